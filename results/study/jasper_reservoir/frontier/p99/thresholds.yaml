controls:
- distance
distance: 0.976447
ego_reward: 0.00171745
percentile: 99
raw:
  distance: 0.9764470142561367
  ego_reward: 0.0017174524000286278
  reward: 0.0021397518094681614
reward: 0.00213975
source: frontier
