"""rule calibrate: message thresholds from missions that send every message."""

from msgutil import pipeline
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.config["compute"]["blas_threads"]):
    pipeline.calibrate(
        snakemake.config,
        snakemake.input.field,
        snakemake.input.gp,
        snakemake.output.thresholds,
        snakemake.output.utilities,
    )
