"""rule stats: the handshake Wilcoxon signed-rank test."""

from msgutil.stages import outputs as reporting
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    reporting.stats(snakemake.input.cells, snakemake.output[0])
