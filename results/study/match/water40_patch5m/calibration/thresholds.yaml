calibrated:
  ego_reward: 5.369151762346949e-06
  reward: 6.0136310685940555e-06
controls: []
ego_reward: 5.36915e-06
observed_count:
  ego_reward: 360
  reward: 330
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 5.369151762346949e-06
  reward: 6.0136310685940555e-06
reward: 6.01363e-06
runs: always
source: calibrate
statistic: expected
