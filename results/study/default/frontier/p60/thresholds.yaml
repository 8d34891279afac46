controls:
- distance
distance: 0.747832
ego_reward: 4.4356e-05
percentile: 60
raw:
  distance: 0.7478319888818624
  ego_reward: 4.435596872382957e-05
  reward: 0.0001826045795500915
reward: 0.000182605
source: frontier
