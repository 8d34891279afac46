calibrated:
  ego_reward: 2.2276204762081675e-05
  reward: 6.273609114906085e-05
controls: []
ego_reward: 2.22762e-05
observed_count:
  ego_reward: 360
  reward: 276
per_quantile_set: false
percentile: 25
raw:
  ego_reward: 2.2276204762081675e-05
  reward: 6.273609114906085e-05
reward: 6.27361e-05
runs: always
source: calibrate
statistic: expected
