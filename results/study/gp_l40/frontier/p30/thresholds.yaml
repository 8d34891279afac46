controls:
- distance
distance: 0.5
ego_reward: 9.46786e-05
percentile: 30
raw:
  distance: 0.5
  ego_reward: 9.467861473170273e-05
  reward: 0.00014374570241224125
reward: 0.000143746
source: frontier
