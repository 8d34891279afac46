calibrated:
  distance: 1.0
  ego_reward: 3.6848361686842224e-06
  reward: 7.783324459052312e-06
controls:
- distance
distance: 1.0
ego_reward: 3.68484e-06
observed_count:
  distance: 1080
  ego_reward: 1080
  reward: 990
per_quantile_set: false
percentile: 25
raw:
  distance: 1.0
  ego_reward: 3.6848361686842224e-06
  reward: 7.783324459052312e-06
reward: 7.78332e-06
runs: always
source: calibrate
statistic: per_teammate
