controls:
- distance
distance: 0.5
ego_reward: 6.08832e-05
percentile: 20
raw:
  distance: 0.5
  ego_reward: 6.088324340664935e-05
  reward: 0.00020250994775622818
reward: 0.00020251
source: frontier
