"""Calibration before the experiment, on seeds disjoint from the evaluation seeds.

1. GP hyperparameters: a pilot survey (noisy footprints at a few random valid
   cells per calibration seed) and a maximum-marginal-likelihood fit of the
   length scale, signal variance and constant mean, noise fixed to the sensor's.
2. Thresholds: missions that send every message and log the finite expected
   utilities under Reward and Ego-reward; T is their configured percentile.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import cho_solve, cholesky
from scipy.optimize import minimize

from msgutil.field import Field
from msgutil.gp import Hyper, Lattice
from msgutil.mission import MissionSpec, grid_of, run_mission
from msgutil.streams import stream
from msgutil.utility import THRESHOLD_NAMES


def pilot_survey(field: Field, noise_sd: float, seeds, n_cells: int):
    """Noisy footprints at n_cells distinct random valid cells per seed.

    Returns (rows (m,), cols (m,), y (m,)) with m = len(seeds) * n_cells * k^2.
    """
    grid = grid_of(field)
    valid = np.argwhere(field.cell_valid)
    parts = []
    for seed in seeds:
        rng = stream(seed, "pilot")
        for r, c in valid[rng.choice(len(valid), min(n_cells, len(valid)), replace=False)]:
            rows, cols = grid.points((r, c))
            parts.append((rows, cols, field.values[rows, cols] + rng.normal(0.0, noise_sd, len(rows))))
    return tuple(np.concatenate(p) for p in zip(*parts))


def _profiled_fit(lattice: Lattice, rows, cols, y) -> tuple[float, float]:
    """(negative log marginal likelihood, GLS constant mean) of the data under lattice.hyper."""
    hyp = lattice.hyper
    factor = cholesky(lattice.kernel(rows, cols, rows, cols) + hyp.noise_var * np.eye(len(y)), lower=True)
    ones = np.ones(len(y))
    mean = float(ones @ cho_solve((factor, True), y) / (ones @ cho_solve((factor, True), ones)))
    resid = y - mean
    nll = 0.5 * resid @ cho_solve((factor, True), resid) + np.log(np.diag(factor)).sum()
    return float(nll + 0.5 * len(y) * np.log(2 * np.pi)), mean


def fit_hyper(field: Field, rows, cols, y, noise_var: float, init: Hyper, length_scale_bounds_m) -> tuple[Hyper, float]:
    """Maximum-marginal-likelihood length scale and signal variance (L-BFGS-B in log space,
    three starts around init), the constant mean profiled out by GLS; noise fixed.

    Returns (hyper, log marginal likelihood).
    """
    y = np.asarray(y, dtype=float)

    def objective(log_params):
        ell, s2 = np.exp(log_params)
        lattice = Lattice(field.x_m, field.y_m, Hyper(ell, s2, 0.0, noise_var))
        return _profiled_fit(lattice, rows, cols, y)[0]

    bounds = [tuple(np.log(length_scale_bounds_m)), (np.log(1e-6), np.log(10.0))]
    best = None
    for factor in (1 / 3, 1.0, 3.0):
        start = [np.clip(np.log(init.length_scale_m * factor), *bounds[0]), np.log(init.signal_var)]
        result = minimize(objective, start, method="L-BFGS-B", bounds=bounds)
        if best is None or result.fun < best.fun:
            best = result
    ell, s2 = (float(v) for v in np.exp(best.x))
    nll, mean = _profiled_fit(Lattice(field.x_m, field.y_m, Hyper(ell, s2, 0.0, noise_var)), rows, cols, y)
    return Hyper(ell, s2, mean, noise_var), -nll


def calibration_utilities(field: Field, hyper: Hyper, spec: MissionSpec, quantile_sets: dict, seeds) -> dict:
    """Finite expected utilities U under Reward and Ego-reward, every message sent.

    One Always mission per (quantile set, calibration seed). Returns
    {quantile set: {utility name: (m,) array}}.
    """
    observed = {}
    for set_name, quantiles in quantile_sets.items():
        per_name = {name: [] for name in THRESHOLD_NAMES}
        for seed in seeds:
            result = run_mission(field, hyper, spec, "always", quantiles, seed, record=THRESHOLD_NAMES)
            for name in THRESHOLD_NAMES:
                per_name[name].extend(step[f"U_{name}"] for step in result.steps)
        observed[set_name] = {name: _finite(values) for name, values in per_name.items()}
    return observed


def pooled(observed: dict) -> dict:
    """{utility name: (m,) array} over every quantile set of ``calibration_utilities`` output."""
    return {name: np.concatenate([by_name[name] for by_name in observed.values()]) for name in THRESHOLD_NAMES}


def _finite(values) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    return values[np.isfinite(values)]


def thresholds_from(utilities: dict, percentile: float) -> dict:
    """{utility name: the percentile of its observed finite utilities}."""
    out = {}
    for name, values in utilities.items():
        if not len(values):
            raise ValueError(f"no finite {name} utilities were observed; cannot calibrate its threshold")
        out[name] = float(np.percentile(values, percentile))
    return out
