calibrated:
  distance: 0.5
  ego_reward: 3.375389789009226e-05
  reward: 8.06388871038077e-05
controls:
- distance
distance: 0.5
ego_reward: 3.37539e-05
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
per_quantile_set: false
percentile: 25
raw:
  distance: 0.5
  ego_reward: 3.375389789009226e-05
  reward: 8.06388871038077e-05
reward: 8.06389e-05
runs: always
source: calibrate
statistic: expected
