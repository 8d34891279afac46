"""The replication report's direction-only rules: each claim of the paper judged from the
regenerated Table I and Wilcoxon test (``RULES``, ``evaluate_claims``), and the paper's Table I
as data (``reported_table``). Below both reports that print them, and below the claims'
seed-bootstrap verdicts (``msgutil.stats.claims``), which keep them as a secondary column.
"""

from __future__ import annotations

import math

import pandas as pd

from msgutil.stats import analysis
from msgutil.stats.analysis import CI_COLUMNS, format_number

NOT_EVALUABLE = "not evaluable"  # a claim whose inputs are missing or undefined, on either scale
SUPPORTED, PARTLY, NOT_SUPPORTED = "supported", "partly", "not supported"
PROPOSED = ("Action", "Ego-reward", "Reward")
LOAD = "attempted_median_decrease_pct"
DELIVERED = "successful_median_decrease_pct"
ERROR = "rmse_median_increase_pct"
ACTION_LOAD_TOLERANCE_PP = 10.0

RULES = {
    "action_load": (
        "supported if Action's median attempted decrease is > 0 and within "
        f"{ACTION_LOAD_TOLERANCE_PP:g} percentage points of the paper's value; partly if it is > 0 "
        "but further away; not supported if <= 0."
    ),
    "action_successful": (
        "supported if Action's median decrease in successful transmissions is smaller than "
        "its median decrease in attempted ones; not supported otherwise."
    ),
    "action_rmse": (
        "supported if Action's median RMSE change is <= 0; partly if it is > 0 but the smallest "
        "of Action, Ego-reward and Reward; not supported otherwise."
    ),
    "reward_tradeoff": (
        "two conditions: (a) Reward's median attempted decrease is the largest of Action, "
        "Ego-reward and Reward; (b) Reward's median RMSE increase is > 0 and the largest of the "
        "three. supported if both hold, partly if one holds, not supported if neither."
    ),
    "ego_tradeoff": (
        "two conditions: (a) Ego-reward's median attempted decrease is the smallest of Action, "
        "Ego-reward and Reward; (b) 0 < Ego-reward's median RMSE increase < Reward's. "
        "supported if both hold, partly if one holds, not supported if neither."
    ),
    "never_rmse": (
        "supported if Never's median RMSE increase is > 0 and the largest of all methods; "
        "partly if it is > 0 but not the largest; not supported if <= 0."
    ),
    "always_load": (
        "supported if Always's attempted mean equals (N - 1) x steps of this run and its sd is 0; "
        "not supported otherwise."
    ),
    "handshake": (
        "uses the headline zero handling. supported if the direction is 'handshake lower' "
        "(median non-zero paired difference, handshake - no handshake, < 0) and p <= 0.05; "
        "partly if the direction is 'handshake lower' but p > 0.05; not supported otherwise."
    ),
}
GENERAL_RULE = (
    "A claim whose inputs are missing or undefined (a method absent, a value undefined) is "
    f"'{NOT_EVALUABLE}'. Verdicts judge directions and orderings, not absolute values, "
    "except where a rule names a tolerance or an exact count."
)


def _value(table: pd.DataFrame, method: str, column: str) -> float:
    """``table.loc[method, column]`` as float; NaN when the method is absent."""
    return float(table.loc[method, column]) if method in table.index else math.nan


def _two_conditions(a: bool, b: bool) -> str:
    return {2: SUPPORTED, 1: PARTLY, 0: NOT_SUPPORTED}[int(a) + int(b)]


def _pct(x: float) -> str:
    return "n/a" if math.isnan(x) else f"{x:+.2f}%"


def evaluate_claims(reported: dict, table: pd.DataFrame, stats: dict, context: dict) -> list[dict]:
    """One dict per claim in ``reported["claims"]`` order: ``id, claim, paper, regenerated, verdict``."""
    paper = reported["table_one"]
    load = {m: _value(table, m, LOAD) for m in PROPOSED}
    error = {m: _value(table, m, ERROR) for m in PROPOSED}
    results = {}

    x = load["Action"]
    ref = paper["Action"][LOAD]
    results["action_load"] = (
        f"{ref:.2f}%",
        f"{x:.2f}%",
        NOT_EVALUABLE if math.isnan(x) else
        (SUPPORTED if x > 0 and abs(x - ref) <= ACTION_LOAD_TOLERANCE_PP
         else PARTLY if x > 0 else NOT_SUPPORTED),
    )

    delivered = _value(table, "Action", DELIVERED)
    results["action_successful"] = (
        f"{paper['Action'][DELIVERED]:.2f}% vs {ref:.2f}%",
        f"{delivered:.2f}% vs {x:.2f}%",
        NOT_EVALUABLE if math.isnan(delivered) or math.isnan(x) else
        (SUPPORTED if delivered < x else NOT_SUPPORTED),
    )

    e = error["Action"]
    any_nan = any(math.isnan(v) for v in error.values())
    results["action_rmse"] = (
        _pct(paper["Action"][ERROR]),
        _pct(e),
        NOT_EVALUABLE if any_nan else
        (SUPPORTED if e <= 0 else PARTLY if e == min(error.values()) else NOT_SUPPORTED),
    )

    three_nan = any_nan or any(math.isnan(v) for v in load.values())
    results["reward_tradeoff"] = (
        f"decrease {paper['Reward'][LOAD]:.2f}%, RMSE {_pct(paper['Reward'][ERROR])}",
        f"decrease {load['Reward']:.2f}%, RMSE {_pct(error['Reward'])}",
        NOT_EVALUABLE if three_nan else _two_conditions(
            load["Reward"] == max(load.values()),
            error["Reward"] > 0 and error["Reward"] == max(error.values()),
        ),
    )
    results["ego_tradeoff"] = (
        f"decrease {paper['Ego-reward'][LOAD]:.2f}%, RMSE {_pct(paper['Ego-reward'][ERROR])}",
        f"decrease {load['Ego-reward']:.2f}%, RMSE {_pct(error['Ego-reward'])}",
        NOT_EVALUABLE if three_nan else _two_conditions(
            load["Ego-reward"] == min(load.values()),
            0 < error["Ego-reward"] < error["Reward"],
        ),
    )

    never = _value(table, "Never", ERROR)
    others = table[ERROR].drop(index="Never", errors="ignore").dropna()
    results["never_rmse"] = (
        _pct(paper["Never"][ERROR]),
        _pct(never),
        NOT_EVALUABLE if math.isnan(never) else
        (SUPPORTED if never > 0 and (others.empty or never >= others.max())
         else PARTLY if never > 0 else NOT_SUPPORTED),
    )

    experiment = reported["experiment"]
    n_robots = context.get("n_robots", experiment["n_robots"])
    steps = context.get("steps", experiment["steps"])
    expected = (n_robots - 1) * steps
    mean, sd = _value(table, "Always", "attempted_mean"), _value(table, "Always", "attempted_sd")
    results["always_load"] = (
        f"({paper['Always']['attempted_mean']:g}, {paper['Always']['attempted_sd']:g})",
        f"({mean:g}, {sd:g}); expected {expected}",
        NOT_EVALUABLE if math.isnan(mean) else
        (SUPPORTED if mean == expected and (sd == 0 or math.isnan(sd)) else NOT_SUPPORTED),
    )

    headline = stats.get(stats.get("headline", ""), {})
    p = headline.get("p")
    p = math.nan if p is None else p
    lower = stats.get("direction") == "handshake lower"
    hs = reported["handshake_wilcoxon"]
    results["handshake"] = (
        f"T = {hs['T']}, p <= {hs['p_max']}",
        f"T = {format_number(headline.get('T'))}, p = {format_number(p, '.3g')} ({stats.get('headline')}), "
        f"{stats.get('direction')}",
        NOT_EVALUABLE if math.isnan(p) else
        (SUPPORTED if lower and p <= 0.05 else PARTLY if lower else NOT_SUPPORTED),
    )

    return [
        {"id": cid, "claim": text, "paper": results[cid][0], "regenerated": results[cid][1],
         "verdict": results[cid][2]}
        for cid, text in reported["claims"].items()
    ]


def reported_table(reported: dict) -> pd.DataFrame:
    """The paper's Table I from ``reported["table_one"]``, shaped like ``table_one`` output.

    The text's mean RMSE reading carries the table's numbers (the paper prints one number
    per method; the text calls Action's a mean); the share of changed pairs and the added
    field-error entries are not given (NaN).
    """
    rows = reported["table_one"]
    frame = pd.DataFrame.from_dict(rows, orient="index", dtype=float).reindex(columns=CI_COLUMNS)
    frame[analysis.RMSE_READINGS["mean"]] = frame[analysis.RMSE_READINGS["median"]]
    frame.index.name = "method"
    return frame
