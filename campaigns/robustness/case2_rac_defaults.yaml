# docs/robustness.md: case2 under RAC at the default settings,
# tracker-noise seeds 1-1000 (scripts/robustness-study.sh runs it).
name: case2_rac_defaults
scenario: case2
overrides: {controller.type: rac}
seeds: [1, 1000]
