"""rule environments_report: results/environments.md, a section per environment."""

from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.environments(
        snakemake.params.names,
        snakemake.input.tables_ci,
        snakemake.input.claims,
        dict(
            zip(
                snakemake.params.frontier_points,
                zip(
                    snakemake.input.frontier,
                    snakemake.input.comparisons,
                    snakemake.input.frontier_claims,
                    snakemake.input.frontier_figures,
                ),
            )
        ),
        snakemake.input.reported,
        snakemake.params.max_load,
        snakemake.output[0],
        next(iter(snakemake.input.plan), None),
        dict(
            zip(
                snakemake.params.paired_points,
                zip(snakemake.input.paired, snakemake.input.below_always),
            )
        ),
    )
