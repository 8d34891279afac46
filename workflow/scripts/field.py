"""rule field: preprocess the raster's band into the field."""

from msgutil.stages import data
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    data.field(snakemake.params.config, snakemake.input.raster, snakemake.output.npz, snakemake.output.png)
