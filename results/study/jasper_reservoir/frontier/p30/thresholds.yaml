controls:
- distance
distance: 0.650283
ego_reward: 5.19994e-06
percentile: 30
raw:
  distance: 0.650283096599551
  ego_reward: 5.199940320741007e-06
  reward: 6.390780310015193e-06
reward: 6.39078e-06
source: frontier
