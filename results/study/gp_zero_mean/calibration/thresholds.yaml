calibrated:
  distance: 0.6350406538401996
  ego_reward: 5.144573710301446e-06
  reward: 9.03072697460513e-06
controls:
- distance
distance: 0.635041
ego_reward: 5.14457e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  distance: 0.6350406538401996
  ego_reward: 5.144573710301446e-06
  reward: 9.03072697460513e-06
reward: 9.03073e-06
runs: always
source: calibrate
statistic: expected
