controls:
- distance
distance: 0.88008
ego_reward: 0.00130075
percentile: 95
raw:
  distance: 0.8800798736425369
  ego_reward: 0.001300752120222101
  reward: 0.0010270086689954164
reward: 0.00102701
source: frontier
