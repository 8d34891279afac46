calibrated:
  distance: 0.8417597383931313
  ego_reward: 2.1781048844617802e-06
  reward: 2.6594018969123926e-06
controls:
- distance
distance: 0.84176
ego_reward: 2.1781e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 330
per_quantile_set: false
percentile: 25
raw:
  distance: 0.8417597383931313
  ego_reward: 2.1781048844617802e-06
  reward: 2.6594018969123926e-06
reward: 2.6594e-06
runs: always
source: calibrate
statistic: expected
