"""rule replication_report: <root>/replication.md."""

from msgutil.stages import outputs as reporting
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    reporting.replication_report(snakemake.params.config, snakemake.input, snakemake.params.raster, snakemake.output[0])
