"""rule table: Table I (CSV, Markdown, LaTeX)."""

from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.table(snakemake.input.cells, *snakemake.output)
