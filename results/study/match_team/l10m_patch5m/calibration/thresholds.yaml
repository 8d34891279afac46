calibrated:
  ego_reward: 5.036382384284135e-05
  reward: 0.0001338128061074286
controls: []
ego_reward: 5.03638e-05
observed_count:
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 5.036382384284135e-05
  reward: 0.0001338128061074286
reward: 0.000133813
runs: always
source: calibrate
statistic: expected
