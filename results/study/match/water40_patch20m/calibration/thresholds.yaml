calibrated:
  ego_reward: 3.608805107703441e-05
  reward: 6.493639146012349e-05
controls: []
ego_reward: 3.60881e-05
observed_count:
  ego_reward: 360
  reward: 330
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 3.608805107703441e-05
  reward: 6.493639146012349e-05
reward: 6.49364e-05
runs: always
source: calibrate
statistic: expected
