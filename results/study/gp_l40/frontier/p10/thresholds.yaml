controls:
- distance
distance: 0.5
ego_reward: 3.46114e-05
percentile: 10
raw:
  distance: 0.5
  ego_reward: 3.461144636185206e-05
  reward: 5.695146214736515e-05
reward: 5.69515e-05
source: frontier
