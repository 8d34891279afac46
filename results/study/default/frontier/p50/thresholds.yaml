controls:
- distance
distance: 0.735157
ego_reward: 1.89741e-05
percentile: 50
raw:
  distance: 0.7351570062811366
  ego_reward: 1.8974107058580003e-05
  reward: 9.058718016028723e-05
reward: 9.05872e-05
source: frontier
