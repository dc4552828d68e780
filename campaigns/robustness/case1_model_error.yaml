# docs/robustness.md: case1 under RAC with the controller's model wrong: its added mass and
# its drag coefficients scaled (the plant keeps its own), a 5 × 5 grid, 40 seeds per cell.
name: case1_model_error
scenario: case1
seeds: [1, 40]
factors:
  controller.added_mass_scale: [0.5, 0.75, 1.0, 1.25, 1.5]
  controller.drag_scale: [0.5, 0.75, 1.0, 1.25, 1.5]
