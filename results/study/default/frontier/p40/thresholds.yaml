controls:
- distance
distance: 0.670339
ego_reward: 1.01516e-05
percentile: 40
raw:
  distance: 0.6703387817608177
  ego_reward: 1.015157821659439e-05
  reward: 2.8605918982809272e-05
reward: 2.86059e-05
source: frontier
