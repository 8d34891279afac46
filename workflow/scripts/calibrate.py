"""rule calibrate: message thresholds from missions that send every message."""

from msgutil.stages import calibration
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    calibration.calibrate(
        snakemake.params.config,
        snakemake.input.field,
        snakemake.input.gp,
        snakemake.output.thresholds,
        snakemake.output.utilities,
    )
