calibrated:
  distance: 0.6390985422140513
  ego_reward: 4.346601613746989e-06
  reward: 5.608667582592479e-06
controls:
- distance
distance: 0.639099
ego_reward: 4.3466e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 330
per_quantile_set: false
percentile: 25
raw:
  distance: 0.6390985422140513
  ego_reward: 4.346601613746989e-06
  reward: 5.608667582592479e-06
reward: 5.60867e-06
runs: always
source: calibrate
statistic: expected
