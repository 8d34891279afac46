"""rule collect: all cells into one table of cells and one of steps."""

from msgutil.stages import calibration as pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    pipeline.collect(snakemake.input.json, snakemake.input.steps, snakemake.output.cells, snakemake.output.steps)
