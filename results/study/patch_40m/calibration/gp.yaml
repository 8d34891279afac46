calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 13.9348
log_marginal_likelihood: 1967.4515096547877
mean: 0.340822
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 13.934757819134507
  mean: 0.3408215414548317
  noise_var: 0.0025000000000000005
  signal_var: 0.04714023130693928
signal_var: 0.0471402
source: fit
