controls:
- distance
distance: 0.510451
ego_reward: 0.000127289
percentile: 40
raw:
  distance: 0.510451341633677
  ego_reward: 0.00012728873181822012
  reward: 0.0002864071405144206
reward: 0.000286407
source: frontier
