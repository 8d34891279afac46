"""rule simulate: one method x quantile set x seed x handshake cell."""

from msgutil import experiment
from msgutil.jobs import job

w = snakemake.wildcards
cell = experiment.Cell(w.method, w.quantile_set, int(w.seed), w.handshake == "handshake")
with job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    experiment.simulate(
        snakemake.config,
        snakemake.input.field,
        snakemake.input.gp,
        snakemake.input.thresholds,
        cell,
        snakemake.output.json,
        snakemake.output.steps,
    )
