"""rule scene: write the synthetic lake scene."""

from msgutil import pipeline

with pipeline.job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    pipeline.scene(snakemake.config, snakemake.output[0])
