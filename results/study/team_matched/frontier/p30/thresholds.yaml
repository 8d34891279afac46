controls:
- distance
distance: 0.5
ego_reward: 8.57525e-05
percentile: 30
raw:
  distance: 0.5
  ego_reward: 8.575252137262434e-05
  reward: 0.00025515418573546813
reward: 0.000255154
source: frontier
