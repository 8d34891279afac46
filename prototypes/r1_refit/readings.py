"""Two readings of the GP model under which greedy planning reads the values.

PROTOTYPE, outside the pipeline: nothing under src/ is changed. It reuses msgutil's
mission, GP, objective, fit and calibration functions, and swaps in

* R2 ``SampleMeanGP``: the pipeline's own (``msgutil.sim.gp.SampleMeanGP``,
  ``planner.reads_values``), the prior mean the sample mean of the model's data, here only
  as the reading R1 is compared with.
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

import msgutil.sim.mission as mission_mod
import msgutil.sim.planner as planner_mod
from msgutil.experiment.calibration import fit_hyper
from msgutil.sim.gp import Hyper, Lattice, LatticeGP, SampleMeanGP  # noqa: F401 - SampleMeanGP: R2, the pipeline's
from msgutil.sim.objective import Objective

ORIGINAL_PLANNING_SCORES = planner_mod.planning_scores
ORIGINAL_PLAN = mission_mod.plan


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
