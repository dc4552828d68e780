# docs/robustness.md: case1 under RAC against the tracker's attitude noise σ (rad; default
# 0.0005), 200 seeds per level.
name: case1_attitude_noise
scenario: case1
seeds: [1, 200]
factors:
  sensors.attitude_noise: [0.0002, 0.0005, 0.001, 0.0015, 0.002, 0.003]
