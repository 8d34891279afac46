controls:
- distance
distance: 0.825987
ego_reward: 0.000916019
percentile: 90
raw:
  distance: 0.8259869172683926
  ego_reward: 0.0009160192877926679
  reward: 0.0008285514275099052
reward: 0.000828551
source: frontier
