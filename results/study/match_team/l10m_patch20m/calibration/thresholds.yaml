calibrated:
  ego_reward: 3.014822277253183e-05
  reward: 9.306379676055739e-05
controls: []
ego_reward: 3.01482e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 3.014822277253183e-05
  reward: 9.306379676055739e-05
reward: 9.30638e-05
runs: always
source: calibrate
statistic: expected
