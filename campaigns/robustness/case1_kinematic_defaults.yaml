# docs/robustness.md: case1 under the kinematic baseline at the default settings,
# tracker-noise seeds 1-1000 (scripts/robustness-study.sh runs it).
name: case1_kinematic_defaults
scenario: case1
overrides: {controller.type: kinematic}
seeds: [1, 1000]
