# docs/robustness.md: case2 under RAC against the computation delay, 0 to 2 T (T = 0.05 s: the
# command computed from the sample at kT acts from kT + delay), 200 seeds per level.
name: case2_delay
scenario: case2
seeds: [1, 200]
factors:
  controller.delay: [0, 0.0125, 0.025, 0.05, 0.075, 0.1]
