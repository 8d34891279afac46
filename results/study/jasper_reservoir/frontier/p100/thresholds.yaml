controls:
- distance
distance: 0.979355
ego_reward: 0.00214626
percentile: 100
raw:
  distance: 0.9793548911616582
  ego_reward: 0.0021462555098905574
  reward: 0.00271969931389509
reward: 0.0027197
source: frontier
