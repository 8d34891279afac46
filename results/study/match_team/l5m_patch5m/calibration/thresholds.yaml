calibrated:
  ego_reward: 1.1229264975619602e-05
  reward: 1.4537483181004884e-05
controls: []
ego_reward: 1.12293e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 1.1229264975619602e-05
  reward: 1.4537483181004884e-05
reward: 1.45375e-05
runs: always
source: calibrate
statistic: expected
