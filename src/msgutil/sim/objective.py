"""The quantile standard-error objective of eq. 2-3, on the robot's own quantile estimate (eq. 1).

f(X; Y, GP) = d / |Q| + c * sum_{x in X} sigma^2(x), with
d = sum_q |se_q(mu_before(X#)) - se_q(mu_after(X#))| and
se_q(v) = sqrt(q (1 - q) / n) / p(v_q), p a Gaussian KDE of v with Scott's
bandwidth evaluated at v_q, the q-quantile of v. sigma^2 is the variance of the
model before adding X. A constant prediction has a zero-bandwidth KDE; its se
is defined as 0 (docs/interpretations.md, "Objective"). A density that underflows to 0 at a quantile
(a quantile far from every value in bandwidth units) would make se infinite and the
utility inf or NaN; it raises NumericalError instead of deciding a broadcast.
"""

from __future__ import annotations

import math
import weakref

import numpy as np

from msgutil.sim.gp import LatticeGP, NumericalError
from msgutil.sim.kernels import kde_sum, kde_tiny_terms, kde_window

INV_SQRT_2PI = 1.0 / np.sqrt(2.0 * np.pi)
# exp(w) is below the smallest normal double (np.finfo(float).tiny = 2.2251e-308) for
# every w < EXP_TINY_BELOW (exp(-708.4) = 2.2171e-308); numpy computes such subnormal or
# zero results one at a time, about a hundred times slower than the vectorised exponentials.
EXP_TINY_BELOW = -708.4
# The KDE's terms whose exponent is below KDE_WINDOW_BELOW (exp(-80) = 1.8e-35) are bounded
# by TINY_TERM_BOUND instead of computed (``_kernel_sum``): a bound that holds for any exp
# accurate to within a factor of 5.
KDE_WINDOW_BELOW = -80.0
TINY_TERM_BOUND = 1e-34


def quantile_se(values: np.ndarray, quantiles: np.ndarray, common: float = math.nan) -> np.ndarray:
    """(|Q|,) standard error of each sample quantile of values (n,).

    The KDE matches scipy.stats.gaussian_kde (Scott's factor n^(-1/5) times the
    sample standard deviation, ddof=1) but is evaluated only at the |Q| quantiles.
    ``common``: a value that many of the values equal exactly (``_kernel_sum``); it
    changes nothing but the time.
    """
    n = len(values)
    q = np.asarray(quantiles, dtype=float)
    low, high = values.min(), values.max()
    if low == high:  # constant: zero-bandwidth KDE, se defined as 0
        return np.zeros(len(q))  # (np.std of a constant array can be ~1e-17, not 0)
    bandwidth = _std_ddof1(values) * n ** (-1.0 / 5.0)
    at = _quantiles(values, q)
    sums = np.array([_kernel_sum(a, values, bandwidth, common) for a in at.tolist()])
    density = sums * (INV_SQRT_2PI / (n * bandwidth))
    if not (density > 0).all():
        bad = ~(density > 0)
        raise NumericalError(
            f"objective: the KDE density at quantiles {q[bad].tolist()} is {density[bad].tolist()} "
            f"(bandwidth {bandwidth:g} over {n} values in [{low:g}, {high:g}]); "
            "the quantile standard error would be infinite"
        )
    return np.sqrt(q * (1.0 - q) / n) / density


def _std_ddof1(values: np.ndarray) -> np.float64:
    """np.std(values (n,), ddof=1), bit for bit: numpy's operations in its order, without its dispatch."""
    n = len(values)
    deviation = values - values.sum() / n
    np.square(deviation, out=deviation)
    return np.sqrt(deviation.sum() / (n - 1))


def _quantiles(values: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(|Q|,) np.quantile(values (n,), q) with the default linear method, bit for bit.

    numpy partitions a copy at the order statistics x_(k), x_(k+1) around each
    virtual index (n - 1) q and also at 0 and n - 1 (to find NaNs); the last two
    cost a third of the time and are left out: a NaN sorts last, so one is
    present iff it is at or beyond the last partition index. The bounds and the
    interpolation a + (b - a) g, or b - (b - a) (1 - g) where g >= 0.5, are numpy's,
    on float scalars (the same IEEE operations as its elementwise ones).
    """
    n = len(values)
    virtual = [(n - 1) * float(p) for p in q]
    prev = [n - 1 if v >= n - 1 else 0 if v < 0 else math.floor(v) for v in virtual]
    after = [n - 1 if v >= n - 1 else 0 if v < 0 else math.floor(v) + 1 for v in virtual]
    kth = sorted({*prev, *after})
    x = values.copy()
    x.partition(kth)
    if np.isnan(x[kth[-1]:]).any():
        return np.full(len(q), np.nan)
    out = []
    for v, i, j in zip(virtual, prev, after):
        gamma = v - i
        a, b = x[i], x[j]
        diff = b - a
        out.append(b - diff * (1 - gamma) if gamma >= 0.5 else a + diff * gamma)
    return np.array(out)


def _kernel_sum(at: float, values: np.ndarray, bandwidth: float, common: float = math.nan) -> float:
    """sum of exp(-0.5 z z), z = (at - values) / bandwidth, over values (n,), bit for bit.

    The sum is numpy's pairwise sum of the n terms that ``np.exp`` gives over the whole
    array of exponents, in their order, as before; only fewer exponentials are computed
    (``msgutil.sim.kernels.kde_window``):

    - a term whose exponent is below KDE_WINDOW_BELOW is in [0, TINY_TERM_BOUND]; the
      terms are summed twice, with every such term 0 and with every such term
      TINY_TERM_BOUND. Rounded addition is monotone and both sums take numpy's pairwise
      order over the same n positions, so when they agree they equal the sum of the true
      terms. Otherwise those terms are computed too (the checked fall-back);
    - the values equal to ``common`` (a model's prior mean: the posterior mean far from
      every observation, often most of the lattice) share one exponent, exponentiated once.

    Each exponential is numpy's ``exp`` on a contiguous float64 array, as the sum over the
    whole array computed it; every loop numpy dispatches ``exp`` to for such an array
    computes each element from its own value alone (the C library's ``exp`` element by
    element; the AVX-512F and SVML kernels lane by lane, the tail lanes masked), so each
    term is the one the whole-array call gives, on any CPU. One quantile at a time keeps
    the temporaries at n values, which the allocator reuses.
    """
    exps, classes, tiny = kde_window(at, values, bandwidth, common, KDE_WINDOW_BELOW)
    np.exp(exps, out=exps)
    if not tiny:
        return kde_sum(classes, exps, 0.0)
    lower = kde_sum(classes, exps, 0.0)
    if lower == kde_sum(classes, exps, TINY_TERM_BOUND):
        return lower
    return kde_tiny_terms(at, values, bandwidth, classes, exps).sum()  # the bounds differ (or the sum is NaN)


class Objective:
    """eq. 2 for one quantile set over the valid lattice points.

    quantiles: (|Q|,); valid: (ny, nx) bool mask of X#; c: variance weight.
    """

    def __init__(self, quantiles, valid: np.ndarray, c: float):
        self.quantiles = np.asarray(quantiles, dtype=float)
        self.valid = valid
        self._all_valid = bool(valid.all())  # X# is the whole lattice: its values are a view, not a gather
        self.c = c
        self._se_cache: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def se(self, gp: LatticeGP) -> np.ndarray:
        """(|Q|,) se of the model's predicted quantiles over X# (memoised per model)."""
        if gp not in self._se_cache:
            mean = gp.mean_lattice
            values = mean.reshape(-1) if self._all_valid else mean[self.valid]  # the same values, in C order
            self._se_cache[gp] = quantile_se(values, self.quantiles, gp.prior_mean)
        return self._se_cache[gp]

    def value(self, before: LatticeGP, after: LatticeGP, rows, cols) -> float:
        """f for measurement points (rows, cols: (m,)); after = before plus the values Y there."""
        d = np.abs(self.se(before) - self.se(after)).sum()
        return d / len(self.quantiles) + self.variance_term(before, rows, cols)

    def variance_term(self, gp: LatticeGP, rows, cols) -> float:
        """c * sum of the model's variance at the points (rows, cols: (m,))."""
        return float(self.variance_terms(gp, [(rows, cols)])[0])

    def variance_terms(self, gp: LatticeGP, point_sets) -> np.ndarray:
        """(len(point_sets),) variance_term of each point set (rows, cols), computed together."""
        return np.array([self.c * float(v.sum()) for v in gp.variances(point_sets)])
