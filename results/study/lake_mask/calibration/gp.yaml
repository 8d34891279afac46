calibration_seeds:
- 1000
- 1001
- 1002
length_scale_m: 3.21971
log_marginal_likelihood: 1740.5967182507309
mean: 0.232546
noise_var: 0.0025
pilot_points: 1500
raw:
  length_scale_m: 3.21971039147847
  mean: 0.23254636959921757
  noise_var: 0.0025000000000000005
  signal_var: 0.015083950261984851
signal_var: 0.015084
source: fit
