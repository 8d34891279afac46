calibrated:
  ego_reward: 8.464922686710874e-05
  reward: 0.00028340919920196377
controls: []
ego_reward: 8.46492e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 8.464922686710874e-05
  reward: 0.00028340919920196377
reward: 0.000283409
runs: always
source: calibrate
statistic: expected
