controls:
- distance
distance: 0.775311
ego_reward: 0.000264839
percentile: 80
raw:
  distance: 0.7753107965776901
  ego_reward: 0.000264839366232899
  reward: 0.0006782441949911033
reward: 0.000678244
source: frontier
