controls:
- distance
distance: 0.950721
ego_reward: 0.00311982
percentile: 99
raw:
  distance: 0.9507207068559276
  ego_reward: 0.0031198233455372484
  reward: 0.0019304717447524813
reward: 0.00193047
source: frontier
