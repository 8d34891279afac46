"""rule figures: every figure of the paper (PDF and PNG), in one job."""

from pathlib import Path

import seaborn  # noqa: F401 - the plotting stack (msgutil.reports.plots); here its import is start-up (msgutil.jobs)
from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    for pdf in snakemake.output[::2]:
        stem = Path(pdf).with_suffix("")
        outputs.figure(stem.name, snakemake.input, stem, snakemake.params.example)
