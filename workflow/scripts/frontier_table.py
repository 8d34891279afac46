"""rule frontier_table: load and RMSE change with seed-bootstrap CIs per method and percentile,
the frontier claims (each utility against distance-only at equal load) and the paired
comparisons at equal load, also of the first stage's seeds alone."""

from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.frontier_table(
        snakemake.params.config,
        snakemake.input.point,
        dict(zip(snakemake.params.percentiles, snakemake.input.sweep)),
        dict(zip(snakemake.params.percentiles, snakemake.input.thresholds)),
        snakemake.output.table,
        snakemake.params.point,
        snakemake.output.comparisons,
        snakemake.output.claims,
        dict(zip(snakemake.params.percentiles, snakemake.input.steps)),
        {
            "comparisons": snakemake.output.paired,
            "loads": snakemake.output.paired_loads,
            "below_always": snakemake.output.below_always,
            "first_stage": snakemake.output.first_stage,
        },
    )
