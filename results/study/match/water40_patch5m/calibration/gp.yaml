calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 0.626217
log_marginal_likelihood: 1114.5406450266216
mean: 0.327089
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 0.6262170412457188
  mean: 0.327088611444725
  noise_var: 0.0025000000000000005
  signal_var: 0.02202274443907762
signal_var: 0.0220227
source: fit
