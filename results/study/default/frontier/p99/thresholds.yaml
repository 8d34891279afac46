controls:
- distance
distance: 0.958131
ego_reward: 0.00233792
percentile: 99
raw:
  distance: 0.958131401422281
  ego_reward: 0.002337917785044132
  reward: 0.0023327431251161414
reward: 0.00233274
source: frontier
