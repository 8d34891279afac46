controls:
- distance
distance: 0.622976
ego_reward: 3.70617e-06
percentile: 20
raw:
  distance: 0.6229762102466795
  ego_reward: 3.7061668521921145e-06
  reward: 4.77507552965389e-06
reward: 4.77508e-06
source: frontier
