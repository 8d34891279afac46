controls:
- distance
distance: 0.906502
ego_reward: 0.00115336
percentile: 95
raw:
  distance: 0.9065015218886873
  ego_reward: 0.001153355350007193
  reward: 0.0012478758977679306
reward: 0.00124788
source: frontier
