calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 7.24927
log_marginal_likelihood: 1849.1736224570234
mean: 0.334841
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 7.2492741446216895
  mean: 0.33484050322183345
  noise_var: 0.0025000000000000005
  signal_var: 0.046452349490809876
signal_var: 0.0464523
source: fit
