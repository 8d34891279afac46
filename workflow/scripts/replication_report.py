"""rule replication_report: results/replication.md."""

from msgutil import pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    pipeline.replication_report(snakemake.config, snakemake.input, snakemake.params.raster, snakemake.output[0])
