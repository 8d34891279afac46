controls:
- distance
distance: 0.562666
ego_reward: 0.000177964
percentile: 50
raw:
  distance: 0.5626660770146102
  ego_reward: 0.00017796434354045787
  reward: 0.0003733571961270163
reward: 0.000373357
source: frontier
