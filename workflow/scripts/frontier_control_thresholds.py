"""rule frontier_control_thresholds: the thresholds of the frontier's dense control settings."""

from msgutil.stages import calibration
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    calibration.frontier_control_thresholds(snakemake.input[0], snakemake.params.methods, snakemake.output[0])
