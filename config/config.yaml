# msgutil default configuration: the paper's Experiments section plus the
# interpretations in docs/interpretations.md. Every key is documented in
# config/README.md and validated against workflow/schemas/config.schema.yaml.

field:
  raster: null              # null = the synthetic scene made by rule `scene`
  band_nm: 400
  band_index: null
  band_tolerance_nm: 15
  clip_percentiles: [0.5, 99.5]
  grid_cells: 25            # G x G locations (paper: 25 x 25)
  footprint: 5              # k x k pixels per measurement (paper: 5 x 5)
  window: null
  extent_m: [80, 60]        # paper's lake, used when the raster is not georeferenced
  water_mask:               # NDWI = (G - NIR) / (G + NIR): non-water pixels invalid
    enabled: false          # the synthetic scene's land is already nodata
    green_nm: 560
    nir_nm: 860             # the synthetic scene needs 800 (its reddest band)
    tolerance_nm: 15
    threshold: 0.0          # water iff NDWI > threshold (McFeeters)

scene:
  seed: 2024
  width_px: 200
  height_px: 150
  extent_m: [80, 60]
  wavelengths_nm: [380, 400, 450, 500, 550, 600, 650, 700, 800]
  patch_scales_m: [10, 20, 30]
  water_fraction: 1.0       # water over the whole 80 x 60 m frame (paper); 0.38553 = the former lake

sensor:
  noise_sd: 0.05            # paper: zero-mean Gaussian noise, sd 0.05

gp:
  source: fit               # maximum marginal likelihood on a pilot survey
  length_scale_m: 10.0      # initial guess for the fit
  signal_var: 0.05
  mean: 0.3
  pilot_cells: 20
  length_scale_bounds_m: [0.5, 200.0]
  fixed: {}                 # hold some of them, e.g. {length_scale_m: 20}; the others the free fit's

mission:
  n_robots: 4               # paper: N = 4
  budget: 10                # paper: B_T = 10 (40 steps in total)
  spread_alpha: 0.2         # paper: alpha = 0.2
  objective_c: 1.0e-6
  tie_rtol: 1.0e-9

planner:
  reads_values: false       # true: every in-mission model's prior mean is its own sample mean

network:
  eta: 0.4                  # paper: eta = 0.4
  radius_m: 15.0            # paper: r = 15.0
  distance_unit: m          # r, 1/eta and robot distances in metres between cell centres

thresholds:
  source: calibrate         # 25th percentile of observed utilities (paper's procedure)
  percentile: 25
  per_quantile_set: false   # one (T_rw, T_ego) pair for all quantile sets, as in the paper
  statistic: expected       # percentile of the expected U (eq. 12), as in the paper
  runs: always              # calibrated on missions that send every message, as in the paper
  reward: 2.8e-4            # paper's T_rw, used only with source: fixed
  ego_reward: 8.3e-5        # paper's T_ego, used only with source: fixed

experiment:
  methods: [action, always, ego_reward, never, reward]
  quantile_sets:
    quartiles: [0.25, 0.5, 0.75]
    median_extrema: [0.5, 0.9, 0.99]
    extrema: [0.9, 0.95, 0.99]
  seeds: [0, 1, 2, 3, 4]
  calibration_seeds: [1000, 1001, 1002]
  handshake: [false, true]
  controls: [distance, random]    # not in the paper: no handshake, not in Table I (docs/interpretations.md, Controls)
  random_probabilities: [0.25, 0.5, 0.75]   # methods random_p25, random_p50, random_p75
  custom_methods: {}              # users' methods {short name: module:attribute} (docs/extending.md)
  example_paths:
    quantile_set: extrema
    seed: 0
    methods: [action, reward]

output:
  dir: results   # the committed tables and statistics are this configuration's

statistics:
  n_resamples: 2000   # seed-bootstrap resamples per CI (at least 2,000)
  seed: 0
  margins:            # smallest effects of interest: a 95% CI strictly inside +-margin is "negligible"
    rmse_pct: 1.84    #   pp of RMSE change: the paper's smallest reported RMSE effect (Action, -1.84%)
    load_pct: 10.0    #   pp of load change: the smallest load difference the paper concludes from (52.5 vs 42.5)
    count: 0.01       #   transmissions per step, per step (time trends): < 0.4 per step over 40 steps
    rmse: 5.0e-4      #   field units (handshake's paired difference): 1% of the sensor noise sd

compute:
  blas_threads: 1
  cells_per_batch: 100      # cells per job (1 = one job per cell)
  job_budget: null          # at most this many cluster jobs for study and frontier (workflow/profiles/slurm: 400)
  use_published: true       # read the study's published per-seed data (docs/data.md) instead of simulating it

frontier:                   # `snakemake --cores 2 frontier`: thresholds swept at these points
  percentiles: [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 95, 99, 100]   # 0: T = 0 (send all); 100: largest finite utility
  methods: [action, ego_reward, reward]
  points: [default, jasper_reservoir, team_matched, gp_l40]
  random_probabilities: [1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05]   # p runs in root p<100 (1 - p)>
  dense_controls:           # more control settings, in root <point>/frontier/controls (devices of the frontier only)
    distance_percentiles: [2.5, 5, 7.5, 12.5, 15, 17.5, 22.5, 25, 27.5, 32.5, 35, 37.5, 42.5, 45, 47.5, 52.5, 55,
                           57.5, 62.5, 65, 67.5, 72.5, 75, 77.5, 82.5, 85, 87.5, 92.5, 97.5]
    send_at_atom: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]   # distance at its atom U = 1/2, sending with this probability
    random_probabilities: [0.95, 0.85, 0.75, 0.65, 0.55, 0.45, 0.35, 0.25, 0.15]

study:                      # `snakemake --cores 2 study`: each point is a whole replication
  dir: results/study
  seeds: 30                 # evaluation seeds per point
  second_stage:             # more seeds per point from the first stage's CI widths (docs/interpretations.md)
    plan: config/second_stage_run.yaml  # a plan written by `msgutil plan-seeds` (null: study.seeds everywhere)
    cap: 150                #   the most seeds a plan gives a point
  match_team:               # point `team_matched`: GP length scale x patch scale nearest the paper's
    target_successful: 44.93        #   Always successful mean and Never median RMSE increase,
    target_never_rmse_pct: 73.98    #   from Always and Never cells only
    length_scales_m: [5, 10, 20, 30, 40]
    smallest_patch_m: [5, 10, 20]   # full-frame scene, patch_scales_m = [s, 2s, 3s]
    seeds: 10
    distance: relative_l1           # |S / S* - 1| + |R / R* - 1|, fixed before any candidate runs
  match:                    # point `matched`: the scene whose Always row is nearest the paper's
    target_successful: 44.93
    water_fraction: [0.4, 0.7, 1.0]
    smallest_patch_m: [5, 10, 20]   # patch_scales_m = [s, 2s, 3s]
  points:                   # name: overrides on this file (merged key by key)
    default: {}
    lake_mask:              # the former default: an irregular lake, 209 of 625 cells
      scene: {water_fraction: 0.38553}
    patch_5m:
      scene: {patch_scales_m: [5, 10, 15]}
    patch_20m:
      scene: {patch_scales_m: [20, 40, 60]}
    patch_40m:
      scene: {patch_scales_m: [40, 80, 120]}
    jasper_ridge:           # real AVIRIS scene, every pixel valid (config/jasper_ridge.yaml)
      field: {raster: data/jasper_ridge/jasperRidge2_R198.img}
    jasper_reservoir:       # its reservoir alone, NDWI water mask (config/jasper_reservoir.yaml)
      field:
        raster: data/jasper_ridge/jasperRidge2_R198.img
        window: [0, 2, 100, 61]
        extent_m: [48.8, 80.0]
        water_mask: {enabled: true, threshold: 0.2}
      gp: {fixed: {length_scale_m: 0.5}}   # its free fit ends on the lower bound
    per_set_thresholds:
      thresholds: {per_quantile_set: true}
    per_teammate_u:
      thresholds: {statistic: per_teammate}
    own_run_calibration:
      thresholds: {runs: own}
    fixed_thresholds:       # the paper's T_rw = 2.8e-4, T_ego = 8.3e-5
      thresholds: {source: fixed}
    radius_cells:           # r = 15 and eta = 0.4 read in cell widths
      network: {distance_unit: cells}
    gp_l10:                 # GP readings: length scale held (m), signal variance and mean the free fit's
      gp: {fixed: {length_scale_m: 10}}
    gp_l20:
      gp: {fixed: {length_scale_m: 20}}
    gp_l40:
      gp: {fixed: {length_scale_m: 40}}
    gp_zero_mean:           # prior mean 0 (scikit-learn's default), the rest the free fit's
      gp: {fixed: {mean: 0}}
    reads_values:           # planning reads values: sample-mean prior in every in-mission model
      planner: {reads_values: true}
    reads_values_l40:       # the same with the length scale held at 40 m (as gp_l40)
      planner: {reads_values: true}
      gp: {fixed: {length_scale_m: 40}}
