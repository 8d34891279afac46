calibrated:
  ego_reward: 6.895354246741871e-06
  reward: 1.1826841708868374e-05
controls: []
ego_reward: 6.89535e-06
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 6.895354246741871e-06
  reward: 1.1826841708868374e-05
reward: 1.18268e-05
runs: always
source: calibrate
statistic: expected
