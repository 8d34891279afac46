"""rules simulate_*: one batch of method x quantile set x seed x handshake cells."""

from msgutil.experiment import cells
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    cells.simulate_batch(
        snakemake.params.config,
        *snakemake.input,  # field, gp, thresholds
        [cells.cell_from_stem(stem) for stem in snakemake.params.cells],
        snakemake.output.json,
        snakemake.output.steps,
        evaluate=snakemake.params.evaluate,
    )
