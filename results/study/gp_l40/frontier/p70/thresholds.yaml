controls:
- distance
distance: 0.615471
ego_reward: 0.000515337
percentile: 70
raw:
  distance: 0.6154714005989758
  ego_reward: 0.000515336740189335
  reward: 0.0005993208898468809
reward: 0.000599321
source: frontier
