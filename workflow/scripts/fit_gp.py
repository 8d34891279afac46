"""rule fit_gp: GP hyperparameters from the pilot survey (the team-matched length scale from its choice)."""

import scipy.optimize  # noqa: F401 - the fit imports it inside; here its import is start-up (msgutil.jobs)
from msgutil.stages import calibration
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    calibration.fit_gp(
        snakemake.params.config, snakemake.input.field, snakemake.output[0], next(iter(snakemake.input.choice), None)
    )
