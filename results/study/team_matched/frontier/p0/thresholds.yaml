controls:
- distance
distance: 0.0
ego_reward: 0.0
percentile: 0
raw:
  distance: 0.0
  ego_reward: 0.0
  reward: 0.0
reward: 0.0
source: frontier
