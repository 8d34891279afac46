"""The quantile standard-error objective of eq. 2-3.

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

import weakref

import numpy as np

from msgutil.gp import LatticeGP, NumericalError

INV_SQRT_2PI = 1.0 / np.sqrt(2.0 * np.pi)


def quantile_se(values: np.ndarray, quantiles: np.ndarray) -> np.ndarray:
    """(|Q|,) standard error of each sample quantile of values (n,).

    The KDE matches scipy.stats.gaussian_kde (Scott's factor n^(-1/5) times the
    sample standard deviation, ddof=1) but is evaluated only at the |Q| quantiles.
    """
    n = len(values)
    q = np.asarray(quantiles, dtype=float)
    if values.min() == values.max():  # constant: zero-bandwidth KDE, se defined as 0
        return np.zeros(len(q))  # (np.std of a constant array can be ~1e-17, not 0)
    spread = np.std(values, ddof=1)
    bandwidth = spread * n ** (-1.0 / 5.0)
    at = _quantiles(values, q)
    z = np.subtract.outer(at, values)  # (|Q|, n)
    z /= bandwidth
    kernel = np.multiply(z, -0.5)  # exp(-0.5 z z) evaluated in place, in the same order
    kernel *= z
    np.exp(kernel, out=kernel)
    density = kernel.sum(axis=1) * (INV_SQRT_2PI / (n * bandwidth))
    if not (density > 0).all():
        bad = ~(density > 0)
        raise NumericalError(
            f"objective: the KDE density at quantiles {q[bad].tolist()} is {density[bad].tolist()} "
            f"(bandwidth {bandwidth:g} over {n} values in [{values.min():g}, {values.max():g}]); "
            "the quantile standard error would be infinite"
        )
    return np.sqrt(q * (1.0 - q) / n) / density


def _quantiles(values: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(|Q|,) np.quantile(values (n,), q) with the default linear method, bit for bit.

    np.quantile selects its order statistics x_(k), x_(k+1) around each virtual
    index (n - 1) q in one multi-kth partition, which numpy runs as one selection
    per index over the whole array. Here each x_(k), in ascending k, is selected
    only among the values above the previous one, and x_(k+1) is the minimum of
    the values above x_(k). The interpolation is numpy's, a + (b - a) g, or
    b - (b - a) (1 - g) where g >= 0.5, and so are its bounds and its NaN result.
    (Equal values can land in another order, which only a signed zero could show.)
    """
    n = len(values)
    virtual = (n - 1) * q
    prev = np.floor(virtual)
    after = prev + 1
    prev[virtual >= n - 1] = after[virtual >= n - 1] = n - 1
    prev[virtual < 0] = after[virtual < 0] = 0
    prev, after = prev.astype(np.intp), after.astype(np.intp)
    x = values.copy()
    start = 0
    for k in np.unique(prev).tolist():
        x[start:].partition(k - start)
        start = k + 1
    if np.isnan(x[-1]):  # NaNs sort last in every partition, so any NaN ends up at x[-1]
        return np.full(len(q), np.nan)
    a = x[prev]
    b = np.array([x[k + 1:].min() if k != j else x[k] for k, j in zip(prev.tolist(), after.tolist())])
    gamma = virtual - prev
    diff = b - a
    return np.where(gamma >= 0.5, b - diff * (1 - gamma), a + diff * gamma)


class Objective:
    """eq. 2 for one quantile set over the valid lattice points.

    quantiles: (|Q|,); valid: (ny, nx) bool mask of X#; c: variance weight.
    """

    def __init__(self, quantiles, valid: np.ndarray, c: float):
        self.quantiles = np.asarray(quantiles, dtype=float)
        self.valid = valid
        self.c = c
        self._se_cache: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def se(self, gp: LatticeGP) -> np.ndarray:
        """(|Q|,) se of the model's predicted quantiles over X# (memoised per model)."""
        if gp not in self._se_cache:
            self._se_cache[gp] = quantile_se(gp.mean_lattice[self.valid], self.quantiles)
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
