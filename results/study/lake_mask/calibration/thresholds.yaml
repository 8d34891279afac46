calibrated:
  distance: 0.6321998495139168
  ego_reward: 9.023370496358363e-06
  reward: 1.9150325333342956e-05
controls:
- distance
distance: 0.6322
ego_reward: 9.02337e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 330
per_quantile_set: false
percentile: 25
raw:
  distance: 0.6321998495139168
  ego_reward: 9.023370496358363e-06
  reward: 1.9150325333342956e-05
reward: 1.91503e-05
runs: always
source: calibrate
statistic: expected
