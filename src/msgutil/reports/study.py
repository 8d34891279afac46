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

import numpy as np
import pandas as pd

from msgutil.stats import claims as cl, margins as mg
from msgutil.stats.analysis import format_number
from msgutil.reports.replication import table_ci_section

LEVEL_RULES = {
    cl.REPRODUCED: "the 95% CI lies on the paper's side of 0 and holds the paper's value",
    cl.DIRECTION_HOLDS: "the CI lies on the paper's side of 0 but misses the paper's value "
                        "(or the paper gives none)",
    cl.NEGLIGIBLE: "the CI lies strictly within ±δ, the estimand's equivalence margin: no effect beyond "
                   "δ (two one-sided tests at 2.5% each), whether or not the CI also excludes 0",
    cl.INCONCLUSIVE: "the CI reaches 0 and reaches past ±δ: undecided",
    cl.CONTRADICTED: "the CI lies wholly on the other side of 0",
    cl.NOT_EVALUABLE: "the estimate is undefined (a method or pair is missing)",
    cl.MATCHED: "the environment was chosen to match this estimand (`team_matched`), so it is no "
                "evidence and is left out of every count",
}
MARGIN_WORDS = {
    "rmse_pct": "pp of RMSE change",
    "load_pct": "pp of load change",
    "count": "transmissions per step per step",
    "rmse": "field units of RMSE",
}
SENSITIVITY = (0.5, 1.0, 2.0)  # margins as multiples of the configured δ
WIDTH_POINTS = ("default", "team_matched")  # the points of the CI-width comparison's own columns


def _points_with(rows: pd.DataFrame, levels, column: str = "verdict") -> list[str]:
    return rows.loc[rows[column].isin(levels), "point"].tolist()


def _names(points: list[str]) -> str:
    return ", ".join(f"`{p}`" for p in points)


def _where(points: list[str]) -> str:
    """"at: `a`, `b`", or "nowhere" for no points."""
    return f"at: {_names(points)}" if points else "nowhere"


def _interval(r) -> str:
    return "n/a" if math.isnan(r.estimate) else f"{r.estimate:.4g} [{r.ci_low:.4g}, {r.ci_high:.4g}]"


def _margin_unit(row) -> str:
    """The ``statistics.margins`` key of a claims row (``margins.margin_unit``)."""
    return mg.margin_unit(row["unit"], row["reading"] if isinstance(row["reading"], str) else "")


def _claim_section(claim: str, rows: pd.DataFrame, reported: dict) -> list[str]:
    first = rows.iloc[0]
    paper_text = reported["claims"].get(first["parent"], "stated in the paper's discussion (no effect size given)")
    negligible = _points_with(rows, [cl.NEGLIGIBLE])
    margin = "" if math.isnan(first["margin"]) else f" Margin δ = {first['margin']:g}."
    lines = [
        f"### {claim}",
        "",
        f"{first['description']}. Paper: {paper_text} Paper value: {format_number(first['paper_value'], '.4g')}."
        f"{margin}",
        "",
        f"- holds (reproduced) {_where(_points_with(rows, [cl.REPRODUCED]))}",
        f"- holds in direction only {_where(_points_with(rows, [cl.DIRECTION_HOLDS]))}",
        f"- negligible (no effect beyond ±δ; {_negligible_bearing(first)} the claim) {_where(negligible)}",
        f"- inconclusive {_where(_points_with(rows, [cl.INCONCLUSIVE]))}",
        f"- fails (contradicted) {_where(_points_with(rows, [cl.CONTRADICTED]))}",
    ]
    for level in cl.UNJUDGED:
        if rows["verdict"].eq(level).any():
            lines.append(f"- {level} {_where(_points_with(rows, [level]))}")
    lines += ["", "| Point | Estimate [95% CI] | p | p (Holm) | Verdict | Claim is | Seeds to decide "
              "| Direction-only rule |", "|:---|---:|---:|---:|:---|:---|---:|:---|"]
    for r in rows.itertuples(index=False):
        old = r.direction_only_verdict if isinstance(r.direction_only_verdict, str) else "n/a"
        seeds = "" if math.isnan(r.seeds_needed) else mg.reach_text(r.seeds_needed)
        lines.append(f"| {r.point} | {_interval(r)} | {format_number(r.p, '.3g')} | "
                     f"{format_number(r.p_holm, '.3g')} | **{r.verdict}** | {r.bearing} | {seeds} | {old} |")
    return lines + [""]


def _negligible_bearing(row) -> str:
    """What a negligible verdict would say of the claim of a claims row: supports or contradicts."""
    return cl.bearing(cl.NEGLIGIBLE, int(row["side"]), bool(row["strict"]))


def _judged(claims: pd.DataFrame) -> pd.DataFrame:
    return claims[~claims["verdict"].isin(cl.UNJUDGED)]


def _undecided_seeds(rows: pd.DataFrame) -> str:
    seeds = rows.loc[rows["bearing"] == cl.UNDECIDED, "seeds_needed"]
    if seeds.empty:
        return ""
    low, high = seeds.min(), seeds.max()
    span = mg.reach_text(low) if low == high else f"{mg.reach_text(low)} to {mg.reach_text(high)}"
    return f"; {span} seeds would decide"


def _summary(claims: pd.DataFrame) -> list[str]:
    """One line per estimand of the paper's metric: where it is supported, negligible, contradicted
    and undecided, and how many seeds would decide the undecided."""
    lines = ["## In one screen", "",
             "Each estimand of the paper's claims under the paper's error metric (Table I's median reading, "
             "and `_mean`, the text's): the points where the replication supports it, finds no effect "
             "beyond its margin δ (*negligible*, which supports a \"does not worsen\" claim and "
             "contradicts a claimed effect), contradicts it, or cannot decide (with the seeds that "
             "would decide, from the 1/√n shrinking of today's CI). The added field-error reading "
             "(`_field`, `_field_mean`) is in the tables below.", ""]
    paper = claims[~claims["reading"].fillna("").str.startswith("field")]
    for claim, rows in paper.groupby("claim", sort=False):
        judged = _judged(rows)
        if judged.empty:
            continue
        said = []
        for label, mask in (
            ("supported", (judged["bearing"] == cl.SUPPORTS) & (judged["verdict"] != cl.NEGLIGIBLE)),
            ("negligible", judged["verdict"] == cl.NEGLIGIBLE),
            ("contradicted", (judged["bearing"] == cl.CONTRADICTS) & (judged["verdict"] != cl.NEGLIGIBLE)),
            ("undecided", judged["bearing"] == cl.UNDECIDED),
        ):
            points = judged.loc[mask, "point"].tolist()
            if points:
                where = "every point" if len(points) == len(judged) else _names(points)
                said.append(f"{label} at {where}" + (_undecided_seeds(judged) if label == "undecided" else ""))
        tail = f" (negligible {_negligible_bearing(rows.iloc[0])} it)" if (judged["verdict"] == cl.NEGLIGIBLE).any() \
            else ""
        lines.append(f"- **{claim}**{tail}: " + "; ".join(said) + f" ({len(judged)} judged).")
    return lines + [""]


def _mapping(claims: pd.DataFrame) -> list[str]:
    """What a negligible verdict means for each claim, from its direction."""
    lines = ["What *negligible* means for each claim (from the claim's direction):", ""]
    first = claims.drop_duplicates("claim")
    supports = [r.claim for r in first.itertuples() if r.side != 0 and _negligible_bearing(r._asdict()) == cl.SUPPORTS]
    contradicts = [r.claim for r in first.itertuples() if r.side != 0 and r.claim not in supports]
    lines.append("- supports the claim (a \"does not worsen\" claim: no worsening beyond δ): "
                 + (", ".join(f"`{c}`" for c in supports) or "no claim"))
    lines.append("- contradicts the claim in practice (the claim is of an effect; none beyond δ is found): "
                 + (", ".join(f"`{c}`" for c in contradicts) or "no claim"))
    exact = first.loc[first["side"] == 0, "claim"].tolist()
    if exact:
        lines.append("- has no margin (an exact count, reproduced or contradicted): "
                     + ", ".join(f"`{c}`" for c in exact))
    return lines + [""]


def _margins(claims: pd.DataFrame) -> list[str]:
    given = {_margin_unit(row): row["margin"] for row in claims.to_dict("records") if not math.isnan(row["margin"])}
    if not given:
        return ["No equivalence margin was given: no estimand can be negligible.", ""]
    said = "; ".join(f"`{key}` δ = {margin:g} {MARGIN_WORDS[key]}" for key, margin in given.items())
    return [f"Equivalence margins (config `statistics.margins`, set from the paper's own numbers; "
            "docs/results.md, \"The margins' history\", says which results were public when they were fixed; "
            f"docs/interpretations.md, \"Equivalence margins\"): {said}.", ""]


def _recount(claims: pd.DataFrame, factor: float | None) -> pd.Series:
    """Verdict counts of the judged claims with every margin times ``factor`` (None: no margin)."""
    levels = []
    for r in _judged(claims).itertuples(index=False):
        paper = None if math.isnan(r.paper_value) else r.paper_value
        margin = None if factor is None or math.isnan(r.margin) else factor * r.margin
        levels.append(cl.verdict(r.estimate, r.ci_low, r.ci_high, paper, int(r.side), bool(r.strict), margin))
    return pd.Series(levels, dtype=object).value_counts()


def sensitivity_table(claims: pd.DataFrame) -> list[str]:
    """The verdict counts without a margin and at 0.5δ, δ and 2δ (Markdown table lines)."""
    columns = {"no margin": _recount(claims, None)} | {f"{f:g}δ": _recount(claims, f) for f in SENSITIVITY}
    total = len(_judged(claims))
    lines = ["| Verdict | " + " | ".join(columns) + " |", "|:---|" + "---:|" * len(columns)]
    for level in (cl.REPRODUCED, cl.DIRECTION_HOLDS, cl.NEGLIGIBLE, cl.INCONCLUSIVE, cl.CONTRADICTED):
        lines.append(f"| {level} | " + " | ".join(str(int(c.get(level, 0))) for c in columns.values()) + " |")
    share = {name: 100 * c.get(cl.INCONCLUSIVE, 0) / total if total else math.nan for name, c in columns.items()}
    lines.append("| *share inconclusive* | " + " | ".join(f"{v:.0f}%" for v in share.values()) + " |")
    return lines


def _sensitivity(claims: pd.DataFrame) -> list[str]:
    return ["## Verdicts and the margin", "",
            f"Counts of the {len(_judged(claims))} judged (point, estimand) pairs of the study (both error "
            "metrics) under each margin; \"no margin\" is the scale without the negligible level.", "",
            *sensitivity_table(claims), ""]


def _seeds_table(claims: pd.DataFrame) -> list[str]:
    """Every undecided (point, estimand), sorted by the seeds that would decide it."""
    open_ = claims[claims["bearing"] == cl.UNDECIDED].sort_values(["seeds_needed", "point", "claim"],
                                                                   kind="stable")
    lines = ["## The seeds each open question needs", "",
             f"Every undecided (point, estimand), sorted by the seeds at which its 95% CI would exclude 0 or "
             f"fall within ±δ, if the estimate stayed and the CI shrank as 1/√n "
             f"(`msgutil.stats.margins.seeds_needed`; medians of discrete counts shrink in steps, so read it "
             f"as an order of magnitude). Above {mg.SEEDS_OUT_OF_REACH:,} seeds it is out of reach here.", ""]
    if open_.empty:
        return lines + ["No estimand is undecided.", ""]
    reach = open_["seeds_needed"] <= mg.SEEDS_OUT_OF_REACH
    lines += [f"{int(reach.sum())} of {len(open_)} undecided estimands would be decided within "
              f"{mg.SEEDS_OUT_OF_REACH:,} seeds.", "",
              "| Point | Estimand | Estimate [95% CI] | δ | Seeds now | Seeds to decide |",
              "|:---|:---|---:|---:|---:|---:|"]
    lines += [f"| {r.point} | {r.claim} | {_interval(r)} | {r.margin:g} | {int(r.n_seeds)} | "
              f"{mg.reach_text(r.seeds_needed)} |" for r in open_.itertuples(index=False)]
    return lines + [""]


def _width_ratios(claims: pd.DataFrame) -> list[str]:
    """CI width of each field-error estimand over its quantile-RMSE twin's, per point."""
    field = claims[claims["reading"].fillna("").str.startswith("field")]
    if field.empty:
        return []
    width = claims.assign(width=claims["ci_high"] - claims["ci_low"]).set_index(["point", "claim"])["width"]
    twins = {}
    for claim in field["claim"].unique():
        base = claim.replace("_field", "")
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = width.xs(claim, level="claim") / width.xs(base, level="claim")
        twins[base] = ratio.replace([np.inf, -np.inf], np.nan)
    points = [p for p in WIDTH_POINTS if p in claims["point"].unique()]
    lines = ["## What the field-error reading buys", "",
             "The added reading is the RMSE of eq. 5's pooled mean against the field over every valid point "
             "(not the paper's metric). Each cell: its 95% CI's width over the quantile-RMSE twin's at the "
             "same point (below 1: the field reading is the sharper); n/a where the twin's CI has zero width, "
             "and the median is over the points where it has not.",
             "", "| Estimand (quantile RMSE) | " + " | ".join(f"`{p}`" for p in points)
             + " | median over the points | points |", "|:---|" + "---:|" * (len(points) + 2)]
    for base, ratio in twins.items():
        cells = [format_number(ratio.get(p, math.nan), ".2f") for p in points]
        lines.append(f"| {base} | " + " | ".join(cells) + f" | {format_number(ratio.median(), '.2f')} "
                     f"| {int(ratio.notna().sum())} |")
    return lines + [""]


def _counted(n: int, noun: str) -> str:
    """``n`` and the noun, plural unless n is 1: "1 study point", "18 study points"."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _listed(names: list) -> str:
    """`` (a, b)`` after a count, or nothing when the list is empty."""
    return f" ({', '.join(names)})" if names else ""


def _conclusion(claims: pd.DataFrame, matched: list) -> list[str]:
    """Plain-language summary from the verdicts' bearing on the claims alone."""
    always, never, mixed = [], [], []
    for claim, rows in claims.groupby("claim", sort=False):
        evaluated = _judged(rows)
        supports = evaluated["bearing"] == cl.SUPPORTS
        if evaluated.empty:
            continue
        (always if supports.all() else never if not supports.any() else mixed).append((claim, evaluated))
    n_points = claims["point"].nunique()
    lines = [f"Over {_counted(n_points, 'study point')}: "
             f"{_counted(len(always), 'estimand')} supported at every point where judged, "
             f"{len(mixed)} at some points only and {len(never)} nowhere."]
    if always:
        lines.append(f"Robust: {', '.join(c for c, _ in always)}.")
    for claim, rows in mixed:
        parts = [f"{word} at {_names(points)}" for word, bearing in
                 (("supported", cl.SUPPORTS), ("contradicted", cl.CONTRADICTS), ("undecided", cl.UNDECIDED))
                 if (points := _points_with(rows, [bearing], "bearing"))]
        lines.append(f"`{claim}` is {', '.join(parts[:-1])} and {parts[-1]}.")
    if never:
        lines.append(f"Not supported anywhere: {', '.join(c for c, _ in never)}.")
    sized = claims[claims["paper_value"].notna() & ~claims["verdict"].isin(cl.UNJUDGED)]
    n_reproduced = int(sized["verdict"].eq(cl.REPRODUCED).sum())
    n_direction = int(sized["verdict"].eq(cl.DIRECTION_HOLDS).sum())
    lines.append(f"Of the {len(sized)} evaluable (point, estimand) pairs where the paper gives an effect size, "
                 f"{n_reproduced} reproduce it (the paper's value is inside the CI) and {n_direction} more "
                 "hold in direction only.")
    for env in matched:
        rows = _judged(claims[claims["point"] == env["point"]])
        holding = rows.loc[rows["bearing"] == cl.SUPPORTS, "claim"].tolist()
        failing = rows.loc[rows["bearing"] == cl.CONTRADICTS, "claim"].tolist()
        lines.append(f"In the {env['kind']} environment (`{env['point']}`) {len(holding)} of {len(rows)} judged "
                     f"estimands are supported{_listed(holding)} and {len(failing)} are "
                     f"contradicted{_listed(failing)}.")
    return ["## Conclusion", "", " ".join(lines), ""]


def _by_reading(claims: pd.DataFrame, readings: dict) -> list[str]:
    """Estimand by estimand, where it is supported under each model reading (``readings``:
    {point: label}, points of one label pooled) and each RMSE reading (the claim ids' suffixes)."""
    labels = list(dict.fromkeys(readings[p] for p in claims["point"].unique()))
    lines = ["## Where each claim holds, by model reading and RMSE reading", "",
             "Each cell: the number of points of that GP reading where the estimand is supported (it holds, "
             "or is negligible for a \"does not worsen\" claim), of those where it is judged. An id without "
             "a suffix is Table I's reading (median of the paired changes); `_mean`, the text's (change of the "
             "mean RMSE); `_field` and `_field_mean`, the same two statistics of the added field RMSE.", "",
             "| Claim | RMSE reading | " + " | ".join(labels) + " |",
             "|:---|:---|" + "---:|" * len(labels)]
    sentences = []
    for claim, rows in claims.groupby("claim", sort=False):
        judged = _judged(rows).assign(label=lambda f: f["point"].map(readings))
        cells, where = [], {"at every judged point under": [], "at some points under": [], "nowhere under": []}
        for label in labels:
            group = judged[judged["label"] == label]
            n_hold = int(group["bearing"].eq(cl.SUPPORTS).sum())
            cells.append(f"{n_hold}/{len(group)}" if len(group) else "–")
            if len(group):
                key = ("at every judged point under" if n_hold == len(group)
                       else "nowhere under" if n_hold == 0 else "at some points under")
                where[key].append(label)
        reading = rows["reading"].iloc[0] if isinstance(rows["reading"].iloc[0], str) else ""
        lines.append(f"| {claim} | {reading or '–'} | " + " | ".join(cells) + " |")
        said = [f"{key} {', '.join(f'*{label}*' for label in found)}" for key, found in where.items() if found]
        if reading and said:
            sentences.append(f"- `{claim}` ({reading} reading): supported " + "; ".join(said) + ".")
    return lines + ["", *sentences, ""]


# {kind of estimand: (what the report calls them, where the other kind's changes are listed)}
SECOND_STAGE_KINDS = {"claim": ("claims' estimands", "the equal-load comparisons' are in `environments.md`"),
                      "frontier": ("equal-load comparisons", "the claims' are in `study.md`")}


def second_stage_lines(plan: dict, changed: list[dict], kind: str) -> list[str]:
    """The second stage in words: its rule, the seeds per point, the estimands beyond the cap
    and the ``changed`` verdicts (``second_stage.changed_verdicts``) of estimands of ``kind``."""
    lines = ["## Second stage of seeds", "",
             f"Rule, fixed before the second stage ran (docs/interpretations.md, \"Second stage of seeds\"): "
             f"{plan['rule']}, from the first stage's {plan['first_stage_seeds']} seeds, at most "
             f"{plan['cap']} per point. It reads the first stage's CI widths only"
             + ("; an equal-load comparison's is its paired CI's." if plan.get("frontier_widths") == "paired" else "."), "",
             "| Point | Seeds | Of them for its frontier |", "|:---|---:|---:|"]
    lines += [f"| `{p}` | {n} | {plan['frontier'].get(p, '')} |" for p, n in plan["points"].items()]
    kept = plan.get("kept", {})
    if any(kept.values()):
        said = [f"`{p}` {plan['points'][p]} (the rule: {n} for the point"
                + (f", {kept['frontier'][p]} for its frontier)" if p in kept.get("frontier", {}) else ")")
                for p, n in kept.get("points", {}).items()]
        said += [f"`{p}`'s frontier {plan['frontier'][p]} (the rule: {n})"
                 for p, n in kept.get("frontier", {}).items() if p not in kept.get("points", {})]
        lines += ["", "These keep the seeds an earlier plan ran where this rule asks for fewer, since seeds whose "
                  "results are known are not dropped: " + "; ".join(said) + "."]
    if plan.get("selected_points"):
        lines += ["", f"The second stage ran at these points only (`msgutil plan-seeds --points`); every other "
                  f"point keeps its {plan['first_stage_seeds']} first-stage seeds."]
        if plan.get("pending"):
            lines += ["", "Still pending (the whole plan gives them more seeds, not yet run): "
                      + ", ".join(f"`{p}` ({n})" for p, n in plan["pending"].items()) + "."]
    beyond = [e for e in plan["estimands"] if e["kind"] == kind and not e["within_cap"]]
    of, other = SECOND_STAGE_KINDS[kind]
    lines += ["", f"{len(beyond)} of the {of} would need more than {plan['cap']} seeds: the second stage "
              "does not aim at them." if beyond else f"None of the {of} would need more than {plan['cap']} seeds.",
              ""]
    mine = [c for c in changed if c["kind"] == kind]
    if mine:
        lines += [f"Verdicts of the {of} that changed between the stages:", ""]
        lines += [f"- `{c['point']}` `{c['estimand']}`: {c['first_stage']} → **{c['now']}**" for c in mine]
    else:
        lines += [f"No verdict of the {of} changed between the stages."]
    return lines + ["", f"These are the {of}; {other}.", ""]


def study_markdown(claims: pd.DataFrame, tables_ci: dict, matched: list, reported: dict, readings: dict,
                   second_stage: list[str] = ()) -> str:
    """results/study.md as Markdown (ends in a newline).

    ``matched``: the matched environments' summaries (``{"point", "kind", ...}``, possibly
    none); ``readings``: {point: its GP model reading's label}; ``second_stage``: the lines
    of ``second_stage_lines`` when a second stage ran.
    """
    points = list(claims["point"].unique())
    lines = [
        "# When do the paper's claims hold?",
        "",
        f"Study points: {_names(points)}. Each claim of the paper is split into single estimands, "
        "each estimated with a 95% cluster-bootstrap CI over seeds (the seed is the unit of "
        "replication) and a one-sided p in the paper's direction, Holm-adjusted over the claims of a "
        "point (the paper's error metric and the added field-error reading are two families).",
        "",
        "![Claims map](figures/claims_map.png)",
        "",
    ]
    lines += _summary(claims)
    lines += ["## Verdicts", ""]
    lines += [f"- **{level}**: {rule};" for level, rule in LEVEL_RULES.items()]
    lines += ["", "The direction-only rules of the replication report are kept as a secondary column.", ""]
    lines += _margins(claims) + _mapping(claims) + _sensitivity(claims) + _seeds_table(claims)
    lines += _width_ratios(claims) + list(second_stage)
    lines += ["## Claims by condition", ""]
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
