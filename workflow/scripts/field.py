"""rule field: preprocess the raster's band into the field."""

from msgutil import pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    pipeline.field(snakemake.config, snakemake.input.raster, snakemake.output.npz, snakemake.output.png)
