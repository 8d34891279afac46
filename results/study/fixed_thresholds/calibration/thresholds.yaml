calibrated:
  distance: 0.6350406538401996
  ego_reward: 2.6390235633399318e-06
  reward: 6.766870956673552e-06
controls:
- distance
distance: 0.635041
ego_reward: 8.3e-05
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  distance: 0.6350406538401996
  ego_reward: 8.3e-05
  reward: 0.00028
reward: 0.00028
runs: always
source: fixed
statistic: expected
