# A small configuration for quick end-to-end runs and the pipeline tests:
# a 10 x 10 grid with 3 x 3 footprints, 3 robots x 4 steps, 2 seeds (the
# quantile sets are the defaults: config files merge mappings key by key), written to
# results/small. Use it on top of config/config.yaml:
#   snakemake --cores 2 --configfile config/config.yaml config/small.yaml
output:
  dir: results/small
field:
  grid_cells: 10
  footprint: 3
scene:
  width_px: 80
  height_px: 60
gp:
  pilot_cells: 8
mission:
  n_robots: 3
  budget: 4
experiment:
  seeds: [0, 1]
  calibration_seeds: [100]
compute:
  cells_per_batch: 20   # 78 cells (54 + 24 of the controls; 42 simulated, docs/architecture.md) in 3 jobs, so the tests see batching
study:
  second_stage:
    plan: null          # config.yaml's plan gives points up to 126 seeds, which would meet calibration seed 100
