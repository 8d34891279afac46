calibrated:
  distance: 0.6350406538401996
  ego_reward: 1.0965007021250936e-06
  reward: 1.3593969963896677e-06
controls:
- distance
distance: 0.635041
ego_reward: 1.0965e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  distance: 0.6350406538401996
  ego_reward: 1.0965007021250936e-06
  reward: 1.3593969963896677e-06
reward: 1.3594e-06
runs: always
source: calibrate
statistic: expected
