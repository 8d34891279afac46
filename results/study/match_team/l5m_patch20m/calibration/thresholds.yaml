calibrated:
  ego_reward: 5.356895004913711e-06
  reward: 1.1746492079007923e-05
controls: []
ego_reward: 5.3569e-06
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 5.356895004913711e-06
  reward: 1.1746492079007923e-05
reward: 1.17465e-05
runs: always
source: calibrate
statistic: expected
