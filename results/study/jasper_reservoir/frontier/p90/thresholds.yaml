controls:
- distance
distance: 0.900089
ego_reward: 0.000571415
percentile: 90
raw:
  distance: 0.900088617928333
  ego_reward: 0.000571415225921593
  reward: 0.0010136829726503371
reward: 0.00101368
source: frontier
