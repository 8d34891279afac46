controls:
- distance
distance: 0.570427
ego_reward: 8.91046e-07
percentile: 10
raw:
  distance: 0.5704266539187042
  ego_reward: 8.910456900607717e-07
  reward: 2.364493283534494e-06
reward: 2.36449e-06
source: frontier
