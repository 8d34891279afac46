controls:
- distance
distance: 0.850999
ego_reward: 0.000752027
percentile: 90
raw:
  distance: 0.8509991765837439
  ego_reward: 0.0007520266095501627
  reward: 0.0008524648419023094
reward: 0.000852465
source: frontier
