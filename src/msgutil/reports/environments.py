"""The environments report (results/environments.md): per environment, its claims and its
load-accuracy frontier next to each other."""

from __future__ import annotations

import math

import pandas as pd

from msgutil.stats import controls, frontier as fr
from msgutil.stats.analysis import DISPLAY_NAMES, format_number
from msgutil.reports.replication import table_ci_section


def _claims_table(rows: pd.DataFrame, interval: str = "95% CI") -> list[str]:
    """One point's claims as a Markdown table: paper value, estimate [interval], verdict."""
    lines = [f"| Claim | Paper | Estimate [{interval}] | p (Holm) | Verdict |", "|:---|---:|---:|---:|:---|"]
    for r in rows.itertuples(index=False):
        estimate = "n/a" if math.isnan(r.estimate) else f"{r.estimate:.4g} [{r.ci_low:.4g}, {r.ci_high:.4g}]"
        lines.append(f"| {r.claim} | {format_number(r.paper_value, '.4g')} | {estimate} | "
                     f"{format_number(r.p_holm, '.3g')} | **{r.verdict}** |")
    return lines


def _frontier_table(table: pd.DataFrame) -> list[str]:
    """The frontier's rows as a Markdown table: load and error under both RMSE readings, each with its CI."""
    lines = ["| Method | Percentile | T | Attempted [95% CI] | Median RMSE change % [95% CI] "
             "| Mean RMSE change % [95% CI] |", "|:---|---:|---:|---:|---:|---:|"]
    for r in table.itertuples(index=False):
        pct = "" if math.isnan(r.percentile) else f"{r.percentile:g}"
        lines.append(
            f"| {r.method} | {pct} | {format_number(r.threshold, '.3g')} | "
            f"{r.attempted_mean:.1f} [{r.attempted_ci_low:.1f}, {r.attempted_ci_high:.1f}] | "
            f"{r.rmse_change_pct:.3g} [{r.rmse_change_ci_low:.3g}, {r.rmse_change_ci_high:.3g}] | "
            f"{r.rmse_mean_change_pct:.3g} [{r.rmse_mean_change_ci_low:.3g}, {r.rmse_mean_change_ci_high:.3g}] |"
        )
    return lines


CONTROLS_INTRO = (
    "Distance-only (u = 1: send when teammates are believed near) and Random (send with probability p) "
    "are controls, not in the paper. Equal load: the utility method's error and CI are interpolated "
    "linearly in load at each control point inside the utility method's load range "
    "(docs/interpretations.md, \"Controls\").\n"
)


CLAIMS_INTRO = ("Claims (no paper value; estimate: distance-only's error minus the method's at equal load, pp; "
                "its interval: the same mean of the CI gaps, not a 95% CI):")


NO_COMMON_LOAD = "without a common load"


def control_summary(environments: dict) -> list[str]:
    """One line per environment with a frontier: how many utility x control x reading
    comparisons fall under each statement (``controls.compare``; "cannot be told" counted
    apart from those without a common load), naming those that are told."""
    lines = []
    for title, env in environments.items():
        if env["frontier"] is None:
            continue
        found = controls.comparisons(env["frontier"])
        statement = found["statement"].where(found["n_loads"] > 0, NO_COMMON_LOAD)
        counts = statement.value_counts()
        said = ", ".join(f"{counts[s]} {s}" for s in (controls.BELOW, controls.NOT_BELOW, controls.MIXED,
                                                     controls.UNTOLD, NO_COMMON_LOAD) if s in counts)
        told = [f"{DISPLAY_NAMES.get(r.method, r.method)} {r.statement} "
                f"{DISPLAY_NAMES.get(r.control, r.control)} ({controls.READINGS[r.error]})"
                for r in found.itertuples() if r.statement != controls.UNTOLD]
        lines.append(f"- {title}: of {len(found)} comparisons, {said or 'none'}"
                     + (f"; {'; '.join(told)}." if told else "."))
    return lines


def environments_markdown(environments: dict, reported: dict, max_load: float) -> str:
    """results/environments.md: a section per environment (the synthetic default and the real
    scenes) with Table I and its CIs beside the paper's, every claim's verdict and, where one
    was run, the load-accuracy frontier and which method dominates where.

    ``environments``: {title: {"point": name, "table_ci": inference.table_one_ci output,
    "claims": that point's claims.csv frame, "frontier": frontier table or None}}.
    """
    lines = [
        "# The replication in each environment",
        "",
        "The synthetic default scene, and the synthetic scene and GP length scale matched to the "
        "paper's Always and Never rows (`team_matched`), beside the real AVIRIS Jasper Ridge scene, "
        "whole and as its reservoir alone (study points, 30 seeds each; verdicts as in `study.md`).",
        "",
    ]
    summary = control_summary(environments)
    if summary:
        lines += ["Does a utility beat the controls at equal load? Each utility method against each control "
                  "and RMSE reading on the frontier (the sections below give each comparison):", "",
                  *summary, ""]
    for title, env in environments.items():
        lines += [f"## {title} (`{env['point']}`)", ""]
        lines += [table_ci_section(env["table_ci"], reported, f"{title}: Table I with 95% CIs")]
        lines += [f"### {title}: claims", ""] + _claims_table(env["claims"]) + [""]
        if env["frontier"] is not None:
            lines += [f"### {title}: load-accuracy frontier", "", fr.dominance_text(env["frontier"], max_load)]
            lines += [f"### {title}: the utilities against the controls (equal load)", "", CONTROLS_INTRO,
                      controls.control_text(env["frontier"], max_load)]
            found = controls.frontier_claims(env["point"], env["frontier"])
            if not found.empty:
                lines += [CLAIMS_INTRO, ""]
                lines += _claims_table(found, "mean CI gaps") + [""]
            lines += _frontier_table(env["frontier"]) + [""]
    return "\n".join(lines).rstrip("\n") + "\n"
