calibrated:
  distance: 0.5682341355504394
  ego_reward: 4.186751975009522e-05
  reward: 9.439669954253223e-05
controls:
- distance
distance: 0.568234
ego_reward: 4.18675e-05
observed_count:
  distance: 360
  ego_reward: 360
  reward: 330
per_quantile_set: false
percentile: 25
raw:
  distance: 0.5682341355504394
  ego_reward: 4.186751975009522e-05
  reward: 9.439669954253223e-05
reward: 9.43967e-05
runs: always
source: calibrate
statistic: expected
