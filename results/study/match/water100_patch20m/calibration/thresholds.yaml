calibrated:
  ego_reward: 9.79463289574009e-06
  reward: 2.4828397842212706e-05
controls: []
ego_reward: 9.79463e-06
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 9.79463289574009e-06
  reward: 2.4828397842212706e-05
reward: 2.48284e-05
runs: always
source: calibrate
statistic: expected
