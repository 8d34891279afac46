controls:
- distance
distance: 0.88008
ego_reward: 0.00148001
percentile: 95
raw:
  distance: 0.8800798736425369
  ego_reward: 0.0014800067638367728
  reward: 0.0012941985574857053
reward: 0.0012942
source: frontier
