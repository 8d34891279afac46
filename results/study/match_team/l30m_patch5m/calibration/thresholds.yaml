calibrated:
  ego_reward: 8.14503853950773e-05
  reward: 0.00018901657854849803
controls: []
ego_reward: 8.14504e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 8.14503853950773e-05
  reward: 0.00018901657854849803
reward: 0.000189017
runs: always
source: calibrate
statistic: expected
