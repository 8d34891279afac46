controls:
- distance
distance: 0.807691
ego_reward: 0.000278864
percentile: 80
raw:
  distance: 0.8076908093272817
  ego_reward: 0.00027886408522727503
  reward: 0.0004668747601886316
reward: 0.000466875
source: frontier
