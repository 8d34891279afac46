# Numbers the paper reports, as data. Source: the paper's LaTeX, Table I
# (\label{tab:comms}, the tabular after "\begin{table*}") and the sections
# "Experiments and Discussion" / "Oracle Handshaking". Percentages are in percent;
# null marks the paper's "--". The paper prints Never's successful median decrease
# as "100.0" without a percent sign; it is stored as 100.0 here.

experiment:
  n_experiments: 60          # "resulting in 60 total instances" (3 sets x 5 seeds per method)
  n_robots: 4                # N
  budget: 10                 # B_T
  steps: 40                  # N * B_T global planning steps
  max_attempted: 120         # 40 x (N - 1)
  seeds_per_set: 5
  quantile_sets:
    quartiles: [0.25, 0.5, 0.75]
    median_extrema: [0.5, 0.9, 0.99]
    extrema: [0.9, 0.95, 0.99]
  spread_alpha: 0.2
  eta: 0.4
  radius_m: 15.0
  thresholds:
    reward: 2.8e-4           # T_rw, used by Reward and Action
    ego_reward: 8.3e-5       # T_ego, used by Ego-reward

table_one:                   # rows exactly as in the LaTeX table
  Action:
    attempted_mean: 66.6
    attempted_sd: 27.95
    attempted_median_decrease_pct: 42.5
    successful_mean: 38.2
    successful_sd: 23.85
    successful_median_decrease_pct: 24.32
    rmse_median_increase_pct: -1.84
  Always:
    attempted_mean: 120.0
    attempted_sd: 0.0
    attempted_median_decrease_pct: null
    successful_mean: 44.93
    successful_sd: 16.78
    successful_median_decrease_pct: null
    rmse_median_increase_pct: null
  Ego-reward:
    attempted_mean: 76.2
    attempted_sd: 28.33
    attempted_median_decrease_pct: 27.5
    successful_mean: 34.4
    successful_sd: 20.27
    successful_median_decrease_pct: 32.2
    rmse_median_increase_pct: 5.96
  Never:
    attempted_mean: 0.0
    attempted_sd: 0.0
    attempted_median_decrease_pct: 100.0
    successful_mean: 0.0
    successful_sd: 0.0
    successful_median_decrease_pct: 100.0
    rmse_median_increase_pct: 73.98
  Reward:
    attempted_mean: 68.2
    attempted_sd: 32.1
    attempted_median_decrease_pct: 52.5
    successful_mean: 36.0
    successful_sd: 22.77
    successful_median_decrease_pct: 35.96
    rmse_median_increase_pct: 16.03

handshake_wilcoxon:          # "Wilcoxon signed-rank test T = 1143, p <= 0.05", one-sided
  T: 1143
  p_max: 0.05
  direction: handshake lower

claims:                      # the headline claims; report.py evaluates each by a written rule
  action_load: "Action cuts attempted load by ~42.5% vs Always (more than 40%)."
  action_successful: "Action's cut in successful transmissions is smaller than its cut in attempted ones (24.32% < 42.5%; caption: less than 25%)."
  action_rmse: "Action does not worsen the final error: median RMSE change -1.84% (<= 0)."
  reward_tradeoff: "Reward has the largest load decrease excluding Never (52.5%) but the largest RMSE increase of the proposed methods (+16.03%)."
  ego_tradeoff: "Ego-reward has the smallest load decrease (27.5%) with a small RMSE increase (+5.96%, below Reward's)."
  never_rmse: "Never (no communication) has the largest RMSE increase (+73.98%)."
  always_load: "Always attempts 40 x (N - 1) = 120 transmissions in every run (sd 0)."
  handshake: "The oracle handshake significantly lowers RMSE (one-sided Wilcoxon T = 1143, p <= 0.05)."
