controls:
- distance
distance: 0.647559
ego_reward: 3.82191e-06
percentile: 30
raw:
  distance: 0.6475586080337105
  ego_reward: 3.821912419455178e-06
  reward: 8.560030894499808e-06
reward: 8.56003e-06
source: frontier
