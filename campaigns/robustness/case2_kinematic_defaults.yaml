# docs/robustness.md: case2 under the kinematic baseline at the default settings,
# tracker-noise seeds 1-1000 (scripts/robustness-study.sh runs it).
name: case2_kinematic_defaults
scenario: case2
overrides: {controller.type: kinematic}
seeds: [1, 1000]
