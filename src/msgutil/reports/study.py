"""The study report (results/study.md): claim by claim, at which study points it holds.

``claims`` is the concatenated ``claims.point_claims`` output of every point,
``tables_ci`` maps a point to its ``inference.table_one_ci`` output, ``matched``
lists the matched environments (``{"point": name, "kind": ..., ...}``: the other
keys, e.g. the grid and the distances, are listed as given), and
``reported`` is paper/reported.yaml. Every sentence is generated from the
verdicts; no number is written by hand.
"""

from __future__ import annotations

import json
import math

import pandas as pd

from msgutil.stats import claims as cl
from msgutil.stats.analysis import format_number
from msgutil.reports.replication import table_ci_section

LEVEL_RULES = {
    cl.REPRODUCED: "the 95% CI lies on the paper's side of 0 and holds the paper's value",
    cl.DIRECTION_HOLDS: "the CI lies on the paper's side of 0 but misses the paper's value "
                        "(or the paper gives none)",
    cl.INCONCLUSIVE: "the CI reaches 0",
    cl.CONTRADICTED: "the CI lies wholly on the other side of 0",
    cl.NOT_EVALUABLE: "the estimate is undefined (a method or pair is missing)",
    cl.MATCHED: "the environment was chosen to match this estimand (`team_matched`), so it is no "
                "evidence and is left out of every count",
}


def _points_with(rows: pd.DataFrame, levels) -> list[str]:
    return rows.loc[rows["verdict"].isin(levels), "point"].tolist()


def _names(points: list[str]) -> str:
    return ", ".join(f"`{p}`" for p in points) if points else "none"


def _claim_section(claim: str, rows: pd.DataFrame, reported: dict) -> list[str]:
    first = rows.iloc[0]
    paper_text = reported["claims"].get(first["parent"], "stated in the paper's discussion (no effect size given)")
    lines = [
        f"### {claim}",
        "",
        f"{first['description']}. Paper: {paper_text} Paper value: {format_number(first['paper_value'], '.4g')}.",
        "",
        f"- holds (reproduced) at: {_names(_points_with(rows, [cl.REPRODUCED]))}",
        f"- holds in direction only at: {_names(_points_with(rows, [cl.DIRECTION_HOLDS]))}",
        f"- inconclusive at: {_names(_points_with(rows, [cl.INCONCLUSIVE]))}",
        f"- fails (contradicted) at: {_names(_points_with(rows, [cl.CONTRADICTED]))}",
    ]
    for level in cl.UNJUDGED:
        if rows["verdict"].eq(level).any():
            lines.append(f"- {level} at: {_names(_points_with(rows, [level]))}")
    lines += ["", "| Point | Estimate [95% CI] | p | p (Holm) | Verdict | Direction-only rule |",
              "|:---|---:|---:|---:|:---|:---|"]
    for r in rows.itertuples(index=False):
        interval = "n/a" if math.isnan(r.estimate) else (
            f"{r.estimate:.4g} [{r.ci_low:.4g}, {r.ci_high:.4g}]")
        old = r.direction_only_verdict if isinstance(r.direction_only_verdict, str) else "n/a"
        lines.append(f"| {r.point} | {interval} | {format_number(r.p, '.3g')} | "
                     f"{format_number(r.p_holm, '.3g')} | **{r.verdict}** | {old} |")
    return lines + [""]


def _conclusion(claims: pd.DataFrame, matched: list) -> list[str]:
    """Plain-language summary from the verdict counts alone."""
    always, never, mixed = [], [], []
    for claim, rows in claims.groupby("claim", sort=False):
        evaluated = rows[~rows["verdict"].isin(cl.UNJUDGED)]
        holds = evaluated["verdict"].isin(cl.HOLDS)
        if evaluated.empty:
            continue
        (always if holds.all() else never if not holds.any() else mixed).append((claim, evaluated))
    n_points = claims["point"].nunique()
    lines = []
    lines.append(f"Over {n_points} study point(s): "
                 f"{len(always)} claim(s) hold at every point where they can be evaluated, "
                 f"{len(mixed)} hold at some points only and {len(never)} hold nowhere.")
    if always:
        lines.append(f"Robust: {', '.join(c for c, _ in always)}.")
    for claim, rows in mixed:
        lines.append(f"`{claim}` holds at {_names(_points_with(rows, cl.HOLDS))} and fails or is "
                     f"inconclusive at {_names(rows.loc[~rows['verdict'].isin(cl.HOLDS), 'point'].tolist())}.")
    if never:
        lines.append(f"Not supported anywhere: {', '.join(c for c, _ in never)}.")
    sized = claims[claims["paper_value"].notna() & ~claims["verdict"].isin(cl.UNJUDGED)]
    n_reproduced = int(sized["verdict"].eq(cl.REPRODUCED).sum())
    n_direction = int(sized["verdict"].eq(cl.DIRECTION_HOLDS).sum())
    lines.append(f"Of the {len(sized)} evaluable (point, claim) pairs where the paper gives an effect size, "
                 f"{n_reproduced} reproduce it (the paper's value is inside the CI) and {n_direction} more "
                 "hold in direction only.")
    for env in matched:
        rows = claims[(claims["point"] == env["point"]) & ~claims["verdict"].isin(cl.UNJUDGED)]
        holding = rows.loc[rows["verdict"].isin(cl.HOLDS), "claim"].tolist()
        failing = rows.loc[rows["verdict"] == cl.CONTRADICTED, "claim"].tolist()
        lines.append(f"In the {env['kind']} environment (`{env['point']}`) {len(holding)} of {len(rows)} judged "
                     f"claims hold ({', '.join(holding) or 'none'}) and {len(failing)} are contradicted "
                     f"({', '.join(failing) or 'none'}).")
    return ["## Conclusion", "", " ".join(lines), ""]


def _readings(labels: list[str]) -> str:
    return ", ".join(f"*{label}*" for label in labels) if labels else "none"


def _by_reading(claims: pd.DataFrame, readings: dict) -> list[str]:
    """Claim by claim, where it holds under each model reading (``readings``: {point: label},
    points of one label pooled) and each RMSE reading (the claim ids: ``_mean`` is the text's)."""
    labels = list(dict.fromkeys(readings[p] for p in claims["point"].unique()))
    lines = ["## Where each claim holds, by model reading and RMSE reading", "",
             "Each cell: the number of points of that GP reading where the claim holds (reproduced or "
             "direction holds), of those where it is judged. A claim id ending in `_mean` is the text's "
             "RMSE reading (change of the mean RMSE), its twin without the suffix Table I's (median of "
             "the paired changes).", "",
             "| Claim | RMSE reading | " + " | ".join(labels) + " |",
             "|:---|:---|" + "---:|" * len(labels)]
    sentences = []
    for claim, rows in claims.groupby("claim", sort=False):
        judged = rows[~rows["verdict"].isin(cl.UNJUDGED)].assign(label=lambda f: f["point"].map(readings))
        cells, where = [], {"holds": [], "mixed": [], "fails": []}
        for label in labels:
            group = judged[judged["label"] == label]
            n_hold = int(group["verdict"].isin(cl.HOLDS).sum())
            cells.append(f"{n_hold}/{len(group)}" if len(group) else "–")
            if len(group):
                where["holds" if n_hold == len(group) else "fails" if n_hold == 0 else "mixed"].append(label)
        reading = rows["reading"].iloc[0] if isinstance(rows["reading"].iloc[0], str) else ""
        lines.append(f"| {claim} | {reading or '–'} | " + " | ".join(cells) + " |")
        if reading:
            sentences.append(f"- `{claim}` ({reading} RMSE): holds at every judged point under "
                             f"{_readings(where['holds'])}; at some points under {_readings(where['mixed'])}; "
                             f"nowhere under {_readings(where['fails'])}.")
    return lines + ["", *sentences, ""]


def study_markdown(claims: pd.DataFrame, tables_ci: dict, matched: list, reported: dict, readings: dict) -> str:
    """results/study.md as Markdown (ends in a newline).

    ``matched``: the matched environments' summaries (``{"point", "kind", ...}``, possibly
    none); ``readings``: {point: its GP model reading's label}.
    """
    points = list(claims["point"].unique())
    lines = [
        "# When do the paper's claims hold?",
        "",
        f"Study points: {_names(points)}. Each claim of the paper is split into single estimands, "
        "each estimated with a 95% cluster-bootstrap CI over seeds (the seed is the unit of "
        "replication) and a one-sided p in the paper's direction, Holm-adjusted over the claims of a "
        "point. Verdicts:",
        "",
    ]
    lines += [f"- **{level}**: {rule};" for level, rule in LEVEL_RULES.items()]
    lines += ["", "The direction-only rules of the replication report are kept as a secondary column.", "",
              "## Claims by condition", ""]
    for claim, rows in claims.groupby("claim", sort=False):
        lines += _claim_section(claim, rows, reported)
    for env in matched:
        lines += [f"## The {env['kind']} environment", "", f"Point: `{env['point']}`."]
        lines += [f"- {key}: {json.dumps(value, sort_keys=True, default=str)}"
                  for key, value in sorted(env.items()) if key not in ("point", "kind")]
        lines += ["", table_ci_section(tables_ci[env["point"]], reported,
                                       f"Table I at `{env['point']}` beside the paper's")]
    lines += _conclusion(claims, matched)
    lines += _by_reading(claims, readings)
    shown = {env["point"] for env in matched}
    others = [p for p in points if p in tables_ci and p not in shown]
    for point in others:
        lines += [table_ci_section(tables_ci[point], reported, f"Appendix: Table I at `{point}`")]
    return "\n".join(lines).rstrip("\n") + "\n"
