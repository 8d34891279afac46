calibration_seeds:
- 1000
- 1001
- 1002
fixed:
  length_scale_m: 0.5
free_fit:
  length_scale_m: 0.5
  mean: 0.4864112573222582
  noise_var: 0.0025000000000000005
  signal_var: 0.037662413849965215
length_scale_m: 0.5
log_marginal_likelihood: 819.4521786003422
mean: 0.486411
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 0.5
  mean: 0.4864112573222582
  noise_var: 0.0025000000000000005
  signal_var: 0.037662413849965215
signal_var: 0.0376624
source: fit
