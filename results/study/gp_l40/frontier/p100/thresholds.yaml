controls:
- distance
distance: 0.958131
ego_reward: 0.00482353
percentile: 100
raw:
  distance: 0.958131401422281
  ego_reward: 0.004823526453103984
  reward: 0.0033317647337513744
reward: 0.00333176
source: frontier
