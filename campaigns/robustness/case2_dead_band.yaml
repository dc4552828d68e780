# docs/robustness.md: case2 under RAC with each rounding of a thrust demand inside the
# thrusters' dead band (docs/simulation.md, "Thrusters"), 200 seeds each.
name: case2_dead_band
scenario: case2
seeds: [1, 200]
factors:
  controller.dead_band: [nearest, zero, edge]
