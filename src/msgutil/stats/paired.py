"""Paired comparisons at equal load, and where a curve lies below Always (docs/interpretations.md,
"Paired comparisons at equal load").

Every row of a frontier table is evaluated on the same seed resamples
(``frontier.FrontierDraws``), so a utility's curve and a control's are resampled jointly,
seed by seed. In each resample both curves are recomputed (loads and errors), sorted by
that resample's loads (ties by percentile) and interpolated linearly at the comparison's
common loads (``controls.common_points``: the control's points inside the utility's load
range, off Always's and Never's loads); the difference at a load is the control's error
change minus the utility's (pp; > 0: the utility's error is lower).

- The primary estimand, ``difference``: the mean of the differences over the common loads,
  with its 95% percentile CI; its verdict is equivalent (CI strictly within ±δ, judged
  first), better (lower bound > 0), worse (upper bound < 0) or undecided.
- Per load: a pointwise 95% CI and a simultaneous 95% band over the comparison's loads
  (``sup_t_band``); better or worse at a load only where the band excludes 0.
- Below Always: a curve point whose error change's simultaneous band over that curve's
  points lies below 0.

Every CI bound is at the committed resolution (``numerics.commit``) before it is judged.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from msgutil.numerics import commit
from msgutil.stats import controls, inference
from msgutil.stats import margins as mg
from msgutil.stats.frontier import FrontierDraws

BETTER, WORSE, EQUIVALENT, UNDECIDED, NO_COMMON_LOAD = (controls.BETTER, controls.WORSE, controls.EQUIVALENT,
                                                        controls.UNDECIDED, controls.NO_COMMON_LOAD)
LOAD = "attempted_mean"


def sup_t_band(estimate: np.ndarray, replicates: np.ndarray,
               level: float = inference.CI_LEVEL) -> tuple[np.ndarray, np.ndarray]:
    """Simultaneous ``level`` band (low, high), each (m,), for ``estimate`` (m,) from its
    ``replicates`` (B, m): estimate ± c s, s the replicates' standard deviation per column and c
    the ``level`` quantile over the finite replicate rows of max |replicate − estimate| / s over
    the columns with s > 0 (columns with s = 0 get the estimate itself)."""
    estimate = np.asarray(estimate, dtype=float)
    finite = replicates[np.isfinite(replicates).all(axis=1)]
    s = finite.std(axis=0, ddof=1) if len(finite) > 1 else np.zeros_like(estimate)
    spread = s > 0
    if not spread.any():
        return estimate.copy(), estimate.copy()
    largest = np.max(np.abs(finite[:, spread] - estimate[spread]) / s[spread], axis=1)
    c = float(np.percentile(largest, 100 * level))
    return estimate - c * s, estimate + c * s


def curve_rows(table: pd.DataFrame, method: str) -> np.ndarray:
    """Row positions (k,) of ``method``'s swept points (percentile set) in ``table``."""
    return np.flatnonzero(((table["method"] == method) & table["percentile"].notna()).to_numpy())


def interpolate(loads: np.ndarray, errors: np.ndarray, percentiles: np.ndarray, at: np.ndarray) -> np.ndarray:
    """Each column's curve at the loads ``at`` (m,): ``loads`` and ``errors`` (k, B) are the curve's
    k points in B resamples, sorted per column by load (ties: by ``percentiles`` (k,)) and
    interpolated linearly, held at the end points outside their range. Returns (B, m)."""
    out = np.empty((loads.shape[1], len(at)))
    for b in range(loads.shape[1]):
        order = np.lexsort((percentiles, loads[:, b]))
        out[b] = np.interp(at, loads[order, b], errors[order, b])
    return out


def _curve_at(draws: FrontierDraws, rows: np.ndarray, percentiles: np.ndarray, error: str,
              at: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(estimate (m,), replicates (B, m)) of the curve of ``rows`` at the loads ``at``."""
    est = interpolate(draws.estimate[LOAD][rows, None], draws.estimate[error][rows, None], percentiles, at)[0]
    return est, interpolate(draws.replicates[LOAD][rows], draws.replicates[error][rows], percentiles, at)


def verdict(low: float, high: float, margin: float) -> str:
    """The paired verdict of a difference's CI [low, high] (module docstring)."""
    if mg.within(low, high, margin):
        return EQUIVALENT
    if low > 0:
        return BETTER
    return WORSE if high < 0 else UNDECIDED


def differences(table: pd.DataFrame, draws: FrontierDraws, method: str, control: str,
                error: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(loads (m,), difference (m,), replicates (B, m)) of control minus ``method`` at their
    common loads (empty arrays if there are none)."""
    at = controls.common_points(table, method, control, error)
    loads = at[LOAD].to_numpy(dtype=float)
    if not len(loads):
        return loads, loads, np.empty((draws.replicates[LOAD].shape[1], 0))
    pct = table["percentile"].to_numpy(dtype=float)
    mine, theirs = curve_rows(table, method), curve_rows(table, control)
    m_est, m_rep = _curve_at(draws, mine, pct[mine], error, loads)
    c_est, c_rep = _curve_at(draws, theirs, pct[theirs], error, loads)
    return loads, c_est - m_est, c_rep - m_rep


def compare(table: pd.DataFrame, draws: FrontierDraws, method: str, control: str, error: str,
            margin: float) -> tuple[dict, pd.DataFrame]:
    """(summary, per-load frame) of ``method`` against ``control`` under the error column ``error``.

    summary: {method, control, error, n_loads, load_from, load_to, difference, ci_low, ci_high,
    verdict, n_better_loads, n_worse_loads (where the simultaneous band excludes 0), margin,
    n_seeds, seeds_needed (undecided only)}; per load: {method, control, error, load,
    difference, ci_low, ci_high, band_low, band_high}."""
    loads, diff, rep = differences(table, draws, method, control, error)
    summary = {"method": method, "control": control, "error": error, "n_loads": len(loads),
               "load_from": math.nan, "load_to": math.nan, "difference": math.nan, "ci_low": math.nan,
               "ci_high": math.nan, "verdict": NO_COMMON_LOAD, "n_better_loads": 0, "n_worse_loads": 0,
               "margin": margin, "n_seeds": draws.n_seeds, "seeds_needed": math.nan}
    per_load = pd.DataFrame({"method": method, "control": control, "error": error, "load": commit(loads, "count")})
    if not len(loads):
        return summary, per_load.assign(difference=[], ci_low=[], ci_high=[], band_low=[], band_high=[])
    mean, mean_rep = float(np.mean(diff)), rep.mean(axis=1)
    low, high = (commit(x, "pct") for x in inference.percentile_ci(mean, mean_rep))
    estimate = commit(mean, "pct")
    pointwise = np.array([inference.percentile_ci(d, rep[:, j]) for j, d in enumerate(diff)]).reshape(-1, 2)
    band_low, band_high = (commit(x, "pct") for x in sup_t_band(diff, rep))
    said = verdict(low, high, margin)
    summary |= {"load_from": float(commit(loads.min(), "count")), "load_to": float(commit(loads.max(), "count")),
                "difference": estimate, "ci_low": low, "ci_high": high, "verdict": said,
                "n_better_loads": int((band_low > 0).sum()), "n_worse_loads": int((band_high < 0).sum()),
                "seeds_needed": (mg.seeds_needed(estimate, low, high, margin, draws.n_seeds)
                                 if said == UNDECIDED else math.nan)}
    per_load = per_load.assign(difference=commit(diff, "pct"), ci_low=commit(pointwise[:, 0], "pct"),
                               ci_high=commit(pointwise[:, 1], "pct"), band_low=band_low, band_high=band_high)
    return summary, per_load


def width_ratio(overlap_low: float, overlap_high: float, low: float, high: float) -> float:
    """The overlap interval's width over the paired CI's: inf where only the paired CI has no
    width, NaN where neither has one or either is undefined."""
    overlap, paired = overlap_high - overlap_low, high - low
    if not (math.isfinite(overlap) and math.isfinite(paired)) or (overlap == 0 and paired == 0):
        return math.nan
    return math.inf if paired == 0 else float(commit(overlap / paired, "ratio"))


OVERLAP_COLUMNS = {"statement": "overlap_statement", "difference_low": "overlap_low",
                   "difference_high": "overlap_high", "seeds_needed": "overlap_seeds_needed"}


def comparisons(table: pd.DataFrame, draws: FrontierDraws, overlap: pd.DataFrame,
                margin: float) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(summaries, per-load rows): ``compare`` for every comparison of ``overlap`` (the overlap
    rule's ``controls.comparisons`` frame of the same table), in its order, each summary with the
    overlap rule's statement, interval and seeds beside it (``OVERLAP_COLUMNS``) and
    ``width_ratio``."""
    summaries, per_load = [], []
    for row in overlap.to_dict("records"):
        summary, loads = compare(table, draws, row["method"], row["control"], row["error"], margin)
        summary |= {new: row[old] for old, new in OVERLAP_COLUMNS.items()}
        summary["width_ratio"] = width_ratio(row["difference_low"], row["difference_high"],
                                             summary["ci_low"], summary["ci_high"])
        summaries.append(summary)
        per_load.append(loads)
    none, no_loads = compare(table.iloc[:0], draws, "", "", "", margin)
    columns = [*none, *OVERLAP_COLUMNS.values(), "width_ratio"]
    return pd.DataFrame(summaries, columns=columns), (pd.concat(per_load, ignore_index=True) if per_load else no_loads)


def below_always(table: pd.DataFrame, draws: FrontierDraws, error: str) -> pd.DataFrame:
    """Every swept point with spread of every curve in ``table`` under the error column ``error``:
    {method, error, percentile, send_at_atom, load, change, band_low, band_high, below}, the band
    simultaneous over the curve's points with spread (``sup_t_band``), ``below`` where its upper
    bound is under 0. Points whose error change is the same in every resample take no part."""
    swept = table.loc[table["percentile"].notna(), "method"]
    parts = []
    for method in swept.drop_duplicates():
        rows = curve_rows(table, method)
        rep = draws.replicates[error][rows].T
        spread = np.isfinite(rep).all(axis=0) & (np.nanstd(rep, axis=0) > 0)
        rows = rows[spread]
        if not len(rows):
            continue
        low, high = (commit(x, "pct") for x in sup_t_band(draws.estimate[error][rows], rep[:, spread]))
        points = table.iloc[rows]
        parts.append(pd.DataFrame({
            "method": method, "error": error, "percentile": points["percentile"].to_numpy(),
            "send_at_atom": points["send_at_atom"].to_numpy(), "load": points[LOAD].to_numpy(),
            "change": points[error].to_numpy(), "band_low": low, "band_high": high, "below": high < 0,
        }))
    columns = ["method", "error", "percentile", "send_at_atom", "load", "change", "band_low", "band_high", "below"]
    return pd.concat(parts, ignore_index=True)[columns] if parts else pd.DataFrame(columns=columns)
