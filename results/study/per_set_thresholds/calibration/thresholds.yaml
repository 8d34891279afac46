by_quantile_set:
  extrema:
    distance: 0.635041
    ego_reward: 3.25261e-05
    raw:
      distance: 0.6350406538401996
      ego_reward: 3.2526118548397085e-05
      reward: 9.816591280085361e-05
    reward: 9.81659e-05
  median_extrema:
    distance: 0.635041
    ego_reward: 1.55252e-05
    raw:
      distance: 0.6350406538401996
      ego_reward: 1.55252432415649e-05
      reward: 8.510828875903196e-05
    reward: 8.51083e-05
  quartiles:
    distance: 0.635041
    ego_reward: 8.28688e-07
    raw:
      distance: 0.6350406538401996
      ego_reward: 8.286880337011897e-07
      reward: 2.087260587808832e-06
    reward: 2.08726e-06
calibrated:
  distance: 0.6350406538401996
  ego_reward: 2.6390235633399318e-06
  reward: 6.766870956673552e-06
controls:
- distance
distance: 0.635041
ego_reward: 2.63902e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: true
percentile: 25
raw:
  distance: 0.6350406538401996
  ego_reward: 2.6390235633399318e-06
  reward: 6.766870956673552e-06
reward: 6.76687e-06
runs: always
source: calibrate
statistic: expected
