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
from msgutil.stats.analysis import format_number, table_markdown
from msgutil.stats.inference import ENTRY_LABELS, format_ci
from msgutil.stats.direction_rules import GENERAL_RULE, RULES, evaluate_claims, reported_table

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
        "project is a synthetic scene made by the pipeline, so absolute numbers are not expected to match the "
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
        "The paper prints one RMSE number per method, headed \"Median RMSE Increase\"; its text calls "
        "Action's a decrease in mean RMSE. The Mean RMSE Increase column repeats the printed numbers as the "
        "paper's values under that reading (docs/interpretations.md, \"Table I\").",
        "",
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


def table_ci_section(table_ci: pd.DataFrame, reported: dict, title: str = "Table I with 95% CIs",
                     level: int = 2) -> str:
    """A Markdown section (its heading at ``level``): every Table I entry, the paper's value
    beside the estimate and its CI.

    ``table_ci`` is ``inference.table_one_ci`` output; rows where both values are
    undefined (Always's changes) are left out. Ends in a newline.
    """
    paper = reported_table(reported)
    lines = [
        f"{'#' * level} {title}",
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
