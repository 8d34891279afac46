controls:
- distance
distance: 0.661444
ego_reward: 7.35301e-05
percentile: 60
raw:
  distance: 0.6614442079672738
  ego_reward: 7.353010373959569e-05
  reward: 0.00014222305627814485
reward: 0.000142223
source: frontier
