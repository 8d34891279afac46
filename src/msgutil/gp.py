"""Exact Gaussian-process regression on the X# lattice with fixed hyperparameters.

Every training input is a lattice point (row r, column c), and the separable RBF
kernel factorises, k((r, c), (r', c')) = s^2 * Ky[r, r'] * Kx[c, c'], so the
posterior mean over the whole lattice is ``m + s^2 * Ky[:, R] @ A @ Kx[:, C].T``
with A the scatter of the weights alpha onto the used rows R and columns C
(DESIGN.md section 3). Models are immutable: ``extend`` returns a new model
whose Cholesky factor grows by one block, so "this model plus a hypothetical
message" never touches the original.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.linalg import cholesky, solve_triangular


@dataclass(frozen=True)
class Hyper:
    """Fixed GP hyperparameters; noise_var is the sensor noise variance."""

    length_scale_m: float
    signal_var: float
    mean: float
    noise_var: float


class Lattice:
    """The X# lattice with its 1-D kernel factors.

    x_m: (nx,) column coordinates, y_m: (ny,) row coordinates (metres).
    Kx: (nx, nx), Ky: (ny, ny) unit-variance RBF correlations.
    """

    def __init__(self, x_m: np.ndarray, y_m: np.ndarray, hyper: Hyper):
        self.x_m = np.asarray(x_m, dtype=float)
        self.y_m = np.asarray(y_m, dtype=float)
        self.hyper = hyper
        self.Kx = _rbf_1d(self.x_m, self.x_m, hyper.length_scale_m)
        self.Ky = _rbf_1d(self.y_m, self.y_m, hyper.length_scale_m)

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.y_m), len(self.x_m)

    def kernel(self, rows_a, cols_a, rows_b, cols_b) -> np.ndarray:
        """Cross-covariance (len(a), len(b)) between lattice points a and b."""
        s2 = self.hyper.signal_var
        return s2 * self.Ky[np.ix_(rows_a, rows_b)] * self.Kx[np.ix_(cols_a, cols_b)]


def _rbf_1d(a: np.ndarray, b: np.ndarray, length_scale: float) -> np.ndarray:
    diff = a[:, None] - b[None, :]
    return np.exp(-0.5 * (diff / length_scale) ** 2)


class LatticeGP:
    """Posterior of a GP conditioned on noisy observations at lattice points.

    rows, cols: (n,) int lattice indices; y: (n,) observations.
    The lower Cholesky factor L of K + noise_var * I is kept as block rows, one
    per ``extend``: blocks[b] = (lower (m_b, s_b), corner (m_b, m_b)) with s_b the
    block's first row, so L[s_b:s_b+m_b, :s_b] = lower and the diagonal block is
    corner. A new model shares its parent's blocks and adds one: ``extend`` costs
    O(n m) memory instead of copying an (n, n) factor.
    white: (n,) = L^-1 (y - mean).
    A model memoises L^-1 K(X, P) for the point sets P it was asked about; a
    model made by ``extend`` derives its own from its parent's in O(n m |P|).
    """

    def __init__(self, lattice: Lattice, rows=None, cols=None, y=None, blocks=(), white=None, parent=None):
        self.lattice = lattice
        self.rows = np.zeros(0, dtype=np.intp) if rows is None else rows
        self.cols = np.zeros(0, dtype=np.intp) if cols is None else cols
        self.y = np.zeros(0) if y is None else y
        self.blocks = blocks
        self.white = np.zeros(0) if white is None else white
        self._whitened: dict = {}
        # the parent's memo when made by extend; keeps no reference to the parent itself
        self._parent_whitened = parent

    @property
    def n(self) -> int:
        """Number of observations."""
        return len(self.y)

    @property
    def chol(self) -> np.ndarray:
        """(n, n) the Cholesky factor L assembled from its block rows (for inspection and tests)."""
        out = np.zeros((self.n, self.n))
        for lower, corner in self.blocks:
            start, stop = lower.shape[1], lower.shape[1] + len(corner)
            out[start:stop, :start] = lower
            out[start:stop, start:stop] = corner
        return out

    def _forward(self, rhs: np.ndarray) -> np.ndarray:
        """L^-1 rhs for rhs (n, p), by block forward substitution."""
        out = np.empty_like(rhs)
        for lower, corner in self.blocks:
            start, stop = lower.shape[1], lower.shape[1] + len(corner)
            out[start:stop] = solve_triangular(
                corner, rhs[start:stop] - lower @ out[:start], lower=True, check_finite=False
            )
        return out

    def whitened(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """(n, m) L^-1 K(X, P) for the lattice points P = (rows, cols), memoised."""
        key = (rows.tobytes(), cols.tobytes())
        out = self._whitened.get(key)
        if out is None:
            above = self._parent_whitened.get(key) if self._parent_whitened is not None else None
            if above is None:
                out = self._forward(self.lattice.kernel(self.rows, self.cols, rows, cols))
            else:
                lower, corner = self.blocks[-1]
                cross = self.lattice.kernel(self.rows[len(above):], self.cols[len(above):], rows, cols)
                below = solve_triangular(corner, cross - lower @ above, lower=True, check_finite=False)
                out = np.vstack([above, below])
            self._whitened[key] = out
        return out

    def extend(self, rows: np.ndarray, cols: np.ndarray, y: np.ndarray) -> LatticeGP:
        """A new model with m more observations (rows, cols, y: (m,)); self is unchanged."""
        lat, hyp = self.lattice, self.lattice.hyper
        rows, cols, y = np.asarray(rows), np.asarray(cols), np.asarray(y, dtype=float)
        k_new = lat.kernel(rows, cols, rows, cols) + hyp.noise_var * np.eye(len(y))
        cross = self.whitened(rows, cols)  # (n, m) = L^-1 K(X, new)
        corner = cholesky(k_new - cross.T @ cross, lower=True, check_finite=False)
        resid = y - hyp.mean - cross.T @ self.white
        return LatticeGP(
            lat,
            np.concatenate([self.rows, rows]),
            np.concatenate([self.cols, cols]),
            np.concatenate([self.y, y]),
            self.blocks + ((np.ascontiguousarray(cross.T), corner),),
            np.concatenate([self.white, solve_triangular(corner, resid, lower=True, check_finite=False)]),
            parent=self._whitened,
        )

    @cached_property
    def alpha(self) -> np.ndarray:
        """(n,) weights (K + noise I)^-1 (y - mean) = L^-T white, by block back substitution."""
        alpha = np.empty(self.n)
        pending = np.zeros(self.n)  # sum over later blocks c of L[c, :]^T alpha_c
        for lower, corner in reversed(self.blocks):
            start, stop = lower.shape[1], lower.shape[1] + len(corner)
            alpha[start:stop] = solve_triangular(
                corner, self.white[start:stop] - pending[start:stop], lower=True, trans="T", check_finite=False
            )
            pending[:start] += lower.T @ alpha[start:stop]
        return alpha

    @cached_property
    def mean_lattice(self) -> np.ndarray:
        """(ny, nx) posterior mean at every lattice point (read-only)."""
        lat = self.lattice
        out = np.full(lat.shape, lat.hyper.mean)
        if self.n:
            used_rows, row_pos = np.unique(self.rows, return_inverse=True)
            used_cols, col_pos = np.unique(self.cols, return_inverse=True)
            scatter = np.zeros((len(used_rows), len(used_cols)))
            np.add.at(scatter, (row_pos, col_pos), self.alpha)
            out += lat.hyper.signal_var * (lat.Ky[:, used_rows] @ scatter @ lat.Kx[:, used_cols].T)
        out.flags.writeable = False
        return out

    def variance(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """(m,) posterior variance of the latent field at lattice points (rows, cols: (m,))."""
        prior = np.full(len(rows), self.lattice.hyper.signal_var)
        if not self.n:
            return prior
        v = self.whitened(rows, cols)
        return prior - np.einsum("ij,ij->j", v, v)

    def predict(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """(m,) posterior mean at lattice points, by a direct kernel product."""
        cross = self.lattice.kernel(rows, cols, self.rows, self.cols)
        return self.lattice.hyper.mean + cross @ self.alpha

    def log_marginal_likelihood(self) -> float:
        """log p(y | hyperparameters)."""
        return float(
            -0.5 * self.white @ self.white
            - sum(np.log(np.diag(corner)).sum() for _, corner in self.blocks)
            - 0.5 * self.n * np.log(2 * np.pi)
        )

