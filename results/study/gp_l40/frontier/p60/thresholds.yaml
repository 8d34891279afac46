controls:
- distance
distance: 0.568941
ego_reward: 0.000330091
percentile: 60
raw:
  distance: 0.5689407403645225
  ego_reward: 0.0003300908169391891
  reward: 0.00044986852638363603
reward: 0.000449869
source: frontier
