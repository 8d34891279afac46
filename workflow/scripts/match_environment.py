"""rule match_environment: the candidate scene whose Always row is closest to the paper's."""

from msgutil.stages import cells
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    cells.match_environment(
        snakemake.params.grid, snakemake.input.cells, snakemake.params.target, snakemake.output[0]
    )
