"""rule fit_gp: GP hyperparameters from the pilot survey."""

from msgutil.stages import calibration as pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    pipeline.fit_gp(snakemake.params.config, snakemake.input.field, snakemake.output[0])
