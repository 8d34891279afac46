calibrated:
  ego_reward: 7.71858706473829e-05
  reward: 0.00010746347322066992
controls: []
ego_reward: 7.71859e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 7.71858706473829e-05
  reward: 0.00010746347322066992
reward: 0.000107463
runs: always
source: calibrate
statistic: expected
