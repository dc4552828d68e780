# How often does case 2 keep its bands as the tracker's attitude noise grows? 20 seeds at each of
# four noise levels (docs/campaign_format.md). uvms sweep campaigns/case2_attitude_noise.yaml
name: case2_attitude_noise
scenario: case2
seeds: [1, 20]                 # replicate r runs with scenario seed 1 + r
factors:
  sensors.attitude_noise: [0.0005, 0.001, 0.0015, 0.002]   # rad, a grid
