"""rule field: preprocess the raster's band into the field."""

import matplotlib.figure  # noqa: F401 - the quick-look's; here its import is start-up (msgutil.jobs)
from msgutil.stages import data
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    data.field(snakemake.params.config, snakemake.input.raster, snakemake.output.npz, snakemake.output.png)
