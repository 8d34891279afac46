calibrated:
  distance: 0.8879532465537515
  ego_reward: 2.6763578935527288e-06
  reward: 3.7815317526656575e-06
controls:
- distance
distance: 0.887953
ego_reward: 2.67636e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 333
per_quantile_set: false
percentile: 25
raw:
  distance: 0.8879532465537515
  ego_reward: 2.6763578935527288e-06
  reward: 3.7815317526656575e-06
reward: 3.78153e-06
runs: always
source: calibrate
statistic: expected
