calibrated:
  ego_reward: 8.046226726655953e-05
  reward: 0.00021579580553195873
controls: []
ego_reward: 8.04623e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 8.046226726655953e-05
  reward: 0.00021579580553195873
reward: 0.000215796
runs: always
source: calibrate
statistic: expected
