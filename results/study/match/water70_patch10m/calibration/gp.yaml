calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 3.1548
log_marginal_likelihood: 1648.8856866492927
mean: 0.274886
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 3.154798714059449
  mean: 0.27488552756655577
  noise_var: 0.0025000000000000005
  signal_var: 0.02763117307629795
signal_var: 0.0276312
source: fit
