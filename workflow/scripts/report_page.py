"""rule report_page: a Markdown report as a page of the HTML report."""

from msgutil.jobs import job
from msgutil.stages import outputs

with job(snakemake.log[0], snakemake.threads):
    outputs.report_page(snakemake.input.md, snakemake.output[0], snakemake.params.title)
