calibrated:
  ego_reward: 2.6390235633399318e-06
  reward: 6.766870956673552e-06
controls: []
ego_reward: 2.63902e-06
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 2.6390235633399318e-06
  reward: 6.766870956673552e-06
reward: 6.76687e-06
runs: always
source: calibrate
statistic: expected
