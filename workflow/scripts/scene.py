"""rule scene: write the synthetic lake scene (the matched point's scene settings from its choice)."""

import msgutil.data.scene  # noqa: F401 - the stage imports it inside; here its import is start-up (msgutil.jobs)
from msgutil.stages import data
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    data.scene(snakemake.params.config, snakemake.output[0], next(iter(snakemake.input.choice), None))
