controls:
- distance
distance: 0.977501
ego_reward: 0.00323099
percentile: 100
raw:
  distance: 0.9775011124516043
  ego_reward: 0.0032309922345229373
  reward: 0.0025078866675886354
reward: 0.00250789
source: frontier
