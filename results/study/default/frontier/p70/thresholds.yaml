controls:
- distance
distance: 0.786356
ego_reward: 0.000110679
percentile: 70
raw:
  distance: 0.7863563946431826
  ego_reward: 0.00011067892337847691
  reward: 0.00030016219723265456
reward: 0.000300162
source: frontier
