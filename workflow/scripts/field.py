"""rule field: preprocess the raster's band into the field."""

from msgutil.stages import calibration as pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    pipeline.field(snakemake.params.config, snakemake.input.raster, snakemake.output.npz, snakemake.output.png)
