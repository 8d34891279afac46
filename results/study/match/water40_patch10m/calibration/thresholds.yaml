calibrated:
  ego_reward: 1.1434998024174221e-05
  reward: 1.6054044026661222e-05
controls: []
ego_reward: 1.1435e-05
observed_count:
  ego_reward: 360
  reward: 330
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 1.1434998024174221e-05
  reward: 1.6054044026661222e-05
reward: 1.6054e-05
runs: always
source: calibrate
statistic: expected
