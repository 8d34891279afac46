calibrated:
  ego_reward: 1.7968383420674796e-06
  reward: 2.9608015858945767e-06
controls: []
ego_reward: 1.79684e-06
observed_count:
  ego_reward: 360
  reward: 324
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 1.7968383420674796e-06
  reward: 2.9608015858945767e-06
reward: 2.9608e-06
runs: always
source: calibrate
statistic: expected
