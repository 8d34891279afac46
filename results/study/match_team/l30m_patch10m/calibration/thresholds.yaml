calibrated:
  ego_reward: 7.932200853376003e-05
  reward: 0.00011379246167504165
controls: []
ego_reward: 7.9322e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 7.932200853376003e-05
  reward: 0.00011379246167504165
reward: 0.000113792
runs: always
source: calibrate
statistic: expected
