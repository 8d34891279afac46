"""rule replication_report: <root>/replication.md."""

from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.replication_report(snakemake.params.config, snakemake.input, snakemake.params.raster, snakemake.output[0])
