controls:
- distance
distance: 0.958131
ego_reward: 0.00336588
percentile: 100
raw:
  distance: 0.958131401422281
  ego_reward: 0.0033658816940622103
  reward: 0.002178280897529061
reward: 0.00217828
source: frontier
