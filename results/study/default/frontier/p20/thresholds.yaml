controls:
- distance
distance: 0.62328
ego_reward: 1.99215e-06
percentile: 20
raw:
  distance: 0.6232797574631097
  ego_reward: 1.9921520923976913e-06
  reward: 4.675615688799783e-06
reward: 4.67562e-06
source: frontier
