"""The control question on the frontier: does a utility beat the controls at equal load?

On a frontier table (``msgutil.stats.frontier``) every swept method has a curve of
(load, error) points with 95% CIs; the controls (``distance``, ``random``) have curves
too. Equal load (docs/interpretations.md, "Controls"): at each point of the control's
curve whose load lies within the load range the utility method's curve covers, the
utility method's error and its CI bounds are interpolated linearly in load between its
two neighbouring points (``np.interp``). A control point at Always's or Never's load (the
table's ``always`` / ``never`` rows: every message sent, or none) is left out: there every
method is that endpoint, cell for cell, and the comparison says nothing. At that load
the utility method is

- *better* than the control where its interpolated upper bound is under the control's lower bound,
- *worse* where its interpolated lower bound is over the control's upper bound,
- undecided otherwise (the CIs overlap).

The gap at a load is the interval [control's lower bound minus the method's upper bound,
control's upper bound minus the method's lower bound]: it holds every difference both CIs
allow. The statement over the curve: *equivalent within ±δ* if the gap lies strictly within
(-δ, δ) at every common load (δ: config ``statistics.margins.rmse_pct``); otherwise *better*
if it is better somewhere and worse nowhere, *worse* if it is worse somewhere and better
nowhere, *mixed* if both (an undecided statement), *undecided* if the CIs overlap at every
common load, and *no common load* if the curves share none. ``seeds_needed`` keeps every point's estimates and shrinks each CI as 1/√n
(``msgutil.stats.margins``): the seeds at which the CIs would come apart at some load or
every gap would fall within ±δ. ``error`` names the error column (one per RMSE reading,
e.g. ``rmse_change_pct``); its CI columns are ``<stem>_ci_low``/``_ci_high`` for ``<stem>_pct``.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from msgutil.numerics import commit
from msgutil.stats import margins as mg
from msgutil.stats.analysis import DISPLAY_NAMES, method_order
from msgutil.stats.claims import (
    COLUMNS as CLAIM_COLUMNS,
    CONTRADICTED,
    DIRECTION_HOLDS,
    INCONCLUSIVE,
    NEGLIGIBLE,
    NOT_EVALUABLE,
    READING_SUFFIX,
    bearing,
)
from msgutil.stats.frontier import ERROR_COLUMNS

CONTROLS = ("distance", "random")
ENDPOINTS = ("always", "never")
BETTER, WORSE, MIXED, UNDECIDED = "better", "worse", "mixed", "undecided"
EQUIVALENT = "equivalent"
NO_COMMON_LOAD = "no common load"
# The RMSE readings of a frontier table (``frontier.ERROR_COLUMNS``): error column -> what it is.
READINGS = {
    ERROR_COLUMNS["median"][0]: "median of paired RMSE changes vs Always",
    ERROR_COLUMNS["mean"][0]: "change of the mean RMSE vs Always",
    ERROR_COLUMNS["field_median"][0]: "median of paired field-RMSE changes vs Always (added reading)",
    ERROR_COLUMNS["field_mean"][0]: "change of the mean field RMSE vs Always (added reading)",
}
READING_NAMES = {column: name for name, (column, _, _) in ERROR_COLUMNS.items()}  # as claims.csv's reading
CLAIM = "beats_distance_equal_load"
VERDICT_OF = {BETTER: DIRECTION_HOLDS, WORSE: CONTRADICTED, EQUIVALENT: NEGLIGIBLE, MIXED: INCONCLUSIVE,
              UNDECIDED: INCONCLUSIVE, NO_COMMON_LOAD: NOT_EVALUABLE}


def ci_columns(error: str) -> tuple[str, str]:
    """The CI columns of an error column (``frontier.ERROR_COLUMNS``, else <stem>_ci_low/_high
    for <stem>_pct): rmse_change_pct -> rmse_change_ci_low, rmse_change_ci_high."""
    for column, low, high in ERROR_COLUMNS.values():
        if column == error:
            return low, high
    stem = error.removesuffix("_pct")
    return f"{stem}_ci_low", f"{stem}_ci_high"


def readings(table: pd.DataFrame) -> list[str]:
    """The error columns of ``READINGS`` that ``table`` holds with their CIs."""
    return [e for e in READINGS if {e, *ci_columns(e)} <= set(table.columns)]


def utility_methods(table: pd.DataFrame) -> list[str]:
    """The swept methods that are not controls (the paper's utilities and users' methods)."""
    swept = table.loc[table["percentile"].notna(), "method"]
    return [m for m in method_order(swept) if m not in CONTROLS + ENDPOINTS]


def endpoint_loads(table: pd.DataFrame) -> list[float]:
    """The loads of the table's Always and Never rows (all messages sent, none)."""
    return table.loc[table["method"].isin(ENDPOINTS), "attempted_mean"].astype(float).tolist()


def _curve(table: pd.DataFrame, method: str) -> pd.DataFrame:
    rows = table[(table["method"] == method) & table["percentile"].notna()]
    return rows.sort_values(["attempted_mean", "percentile"], kind="stable")


def common_points(table: pd.DataFrame, method: str, control: str, error: str) -> pd.DataFrame:
    """The rows of ``control``'s curve at whose loads ``method`` is compared with it (module
    docstring): within ``method``'s load range, not at Always's or Never's load, with a finite
    ``error`` and CI; empty if there are none."""
    low, high = ci_columns(error)
    mine, theirs = _curve(table, method), _curve(table, control)
    if mine.empty or theirs.empty:
        return theirs.iloc[:0]
    load = mine["attempted_mean"].to_numpy(dtype=float)
    at = theirs[theirs["attempted_mean"].between(load.min(), load.max())]
    at = at[~at["attempted_mean"].isin(endpoint_loads(table))]
    return at[np.isfinite(at[[error, low, high]].to_numpy(dtype=float)).all(axis=1)]


def compare(table: pd.DataFrame, method: str, control: str, error: str = "rmse_change_pct",
            margin: float | None = None, n_seeds: int | None = None) -> dict:
    """``method`` against ``control`` at the control's loads (module docstring); without a
    ``margin`` nothing is equivalent, without ``n_seeds`` seeds_needed is NaN.

    Returns {method, control, error, statement, n_loads, n_better, n_worse, load_from, load_to,
    difference (mean over the common loads of control minus method error; > 0: the method's
    error is lower), difference_low / _high (the same of the gaps: control lower bound
    minus method upper bound, control upper bound minus method lower bound), largest_gap
    (the largest |bound| of a gap over the loads), largest_width (the widest gap, upper minus
    lower bound, over the loads), margin, n_seeds, seeds_needed (statements mixed and undecided
    only)}.
    """
    low, high = ci_columns(error)
    mine = _curve(table, method)
    out = {"method": method, "control": control, "error": error, "n_loads": 0, "n_better": 0, "n_worse": 0,
           "load_from": math.nan, "load_to": math.nan, "difference": math.nan,
           "difference_low": math.nan, "difference_high": math.nan, "largest_gap": math.nan,
           "largest_width": math.nan,
           "margin": math.nan if margin is None else margin, "n_seeds": math.nan if n_seeds is None else n_seeds,
           "seeds_needed": math.nan, "statement": NO_COMMON_LOAD}
    at = common_points(table, method, control, error)
    if at.empty:
        return out
    load = mine["attempted_mean"].to_numpy(dtype=float)
    x = at["attempted_mean"].to_numpy(dtype=float)
    value, lo, hi = (np.interp(x, load, mine[c].to_numpy(dtype=float)) for c in (error, low, high))
    gap, gap_low, gap_high = (commit(x, "pct") for x in (  # at the printed resolution, as the claims' CIs
        at[error].to_numpy(dtype=float) - value, at[low].to_numpy(dtype=float) - hi,
        at[high].to_numpy(dtype=float) - lo))
    better, worse = gap_low > 0, gap_high < 0
    statement = {(True, False): BETTER, (False, True): WORSE, (True, True): MIXED}.get(
        (bool(better.any()), bool(worse.any())), UNDECIDED)
    if margin is not None and all(mg.within(a, b, margin) for a, b in zip(gap_low, gap_high)):
        statement = EQUIVALENT
    seeds = math.nan
    if statement in (MIXED, UNDECIDED) and n_seeds is not None:  # a mixed curve decides only by equivalence
        apart = float(np.max(mg.scale_excluding_zero(gap, gap_low, gap_high))) if statement == UNDECIDED else 0.0
        inside = float(np.min(mg.scale_within(gap, gap_low, gap_high, margin))) if margin is not None else 0.0
        seeds = mg.seeds_for_scale(n_seeds, max(apart, inside))
    return out | {
        "n_loads": int(len(x)), "n_better": int(better.sum()), "n_worse": int(worse.sum()),
        "load_from": float(x.min()), "load_to": float(x.max()),
        "difference": float(np.mean(gap)), "difference_low": float(np.mean(gap_low)),
        "difference_high": float(np.mean(gap_high)),
        "largest_gap": float(np.max(np.abs(np.concatenate([gap_low, gap_high])))),
        "largest_width": float(np.max(gap_high - gap_low)),
        "seeds_needed": seeds, "statement": statement,
    }


GAP_COLUMNS = ["difference", "difference_low", "difference_high", "largest_gap", "largest_width"]  # pp, committed


def comparisons(table: pd.DataFrame, margin: float | None = None, n_seeds: int | None = None) -> pd.DataFrame:
    """``compare`` for every RMSE reading x utility method x control present in ``table``, with
    the loads, errors and gaps at their committed resolution."""
    controls = [c for c in CONTROLS if (table["method"] == c).any()]
    rows = [compare(table, m, c, e, margin, n_seeds)
            for e in readings(table) for m in utility_methods(table) for c in controls]
    found = pd.DataFrame(rows, columns=list(compare(table.iloc[:0], "", "").keys()))
    for columns, unit in ((["load_from", "load_to"], "count"), (GAP_COLUMNS, "pct")):
        found[columns] = commit(found[columns].to_numpy(dtype=float), unit)
    return found


def _name(method: str) -> str:
    return DISPLAY_NAMES.get(method, method)


def statement_text(row: dict, max_load: float) -> str:
    """One comparison of ``comparisons`` in plain words."""
    m, c, reading = _name(row["method"]), _name(row["control"]), READINGS.get(row["error"], row["error"])
    if row["n_loads"] == 0:
        return (f"- {m} against {c}, {reading}: the curves share no load other than Always's or Never's, "
                "so they cannot be compared.")
    n = row["n_loads"]
    loads = (f"at {n} loads of {c}'s curve" if n > 1 else f"at one load of {c}'s curve") + (
        f" ({row['load_from']:.1f} to {row['load_to']:.1f} attempted transmissions of {max_load:g})"
        if row["load_from"] != row["load_to"] else f" ({row['load_from']:.1f} attempted transmissions of {max_load:g})")
    said = {
        EQUIVALENT: f"**equivalent within ±{row['margin']:g} pp**: {loads}, every difference both 95% CIs "
                    f"allow is smaller than {row['margin']:g} pp (at most {row['largest_gap']:.2f})",
        BETTER: f"**better**: the 95% CIs are apart at {row['n_better']} of {n} common loads, "
                f"with {m}'s error lower, and nowhere with it higher ({loads})",
        WORSE: f"**worse**: the 95% CIs are apart at {row['n_worse']} of {n} common loads, "
               f"with {m}'s error higher, and nowhere with it lower ({loads})",
        MIXED: f"**undecided (mixed)**: {m}'s error is lower at {row['n_better']} and higher at {row['n_worse']} "
               f"of {n} common loads ({loads})",
        UNDECIDED: f"**undecided**: the 95% CIs overlap {loads}",
    }[row["statement"]]
    average = (f"on average {c}'s error is {abs(row['difference']):.2f} pp "
               f"{'higher' if row['difference'] > 0 else 'lower'} than {m}'s"
               if row["difference"] != 0 else "on average the two errors are equal")
    seeds = (f"; about {mg.reach_text(row['seeds_needed'])} seeds would decide it"
             if not math.isnan(row["seeds_needed"]) else "")
    return f"- {m} against {c}, {reading}: {said}; {average}{seeds}."


def control_text(found: pd.DataFrame, max_load: float) -> str:
    """Every comparison of a ``comparisons`` frame in words (Markdown list)."""
    if found.empty:
        return "No control curve to compare with.\n"
    return "\n".join(statement_text(r, max_load) for r in found.to_dict("records")) + "\n"


def frontier_claims(point: str, found: pd.DataFrame) -> pd.DataFrame:
    """The claim "beats distance-only at equal load" of every utility method, per RMSE reading,
    from a ``comparisons`` frame (claims.csv's ``COLUMNS``; no paper value; claim ids with
    claims.py's reading suffixes). Verdict: direction holds where the method's error is
    lower (better), contradicted where higher (worse), negligible where equivalent within
    ± its margin, inconclusive where mixed or undecided, not evaluable without a common load.
    estimate / ci_low / ci_high are ``compare``'s difference / difference_low /
    difference_high (pp; the interval is a mean of CI gaps, wider than a 95% CI of the
    difference)."""
    rows = []
    for r in found.to_dict("records"):
        if r["control"] != "distance":
            continue
        reading = READING_NAMES.get(r["error"], r["error"])
        level = VERDICT_OF[r["statement"]]
        rows.append({
            "point": point, "claim": f"{CLAIM}_{r['method']}{READING_SUFFIX[reading]}", "parent": CLAIM,
            "description": f"{_name(r['method'])} beats distance-only at equal load ({READINGS[r['error']]})",
            "reading": reading, "unit": "pct", "paper_value": math.nan,
            "estimate": r["difference"], "ci_low": r["difference_low"], "ci_high": r["difference_high"],
            "p": math.nan, "p_holm": math.nan, "verdict": level, "direction_only_verdict": None,
            "side": 1, "strict": True, "margin": r["margin"],
            "bearing": bearing(level, 1, True), "n_seeds": r["n_seeds"],
            "seeds_needed": r["seeds_needed"] if level == INCONCLUSIVE else math.nan,
        })
    return pd.DataFrame(rows, columns=CLAIM_COLUMNS)
