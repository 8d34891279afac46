calibrated:
  distance: 0.5
  ego_reward: 7.358440351789373e-05
  reward: 0.00013717635360468696
controls:
- distance
distance: 0.5
ego_reward: 7.35844e-05
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  distance: 0.5
  ego_reward: 7.358440351789373e-05
  reward: 0.00013717635360468696
reward: 0.000137176
runs: always
source: calibrate
statistic: expected
