"""Equivalence margins: no effect beyond ±δ, what that says of a claim, and the seeds a CI needs.

A margin δ is the smallest effect of interest in one unit of the claims' estimands
(config ``statistics.margins``, docs/interpretations.md "Equivalence margins"). An
estimand whose CI [low, high] lies strictly within (−δ, δ) shows no effect beyond δ:
the two one-sided tests (H0: θ <= −δ, H0: θ >= δ), each at 2.5%, both reject when the
95% CI is inside, so the same CI decides the direction verdicts and this one.

``seeds_needed`` is a planning figure, not a prediction: it keeps the estimate and the
CI's shape and shrinks the CI's two half-widths as 1/√n (the bootstrap's spread at n
seeds), and returns the smallest number of seeds at which the CI would exclude 0 or fall
strictly within ±δ. It is ``inf`` where neither can happen (an estimate exactly 0 or ±δ
away from both). Medians of discrete counts shrink in steps, not smoothly, so read it
as an order of magnitude.
"""

from __future__ import annotations

import math

import numpy as np

MARGIN_UNITS = ("rmse_pct", "load_pct", "count", "rmse")
SEEDS_OUT_OF_REACH = 1000  # the reports call a larger seeds_needed out of reach


def margin_unit(unit: str, reading: str) -> str:
    """The ``statistics.margins`` key of an estimand of committed ``unit`` (``numerics.UNITS``):
    a percentage is an RMSE change when the estimand has an RMSE ``reading``, else a load change."""
    if unit == "pct":
        return "rmse_pct" if reading else "load_pct"
    if unit in MARGIN_UNITS:
        return unit
    raise ValueError(f"no equivalence margin for unit {unit!r}")


def within(low: float, high: float, margin: float) -> bool:
    """Whether the CI [low, high] lies strictly within (−margin, margin): both one-sided tests reject."""
    return -margin < low and high < margin


def _scale(distance: np.ndarray, width: np.ndarray) -> np.ndarray:
    """The factor s by which a half-width ``width`` may grow (s > 1) or must shrink (s < 1) before
    it reaches ``distance`` (both >= 0): distance / width, inf for a zero width, 0 for no room."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(width > 0, distance / np.where(width > 0, width, 1.0), np.where(distance > 0, np.inf, 0.0))


def scale_excluding_zero(estimate, low, high) -> np.ndarray:
    """The factor s such that the CI with its half-widths times any factor below s excludes 0; 0 for an
    estimate of 0."""
    estimate, low, high = (np.asarray(x, dtype=float) for x in (estimate, low, high))
    above = _scale(np.maximum(estimate, 0.0), estimate - low)
    below = _scale(np.maximum(-estimate, 0.0), high - estimate)
    return np.where(estimate > 0, above, np.where(estimate < 0, below, 0.0))


def scale_within(estimate, low, high, margin: float) -> np.ndarray:
    """The factor s such that the CI with its half-widths times any factor below s lies strictly within
    (−margin, margin); 0 if |estimate| >= margin."""
    estimate, low, high = (np.asarray(x, dtype=float) for x in (estimate, low, high))
    room_up, room_down = np.maximum(margin - estimate, 0.0), np.maximum(margin + estimate, 0.0)
    s = np.minimum(_scale(room_up, high - estimate), _scale(room_down, estimate - low))
    return np.where(np.abs(estimate) < margin, s, 0.0)


def seeds_for_scale(n_seeds: int, scale: float) -> float:
    """Seeds n' at which half-widths shrunk by sqrt(n_seeds / n') fall strictly below ``scale``
    times today's: the smallest n' > n_seeds / scale²; inf for a scale of 0."""
    if not scale > 0:
        return math.inf
    if math.isinf(scale):
        return float(n_seeds)
    return float(math.floor(n_seeds / scale**2) + 1)


def seeds_needed(estimate: float, low: float, high: float, margin: float, n_seeds: int) -> float:
    """Seeds at which the CI [low, high] of ``estimate`` at ``n_seeds`` seeds would decide: exclude 0
    or fall strictly within ±``margin`` (module docstring); NaN for an undefined estimate."""
    if not all(math.isfinite(x) for x in (estimate, low, high)):
        return math.nan
    scale = max(float(scale_excluding_zero(estimate, low, high)), float(scale_within(estimate, low, high, margin)))
    return seeds_for_scale(n_seeds, scale)


def reach_text(seeds: float) -> str:
    """A seeds_needed value in words for the reports."""
    if math.isnan(seeds):
        return "n/a"
    if math.isinf(seeds):
        return "never (the estimate sits on 0 or on ±δ)"
    if seeds > SEEDS_OUT_OF_REACH:
        return f"{seeds:,.0f} (out of reach)"
    return f"{seeds:,.0f}"
