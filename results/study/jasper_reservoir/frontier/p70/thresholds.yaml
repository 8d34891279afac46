controls:
- distance
distance: 0.664067
ego_reward: 0.000130739
percentile: 70
raw:
  distance: 0.6640665870600283
  ego_reward: 0.00013073888762665423
  reward: 0.0002419376801097522
reward: 0.000241938
source: frontier
