controls:
- distance
distance: 0.506271
ego_reward: 0.000140687
percentile: 40
raw:
  distance: 0.506270804980206
  ego_reward: 0.00014068708488420046
  reward: 0.0002178136529658255
reward: 0.000217814
source: frontier
