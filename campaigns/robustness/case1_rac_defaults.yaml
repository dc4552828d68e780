# docs/robustness.md: case1 under RAC at the default settings,
# tracker-noise seeds 1-1000 (scripts/robustness-study.sh runs it).
name: case1_rac_defaults
scenario: case1
overrides: {controller.type: rac}
seeds: [1, 1000]
