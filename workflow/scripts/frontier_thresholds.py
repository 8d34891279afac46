"""rule frontier_thresholds: T_rw and T_ego at one percentile of the calibration utilities."""

from msgutil.stages import calibration as pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    pipeline.frontier_thresholds(snakemake.input[0], snakemake.params.percentile, snakemake.output[0])
