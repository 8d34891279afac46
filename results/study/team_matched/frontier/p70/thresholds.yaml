controls:
- distance
distance: 0.615471
ego_reward: 0.000371173
percentile: 70
raw:
  distance: 0.6154714005989758
  ego_reward: 0.00037117265699657787
  reward: 0.0005610409134510883
reward: 0.000561041
source: frontier
