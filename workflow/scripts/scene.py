"""rule scene: write the synthetic lake scene."""

from msgutil import pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    pipeline.scene(snakemake.config, snakemake.output[0])
