calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 1.4976
log_marginal_likelihood: 1587.0045413143314
mean: 0.242254
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 1.4975978782735226
  mean: 0.2422537366921833
  noise_var: 0.0025000000000000005
  signal_var: 0.01720307735419763
signal_var: 0.0172031
source: fit
