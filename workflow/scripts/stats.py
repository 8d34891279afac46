"""rule stats: the handshake Wilcoxon signed-rank test."""

from msgutil import pipeline

with pipeline.job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    pipeline.stats(snakemake.input.cells, snakemake.output[0])
