"""The numbers of docs/results.md, written from the committed results (``msgutil findings``).

Each function returns one Markdown block of docs/results.md (the text between its markers,
``msgutil.reports.findings``): Table I and the handshake test, the study's verdicts per
claim, the margins' sensitivity and the verdicts a bound exactly on 0 or ±δ decides, the
frontier's equal-load statements, and the second stage. Inputs are the committed frames:
``claims`` is results/study/claims.csv (one row per point x estimand), ``comparisons``
{point: frontier_comparisons.csv}.
"""

from __future__ import annotations

import itertools
import math

import pandas as pd

from msgutil.reports import study as study_report
from msgutil.reports.findings import paper_metric
from msgutil.stats import claims as cl, controls
from msgutil.stats.analysis import DISPLAY_NAMES
from msgutil.stats.second_stage import changed_verdicts


def _seeds(rows: pd.DataFrame) -> str:
    seeds = rows["seeds_needed"].dropna()
    if seeds.empty:
        return ""
    low, high = seeds.min(), seeds.max()
    return f"{low:,.0f}" if low == high else f"{low:,.0f} to {high:,.0f}"


def table_one(table_md: str, table: pd.DataFrame, wilcoxon: dict, reported: dict) -> str:
    """Table I (results/tables/comms.md as written), the utilities' share of changed pairs
    (comms.csv) and the paper's handshake test here and in the paper."""
    utilities = table[table["method"].isin(["Action", "Ego-reward", "Reward"])]["rmse_changed_share_pct"]
    paper = reported["handshake_wilcoxon"]
    w, z = wilcoxon["wilcox"], wilcoxon["zsplit"]
    return (
        f"{table_md.rstrip()}\n\n"
        f"{utilities.min():.0f} to {utilities.max():.0f}% of the three utility methods' pairs change "
        "their RMSE at all (`rmse_changed_share_pct`), so their medians are exactly 0. The paper's "
        f"handshake test over all {wilcoxon['n_pairs']} pairs has {wilcoxon['n_zero_differences']} exact "
        f"ties; it gives T = {w['T']:g}, p = {w['p']:.2g} with scipy's default zero handling and "
        f"T = {z['T']:g}, p = {z['p']:.2g} with `zsplit` (the paper: T = {paper['T']}, "
        f"p ≤ {paper['p_max']:g}).\n")


def study_table(claims: pd.DataFrame) -> str:
    """Per estimand of the paper's metric: where the replication supports it, contradicts it or
    leaves it undecided, with the seeds that would decide."""
    rows = paper_metric(claims)
    lines = [f"{rows['point'].nunique()} points, {len(rows)} verdicts on the paper's error metric; "
             f"{int((rows['verdict'] == cl.INCONCLUSIVE).sum())} are inconclusive.", "",
             "| Estimand | Supported at | Contradicted at | Undecided at | Seeds that would decide |",
             "|:---|---:|---:|---:|:---|"]
    for claim, part in rows.groupby("claim", sort=False):
        counts = part["bearing"].value_counts()
        lines.append(f"| `{claim}` | {counts.get(cl.SUPPORTS, 0)} | {counts.get(cl.CONTRADICTS, 0)} | "
                     f"{counts.get(cl.UNDECIDED, 0)} | {_seeds(part)} |")
    return "\n".join(lines) + "\n"


def hinging(claims: pd.DataFrame) -> pd.DataFrame:
    """The judged claims whose verdict a bound exactly on 0 or on ±δ decides: moving that
    bound by 1e-9 either way changes it."""
    out = []
    for r in claims[claims["verdict"] != cl.MATCHED].itertuples():
        margin = None if math.isnan(r.margin) or r.side == 0 else r.margin
        paper = None if math.isnan(r.paper_value) else r.paper_value
        on = [b for b in (r.ci_low, r.ci_high) if b == 0 or (margin is not None and abs(b) == margin)]
        if not on:
            continue
        moved = set()
        for dl, dh in itertools.product((-1e-9, 0.0, 1e-9), repeat=2):
            low = r.ci_low + (dl if r.ci_low in on else 0.0)
            high = r.ci_high + (dh if r.ci_high in on else 0.0)
            if low <= high:
                moved.add(cl.verdict(r.estimate, low, high, paper, int(r.side), bool(r.strict), margin))
        if moved - {r.verdict}:
            out.append(r.Index)
    return claims.loc[out]


def margins(claims: pd.DataFrame) -> str:
    """The margins' sensitivity table (study.md's) and the count of verdicts on a bound."""
    on = hinging(claims)
    return ("\n".join(study_report.sensitivity_table(claims)) + "\n\n"
            f"{len(on)} verdicts rest on a bound exactly on 0 or ±δ, at {on['point'].nunique()} points.\n")


def _statement_counts(found: pd.DataFrame, control: str) -> str:
    rows = found[found["control"] == control]["statement"].value_counts()
    order = (controls.BETTER, controls.WORSE, controls.EQUIVALENT, controls.MIXED, controls.UNDECIDED,
             controls.NO_COMMON_LOAD)
    return ", ".join(f"{rows[s]} {s}" for s in order if s in rows)


def frontier(comparisons: dict[str, pd.DataFrame]) -> str:
    """Per frontier point: its seeds and the statements against each control, then every
    comparison that is decided other than equivalent."""
    lines = ["| Point | Seeds | Against distance-only | Against random | Seeds that would decide |",
             "|:---|---:|:---|:---|:---|"]
    decided = []
    for point, found in comparisons.items():
        lines.append(f"| `{point}` | {int(found['n_seeds'].iloc[0])} | {_statement_counts(found, 'distance')} | "
                     f"{_statement_counts(found, 'random')} | {_seeds(found)} |")
        for r in found[found["statement"].isin([controls.BETTER, controls.WORSE, controls.MIXED])].itertuples():
            apart = r.n_better if r.statement == controls.BETTER else r.n_worse
            decided.append(f"- `{point}`: {DISPLAY_NAMES.get(r.method, r.method)} is {r.statement} "
                           f"than {DISPLAY_NAMES.get(r.control, r.control)} "
                           f"({controls.READINGS[r.error]}; CIs apart at {apart} of {r.n_loads} common loads)")
    return "\n".join(lines + ["", "Decided other than equivalent:", "", *decided]) + "\n"


def second_stage(plan_ran: dict, plan_whole: dict, claims: pd.DataFrame,
                 comparisons: dict[str, pd.DataFrame]) -> str:
    """The seeds of the plan that ran and of the whole plan, and the verdicts that changed
    (``comparisons``: the frames of the plan's frontier verdicts, ``second_stage.FRONTIER_WIDTHS``)."""
    by_point = {p: rows for p, rows in claims.groupby("point", sort=False) if p in plan_ran["points"]}
    changed = changed_verdicts(plan_ran, by_point, {p: f for p, f in comparisons.items() if p in plan_ran["points"]})
    kinds = pd.Series([c["kind"] for c in changed], dtype=object).value_counts()
    ran = ", ".join(f"`{p}` {n}" for p, n in plan_ran["points"].items())
    first = plan_whole["first_stage_seeds"]
    others = {p: n for p, n in plan_whole["points"].items() if p not in plan_ran["points"]}
    pending = {p: n for p, n in others.items() if n > first}
    if pending:
        rest = (f"The whole plan would add {sum(n - first for n in pending.values()):,} seeds over the other "
                f"{len(pending)} points ({min(pending.values())} to {max(pending.values())} each).")
    elif others:
        named = ", ".join(f"`{p}`" for p in others)
        rest = f"The whole plan has run; it gives {named} no more than the first stage's seeds."
    else:
        rest = "The whole plan has run."
    return (
        f"The plan that ran gives {ran} seeds (first stage {first}, cap {plan_whole['cap']}); "
        f"{kinds.get('claim', 0)} claim verdicts and {kinds.get('frontier', 0)} equal-load verdicts changed "
        f"between the stages. {rest}\n")
