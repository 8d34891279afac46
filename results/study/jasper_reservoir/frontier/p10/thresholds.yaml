controls:
- distance
distance: 0.621556
ego_reward: 2.33923e-06
percentile: 10
raw:
  distance: 0.621556120244026
  ego_reward: 2.3392260709582745e-06
  reward: 3.0882383650644606e-06
reward: 3.08824e-06
source: frontier
