"""The slow, obvious reference implementation: oracle for tests, baseline for benchmarks.

Everything here is written the plain way from the paper's equations, sharing
no numerical code with the fast simulator (msgutil.sim.gp, msgutil.sim.objective,
msgutil.sim.planner, msgutil.sim.utility):

- :class:`DenseGP` refits scikit-learn's ``GaussianProcessRegressor`` on all
  its data at every ``extend`` and predicts every point of X# densely;
- :func:`reference_quantile_se` uses ``scipy.stats.gaussian_kde`` (Scott);
- :class:`ReferenceObjective` is eq. 2-3 on top of it, without caching;
- the reference utilities (eq. 7-11) refit GP^j from the data M^j (plus the
  message) and, for Action, recompute j's greedy choice with the *full*
  objective f(X; mu(X), GP) of every candidate (not the variance shortcut);
- :func:`run_reference_mission` runs ``msgutil.sim.mission.run_mission`` with all of
  the above injected.

Only for small grids: each DenseGP costs a dense |X#| x n kernel.
"""

from __future__ import annotations

import math
from functools import cached_property

import numpy as np
from scipy.stats import gaussian_kde
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel

from msgutil.sim.gp import Lattice
from msgutil.sim.mission import run_mission
from msgutil.sim.utility import Context, Message, Teammate

# The four greedy moves (d_row, d_col): +x, -x, +y, -y (paper, Methods).
REFERENCE_MOVES = ((0, 1), (0, -1), (1, 0), (-1, 0))

# In planning d is 0 in exact arithmetic, but the general formula computes it as a
# difference of two se vectors, leaving an absolute rounding residue (measured
# ~1e-17 for se ~1e-3). Relative to the variance term c * sum sigma^2, which
# can be ~1e-9 near data, that residue exceeds the planner's relative tie
# tolerance (1e-9) and would split exact ties. The reference therefore treats
# scores within D_ROUNDING_RTOL * (mean se) of the best as tied as well.
D_ROUNDING_RTOL = 1e-12


class DenseGP:
    """Exact GP posterior by scikit-learn, refitted on all data at every ``extend``.

    Same interface as :class:`msgutil.sim.gp.LatticeGP`: ``n``, ``rows``, ``cols``,
    ``y`` ((n,) lattice indices and observations), ``extend``, ``extend_parts``, ``mean_lattice``
    ((ny, nx)), ``pooled_mean_lattice``, ``variance(rows, cols)`` and
    ``predict(rows, cols)``.
    Coordinates are metres, (x_m[col], y_m[row]).
    """

    fixed_prior_mean = True  # the constant hyper.mean, as LatticeGP's (planning's d = 0)

    def __init__(self, lattice: Lattice, rows=None, cols=None, y=None):
        self.lattice = lattice
        self.rows = np.zeros(0, dtype=np.intp) if rows is None else np.asarray(rows, dtype=np.intp)
        self.cols = np.zeros(0, dtype=np.intp) if cols is None else np.asarray(cols, dtype=np.intp)
        self.y = np.zeros(0) if y is None else np.asarray(y, dtype=float)
        self._gpr = None
        if self.n:
            hyp = lattice.hyper
            kernel = ConstantKernel(hyp.signal_var, "fixed") * RBF(hyp.length_scale_m, "fixed")
            self._gpr = GaussianProcessRegressor(
                kernel=kernel, alpha=hyp.noise_var, optimizer=None, normalize_y=False
            )
            self._gpr.fit(self._coords(self.rows, self.cols), self.y - hyp.mean)

    @property
    def n(self) -> int:
        """Number of observations."""
        return len(self.y)

    def _coords(self, rows, cols) -> np.ndarray:
        """(m, 2) metre coordinates (x, y) of lattice points."""
        return np.column_stack([self.lattice.x_m[np.asarray(cols)], self.lattice.y_m[np.asarray(rows)]])

    def extend(self, rows, cols, y) -> DenseGP:
        """A new model refitted on all data plus (rows, cols, y: (m,)); self is unchanged."""
        return DenseGP(
            self.lattice,
            np.concatenate([self.rows, np.asarray(rows, dtype=np.intp)]),
            np.concatenate([self.cols, np.asarray(cols, dtype=np.intp)]),
            np.concatenate([self.y, np.asarray(y, dtype=float)]),
        )

    def extend_parts(self, parts) -> DenseGP:
        """A new model refitted on all data plus every part (rows, cols, y: (m_p,))."""
        rows, cols, y = (np.concatenate(column) for column in zip(*parts))
        return self.extend(rows, cols, y)

    @classmethod
    def pooled_mean_lattice(cls, lattice: Lattice, rows, cols, y) -> np.ndarray:
        """(ny, nx) posterior mean of the GP fitted on all of (rows, cols, y: (n,))."""
        return cls(lattice, rows, cols, y).mean_lattice

    def predict(self, rows, cols) -> np.ndarray:
        """(m,) posterior mean at lattice points."""
        rows = np.asarray(rows)
        if not self.n:
            return np.full(len(rows), self.lattice.hyper.mean)
        return self.lattice.hyper.mean + self._gpr.predict(self._coords(rows, cols))

    @cached_property
    def mean_lattice(self) -> np.ndarray:
        """(ny, nx) posterior mean, predicted densely at every lattice point (read-only)."""
        ny, nx = self.lattice.shape
        rows, cols = np.meshgrid(np.arange(ny), np.arange(nx), indexing="ij")
        out = self.predict(rows.ravel(), cols.ravel()).reshape(ny, nx)
        out.flags.writeable = False
        return out

    def variance(self, rows, cols) -> np.ndarray:
        """(m,) posterior latent variance (sklearn's return_std squared)."""
        rows = np.asarray(rows)
        if not self.n:
            return np.full(len(rows), self.lattice.hyper.signal_var)
        _, std = self._gpr.predict(self._coords(rows, cols), return_std=True)
        return std**2

    def log_marginal_likelihood(self) -> float:
        """log p(y | hyperparameters) as sklearn reports it."""
        return float(self._gpr.log_marginal_likelihood_value_) if self.n else 0.0


def reference_quantile_se(values, quantiles) -> np.ndarray:
    """(|Q|,) se_q = sqrt(q (1 - q) / n) / p(v_q), p = scipy's Gaussian KDE (Scott); 0 if constant."""
    values = np.asarray(values, dtype=float)
    q = np.asarray(quantiles, dtype=float)
    if values.min() == values.max():
        return np.zeros(len(q))
    density = gaussian_kde(values, bw_method="scott")(np.quantile(values, q))
    return np.sqrt(q * (1.0 - q) / len(values)) / density


class ReferenceObjective:
    """eq. 2-3 with reference_quantile_se and no caching (same attributes as Objective)."""

    def __init__(self, quantiles, valid: np.ndarray, c: float):
        self.quantiles = np.asarray(quantiles, dtype=float)
        self.valid = valid
        self.c = c

    def se(self, gp) -> np.ndarray:
        """(|Q|,) se of the model's predicted quantiles over the valid X#."""
        return reference_quantile_se(gp.mean_lattice[self.valid], self.quantiles)

    def value(self, before, after, rows, cols) -> float:
        """f(X; Y, GP) = d / |Q| + c sum sigma^2_before(X)."""
        d = np.sum(np.abs(self.se(before) - self.se(after)))
        return float(d / len(self.quantiles) + self.variance_term(before, rows, cols))

    def variance_term(self, gp, rows, cols) -> float:
        """c * sum of the model's variance at (rows, cols)."""
        return self.c * float(np.sum(gp.variance(rows, cols)))

    def variance_terms(self, gp, point_sets) -> np.ndarray:
        """(len(point_sets),) variance_term of each point set (rows, cols)."""
        return np.array([self.variance_term(gp, rows, cols) for rows, cols in point_sets])


# --- reference utilities (eq. 7-11), same signature as msgutil.sim.utility ----------------------


def _objective(ctx: Context) -> ReferenceObjective:
    obj = ctx.objective
    return ReferenceObjective(obj.quantiles, obj.valid, obj.c)


def _refit(model, rows=(), cols=(), y=()) -> DenseGP:
    """A fresh DenseGP on the data of `model` (any GP with rows, cols, y) plus (rows, cols, y)."""
    return DenseGP(
        model.lattice,
        np.concatenate([model.rows, np.asarray(rows, dtype=np.intp)]),
        np.concatenate([model.cols, np.asarray(cols, dtype=np.intp)]),
        np.concatenate([model.y, np.asarray(y, dtype=float)]),
    )


def reference_points(cell, k: int) -> tuple[np.ndarray, np.ndarray]:
    """(k*k,) lattice rows and cols of the footprint of cell (row, col)."""
    rows, cols = np.meshgrid(np.arange(k) + cell[0] * k, np.arange(k) + cell[1] * k, indexing="ij")
    return rows.ravel(), cols.ravel()


def reference_neighbours(cell, cell_valid: np.ndarray) -> list[tuple[int, int]]:
    """Valid cells one +-x / +-y move from cell."""
    out = []
    for dr, dc in REFERENCE_MOVES:
        r, c = cell[0] + dr, cell[1] + dc
        if 0 <= r < cell_valid.shape[0] and 0 <= c < cell_valid.shape[1] and cell_valid[r, c]:
            out.append((r, c))
    return out


def reference_greedy_moves(gp: DenseGP, cell, ctx: Context) -> set[tuple[int, int]]:
    """eq. 4 by brute force: the set of candidates whose full f(X; mu(X), GP) ties with the best.

    Each candidate's f refits the GP on its data plus (X, mu(X)); ties use the
    planner's relative tolerance plus the rounding allowance of d (see
    D_ROUNDING_RTOL). No valid neighbour: the robot stays.
    """
    objective = _objective(ctx)
    candidates = reference_neighbours(cell, ctx.grid.cell_valid)
    if not candidates:
        return {tuple(cell)}
    rounding = 2 * D_ROUNDING_RTOL * float(np.mean(objective.se(gp)))
    scores = []
    for cand in candidates:
        rows, cols = reference_points(cand, ctx.grid.footprint)
        after = _refit(gp, rows, cols, gp.mean_lattice[rows, cols])
        scores.append(objective.value(gp, after, rows, cols))
    best = max(scores)
    return {c for c, s in zip(candidates, scores) if abs(s - best) <= ctx.tie_rtol * abs(best) + rounding}


def reference_reward(ctx: Context, msg: Message, own_before, mate: Teammate) -> float:
    """eq. 7: f(X; Y, GP^j) with GP^j refitted on M^j and on M^j + message; inf if M^j is empty."""
    if len(mate.model.y) == 0:
        return math.inf
    before = _refit(mate.model)
    after = _refit(mate.model, msg.rows, msg.cols, msg.y)
    return _objective(ctx).value(before, after, msg.rows, msg.cols)


def reference_action(ctx: Context, msg: Message, own_before, mate: Teammate) -> float:
    """eq. 8: inf if j's tied-best greedy moves from g^j differ with and without the message."""
    if len(mate.model.y) == 0:
        return math.inf
    without = reference_greedy_moves(_refit(mate.model), mate.cell, ctx)
    with_msg = reference_greedy_moves(_refit(mate.model, msg.rows, msg.cols, msg.y), mate.cell, ctx)
    if without != with_msg:
        return math.inf
    return reference_reward(ctx, msg, own_before, mate)


def reference_ego_reward(ctx: Context, msg: Message, own_before, mate: Teammate) -> float:
    """eq. 9: f(X; Y, GP^i) with GP^i refitted on i's data before the message."""
    before = _refit(own_before)
    after = _refit(own_before, msg.rows, msg.cols, msg.y)
    return _objective(ctx).value(before, after, msg.rows, msg.cols)


def reference_always(ctx: Context, msg: Message, own_before, mate: Teammate) -> float:
    """eq. 10."""
    return math.inf


def reference_never(ctx: Context, msg: Message, own_before, mate: Teammate) -> float:
    """eq. 11."""
    return 0.0


REFERENCE_UTILITIES = {
    "action": reference_action,
    "always": reference_always,
    "ego_reward": reference_ego_reward,
    "never": reference_never,
    "reward": reference_reward,
}


def reference_context(grid, quantiles, valid: np.ndarray, c: float, tie_rtol: float) -> Context:
    """A utility Context whose objective is the ReferenceObjective."""
    return Context(grid, ReferenceObjective(quantiles, valid, c), tie_rtol)


def run_reference_mission(field, hyper, spec, method, quantiles, seed, handshake=False, threshold=0.0,
                          record=(), keep_state=False):
    """``run_mission`` on DenseGP, ReferenceObjective and the reference utilities.

    The planner (msgutil.sim.planner) still picks moves by the variance shortcut, now
    evaluated on DenseGP; tests prove that shortcut equals the full objective.
    """
    return run_mission(
        field, hyper, spec, method, quantiles, seed, handshake, threshold, record,
        gp_class=DenseGP, objective_class=ReferenceObjective, utilities=REFERENCE_UTILITIES,
        keep_state=keep_state,
    )
