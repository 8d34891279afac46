"""rule stats: the handshake Wilcoxon signed-rank test."""

from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.stats(snakemake.input.cells, snakemake.output[0])
