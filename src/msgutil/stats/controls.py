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

- *below* the control where its interpolated upper bound is under the control's lower bound,
- *above* where its interpolated lower bound is over the control's upper bound,
- undecided otherwise (the CIs overlap).

The statement over the curve: *below* if it is below somewhere and above nowhere, *not below*
if it is above somewhere and below nowhere, *mixed* if both, *cannot be told* if the CIs
overlap at every common load (or there is none). ``error`` names the error column (one per
RMSE reading, e.g. ``rmse_change_pct``); its CI columns are ``<stem>_ci_low``/``_ci_high``
for ``<stem>_pct``.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from msgutil.numerics import commit
from msgutil.stats.analysis import DISPLAY_NAMES, method_order
from msgutil.stats.claims import COLUMNS as CLAIM_COLUMNS, CONTRADICTED, DIRECTION_HOLDS, INCONCLUSIVE, NOT_EVALUABLE
from msgutil.stats.frontier import ERROR_COLUMNS

CONTROLS = ("distance", "random")
ENDPOINTS = ("always", "never")
BELOW, NOT_BELOW, MIXED, UNTOLD = "below", "not below", "mixed", "cannot be told"
# The RMSE readings of a frontier table (``frontier.ERROR_COLUMNS``): error column -> what it is.
READINGS = {
    ERROR_COLUMNS["median"][0]: "median of paired RMSE changes vs Always",
    ERROR_COLUMNS["mean"][0]: "change of the mean RMSE vs Always",
}
READING_NAMES = {column: name for name, (column, _, _) in ERROR_COLUMNS.items()}  # as claims.csv's reading
CLAIM = "beats_distance_equal_load"
VERDICT_OF = {BELOW: DIRECTION_HOLDS, NOT_BELOW: CONTRADICTED, MIXED: INCONCLUSIVE, UNTOLD: INCONCLUSIVE}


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


def compare(table: pd.DataFrame, method: str, control: str, error: str = "rmse_change_pct") -> dict:
    """``method`` against ``control`` at the control's loads (module docstring).

    Returns {method, control, error, statement, n_loads, n_below, n_above, load_from, load_to,
    difference (mean over the common loads of control minus method error; > 0: the method's
    error is lower), difference_low / _high (the same of the CI gaps: control lower bound
    minus method upper bound, control upper bound minus method lower bound)}.
    """
    low, high = ci_columns(error)
    mine, theirs = _curve(table, method), _curve(table, control)
    out = {"method": method, "control": control, "error": error, "n_loads": 0, "n_below": 0, "n_above": 0,
           "load_from": math.nan, "load_to": math.nan, "difference": math.nan,
           "difference_low": math.nan, "difference_high": math.nan, "statement": UNTOLD}
    if mine.empty or theirs.empty:
        return out
    load = mine["attempted_mean"].to_numpy(dtype=float)
    at = theirs[theirs["attempted_mean"].between(load.min(), load.max())]
    at = at[~at["attempted_mean"].isin(endpoint_loads(table))]
    at = at[np.isfinite(at[[error, low, high]].to_numpy(dtype=float)).all(axis=1)]
    if at.empty:
        return out
    x = at["attempted_mean"].to_numpy(dtype=float)
    value, lo, hi = (np.interp(x, load, mine[c].to_numpy(dtype=float)) for c in (error, low, high))
    below, above = hi < at[low].to_numpy(dtype=float), lo > at[high].to_numpy(dtype=float)
    statement = {(True, False): BELOW, (False, True): NOT_BELOW, (True, True): MIXED}.get(
        (bool(below.any()), bool(above.any())), UNTOLD)
    return out | {
        "n_loads": int(len(x)), "n_below": int(below.sum()), "n_above": int(above.sum()),
        "load_from": float(x.min()), "load_to": float(x.max()),
        "difference": float(np.mean(at[error].to_numpy(dtype=float) - value)),
        "difference_low": float(np.mean(at[low].to_numpy(dtype=float) - hi)),
        "difference_high": float(np.mean(at[high].to_numpy(dtype=float) - lo)),
        "statement": statement,
    }


def comparisons(table: pd.DataFrame) -> pd.DataFrame:
    """``compare`` for every utility method x control present x RMSE reading of ``table``."""
    controls = [c for c in CONTROLS if (table["method"] == c).any()]
    rows = [compare(table, m, c, e) for e in readings(table) for m in utility_methods(table) for c in controls]
    return pd.DataFrame(rows, columns=list(compare(table.iloc[:0], "", "").keys()))


def _name(method: str) -> str:
    return DISPLAY_NAMES.get(method, method)


def statement_text(row: dict, max_load: float) -> str:
    """One comparison in words."""
    m, c, reading = _name(row["method"]), _name(row["control"]), READINGS.get(row["error"], row["error"])
    if row["n_loads"] == 0:
        return f"- {m} vs {c} ({reading}): no common load other than Always's or Never's, cannot be told."
    where = f"at {row['n_loads']} load(s) of {c}'s curve in {row['load_from']:.1f}-{row['load_to']:.1f} of {max_load:g}"
    said = {
        BELOW: f"{m}'s curve lies **below** {c}'s (lower error at equal load, CIs apart at {row['n_below']})",
        NOT_BELOW: f"{m}'s curve does **not** lie below {c}'s (higher error, CIs apart at {row['n_above']})",
        MIXED: f"{m}'s curve is **below** {c}'s at {row['n_below']} and **above** at {row['n_above']} (mixed)",
        UNTOLD: f"whether {m}'s curve lies below {c}'s **cannot be told** (the CIs overlap everywhere)",
    }[row["statement"]]
    return f"- {reading}: {said}; {where}; mean difference {row['difference']:.3g} pp (control minus {m})."


def control_text(table: pd.DataFrame, max_load: float) -> str:
    """Every comparison of ``comparisons`` in words (Markdown list)."""
    found = comparisons(table)
    if found.empty:
        return "No control curve to compare with.\n"
    return "\n".join(statement_text(r, max_load) for r in found.to_dict("records")) + "\n"


def frontier_claims(point: str, table: pd.DataFrame) -> pd.DataFrame:
    """The claim "beats distance-only at equal load" of every utility method, per RMSE reading
    (claims.csv's ``COLUMNS``; no paper value; claim ids as claims.py's: ``_mean`` for the
    mean reading). Verdict: direction holds where the method's
    curve is below distance's, contradicted where not below, inconclusive where mixed or
    untold, not evaluable without a common load. estimate / ci_low / ci_high are ``compare``'s
    difference / difference_low / difference_high (pp)."""
    rows = []
    for r in comparisons(table).to_dict("records"):
        if r["control"] != "distance":
            continue
        reading = READING_NAMES.get(r["error"], r["error"])
        suffix = "" if reading == "median" else f"_{reading}"  # as claims.Reading's suffixes
        rows.append({
            "point": point, "claim": f"{CLAIM}_{r['method']}{suffix}", "parent": CLAIM,
            "description": f"{_name(r['method'])} beats distance-only at equal load ({READINGS[r['error']]})",
            "reading": reading, "unit": "pct", "paper_value": math.nan,
            "estimate": commit(r["difference"], "pct"), "ci_low": commit(r["difference_low"], "pct"),
            "ci_high": commit(r["difference_high"], "pct"), "p": math.nan, "p_holm": math.nan,
            "verdict": VERDICT_OF[r["statement"]] if r["n_loads"] else NOT_EVALUABLE,
            "direction_only_verdict": None,
        })
    return pd.DataFrame(rows, columns=CLAIM_COLUMNS)
