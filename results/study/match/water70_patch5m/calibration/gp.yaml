calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 0.662758
log_marginal_likelihood: 1176.993077033717
mean: 0.283605
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 0.6627575014526133
  mean: 0.28360487727587164
  noise_var: 0.0025000000000000005
  signal_var: 0.01847112140789487
signal_var: 0.0184711
source: fit
