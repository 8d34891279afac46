action: 7.5059e-06
calibrated:
  distance: 0.6350406538401996
  ego_reward: 2.6390235633399318e-06
  reward: 6.766870956673552e-06
controls:
- distance
distance: 0.635041
ego_reward: 2.74623e-06
observed_count:
  distance: 360
  ego_reward: 360
  reward: 303
own_rounds:
  action:
  - next: 7.490801864131594e-06
    observed: 285
    threshold: 6.76687e-06
  - next: 7.505904004148312e-06
    observed: 282
    threshold: 7.4908e-06
  ego_reward:
  - next: 2.746230541140417e-06
    observed: 360
    threshold: 2.63902e-06
  - next: 2.746230541140417e-06
    observed: 360
    threshold: 2.74623e-06
  reward:
  - next: 6.9230273321244665e-06
    observed: 303
    threshold: 6.76687e-06
  - next: 6.9230273321244665e-06
    observed: 303
    threshold: 6.92303e-06
per_quantile_set: false
percentile: 25
raw:
  action: 7.5059e-06
  distance: 0.6350406538401996
  ego_reward: 2.74623e-06
  reward: 6.92303e-06
reward: 6.92303e-06
runs: own
source: calibrate
statistic: expected
