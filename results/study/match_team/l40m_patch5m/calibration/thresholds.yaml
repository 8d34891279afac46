calibrated:
  ego_reward: 7.010216298671947e-05
  reward: 0.00015671975881731344
controls: []
ego_reward: 7.01022e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 7.010216298671947e-05
  reward: 0.00015671975881731344
reward: 0.00015672
runs: always
source: calibrate
statistic: expected
