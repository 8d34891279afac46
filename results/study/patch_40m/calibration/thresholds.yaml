calibrated:
  distance: 0.5
  ego_reward: 3.3053614134417586e-05
  reward: 9.465821001437983e-05
controls:
- distance
distance: 0.5
ego_reward: 3.30536e-05
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  distance: 0.5
  ego_reward: 3.3053614134417586e-05
  reward: 9.465821001437983e-05
reward: 9.46582e-05
runs: always
source: calibrate
statistic: expected
