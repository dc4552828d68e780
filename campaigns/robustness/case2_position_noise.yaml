# docs/robustness.md: case2 under RAC against the tracker's position noise σ (m; default
# 0.0005), 200 seeds per level.
name: case2_position_noise
scenario: case2
seeds: [1, 200]
factors:
  sensors.position_noise: [0.0002, 0.0005, 0.001, 0.002, 0.003]
