"""rule fit_gp: GP hyperparameters from the pilot survey."""

from msgutil import pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    pipeline.fit_gp(snakemake.config, snakemake.input.field, snakemake.output[0])
