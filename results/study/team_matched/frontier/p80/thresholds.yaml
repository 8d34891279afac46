controls:
- distance
distance: 0.707753
ego_reward: 0.000483168
percentile: 80
raw:
  distance: 0.7077530094797752
  ego_reward: 0.0004831675271762342
  reward: 0.0006654867902537364
reward: 0.000665487
source: frontier
