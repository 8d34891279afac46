# A tiny study for CI and quick checks: the small configuration, three points (one of them
# a GP reading), two seeds, a 2-candidate matched-environment grid, a 2-candidate
# team-matched grid (10 seeds of Always and Never) and a 3-percentile frontier with a small
# controls root. On top of
# config/config.yaml and config/small.yaml:
#   snakemake --cores 2 study frontier --configfile config/config.yaml config/small.yaml config/small_study.yaml
study:
  dir: results/small/study
  seeds: 2
  match:
    water_fraction: [0.5, 1.0]
    smallest_patch_m: [10]
  match_team:
    length_scales_m: [5, 20]
    smallest_patch_m: [10]
  points:          # config files merge key by key: null removes a point of config.yaml
    default: {}
    fixed_thresholds:
      thresholds: {source: fixed}
    lake_mask: null
    patch_5m: null
    patch_20m: null
    patch_40m: null
    jasper_ridge: null
    jasper_reservoir: null
    per_set_thresholds: null
    per_teammate_u: null
    own_run_calibration: null
    radius_cells: null
    gp_l10: null
    gp_l40: null
    gp_zero_mean: null
    reads_values: null
    reads_values_l40: null
frontier:
  percentiles: [0, 50, 95]
  random_probabilities: [1.0, 0.5, 0.05]   # the random control in the same three roots
  points: [default]
  dense_controls:                          # one setting of each kind in the controls root
    distance_percentiles: [75]
    send_at_atom: [0.5]
    random_probabilities: [0.25]
