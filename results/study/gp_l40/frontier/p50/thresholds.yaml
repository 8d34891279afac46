controls:
- distance
distance: 0.562666
ego_reward: 0.000213644
percentile: 50
raw:
  distance: 0.5626660770146102
  ego_reward: 0.00021364395380279655
  reward: 0.00031732517909888826
reward: 0.000317325
source: frontier
