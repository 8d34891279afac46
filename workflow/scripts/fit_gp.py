"""rule fit_gp: GP hyperparameters from the pilot survey."""

from msgutil.stages import calibration
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    calibration.fit_gp(snakemake.params.config, snakemake.input.field, snakemake.output[0])
