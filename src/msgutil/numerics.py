"""The numerical contract (docs/reproducibility.md): what a committed number may depend on.

Floating-point results differ in their last bits between CPUs, BLAS kernels and numpy's
SIMD paths. Three rules keep that noise out of every committed table, statistic and
report, so they regenerate byte for byte on any machine:

- **Snapping.** Values that later stages decide on (the GP hyperparameters, every message
  threshold) are rounded to ``SNAP_SIGNIFICANT`` significant digits before use
  (``snap``); the calibration files keep the raw value beside the snapped one.
- **Ties.** A paired difference with |a - b| <= ``TIE_RTOL`` max(|a|, |b|) is exactly 0
  (``paired_difference``), before any median, share of changed pairs or test.
- **Committed precision.** Every committed float is rounded to the resolution of its unit
  (``UNITS``, ``commit``) before it is written or a verdict is read from it; a value
  below half that resolution is written as 0. Counts are exact.
"""

from __future__ import annotations

import math

import numpy as np

SNAP_SIGNIFICANT = 6
TIE_RTOL = 1e-9
# unit -> ("decimals", d): rounded to d decimal places; ("significant", s): to s significant digits.
UNITS = {
    "pct": ("decimals", 4),  # percent changes and percentage points
    "count": ("decimals", 6),  # means, sds and slopes of message counts, ranks
    "rmse": ("decimals", 9),  # RMSE and its differences (field units, the field is in [0, 1])
    "p": ("significant", 6),  # p-values
    "snapped": ("significant", SNAP_SIGNIFICANT),  # hyperparameters and thresholds (already on the grid)
    "table_one": ("decimals", 4),  # every column of Table I's CSV (its historical format, %.4f)
    "ratio": ("decimals", 4),  # ratios of two interval widths
}


def _significant(x: float, digits: int) -> float:
    return float(f"{x:.{digits}g}") if math.isfinite(x) and x != 0 else x


def snap(x: float) -> float:
    """``x`` rounded to ``SNAP_SIGNIFICANT`` significant digits (correctly rounded decimal)."""
    return _significant(float(x), SNAP_SIGNIFICANT) + 0.0


def snap_all(values: dict) -> dict:
    """{name: snap(value)} of a {name: float} mapping."""
    return {name: snap(value) for name, value in values.items()}


def commit(x, unit: str):
    """``x`` (a float or an array) at the committed resolution of ``unit`` (``UNITS``); NaN stays NaN.

    -0.0 becomes 0.0, so a value that rounds to zero prints as ``0``.
    """
    kind, digits = UNITS[unit]
    if np.ndim(x):
        return np.array([commit(v, unit) for v in np.asarray(x, dtype=float).ravel()]).reshape(np.shape(x))
    x = float(x)
    if not math.isfinite(x):
        return x
    out = round(x, digits) if kind == "decimals" else _significant(x, digits)
    return out + 0.0


def paired_difference(a, b) -> np.ndarray:
    """a - b elementwise, with differences within ``TIE_RTOL`` of max(|a|, |b|) set to exactly 0."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    d = a - b
    return np.where(np.abs(d) <= TIE_RTOL * np.maximum(np.abs(a), np.abs(b)), 0.0, d)


def commit_columns(frame, columns, units):
    """A copy of ``frame`` with ``columns`` at their committed resolution; ``units`` is one
    unit for every row, or a sequence of one unit per row."""
    out = frame.copy()
    row_units = [units] * len(frame) if isinstance(units, str) else list(units)
    for column in columns:
        out[column] = [commit(x, unit) for x, unit in zip(out[column].to_numpy(dtype=float), row_units, strict=True)]
    return out
