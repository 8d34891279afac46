"""The paired comparisons at equal load and the curves' points below Always as a report
(results/study/paired.md), from ``msgutil.stats.paired``'s frontier_paired.csv and
frontier_below_always.csv of each frontier point whose per-seed data is published."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from msgutil.reports.environments import READING_LABELS
from msgutil.stats import controls, margins, paired
from msgutil.stats.analysis import DISPLAY_NAMES

VERDICTS = [paired.BETTER, paired.WORSE, paired.EQUIVALENT, paired.UNDECIDED, paired.NO_COMMON_LOAD]
OVERLAP_STATEMENTS = [controls.BETTER, controls.WORSE, controls.MIXED, controls.EQUIVALENT, controls.UNDECIDED,
                      controls.NO_COMMON_LOAD]
OPEN = (paired.UNDECIDED,)
OVERLAP_OPEN = (controls.UNDECIDED, controls.MIXED)


def _name(method: str) -> str:
    return DISPLAY_NAMES.get(method, method)


def _seeds(value: float) -> str:
    return "" if math.isnan(value) else margins.reach_text(value)


def counts_table(found: pd.DataFrame) -> list[str]:
    """The overlap rule's statements (rows) against the paired verdicts (columns), with totals."""
    present = [v for v in VERDICTS if (found["verdict"] == v).any()]
    lines = ["| Overlap rule \\ paired rule | " + " | ".join(present) + " | all |",
             "|:---|" + "---:|" * (len(present) + 1)]
    for said in OVERLAP_STATEMENTS:
        rows = found[found["overlap_statement"] == said]
        if rows.empty:
            continue
        cells = [str(int((rows["verdict"] == v).sum())) for v in present]
        lines.append(f"| {said} | " + " | ".join(cells) + f" | {len(rows)} |")
    totals = [str(int((found["verdict"] == v).sum())) for v in present]
    lines.append("| all | " + " | ".join(totals) + f" | {len(found)} |")
    return lines


def open_counts(found: pd.DataFrame) -> str:
    """How many comparisons with a common load each rule leaves open, and the width ratios."""
    compared = found[found["n_loads"] > 0]
    before = int(compared["overlap_statement"].isin(OVERLAP_OPEN).sum())
    after = int(compared["verdict"].isin(OPEN).sum())
    ratio = compared["width_ratio"].to_numpy(dtype=float)
    ratio = ratio[np.isfinite(ratio)]
    widths = (f"; the overlap interval is {np.median(ratio):.2f} times as wide as the paired CI in the median "
              f"comparison ({ratio.min():.2f} to {ratio.max():.2f})") if len(ratio) else ""
    return (f"Of {len(compared)} comparisons with a common load, the overlap rule leaves {before} open "
            f"({controls.UNDECIDED} or {controls.MIXED}) and the paired rule {after} {paired.UNDECIDED}{widths}.")


def comparisons_table(found: pd.DataFrame) -> list[str]:
    """One row per comparison: common loads, the mean difference with its paired 95% CI, the
    paired verdict beside the overlap rule's, the width ratio and the seeds each would need."""
    lines = ["| Utility | Control | Reading | Common loads | Difference, pp [paired 95% CI] | Paired "
             "| Loads better / worse (band) | Overlap rule | Overlap / paired width "
             "| Seeds to decide: paired | overlap |",
             "|:---|:---|:---|---:|---:|:---|---:|:---|---:|---:|---:|"]
    for r in found.itertuples(index=False):
        reading = READING_LABELS.get(r.error, r.error)
        if r.n_loads == 0:
            lines.append(f"| {_name(r.method)} | {_name(r.control)} | {reading} | 0 | | {r.verdict} | "
                         f"| {r.overlap_statement} | | | |")
            continue
        ratio = "" if math.isnan(r.width_ratio) else f"{r.width_ratio:.2f}"
        lines.append(
            f"| {_name(r.method)} | {_name(r.control)} | {reading} | {r.n_loads} "
            f"({r.load_from:.1f}–{r.load_to:.1f}) | {r.difference:.2f} [{r.ci_low:.2f}, {r.ci_high:.2f}] "
            f"| **{r.verdict}** | {r.n_better_loads} / {r.n_worse_loads} | {r.overlap_statement} | {ratio} "
            f"| {_seeds(r.seeds_needed)} | {_seeds(r.overlap_seeds_needed)} |")
    return lines


def below_always_lines(below: pd.DataFrame, max_load: float) -> list[str]:
    """Per curve and reading, the points decided below Always (their simultaneous band under 0)."""
    lines = []
    for (method, error), rows in below.groupby(["method", "error"], sort=False):
        hits = rows[rows["below"].astype(bool)]
        if hits.empty:
            continue
        at = ", ".join(f"{load:.1f} ({change:+.2f} %)" for load, change in zip(hits["load"], hits["change"]))
        lines.append(f"- {_name(method)}, {READING_LABELS.get(error, error)}: {len(hits)} of its {len(rows)} "
                     f"points, at loads (of {max_load:g}) {at}.")
    return lines


def below_always_sentence(point: str, below: pd.DataFrame) -> str:
    """One sentence: where the point's curves are decided below Always, or that none is."""
    hits = below[below["below"].astype(bool)]
    if hits.empty:
        return (f"At `{point}` no curve point is decided below Always under any reading (each band "
                "simultaneous over its curve's points).")
    curves = hits.groupby(["method", "error"], sort=False).size()
    named = "; ".join(f"{_name(m)} ({READING_LABELS.get(e, e)}, {n} points)" for (m, e), n in curves.items())
    return f"At `{point}` points decided below Always (fewer messages, lower error): {named}."


def paired_markdown(points: dict[str, tuple[pd.DataFrame, pd.DataFrame]], max_load: float) -> str:
    """results/study/paired.md: ``points`` {point: (frontier_paired frame, frontier_below_always
    frame)} in report order."""
    lines = [
        "# Paired answers at equal load", "",
        "Every method of a frontier runs on the same seeds, so a utility's curve and a control's are "
        "compared on the same resampled seeds: in every bootstrap draw both curves are recomputed and "
        "interpolated at the comparison's common loads, and the primary estimand is the mean over those "
        "loads of the control's error change minus the utility's (pp; > 0: the utility's error is lower). "
        "Its 95% CI gives the verdict: equivalent (within ±δ), better, worse or undecided. Per load a band "
        "simultaneous over the comparison's loads says where it is better or worse. The overlap rule's "
        "statement stands beside it for one release. The rule, written down before these results, is in "
        "[docs/interpretations.md](../docs/interpretations.md#paired-comparisons-at-equal-load).", "",
        "These are the frontier points whose per-seed data is published (`results/study/published.json`, "
        "[docs/data.md](../docs/data.md)); `snakemake --cores 2 reanalysis --forcerun collect` "
        "regenerates this report from that data alone.", "",
    ]
    for point, (found, below) in points.items():
        seeds = ", ".join(str(int(n)) for n in found["n_seeds"].dropna().unique())
        lines += [f"## `{point}` ({seeds} seeds)", "", open_counts(found), "", *counts_table(found), "",
                  below_always_sentence(point, below), ""]
        detail = below_always_lines(below, max_load)
        if detail:
            lines += detail + [""]
        lines += ["### Every comparison", "", *comparisons_table(found), ""]
    return "\n".join(lines)
