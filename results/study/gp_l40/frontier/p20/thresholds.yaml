controls:
- distance
distance: 0.5
ego_reward: 6.22228e-05
percentile: 20
raw:
  distance: 0.5
  ego_reward: 6.22228344085061e-05
  reward: 8.960067450321947e-05
reward: 8.96007e-05
source: frontier
