# Case 1 under model error: the controller's added mass and drag drawn over ±50 % by a Latin
# hypercube, 200 runs with seeds drawn from the campaign seed (docs/campaign_format.md).
name: case1_model_error
scenario: case1
seed: 7
runs: 200
sampling: latin_hypercube
factors:
  controller.added_mass_scale: {uniform: [0.5, 1.5]}
  controller.drag_scale: {normal: {mean: 1.0, sd: 0.25, bounds: [0.5, 1.5]}}
