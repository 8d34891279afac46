calibrated:
  ego_reward: 8.789303352173917e-05
  reward: 0.0002077310311529688
controls: []
ego_reward: 8.7893e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 8.789303352173917e-05
  reward: 0.0002077310311529688
reward: 0.000207731
runs: always
source: calibrate
statistic: expected
