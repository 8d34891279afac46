calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 1.41463
log_marginal_likelihood: 1121.8386669088475
mean: 0.275391
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 1.4146331323931363
  mean: 0.27539073091261085
  noise_var: 0.0025000000000000005
  signal_var: 0.02126966793838696
signal_var: 0.0212697
source: fit
