controls:
- distance
distance: 0.947442
ego_reward: 0.000981395
percentile: 95
raw:
  distance: 0.9474421117765113
  ego_reward: 0.000981394687239521
  reward: 0.0013414622568132014
reward: 0.00134146
source: frontier
