calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 3.02765
log_marginal_likelihood: 1602.2249501512672
mean: 0.286345
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 3.027649420098668
  mean: 0.28634484462751353
  noise_var: 0.0025000000000000005
  signal_var: 0.02952075114737403
signal_var: 0.0295208
source: fit
