"""rule study_summary: the study's claims table, claims map and results/study.md."""

from pathlib import Path

import seaborn  # noqa: F401 - the plotting stack (msgutil.reports.plots); here its import is start-up (msgutil.jobs)
from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.study(
        snakemake.params.points,
        snakemake.input.claims,
        snakemake.input.tables_ci,
        snakemake.input.reported,
        next(iter(snakemake.input.match), None),
        next(iter(snakemake.input.match_team), None),
        snakemake.params.readings,
        snakemake.output.claims,
        snakemake.output.md,
        Path(snakemake.output.pdf).with_suffix(""),
        next(iter(snakemake.input.plan), None),
    )
