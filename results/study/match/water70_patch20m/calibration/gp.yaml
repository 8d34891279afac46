calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 7.38845
log_marginal_likelihood: 1887.4963939932134
mean: 0.309535
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 7.388447051494803
  mean: 0.3095348802557154
  noise_var: 0.0025000000000000005
  signal_var: 0.03522961561388234
signal_var: 0.0352296
source: fit
