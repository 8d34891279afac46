"""Greedy one-step planning (eq. 4) over the valid +x, -x, +y, -y moves."""

from __future__ import annotations

import math

import numpy as np

from msgutil.sim.gp import LatticeGP
from msgutil.sim.objective import Objective

# (d_row, d_col): +x, -x, +y, -y
MOVES = ((0, 1), (0, -1), (1, 0), (-1, 0))


class Grid:
    """Cell geometry: which cells are valid and which lattice points each measures.

    cell_valid: (G, G) bool; footprint: k; centres_m: (G, G, 2) (x, y) in the network's
    distance unit (metres, or cell indices with network.distance_unit: cells).
    """

    def __init__(self, cell_valid: np.ndarray, footprint: int, centres_m: np.ndarray):
        self.cell_valid = cell_valid
        self.footprint = footprint
        self.centres_m = centres_m
        offsets = np.arange(footprint)
        self._dr = np.repeat(offsets, footprint)
        self._dc = np.tile(offsets, footprint)

    def points(self, cell) -> tuple[np.ndarray, np.ndarray]:
        """(k*k,) lattice rows and cols measured from cell (row, col)."""
        k = self.footprint
        return cell[0] * k + self._dr, cell[1] * k + self._dc

    def neighbours(self, cell) -> list[tuple[int, int]]:
        """Valid cells one move away, in MOVES order."""
        rows, cols = self.cell_valid.shape
        out = []
        for dr, dc in MOVES:
            r, c = cell[0] + dr, cell[1] + dc
            if 0 <= r < rows and 0 <= c < cols and self.cell_valid[r, c]:
                out.append((r, c))
        return out

    def distance(self, a, b) -> float:
        """Distance between the centres of cells a and b (in the unit of centres_m)."""
        return float(np.hypot(*(self.centres_m[a[0], a[1]] - self.centres_m[b[0], b[1]])))


def planning_scores(gp: LatticeGP, candidates, grid: Grid, objective: Objective, exact=False):
    """(len(candidates),) eq. 4 scores f(X; mu(X), GP) of measuring at each candidate cell.

    With Y = mu_before(X), fixed hyperparameters and a fixed prior mean
    (``gp.fixed_prior_mean``) the posterior mean does not change, so d = 0 and f
    reduces to the variance term, which reads neither the values nor the quantile set.
    A model whose prior mean reads its data (``SampleMeanGP``, planner.reads_values)
    and exact=True evaluate the general formula (tests prove the two agree where d = 0).
    """
    if not exact and gp.fixed_prior_mean:
        return objective.variance_terms(gp, [grid.points(cell) for cell in candidates])
    scores = []
    for cell in candidates:
        rows, cols = grid.points(cell)
        after = gp.extend(rows, cols, gp.mean_lattice[rows, cols])
        scores.append(objective.value(gp, after, rows, cols))
    return np.array(scores)


def best_moves(gp: LatticeGP, cell, grid: Grid, objective: Objective, tie_rtol: float):
    """The candidate cells whose score ties with the best one (MOVES order).

    A cell with no valid neighbour yields itself (the robot measures in place).
    """
    candidates = grid.neighbours(cell)
    if not candidates:
        return [tuple(cell)]
    scores = planning_scores(gp, candidates, grid, objective)
    best = float(scores.max())
    return [c for c, s in zip(candidates, scores.tolist()) if _is_close(s, best, tie_rtol)]


def _is_close(score: float, best: float, rtol: float) -> bool:
    """np.isclose(score, best, rtol=rtol, atol=0.0) on two floats, without its array set-up."""
    return (abs(score - best) <= rtol * abs(best) and math.isfinite(best)) or score == best


def plan(gp: LatticeGP, cell, grid: Grid, objective: Objective, tie_rtol: float, rng) -> tuple[int, int]:
    """eq. 4: the next cell, ties broken uniformly with rng (drawn only on a tie)."""
    best = best_moves(gp, cell, grid, objective, tie_rtol)
    if len(best) == 1:
        return best[0]
    return best[int(rng().integers(len(best)))]
