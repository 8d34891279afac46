"""rule match_environment: the candidate scene whose Always row is closest to the paper's."""

from msgutil.stages import calibration as pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    pipeline.match_environment(
        snakemake.params.grid, snakemake.input.cells, snakemake.params.target, snakemake.output[0]
    )
