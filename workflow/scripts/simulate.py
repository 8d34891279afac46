"""rules simulate_*: one batch of method x quantile set x seed x handshake cells."""

from msgutil.experiment import cells as experiment
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    experiment.simulate_batch(
        snakemake.params.config,
        *snakemake.input,  # field, gp, thresholds
        [experiment.cell_from_stem(stem) for stem in snakemake.params.cells],
        snakemake.output.json,
        snakemake.output.steps,
    )
