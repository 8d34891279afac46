"""Exact Gaussian-process regression on the X# lattice with fixed hyperparameters.

Every training input is a lattice point (row r, column c), and the separable RBF
kernel factorises, k((r, c), (r', c')) = s^2 * Ky[r, r'] * Kx[c, c'], so the
posterior mean over the whole lattice is ``m + s^2 * Ky[:, R] @ A @ Kx[:, C].T``
with A the scatter of the weights alpha onto the used rows R and columns C:
two small matrix products instead of a (|X#|, n) kernel. Models are immutable: ``extend`` returns a new model
whose Cholesky factor grows by one block, so "this model plus a hypothetical
message" never touches the original. The pooled model of eq. 5, built once
from all data, is solved by conjugate gradients on the same factorised product
instead of a Cholesky factor. ``SampleMeanGP`` (planner.reads_values) takes the sample
mean of its own observations as its prior mean instead of the constant hyper.mean.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.linalg import LinAlgError
from scipy.linalg.lapack import dtrtrs
from scipy.sparse.linalg import LinearOperator, cg

from msgutil.sim.kernels import back_substitute, extend_factor, forward_points, gather_kernel, variances

# Relative residual at which the pooled model's conjugate-gradient solve stops.
POOLED_CG_RTOL = 1e-14
# How many generations of ancestors' L^-1 K(X, P) memos a model derives from.
ANCESTOR_MEMOS = 6


class NumericalError(RuntimeError):
    """A computation gave no usable number (non-finite value, failed factorisation or solve).

    The mission adds the cell (method, quantile set, seed, step) to the message.
    """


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
        self._s2_ky = hyper.signal_var * self.Ky  # (ny, ny): s^2 Ky, gathered by ``kernel``

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.y_m), len(self.x_m)

    def kernel(self, rows_a, cols_a, rows_b, cols_b) -> np.ndarray:
        """Cross-covariance (len(a), len(b)) between lattice points a and b: the entries
        s^2 Ky[r, r'] * Kx[c, c'] (``msgutil.sim.kernels.gather_kernel``)."""
        return gather_kernel(self._s2_ky, self.Kx, _index(rows_a), _index(cols_a), _index(rows_b), _index(cols_b))


def _index(points) -> np.ndarray:
    """Integer lattice indices as a C-contiguous intp array (no copy when they already are one)."""
    index = np.ascontiguousarray(points)
    if index.dtype == np.intp:
        return index
    if index.size and index.dtype.kind not in "iu":
        raise TypeError(f"lattice indices must be integers, not {index.dtype}")
    return index.astype(np.intp)


def _solve_lower(corner: np.ndarray, b: np.ndarray, trans: int = 0) -> np.ndarray:
    """corner^-1 b (trans 0) or corner^-T b (trans 1) for lower-triangular corner (m, m), b (m,) or (m, p).

    The LAPACK trtrs call that scipy.linalg.solve_triangular(..., lower=True,
    check_finite=False) makes, without its per-call validation and dispatch.
    """
    if corner.flags.f_contiguous:
        x, info = dtrtrs(corner, b, lower=1, trans=trans)
    else:  # trtrs expects Fortran order: solve the transposed system, as scipy does
        x, info = dtrtrs(corner.T, b, lower=0, trans=1 - trans)
    if info:
        raise LinAlgError(f"singular matrix: resolution failed at diagonal {info - 1}")
    return x


def _rbf_1d(a: np.ndarray, b: np.ndarray, length_scale: float) -> np.ndarray:
    diff = a[:, None] - b[None, :]
    return np.exp(-0.5 * (diff / length_scale) ** 2)


def _unique_inverse(index: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """np.unique(index, return_inverse=True) for lattice indices index (n,) >= 0, by counting instead of sorting."""
    present = np.bincount(index) > 0
    return np.flatnonzero(present), (np.cumsum(present) - 1)[index]


class Scatter:
    """Lattice points (rows, cols: (n,)) as positions in the grid of their used rows R and columns C."""

    def __init__(self, rows: np.ndarray, cols: np.ndarray):
        self.used_rows, row_pos = _unique_inverse(rows)
        self.used_cols, col_pos = _unique_inverse(cols)
        self.shape = (len(self.used_rows), len(self.used_cols))
        self.flat = np.ravel_multi_index((row_pos, col_pos), self.shape)

    def sum_at(self, z: np.ndarray) -> np.ndarray:
        """(|R|, |C|) sums of z (n,) at each used (row, col); repeated points add up."""
        return np.bincount(self.flat, weights=z, minlength=self.shape[0] * self.shape[1]).reshape(self.shape)


def _posterior_mean(lattice: Lattice, scatter: Scatter, alpha: np.ndarray, prior_mean: float) -> np.ndarray:
    """(ny, nx) read-only m + K(X#, X) alpha for weights alpha (n,) at the scattered points, m = prior_mean."""
    out = lattice.Ky[:, scatter.used_rows] @ scatter.sum_at(alpha) @ lattice.Kx[:, scatter.used_cols].T
    out *= lattice.hyper.signal_var  # m + s^2 (...), in place
    out += prior_mean
    out.flags.writeable = False
    return out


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
    model made by ``extend`` derives its own from the nearest of its
    ANCESTOR_MEMOS ancestors that knew P, in O(n m |P|) for the m rows added since.
    The prior mean is the constant hyper.mean (``prior_mean``); ``SampleMeanGP`` reads it
    from the data instead.
    """

    # Adding Y = mu(X) at any X leaves the posterior mean over X# unchanged (the residual
    # Y - mu(X) is 0), so greedy planning's d is 0 (``msgutil.sim.planner.planning_scores``).
    fixed_prior_mean = True

    def __init__(self, lattice: Lattice, rows=None, cols=None, y=None, blocks=(), white=None, ancestors=()):
        self.lattice = lattice
        self.rows = np.zeros(0, dtype=np.intp) if rows is None else rows
        self.cols = np.zeros(0, dtype=np.intp) if cols is None else cols
        self.y = np.zeros(0) if y is None else y
        self.blocks = blocks
        self.white = np.zeros(0) if white is None else white
        self._whitened: dict = {}
        # the memos of the nearest ancestors, parent first; keeps no reference to the models themselves
        self._ancestor_whitened = ancestors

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

    def _forward(self, rows: np.ndarray, cols: np.ndarray, known: np.ndarray | None = None) -> np.ndarray:
        """(n, m) L^-1 K(X, P) for P = (rows, cols), by block forward substitution.

        known: (d, m) its first d rows if already solved (an ancestor's memo, so d
        is a block boundary); only the blocks after them are substituted.
        """
        lat = self.lattice
        return forward_points(self.blocks, lat._s2_ky, lat.Kx, _index(self.rows), _index(self.cols), _index(rows),
                              _index(cols), known)

    def whitened(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """(n, m) L^-1 K(X, P) for the lattice points P = (rows, cols), memoised."""
        return self.whitened_sets([(rows, cols)])[0]

    def whitened_sets(self, point_sets) -> list[np.ndarray]:
        """[(n, m_s)] L^-1 K(X, P_s) for point sets P_s = (rows, cols), each memoised.

        A set a recent ancestor knew is continued from its rows; the remaining
        sets share one block forward substitution.
        """
        point_sets = [(np.asarray(rows, dtype=np.intp), np.asarray(cols, dtype=np.intp)) for rows, cols in point_sets]
        keys = [(rows.tobytes(), cols.tobytes()) for rows, cols in point_sets]
        missing = {}
        for key, (rows, cols) in zip(keys, point_sets):
            if key in self._whitened or key in missing:
                continue
            known = next((memo[key] for memo in self._ancestor_whitened if key in memo), None)
            if known is None:
                missing[key] = (rows, cols)
            else:
                self._whitened[key] = self._forward(rows, cols, known)
        if missing:
            rows, cols = (np.concatenate(parts) for parts in zip(*missing.values()))
            solved = self._forward(rows, cols)
            start = 0
            for key, (part_rows, _) in missing.items():  # column views, as np.split gives
                self._whitened[key] = solved[:, start:start + len(part_rows)]
                start += len(part_rows)
        return [self._whitened[key] for key in keys]

    def extend(self, rows: np.ndarray, cols: np.ndarray, y: np.ndarray) -> LatticeGP:
        """A new model with m more observations (rows, cols, y: (m,)); self is unchanged."""
        return self.extend_parts([(rows, cols, y)])

    def extend_parts(self, parts) -> LatticeGP:
        """A new model with the observations of every part (rows, cols, y: (m_p,)) in one block.

        L^-1 K(X, part) is looked up or derived per part (``whitened_sets``);
        self is unchanged.
        """
        lat, hyp = self.lattice, self.lattice.hyper
        parts = [(np.asarray(r), np.asarray(c), np.asarray(v, dtype=float)) for r, c, v in parts]
        rows, cols, y = (np.concatenate(column) for column in zip(*parts))
        k_new = lat.kernel(rows, cols, rows, cols)
        solved = self.whitened_sets([(r, c) for r, c, _ in parts])
        # (n, m) = L^-1 K(X, new), C-contiguous as np.hstack makes it (which would copy even one part)
        cross = solved[0] if len(solved) == 1 and solved[0].flags.c_contiguous else np.hstack(solved)
        try:
            lower, corner, tail = extend_factor(cross, k_new, hyp.noise_var, y, hyp.mean, self.white)
        except LinAlgError as err:
            raise NumericalError(
                f"GP: the covariance of {len(y)} new observations given {self.n} is not positive "
                f"definite ({err}; length scale {hyp.length_scale_m:g} m, signal variance "
                f"{hyp.signal_var:g}, noise variance {hyp.noise_var:g})"
            ) from None
        return type(self)(
            lat,
            np.concatenate([self.rows, rows]),
            np.concatenate([self.cols, cols]),
            np.concatenate([self.y, y]),
            self.blocks + ((lower, corner),),
            np.concatenate([self.white, tail]),
            ancestors=((self._whitened,) + self._ancestor_whitened)[:ANCESTOR_MEMOS],
        )

    @property
    def prior_mean(self) -> float:
        """The constant prior mean m of this model: hyper.mean."""
        return self.lattice.hyper.mean

    def _back(self, rhs: np.ndarray) -> np.ndarray:
        """(n,) L^-T rhs for rhs (n,), by block back substitution (``kernels.back_substitute``)."""
        return back_substitute(self.blocks, rhs)

    @cached_property
    def alpha(self) -> np.ndarray:
        """(n,) weights (K + noise I)^-1 (y - mean) = L^-T white."""
        return self._back(self.white)

    @cached_property
    def mean_lattice(self) -> np.ndarray:
        """(ny, nx) posterior mean at every lattice point (read-only)."""
        return _posterior_mean(self.lattice, Scatter(self.rows, self.cols), self.alpha, self.prior_mean)

    @staticmethod
    def pooled_mean_lattice(lattice: Lattice, rows, cols, y) -> np.ndarray:
        """(ny, nx) read-only posterior mean of the GP on all of (rows, cols, y: (n,)) at once (eq. 5).

        Solves (K + noise I) alpha = y - mean by conjugate gradients with the
        product K z = s^2 Ky[R, R] Z Kx[C, C]^T (Z the scatter of z onto the
        used rows R and columns C): two small matrix products per iteration
        whatever n is, where the Cholesky factor of ``extend`` costs O(n^3).
        Stops at relative residual POOLED_CG_RTOL.
        """
        hyp = lattice.hyper
        rows, cols, y = np.asarray(rows), np.asarray(cols), np.asarray(y, dtype=float)
        scatter = Scatter(rows, cols)
        ky = hyp.signal_var * lattice.Ky[np.ix_(scatter.used_rows, scatter.used_rows)]
        kx_t = lattice.Kx[np.ix_(scatter.used_cols, scatter.used_cols)].T

        def k_plus_noise(z: np.ndarray) -> np.ndarray:
            return (ky @ scatter.sum_at(z) @ kx_t).ravel()[scatter.flat] + hyp.noise_var * z

        n = len(y)
        alpha, info = cg(LinearOperator((n, n), k_plus_noise), y - hyp.mean, rtol=POOLED_CG_RTOL, atol=0.0,
                         maxiter=10 * n)
        if info != 0:
            raise NumericalError(
                f"pooled GP: conjugate gradients on {n} observations did not reach relative residual "
                f"{POOLED_CG_RTOL} (scipy cg info {info}; length scale {hyp.length_scale_m:g} m, "
                f"noise variance {hyp.noise_var:g})"
            )
        return _posterior_mean(lattice, scatter, alpha, hyp.mean)

    def variance(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """(m,) posterior variance of the latent field at lattice points (rows, cols: (m,))."""
        return self.variances([(rows, cols)])[0]

    def variances(self, point_sets) -> list[np.ndarray]:
        """[(m_s,)] posterior variances at each point set (rows, cols), computed together."""
        prior = self.lattice.hyper.signal_var
        if not self.n:
            return [np.full(len(rows), prior) for rows, _ in point_sets]
        return [variances(v, prior) for v in self.whitened_sets(point_sets)]

    def predict(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """(m,) posterior mean at lattice points, by a direct kernel product."""
        cross = self.lattice.kernel(rows, cols, self.rows, self.cols)
        return self.prior_mean + cross @ self.alpha

    def log_marginal_likelihood(self) -> float:
        """log p(y | hyperparameters)."""
        return float(
            -0.5 * self.white @ self.white
            - sum(np.log(np.diag(corner)).sum() for _, corner in self.blocks)
            - 0.5 * self.n * np.log(2 * np.pi)
        )


class SampleMeanGP(LatticeGP):
    """A LatticeGP whose prior mean is the sample mean of its own observations
    (planner.reads_values): m = mean(y), hyper.mean while the model holds no data.

    The mean part of scikit-learn's ``normalize_y`` (not its division by the sample
    standard deviation): the kernel and the variances are LatticeGP's. The Cholesky
    factor does not depend on the mean, so the model keeps LatticeGP's blocks and white
    (L^-1 (y - hyper.mean)) and also whitens the ones vector, white1: (n,) = L^-1 1; then
    alpha = L^-T (white - (m - hyper.mean) white1) = (K + noise I)^-1 (y - m).
    ``log_marginal_likelihood`` stays LatticeGP's, at the prior mean hyper.mean.
    """

    # Adding Y = mu(X) moves the sample mean, hence the posterior mean over X#: d != 0.
    fixed_prior_mean = False

    def __init__(self, lattice: Lattice, rows=None, cols=None, y=None, blocks=(), white=None, ancestors=()):
        super().__init__(lattice, rows, cols, y, blocks, white, ancestors)
        self.white1 = np.zeros(0)  # set by ``extend_parts`` for the block it adds

    def extend_parts(self, parts) -> SampleMeanGP:
        """LatticeGP's ``extend_parts``, with white1 grown by the new block."""
        child = super().extend_parts(parts)
        lower, corner = child.blocks[-1]
        child.white1 = np.concatenate([self.white1, _solve_lower(corner, 1.0 - lower @ self.white1)])
        return child

    @property
    def prior_mean(self) -> float:
        """The sample mean of the observations (hyper.mean with none)."""
        return float(self.y.mean()) if self.n else self.lattice.hyper.mean

    @cached_property
    def alpha(self) -> np.ndarray:
        """(n,) weights (K + noise I)^-1 (y - mean(y))."""
        return self._back(self.white - (self.prior_mean - self.lattice.hyper.mean) * self.white1)
