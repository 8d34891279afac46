"""rule frontier_figure: attempted load against RMSE change, one line per method."""

from pathlib import Path

import seaborn  # noqa: F401 - the plotting stack (msgutil.reports.plots); here its import is start-up (msgutil.jobs)
from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.frontier_figure(snakemake.input.table, Path(snakemake.output[0]).with_suffix(""),
                            snakemake.params.point, snakemake.input.comparisons)
