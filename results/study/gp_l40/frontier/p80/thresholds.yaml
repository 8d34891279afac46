controls:
- distance
distance: 0.707753
ego_reward: 0.000752042
percentile: 80
raw:
  distance: 0.7077530094797752
  ego_reward: 0.0007520418139174393
  reward: 0.0007645896470926581
reward: 0.00076459
source: frontier
