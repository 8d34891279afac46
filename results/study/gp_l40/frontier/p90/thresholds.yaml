controls:
- distance
distance: 0.825987
ego_reward: 0.00101823
percentile: 90
raw:
  distance: 0.8259869172683926
  ego_reward: 0.0010182302617846356
  reward: 0.0010731896387130738
reward: 0.00107319
source: frontier
