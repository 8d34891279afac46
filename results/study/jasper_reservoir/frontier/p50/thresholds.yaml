controls:
- distance
distance: 0.658285
ego_reward: 3.34492e-05
percentile: 50
raw:
  distance: 0.6582847575463653
  ego_reward: 3.344920814868677e-05
  reward: 5.8804686372804826e-05
reward: 5.88047e-05
source: frontier
