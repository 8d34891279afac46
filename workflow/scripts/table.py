"""rule table: Table I (CSV, Markdown, LaTeX)."""

from msgutil.stages import outputs as reporting
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    reporting.table(snakemake.input.cells, *snakemake.output)
