calibrated:
  distance: 0.6325556829217234
  ego_reward: 1.6210556985772564e-06
  reward: 2.672442082289708e-06
controls:
- distance
distance: 0.632556
ego_reward: 1.62106e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  distance: 0.6325556829217234
  ego_reward: 1.6210556985772564e-06
  reward: 2.672442082289708e-06
reward: 2.67244e-06
runs: always
source: calibrate
statistic: expected
