calibrated:
  distance: 0.5
  ego_reward: 7.201425991462375e-05
  reward: 0.00023156223990739543
controls:
- distance
distance: 0.5
ego_reward: 7.20143e-05
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  distance: 0.5
  ego_reward: 7.201425991462375e-05
  reward: 0.00023156223990739543
reward: 0.000231562
runs: always
source: calibrate
statistic: expected
