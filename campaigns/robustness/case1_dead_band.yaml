# docs/robustness.md: case1 under RAC with each rounding of a thrust demand inside the
# thrusters' dead band (docs/simulation.md, "Thrusters"), 200 seeds each.
name: case1_dead_band
scenario: case1
seeds: [1, 200]
factors:
  controller.dead_band: [nearest, zero, edge]
