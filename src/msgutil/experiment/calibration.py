"""Calibration before the experiment, on seeds disjoint from the evaluation seeds.

1. GP hyperparameters: a pilot survey (noisy footprints at a few random valid
   cells per calibration seed) and a maximum-marginal-likelihood fit of the
   length scale, signal variance and constant mean, noise fixed to the sensor's.
2. Thresholds: missions that send every message and log the finite utilities
   under Reward and Ego-reward (the expected U, or every teammate's u^j); T is
   their configured percentile. Optionally each method is then recalibrated on
   its own runs, iterated to a fixed point (``own_run_threshold``).
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import cho_solve, cholesky
from scipy.linalg.lapack import dpotri

from msgutil.data.field import Field
from msgutil.numerics import snap
from msgutil.sim.controls import MethodError
from msgutil.sim.gp import Hyper, Lattice
from msgutil.sim.mission import MissionSpec, grid_of, run_mission
from msgutil.sim.streams import stream
from msgutil.sim.utility import THRESHOLD_METHODS, THRESHOLD_NAMES, THRESHOLD_OF

# Projected-gradient norm at which the hyperparameter fit stops (NLL per unit of log parameter).
FIT_GTOL = 1e-6
# Log-spaced length scales across gp.length_scale_bounds_m at which the fit scans the NLL.
FIT_SCAN = 9
# The fit's search range of the signal variance; a fitted value within BOUND_RTOL of a bound is on it.
SIGNAL_VAR_BOUNDS = (1e-6, 10.0)
BOUND_RTOL = 1e-6
# thresholds.runs: own stops once T moves by less than this (relative), or after OWN_MAX_ROUNDS.
OWN_RTOL = 0.01
OWN_MAX_ROUNDS = 5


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


def _gls_terms(log_params, sq_dist: np.ndarray, y: np.ndarray, noise_var: float):
    """(signal (n, n), lower Cholesky factor of K, alpha (n,), profiled NLL) at (log ell, log s^2)."""
    ell, s2 = np.exp(log_params)
    signal = s2 * np.exp(-0.5 / ell**2 * sq_dist)
    factor = cholesky(signal + noise_var * np.eye(len(y)), lower=True, check_finite=False)
    ones_k = cho_solve((factor, True), np.ones(len(y)))  # K^-1 1
    mean = float(ones_k @ y / ones_k.sum())
    alpha = cho_solve((factor, True), y - mean)
    nll = 0.5 * (y - mean) @ alpha + np.log(np.diag(factor)).sum() + 0.5 * len(y) * np.log(2 * np.pi)
    return signal, factor, alpha, float(nll)


def profiled_nll(log_params, sq_dist: np.ndarray, y: np.ndarray, noise_var: float) -> float:
    """The profiled negative log marginal likelihood of ``profiled_nll_and_grad`` alone."""
    return _gls_terms(log_params, sq_dist, y, noise_var)[3]


def profiled_nll_and_grad(log_params, sq_dist: np.ndarray, y: np.ndarray, noise_var: float):
    """Profiled negative log marginal likelihood and its gradient in (log ell, log s^2).

    sq_dist: (n, n) squared distances (m^2) between the observation points; y: (n,).
    K = s^2 exp(-sq_dist / (2 ell^2)) + noise_var I, the constant mean at its GLS value.
    The GLS mean minimises the NLL at every (ell, s^2), so its own derivative drops out:
    d NLL / d theta = (tr(K^-1 dK) - alpha^T dK alpha) / 2 with alpha = K^-1 (y - mean).
    Returns (nll, (2,) gradient).
    """
    signal, factor, alpha, nll = _gls_terms(log_params, sq_dist, y, noise_var)
    # lower triangle of K^-1; the upper one keeps the factor's zeros (no symmetric copy needed)
    inverse_lower, info = dpotri(factor, lower=1)
    if info:
        raise np.linalg.LinAlgError(f"dpotri failed with info {info}")
    inverse_diag = np.diag(inverse_lower)

    def trace_inverse_times(sym: np.ndarray) -> float:
        """tr(K^-1 sym) for a symmetric sym (n, n), from the lower triangle of K^-1."""
        return 2.0 * np.vdot(inverse_lower, sym) - inverse_diag @ np.diag(sym)

    d_ell = signal * sq_dist / np.exp(2 * log_params[0])  # dK / d log ell
    grad = 0.5 * np.array(
        [
            trace_inverse_times(d_ell) - alpha @ d_ell @ alpha,
            trace_inverse_times(signal) - alpha @ signal @ alpha,  # dK / d log s^2 = signal
        ]
    )
    return nll, grad


def fit_hyper(field: Field, rows, cols, y, noise_var: float, init: Hyper, length_scale_bounds_m) -> tuple[Hyper, float]:
    """Maximum-marginal-likelihood length scale and signal variance, the constant mean
    profiled out by GLS; noise fixed.

    The NLL (``profiled_nll``, one Cholesky factor each) is scanned at signal variance
    init.signal_var over FIT_SCAN log-spaced length scales across the bounds plus init's
    length scale times 1/3, 1 and 3; L-BFGS-B in log space with the analytic gradient
    (``profiled_nll_and_grad``) then runs from the best of them to FIT_GTOL.
    Returns (hyper, log marginal likelihood).
    """
    from scipy.optimize import minimize  # noqa: PLC0415 - 0.13 s to import; calibrate never needs it

    y = np.asarray(y, dtype=float)
    x, yy = field.x_m[np.asarray(cols)], field.y_m[np.asarray(rows)]
    sq_dist = (x[:, None] - x[None, :]) ** 2 + (yy[:, None] - yy[None, :]) ** 2
    bounds = [tuple(np.log(length_scale_bounds_m)), tuple(np.log(SIGNAL_VAR_BOUNDS))]
    around_init = np.clip(np.log(init.length_scale_m * np.array([1 / 3, 1.0, 3.0])), *bounds[0])
    candidates = np.concatenate([around_init, np.linspace(*bounds[0], FIT_SCAN)])
    log_s2 = np.clip(np.log(init.signal_var), *bounds[1])
    scan = [profiled_nll((log_ell, log_s2), sq_dist, y, noise_var) for log_ell in candidates]
    result = minimize(
        profiled_nll_and_grad,
        [candidates[int(np.argmin(scan))], log_s2],
        args=(sq_dist, y, noise_var),
        jac=True,
        method="L-BFGS-B",
        bounds=bounds,
        options={"ftol": 0.0, "gtol": FIT_GTOL},
    )
    ell, s2 = (float(v) for v in np.exp(result.x))
    nll, mean = _profiled_fit(Lattice(field.x_m, field.y_m, Hyper(ell, s2, 0.0, noise_var)), rows, cols, y)
    return Hyper(ell, s2, mean, noise_var), -nll


def check_interior(hyper: Hyper, length_scale_bounds_m, held=()) -> None:
    """Raise ValueError naming the config key if a fitted hyperparameter not in ``held``
    ended on a bound of its search (``fit_hyper``): such a fit is no estimate."""
    searched = {"length_scale_m": (tuple(length_scale_bounds_m), "gp.length_scale_bounds_m"),
                "signal_var": (SIGNAL_VAR_BOUNDS, "gp.fixed.signal_var")}
    for name, ((low, high), key) in searched.items():
        value = getattr(hyper, name)
        if name not in held and not low * (1 + BOUND_RTOL) < value < high / (1 + BOUND_RTOL):
            raise ValueError(
                f"config key {key}: the pilot fit's {name} ended on its bound ({value:g}, search "
                f"[{low:g}, {high:g}]); widen the search or hold it with gp.fixed.{name}"
            )


def step_utilities(steps, statistic: str, name: str | None = None) -> np.ndarray:
    """(m,) finite utilities of a mission's step log under a calibration statistic.

    name None: the deciding method's own U (``utility``) or teammate u^j (``u_<j>``);
    else the recorded utility's U_<name> or u_<name>_<j>. statistic: ``expected`` (U,
    eq. 12, one per step) or ``per_teammate`` (every teammate's u^j, N - 1 per step).
    """
    if statistic == "expected":
        column = "utility" if name is None else f"U_{name}"
        values = [step[column] for step in steps]
    elif statistic == "per_teammate":
        prefix = "u_" if name is None else f"u_{name}_"
        values = [v for step in steps for key, v in step.items() if key.startswith(prefix) and key[len(prefix):].isdigit()]
    else:
        raise ValueError(f"unknown thresholds.statistic {statistic!r}; valid: expected, per_teammate")
    return _finite(values)


def calibration_utilities(
    field: Field, hyper: Hyper, spec: MissionSpec, quantile_sets: dict, seeds, statistic: str = "expected",
    controls=(), custom_methods: dict | None = None,
) -> dict:
    """Finite utilities under Reward and Ego-reward and every calibrated control or user's
    method of ``controls`` (``custom_methods`` names the users'), every message sent
    (``step_utilities``).

    One Always mission per (quantile set, calibration seed). Returns
    {quantile set: {utility name: (m,) array}}.
    """
    names = (*THRESHOLD_NAMES, *controls)
    observed = {}
    for set_name, quantiles in quantile_sets.items():
        per_name = {name: [] for name in names}
        for seed in seeds:
            try:
                result = run_mission(field, hyper, spec, "always", quantiles, seed, record=names,
                                     custom_methods=custom_methods)
            except MethodError as err:
                where = f"calibration mission (Always, quantile set {set_name}, calibration seed {seed})"
                raise MethodError(f"{where}: {err}") from err.__cause__
            for name in names:
                per_name[name].append(step_utilities(result.steps, statistic, name))
        observed[set_name] = {name: np.concatenate(parts) for name, parts in per_name.items()}
    return observed


def own_run_utilities(
    field: Field, hyper: Hyper, spec: MissionSpec, method: str, quantile_sets: dict, seeds, threshold: float,
    statistic: str = "expected",
) -> np.ndarray:
    """(m,) finite utilities a method observes deciding with threshold T on its own missions,
    one per (quantile set, calibration seed), pooled (``step_utilities``)."""
    evaluate = "infinite" if statistic == "expected" else "all"  # what step_utilities reads: finite U, or every u^j
    return np.concatenate(
        [
            step_utilities(run_mission(field, hyper, spec, method, quantiles, seed, threshold=threshold,
                                       evaluate=evaluate).steps, statistic)
            for quantiles in quantile_sets.values()
            for seed in seeds
        ]
    )


def own_run_threshold(observe, start: float, percentile: float, rtol: float = OWN_RTOL, max_rounds: int = OWN_MAX_ROUNDS):
    """Fixed point T = percentile(observe(T)), iterated from start.

    observe: T -> (m,) finite utilities seen when deciding with T. Each round sets T to the
    percentile of what it observed; stops once T moved by at most rtol relative (so a
    round that keeps T, even T = 0, stops), or after max_rounds. Every T used is snapped
    (``numerics.snap``), so the missions do not see last-bit noise in the percentile.
    Returns (T, rounds) with rounds a list of {threshold (T used), next (the percentile),
    observed (m)}.
    """
    threshold, rounds = snap(start), []
    for _ in range(max_rounds):
        values = observe(threshold)
        if not len(values):
            raise ValueError(f"no finite utilities were observed with T = {threshold!r}; cannot calibrate on own runs")
        new = float(np.percentile(values, percentile))
        rounds.append({"threshold": threshold, "next": new, "observed": int(len(values))})
        moved = abs(snap(new) - threshold)
        threshold = snap(new)
        if moved <= rtol * abs(rounds[-1]["threshold"]):
            break
    return threshold, rounds


def own_run_thresholds(
    field: Field, hyper: Hyper, spec: MissionSpec, always: dict, quantile_sets: dict, seeds, percentile: float,
    statistic: str = "expected",
) -> tuple[dict, dict]:
    """({method: T}, {method: rounds}) for every threshold method calibrated on its own runs
    over quantile_sets x seeds (``own_run_threshold``), each starting from its Always-run T
    in always {'reward', 'ego_reward'}."""
    thresholds, rounds = {}, {}
    for method in THRESHOLD_METHODS:
        def observe(threshold, method=method):
            return own_run_utilities(field, hyper, spec, method, quantile_sets, seeds, threshold, statistic)

        thresholds[method], rounds[method] = own_run_threshold(observe, always[THRESHOLD_OF[method]], percentile)
    return thresholds, rounds


def pooled(observed: dict) -> dict:
    """{utility name: (m,) array} over every quantile set of ``calibration_utilities`` output."""
    names = next(iter(observed.values()))
    return {name: np.concatenate([by_name[name] for by_name in observed.values()]) for name in names}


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
