"""rule collect: all cells, simulated and published, into one table of cells and one of steps."""

from msgutil.stages import cells
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    cells.collect(
        snakemake.input.json,
        snakemake.input.steps,
        snakemake.output.cells,
        snakemake.output.steps,
        snakemake.input.published,
        snakemake.params.experiment,
        (snakemake.output.provenance, snakemake.params.config_sha256),
    )
