candidates:
  l10m_patch10m:
    always_successful_mean: 43.6
    distance: 0.847969
    gp:
      fixed:
        length_scale_m: 10
    gp_hyperparameters:
      length_scale_m: 10.0
      mean: 0.286345
      signal_var: 0.0295208
    never_rmse_median_increase_pct: 13.4372
    scene:
      patch_scales_m:
      - 10
      - 20
      - 30
      water_fraction: 1.0
  l10m_patch20m:
    always_successful_mean: 43.3
    distance: 0.818978
    gp:
      fixed:
        length_scale_m: 10
    gp_hyperparameters:
      length_scale_m: 10.0
      mean: 0.334841
      signal_var: 0.0464523
    never_rmse_median_increase_pct: 16.0759
    scene:
      patch_scales_m:
      - 20
      - 40
      - 60
      water_fraction: 1.0
  l10m_patch5m:
    always_successful_mean: 42.7
    distance: 0.864376
    gp:
      fixed:
        length_scale_m: 10
    gp_hyperparameters:
      length_scale_m: 10.0
      mean: 0.275391
      signal_var: 0.0212697
    never_rmse_median_increase_pct: 13.7053
    scene:
      patch_scales_m:
      - 5
      - 10
      - 15
      water_fraction: 1.0
  l20m_patch10m:
    always_successful_mean: 38.0
    distance: 0.567834
    gp:
      fixed:
        length_scale_m: 20
    gp_hyperparameters:
      length_scale_m: 20.0
      mean: 0.286345
      signal_var: 0.0295208
    never_rmse_median_increase_pct: 43.3823
    scene:
      patch_scales_m:
      - 10
      - 20
      - 30
      water_fraction: 1.0
  l20m_patch20m:
    always_successful_mean: 39.8
    distance: 1.656335
    gp:
      fixed:
        length_scale_m: 20
    gp_hyperparameters:
      length_scale_m: 20.0
      mean: 0.334841
      signal_var: 0.0464523
    never_rmse_median_increase_pct: -40.1088
    scene:
      patch_scales_m:
      - 20
      - 40
      - 60
      water_fraction: 1.0
  l20m_patch5m:
    always_successful_mean: 36.7
    distance: 1.047272
    gp:
      fixed:
        length_scale_m: 20
    gp_hyperparameters:
      length_scale_m: 20.0
      mean: 0.275391
      signal_var: 0.0212697
    never_rmse_median_increase_pct: 10.054
    scene:
      patch_scales_m:
      - 5
      - 10
      - 15
      water_fraction: 1.0
  l30m_patch10m:
    always_successful_mean: 34.2
    distance: 0.965274
    gp:
      fixed:
        length_scale_m: 30
    gp_hyperparameters:
      length_scale_m: 30.0
      mean: 0.286345
      signal_var: 0.0295208
    never_rmse_median_increase_pct: 20.2366
    scene:
      patch_scales_m:
      - 10
      - 20
      - 30
      water_fraction: 1.0
  l30m_patch20m:
    always_successful_mean: 34.1
    distance: 1.325988
    gp:
      fixed:
        length_scale_m: 30
    gp_hyperparameters:
      length_scale_m: 30.0
      mean: 0.334841
      signal_var: 0.0464523
    never_rmse_median_increase_pct: -6.2843
    scene:
      patch_scales_m:
      - 20
      - 40
      - 60
      water_fraction: 1.0
  l30m_patch5m:
    always_successful_mean: 33.8
    distance: 1.463737
    gp:
      fixed:
        length_scale_m: 30
    gp_hyperparameters:
      length_scale_m: 30.0
      mean: 0.275391
      signal_var: 0.0212697
    never_rmse_median_increase_pct: -15.981
    scene:
      patch_scales_m:
      - 5
      - 10
      - 15
      water_fraction: 1.0
  l40m_patch10m:
    always_successful_mean: 33.2
    distance: 0.439835
    gp:
      fixed:
        length_scale_m: 40
    gp_hyperparameters:
      length_scale_m: 40.0
      mean: 0.286345
      signal_var: 0.0295208
    never_rmse_median_increase_pct: 60.7552
    scene:
      patch_scales_m:
      - 10
      - 20
      - 30
      water_fraction: 1.0
  l40m_patch20m:
    always_successful_mean: 33.9
    distance: 0.384878
    gp:
      fixed:
        length_scale_m: 40
    gp_hyperparameters:
      length_scale_m: 40.0
      mean: 0.334841
      signal_var: 0.0464523
    never_rmse_median_increase_pct: 84.2917
    scene:
      patch_scales_m:
      - 20
      - 40
      - 60
      water_fraction: 1.0
  l40m_patch5m:
    always_successful_mean: 33.2
    distance: 1.04603
    gp:
      fixed:
        length_scale_m: 40
    gp_hyperparameters:
      length_scale_m: 40.0
      mean: 0.275391
      signal_var: 0.0212697
    never_rmse_median_increase_pct: 15.9089
    scene:
      patch_scales_m:
      - 5
      - 10
      - 15
      water_fraction: 1.0
  l5m_patch10m:
    always_successful_mean: 48.2
    distance: 0.981366
    gp:
      fixed:
        length_scale_m: 5
    gp_hyperparameters:
      length_scale_m: 5.0
      mean: 0.286345
      signal_var: 0.0295208
    never_rmse_median_increase_pct: 6.7628
    scene:
      patch_scales_m:
      - 10
      - 20
      - 30
      water_fraction: 1.0
  l5m_patch20m:
    always_successful_mean: 48.1
    distance: 0.981803
    gp:
      fixed:
        length_scale_m: 5
    gp_hyperparameters:
      length_scale_m: 5.0
      mean: 0.334841
      signal_var: 0.0464523
    never_rmse_median_increase_pct: 6.5658
    scene:
      patch_scales_m:
      - 20
      - 40
      - 60
      water_fraction: 1.0
  l5m_patch5m:
    always_successful_mean: 48.7
    distance: 1.048651
    gp:
      fixed:
        length_scale_m: 5
    gp_hyperparameters:
      length_scale_m: 5.0
      mean: 0.275391
      signal_var: 0.0212697
    never_rmse_median_increase_pct: 2.6083
    scene:
      patch_scales_m:
      - 5
      - 10
      - 15
      water_fraction: 1.0
chosen: l40m_patch20m
distance: relative_l1
gp_fixed:
  length_scale_m: 40
scene:
  patch_scales_m:
  - 20
  - 40
  - 60
  water_fraction: 1.0
targets:
  always_successful_mean: 44.93
  never_rmse_median_increase_pct: 73.98
