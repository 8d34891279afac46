"""rule point_statistics: the claims, Table I with CIs and the handshake over seeds and the
controls table of one root."""

from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.point_statistics(
        snakemake.params.config,
        snakemake.params.point,
        snakemake.input.cells,
        snakemake.input.steps,
        snakemake.input.reported,
        snakemake.output.claims,
        snakemake.output.table_ci,
        snakemake.output.table_ci_md,
        snakemake.output.handshake,
        snakemake.output.controls_ci,
        snakemake.output.controls_ci_md,
    )
