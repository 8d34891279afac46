controls:
- distance
distance: 0.5
ego_reward: 3.25363e-05
percentile: 10
raw:
  distance: 0.5
  ego_reward: 3.253631472871003e-05
  reward: 0.00012265367344703272
reward: 0.000122654
source: frontier
