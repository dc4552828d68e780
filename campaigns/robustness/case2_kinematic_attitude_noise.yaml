# docs/robustness.md: case2 under the kinematic baseline against the tracker's attitude noise
# σ (rad), 100 seeds per level: whether noise is what makes it fail.
name: case2_kinematic_attitude_noise
scenario: case2
overrides: {controller.type: kinematic}
seeds: [1, 100]
factors:
  sensors.attitude_noise: [0, 0.0002, 0.0005, 0.001, 0.002]
