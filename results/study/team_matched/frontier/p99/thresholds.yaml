controls:
- distance
distance: 0.950721
ego_reward: 0.00218458
percentile: 99
raw:
  distance: 0.9507207068559276
  ego_reward: 0.002184583749701596
  reward: 0.001827681306654703
reward: 0.00182768
source: frontier
