"""rule paired_report: results/paired.md, the paired comparisons of the published frontiers."""

from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.paired_report(
        dict(
            zip(
                snakemake.params.points,
                zip(snakemake.input.paired, snakemake.input.below_always),
            )
        ),
        snakemake.params.max_load,
        snakemake.output[0],
    )
