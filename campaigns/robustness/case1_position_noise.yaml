# docs/robustness.md: case1 under RAC against the tracker's position noise σ (m; default
# 0.0005), 200 seeds per level.
name: case1_position_noise
scenario: case1
seeds: [1, 200]
factors:
  sensors.position_noise: [0.0002, 0.0005, 0.001, 0.002, 0.003]
