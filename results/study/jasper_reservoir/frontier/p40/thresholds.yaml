controls:
- distance
distance: 0.655156
ego_reward: 9.52217e-06
percentile: 40
raw:
  distance: 0.6551555485000429
  ego_reward: 9.522170789381448e-06
  reward: 1.1723911772957402e-05
reward: 1.17239e-05
source: frontier
