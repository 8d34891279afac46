"""Shared set-up for the prototype scripts: the default scene, hyperparameters, thresholds."""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")  # compute.blas_threads: 1, as the pipeline
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import yaml

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))

from msgutil.experiment.calibration import pilot_survey, step_utilities, thresholds_from  # noqa: E402
from msgutil.experiment.cells import read_hyper, read_thresholds  # noqa: E402
from msgutil.data.field import Field  # noqa: E402
from msgutil.sim.gp import Hyper, LatticeGP  # noqa: E402
from msgutil.sim.mission import MissionSpec, run_mission  # noqa: E402
from msgutil.sim.utility import THRESHOLD_NAMES  # noqa: E402

import readings  # noqa: E402

RESULTS = ROOT / "results"
OUT = HERE / "out"


def config() -> dict:
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def setup():
    """(config, field, spec, {hyper name: Hyper}) on the default scene (results/ must exist)."""
    cfg = config()
    fld = Field.load(RESULTS / "field" / "field.npz")
    spec = MissionSpec.from_config(cfg)
    fitted = read_hyper(RESULTS / "calibration" / "gp.yaml")
    noise_sd = cfg["sensor"]["noise_sd"]
    _, _, y = pilot_survey(fld, noise_sd, cfg["experiment"]["calibration_seeds"], cfg["gp"]["pilot_cells"])
    # l = 20 m with the pilot's sample moments: mean, and sample variance less the sensor noise
    l20 = Hyper(20.0, float(np.var(y, ddof=1) - noise_sd**2), float(np.mean(y)), noise_sd**2)
    return cfg, fld, spec, {"fit": fitted, "l20": l20}


def reading_kwargs(reading: str, fld, hyper, cfg, fit_log=None) -> dict:
    """run_mission keyword arguments for a reading: today, r2 (sample mean), r1 (refit)."""
    if reading == "today":
        readings.uninstall()
        return {}
    readings.install()
    if reading == "r2":
        return {"gp_class": readings.SampleMeanGP}
    if reading == "r1":
        obj = readings.RefitObjective.factory(fld, hyper, cfg["gp"]["length_scale_bounds_m"], fit_log)
        return {"objective_class": obj}
    raise ValueError(reading)


def thresholds(reading: str, hyper_name: str, fld, spec, hyper, cfg) -> dict:
    """T_rw, T_ego as the package calibrates them (25th percentile of the expected U over
    Always missions on the calibration seeds, all quantile sets pooled), under the reading.
    Today at the fitted hyperparameters: results/calibration/thresholds.yaml."""
    if reading == "today" and hyper_name == "fit":
        return read_thresholds(RESULTS / "calibration" / "thresholds.yaml")
    cache = OUT / f"thresholds_{reading}_{hyper_name}.yaml"
    if cache.exists():
        return yaml.safe_load(cache.read_text())
    kwargs = reading_kwargs(reading, fld, hyper, cfg)
    observed = {name: [] for name in THRESHOLD_NAMES}
    for quantiles in cfg["experiment"]["quantile_sets"].values():
        for seed in cfg["experiment"]["calibration_seeds"]:
            steps = run_mission(fld, hyper, spec, "always", quantiles, seed, record=THRESHOLD_NAMES, **kwargs).steps
            for name in THRESHOLD_NAMES:
                observed[name].append(step_utilities(steps, "expected", name))
    out = thresholds_from({k: np.concatenate(v) for k, v in observed.items()}, cfg["thresholds"]["percentile"])
    OUT.mkdir(exist_ok=True)
    cache.write_text(yaml.safe_dump(out))
    return out


__all__ = ["setup", "reading_kwargs", "thresholds", "replace", "LatticeGP", "OUT"]
