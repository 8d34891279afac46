calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 3.11075
log_marginal_likelihood: 1767.1670984815307
mean: 0.252206
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 3.1107452400932143
  mean: 0.2522056479519141
  noise_var: 0.0025000000000000005
  signal_var: 0.01761387289178298
signal_var: 0.0176139
source: fit
