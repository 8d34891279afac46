"""rule frontier_thresholds: the thresholds at one percentile of the calibration utilities, or
of the dense control settings."""

from msgutil.stages import calibration
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    calibration.frontier_thresholds(
        snakemake.input[0], snakemake.params.percentile, snakemake.output[0], snakemake.params.methods
    )
