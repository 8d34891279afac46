calibrated:
  ego_reward: 5.090702329518521e-06
  reward: 9.733327573609917e-06
controls: []
ego_reward: 5.0907e-06
observed_count:
  ego_reward: 360
  reward: 330
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 5.090702329518521e-06
  reward: 9.733327573609917e-06
reward: 9.73333e-06
runs: always
source: calibrate
statistic: expected
