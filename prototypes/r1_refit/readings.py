"""Two readings of the GP model under which greedy planning reads the values.

PROTOTYPE, outside the pipeline: nothing under src/ is changed. It reuses msgutil's
mission, GP, objective, fit and calibration functions, and swaps in

* R2 ``SampleMeanGP``: a LatticeGP whose prior mean is the sample mean of its own
  data (the mean part of scikit-learn's ``normalize_y``; the std rescaling is not
  prototyped). The empty model keeps the mission's prior mean.
* R1 ``RefitObjective``: an Objective that, for every model it evaluates, refits
  (length scale, signal variance, GLS constant mean) by maximum marginal likelihood on
  that model's data with ``msgutil.experiment.calibration.fit_hyper`` (the package's pilot fit,
  started from the mission's hyperparameters, noise fixed) and computes se and the
  variance term on the refitted posterior (what scikit-learn's ``fit`` does by default:
  refit at every fit). The empty model keeps the mission's hyperparameters.

Under both, planning evaluates the general eq. 4 score with Y = mu(X) of the model as
the reading sees it (``exact_scores``), installed by ``install``: it replaces
``msgutil.sim.planner.planning_scores`` (used by the robots' own planning and by Action's
prediction of a teammate's move) and wraps ``msgutil.sim.mission.plan`` to log, for every
robot planning step, whether the tied-best set differs from variance-only planning.
The final aggregate estimate (eq. 11) is today's in both (see README).
"""

from __future__ import annotations

import weakref

import numpy as np
from scipy.linalg import cholesky, LinAlgError, solve_triangular

import msgutil.sim.mission as mission_mod
import msgutil.sim.planner as planner_mod
from msgutil.experiment.calibration import fit_hyper
from msgutil.sim.gp import Hyper, Lattice, LatticeGP, NumericalError, Scatter
from msgutil.sim.objective import Objective

ORIGINAL_PLANNING_SCORES = planner_mod.planning_scores
ORIGINAL_PLAN = mission_mod.plan


# ----------------------------------------------------------------------------- R2
class SampleMeanGP(LatticeGP):
    """LatticeGP with prior mean = the sample mean of its own observations y (n > 0).

    The Cholesky factor does not depend on the mean, so the model keeps the base's
    blocks and whitens both y and the ones vector: white = L^-1 y, white1 = L^-1 1,
    and alpha = L^-T (white - m white1) with m = mean(y).
    """

    def __init__(self, lattice, rows=None, cols=None, y=None, blocks=(), white=None, ancestors=(), white1=None):
        super().__init__(lattice, rows, cols, y, blocks, white, ancestors)
        self.white1 = np.zeros(0) if white1 is None else white1

    @property
    def offset(self) -> float:
        return float(self.y.mean()) if self.n else self.lattice.hyper.mean

    def extend_parts(self, parts) -> "SampleMeanGP":
        lat, hyp = self.lattice, self.lattice.hyper
        parts = [(np.asarray(r), np.asarray(c), np.asarray(v, dtype=float)) for r, c, v in parts]
        rows, cols, y = (np.concatenate(column) for column in zip(*parts))
        k_new = lat.kernel(rows, cols, rows, cols) + hyp.noise_var * np.eye(len(y))
        cross = np.hstack(self.whitened_sets([(r, c) for r, c, _ in parts]))
        try:
            corner = cholesky(k_new - cross.T @ cross, lower=True, check_finite=False)
        except LinAlgError as err:
            raise NumericalError(f"SampleMeanGP: not positive definite ({err})") from None
        new_white = solve_triangular(corner, y - cross.T @ self.white, lower=True, check_finite=False)
        new_white1 = solve_triangular(corner, 1.0 - cross.T @ self.white1, lower=True, check_finite=False)
        return SampleMeanGP(
            lat,
            np.concatenate([self.rows, rows]),
            np.concatenate([self.cols, cols]),
            np.concatenate([self.y, y]),
            self.blocks + ((np.ascontiguousarray(cross.T), corner),),
            np.concatenate([self.white, new_white]),
            ancestors=((self._whitened,) + self._ancestor_whitened)[:6],
            white1=np.concatenate([self.white1, new_white1]),
        )

    def _back(self, rhs: np.ndarray) -> np.ndarray:
        out = np.empty(self.n)
        pending = np.zeros(self.n)
        for lower, corner in reversed(self.blocks):
            start, stop = lower.shape[1], lower.shape[1] + len(corner)
            out[start:stop] = solve_triangular(
                corner, rhs[start:stop] - pending[start:stop], lower=True, trans="T", check_finite=False
            )
            pending[:start] += lower.T @ out[start:stop]
        return out

    @property
    def alpha(self) -> np.ndarray:
        if "_alpha" not in self.__dict__:
            self.__dict__["_alpha"] = self._back(self.white - self.offset * self.white1)
        return self.__dict__["_alpha"]

    @property
    def mean_lattice(self) -> np.ndarray:
        if "_mean_lattice" not in self.__dict__:
            lat = self.lattice
            if self.n:
                sc = Scatter(self.rows, self.cols)
                out = self.offset + lat.hyper.signal_var * (
                    lat.Ky[:, sc.used_rows] @ sc.sum_at(self.alpha) @ lat.Kx[:, sc.used_cols].T
                )
            else:
                out = np.full(lat.shape, self.offset)
            out.flags.writeable = False
            self.__dict__["_mean_lattice"] = out
        return self.__dict__["_mean_lattice"]

    def predict(self, rows, cols):
        return self.offset + self.lattice.kernel(rows, cols, self.rows, self.cols) @ self.alpha


# ----------------------------------------------------------------------------- R1
class RefitObjective(Objective):
    """eq. 2 with every evaluated model refitted by ML on its own data (R1).

    Make one with ``RefitObjective.factory(field, hyper, bounds)`` and pass it to
    run_mission as objective_class. ``fits`` counts refits and their wall time by n.
    """

    field = None
    hyper: Hyper = None
    bounds = (0.5, 200.0)
    fit_log: list = []

    @classmethod
    def factory(cls, field, hyper, bounds, log=None):
        return type("RefitObjectiveBound", (cls,), {
            "field": field, "hyper": hyper, "bounds": tuple(bounds), "fit_log": [] if log is None else log})

    def __init__(self, quantiles, valid, c):
        super().__init__(quantiles, valid, c)
        self._refits: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def refitted(self, gp: LatticeGP) -> LatticeGP:
        """gp's data under hyperparameters refitted on it (memoised per model)."""
        if gp.n == 0:
            return gp
        if gp not in self._refits:
            import time
            t0 = time.perf_counter()
            hyper, _ = fit_hyper(self.field, gp.rows, gp.cols, gp.y, self.hyper.noise_var, self.hyper, self.bounds)
            model = LatticeGP(Lattice(self.field.x_m, self.field.y_m, hyper)).extend(gp.rows, gp.cols, gp.y)
            self.fit_log.append((gp.n, time.perf_counter() - t0, hyper.length_scale_m, hyper.signal_var, hyper.mean))
            self._refits[gp] = model
        return self._refits[gp]

    def se(self, gp):
        return super().se(self.refitted(gp))

    def variance_terms(self, gp, point_sets):
        return super().variance_terms(self.refitted(gp), point_sets)

    def hypothetical_mean(self, gp):
        return self.refitted(gp).mean_lattice


# ----------------------------------------------------------------------------- planning
def exact_scores(gp, candidates, grid, objective, exact=False):
    """eq. 4 with the general formula, Y = mu(X) of the model as the reading sees it."""
    mean = objective.hypothetical_mean(gp) if hasattr(objective, "hypothetical_mean") else gp.mean_lattice
    scores = []
    for cell in candidates:
        rows, cols = grid.points(cell)
        after = gp.extend(rows, cols, mean[rows, cols])
        scores.append(objective.value(gp, after, rows, cols))
    return np.array(scores)


def _tied(scores, rtol):
    scores = np.asarray(scores)
    return frozenset(np.flatnonzero(np.isclose(scores, scores.max(), rtol=rtol, atol=0.0)).tolist())


PLAN_LOG: list = []  # one dict per robot planning step: n, differs (vs variance-only), differs_today


def logging_plan(gp, cell, grid, objective, tie_rtol, rng):
    """msgutil.sim.planner.plan (same tie rule, same tie stream) under the general eq. 4 score,
    logging whether the tied-best set differs from variance-only planning on the same
    model ("differs") and from today's variance term with the mission's hyperparameters
    ("differs_today"; the same as "differs" except under R1)."""
    candidates = grid.neighbours(cell)
    if not candidates:
        return tuple(cell)
    scores = exact_scores(gp, candidates, grid, objective)
    tied = np.isclose(scores, scores.max(), rtol=tie_rtol, atol=0.0)
    best = [c for c, t in zip(candidates, tied) if t]
    if gp.n:
        point_sets = [grid.points(c) for c in candidates]
        reading = frozenset(np.flatnonzero(tied).tolist())
        var_same = _tied(objective.variance_terms(gp, point_sets), tie_rtol)
        var_today = _tied(Objective.variance_terms(objective, gp, point_sets), tie_rtol)
        PLAN_LOG.append({"n": gp.n, "differs": reading != var_same, "differs_today": reading != var_today})
    if len(best) == 1:
        return best[0]
    return best[int(rng().integers(len(best)))]


def install() -> None:
    """Route planning (own and Action's prediction) through the general eq. 4 score."""
    planner_mod.planning_scores = exact_scores
    mission_mod.plan = logging_plan


def uninstall() -> None:
    planner_mod.planning_scores = ORIGINAL_PLANNING_SCORES
    mission_mod.plan = ORIGINAL_PLAN
