"""rule frontier_thresholds: T_rw and T_ego at one percentile of the calibration utilities."""

from msgutil.stages import calibration
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    calibration.frontier_thresholds(snakemake.input[0], snakemake.params.percentile, snakemake.output[0])
