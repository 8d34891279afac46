"""The replication report: the paper's numbers next to the regenerated ones, with verdicts.

``reported`` is ``paper/reported.yaml`` loaded as a dict, ``table`` is
``analysis.table_one`` output, ``stats`` is ``analysis.handshake_wilcoxon`` output
and ``context`` describes the run (field source, GP hyperparameters, thresholds,
number of cells, ...). Each claim gets a verdict from an explicit rule in
``RULES``; the rules are printed in the report.
"""

from __future__ import annotations

import json
import math

import pandas as pd

from msgutil import __version__
from msgutil.stats.analysis import TABLE_COLUMNS, format_number, table_markdown
from msgutil.stats.inference import ENTRY_LABELS, format_ci

SUPPORTED, PARTLY, NOT_SUPPORTED, NOT_EVALUABLE = "supported", "partly", "not supported", "not evaluable"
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
    "A claim whose inputs are missing or undefined (method absent, NaN) is "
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
    """The paper's Table I from ``reported["table_one"]``, shaped like ``table_one`` output."""
    rows = reported["table_one"]
    frame = pd.DataFrame.from_dict(rows, orient="index", columns=TABLE_COLUMNS, dtype=float)
    frame.index.name = "method"
    return frame


def _context_value(value) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, (dict, list, tuple)):
        return json.dumps(value, sort_keys=True)
    return str(value)


def _wilcoxon_section(reported: dict, stats: dict) -> list[str]:
    n, n_zero = stats["n_pairs"], stats["n_zero_differences"]
    lines = [
        "## Oracle handshake: one-sided Wilcoxon signed-rank test",
        "",
        f"Pairs (method != Never, set, seed): {n}; zero differences: {n_zero}. "
        "H1: RMSE with handshake is lower (scipy: x = with, y = without, alternative='less'); "
        "T is scipy's statistic, R+ of the differences with - without.",
        "",
        "| zero handling | T | R+ | R- | p |",
        "|:---|---:|---:|---:|---:|",
    ]
    for zero_method in ("wilcox", "zsplit"):
        r = stats[zero_method]
        cells = [format_number(r[key]) for key in ("T", "r_plus", "r_minus")] + [format_number(r["p"], ".4g")]
        lines.append(f"| {zero_method} | {' | '.join(cells)} |")
    by_method = ", ".join(f"{m}: {v:.4g}" for m, v in sorted(stats["median_difference_by_method"].items()))
    n_nonzero = n - n_zero
    paper_t = reported["handshake_wilcoxon"]["T"]
    min_pairs = math.ceil((math.sqrt(1 + 8 * paper_t) - 1) / 2)  # smallest k with k(k+1)/2 >= T
    lines += [
        "",
        f"Headline: {stats['headline']}. {stats['note']}",
        "",
        f"Median paired difference (with - without): {format_number(stats['median_difference'], '.4g')} "
        f"over all pairs, {format_number(stats['median_nonzero_difference'], '.4g')} over non-zero pairs "
        f"({stats['direction']}); per method: {by_method}. "
        f"Significant at 0.05: {'yes' if stats['significant_at_0.05'] else 'no'}.",
        "",
        f"On the paper's T = {paper_t}: here T = R+ and a small T favours the handshake; "
        f"R+ + R- = n(n+1)/2 = {n_nonzero * (n_nonzero + 1) // 2} over the {n_nonzero} non-zero "
        f"pairs (wilcox) and {n * (n + 1) // 2} over all {n} pairs (zsplit). A rank sum of "
        f"{paper_t} needs at least {min_pairs} ranked pairs, and if it supports 'handshake lower' "
        "it is the sum over pairs where the handshake is lower (R- here), not scipy's "
        "alternative='less' statistic.",
        "",
    ]
    return lines


def build_report(reported: dict, table: pd.DataFrame, stats: dict, context: dict,
                 table_ci: pd.DataFrame | None = None) -> str:
    """The replication report as Markdown (ends in a newline), naming the msgutil version.

    With ``table_ci`` (``inference.table_one_ci`` output) a section with every
    Table I entry's 95% seed-bootstrap CI beside the paper's value follows Table I.
    """
    claims = evaluate_claims(reported, table, stats, context)
    source = context.get("field_source", "unspecified")
    lines = [
        "# Replication report",
        "",
        f"Produced by msgutil {__version__}.",
        "",
        "The paper's drone hyperspectral data is not public. The default field of this "
        "project is a synthetic lake scene, so absolute numbers are not expected to match the "
        f"paper; the verdicts below judge directions and orderings. Field used: {source}.",
        "",
        "## Run context",
        "",
    ]
    lines += [f"- {key}: {_context_value(context[key])}" for key in sorted(context)]
    lines += [
        "",
        "## Table I as reported in the paper",
        "",
        table_markdown(reported_table(reported)),
        "## Table I regenerated",
        "",
        table_markdown(table),
        *([] if table_ci is None else [table_ci_section(table_ci, reported)]),
        "## Claims",
        "",
        "| Claim | Paper | Regenerated | Verdict |",
        "|:---|:---|:---|:---|",
    ]
    lines += [f"| {c['claim']} | {c['paper']} | {c['regenerated']} | **{c['verdict']}** |" for c in claims]
    lines += ["", "## Verdict rules", "", f"- general: {GENERAL_RULE}"]
    lines += [f"- {cid}: {RULES[cid]}" for cid in reported["claims"]]
    lines += [""]
    lines += _wilcoxon_section(reported, stats)
    return "\n".join(lines)


def table_ci_section(table_ci: pd.DataFrame, reported: dict, title: str = "Table I with 95% CIs") -> str:
    """A Markdown section: every Table I entry, the paper's value beside the estimate and its CI.

    ``table_ci`` is ``inference.table_one_ci`` output; rows where both values are
    undefined (Always's changes) are left out. Ends in a newline.
    """
    paper = reported_table(reported)
    lines = [
        f"## {title}",
        "",
        "Percentile 95% intervals from a cluster bootstrap over seeds (every cell of a drawn seed "
        "is kept, a seed drawn twice counts twice). \"inside\" says whether the paper's value lies "
        "in the interval.",
        "",
        "| Method | Entry | Paper | Estimate [95% CI] | Paper inside |",
        "|:---|:---|---:|---:|:---|",
    ]
    for row in table_ci.itertuples(index=False):
        ref = paper.loc[row.method, row.entry] if row.method in paper.index else math.nan
        if math.isnan(ref) and math.isnan(row.estimate):
            continue
        inside = "n/a" if math.isnan(ref) or math.isnan(row.ci_low) else (
            "yes" if row.ci_low <= ref <= row.ci_high else "no")
        estimate = format_ci(row.estimate, row.ci_low, row.ci_high, "n/a")
        lines.append(f"| {row.method} | {ENTRY_LABELS[row.entry]} | {format_number(ref, '.2f')} | {estimate} "
                     f"| {inside} |")
    return "\n".join(lines) + "\n"
