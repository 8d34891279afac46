"""rule simulate: one method x quantile set x seed x handshake cell."""

from msgutil import pipeline
from msgutil.experiment import Cell

w = snakemake.wildcards
cell = Cell(w.method, w.quantile_set, int(w.seed), w.handshake == "handshake")
with pipeline.job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    pipeline.simulate(
        snakemake.config,
        snakemake.input.field,
        snakemake.input.gp,
        snakemake.input.thresholds,
        cell,
        snakemake.output.json,
        snakemake.output.steps,
    )
