controls:
- distance
distance: 0.568941
ego_reward: 0.000250553
percentile: 60
raw:
  distance: 0.5689407403645225
  ego_reward: 0.0002505534316386396
  reward: 0.0004682149284559477
reward: 0.000468215
source: frontier
