calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 7.1403
log_marginal_likelihood: 1875.2313574033158
mean: 0.365912
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 7.140296852681387
  mean: 0.36591164203566606
  noise_var: 0.0025000000000000005
  signal_var: 0.04130337103930097
signal_var: 0.0413034
source: fit
