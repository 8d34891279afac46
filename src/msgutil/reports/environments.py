"""The environments report (results/environments.md): per environment, its claims and its
load-accuracy frontier next to each other."""

from __future__ import annotations

import math
from collections import Counter

import pandas as pd

from msgutil.stats import controls, frontier as fr, margins
from msgutil.stats.analysis import DISPLAY_NAMES, format_number
from msgutil.reports.replication import table_ci_section

READING_LABELS = {  # the short column headings of the verdict and common-load tables
    "rmse_change_pct": "Median RMSE change",
    "rmse_mean_change_pct": "Mean RMSE change",
    "field_rmse_change_pct": "Median field-RMSE change (added)",
    "field_rmse_mean_change_pct": "Mean field-RMSE change (added)",
}


def _claims_table(rows: pd.DataFrame, interval: str = "95% CI") -> list[str]:
    """One point's claims as a Markdown table: paper value, estimate [interval], verdict, what it
    says of the claim, and the seeds that would decide an undecided one."""
    lines = [f"| Claim | Paper | Estimate [{interval}] | p (Holm) | Verdict | Claim is | Seeds to decide |",
             "|:---|---:|---:|---:|:---|:---|---:|"]
    for r in rows.itertuples(index=False):
        estimate = "n/a" if math.isnan(r.estimate) else f"{r.estimate:.4g} [{r.ci_low:.4g}, {r.ci_high:.4g}]"
        seeds = "" if math.isnan(r.seeds_needed) else margins.reach_text(r.seeds_needed)
        lines.append(f"| {r.claim} | {format_number(r.paper_value, '.4g')} | {estimate} | "
                     f"{format_number(r.p_holm, '.3g')} | **{r.verdict}** | {r.bearing} | {seeds} |")
    return lines


def _interval(row, columns) -> str:
    value, low, high = (getattr(row, c) for c in columns)
    return f"{value:.3g} [{low:.3g}, {high:.3g}]"


def _frontier_table(table: pd.DataFrame) -> list[str]:
    """The frontier's rows as a Markdown table: the setting (percentile, T, probability of
    sending at distance's atom), load, its part of infinite utility, and the error under
    every RMSE reading, each with its CI."""
    lines = ["| Method | Percentile | T | Sent at U = T | Attempted [95% CI] | Of infinite utility "
             "| Median RMSE change % [95% CI] | Mean RMSE change % [95% CI] "
             "| Median field-RMSE change % [95% CI] | Mean field-RMSE change % [95% CI] |",
             "|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in table.itertuples(index=False):
        pct = "" if math.isnan(r.percentile) else f"{r.percentile:g}"
        atom = "" if math.isnan(r.send_at_atom) else f"{r.send_at_atom:g}"
        infinite = "" if math.isnan(r.attempted_infinite_mean) else f"{r.attempted_infinite_mean:.1f}"
        errors = " | ".join(_interval(r, fr.ERROR_COLUMNS[reading]) for reading in fr.ERROR_COLUMNS)
        lines.append(
            f"| {r.method} | {pct} | {format_number(r.threshold, '.3g')} | {atom} | "
            f"{r.attempted_mean:.1f} [{r.attempted_ci_low:.1f}, {r.attempted_ci_high:.1f}] | {infinite} | {errors} |"
        )
    return lines


MIN_COMMON_LOADS = 5  # common loads below the all-send end a pair should have (its comparison rests on them)


FLOOR_REASONS = {  # why a utility returns inf (the messages its floor is made of)
    "action": "the teammate holds no data, or its greedy next move changes with the message, eq. 8",
    "reward": "the teammate holds no data",
}


def _floors(table: pd.DataFrame) -> list[str]:
    """One line per utility method: the lowest load its sweep reaches and why it goes no lower."""
    lines = []
    for method in controls.utility_methods(table):
        curve = table[(table["method"] == method) & table["percentile"].notna()]
        low = curve.loc[curve["attempted_mean"].idxmin()]
        infinite = low["attempted_infinite_mean"]
        if math.isnan(infinite):
            why = ""
        elif infinite == 0:
            why = "; none of them has infinite utility, so a higher threshold would go lower still"
        else:
            why = (f"; {infinite:.1f} of them are messages of infinite utility, which the paper's rule always "
                   f"sends ({FLOOR_REASONS.get(method, 'the method returned inf')})")
        lines.append(f"- {DISPLAY_NAMES.get(method, method)}: lowest load {low['attempted_mean']:.1f} attempted "
                     f"transmissions, at percentile {low['percentile']:g} (T = {low['threshold']:.3g}){why}.")
    return lines


def _few_common_loads(found: pd.DataFrame) -> list[str]:
    """The (utility, control) pairs with fewer than MIN_COMMON_LOADS common loads, and why."""
    first = found.drop_duplicates(["method", "control"])
    few = first[first["n_loads"] < MIN_COMMON_LOADS]
    if few.empty:
        return [f"Every pair has at least {MIN_COMMON_LOADS} common loads below the all-send end."]
    return [f"Fewer than {MIN_COMMON_LOADS} common loads below the all-send end (a comparison rests on "
            "the control's loads inside the utility's load range, the all-send end left out):"] + [
        f"- {DISPLAY_NAMES.get(r.method, r.method)} against {DISPLAY_NAMES.get(r.control, r.control)}: "
        f"{int(r.n_loads)}" + ("" if r.n_loads == 0 else f", at {r.load_from:.1f} to {r.load_to:.1f}") + "."
        for r in few.itertuples()]


def _common_loads_table(found: pd.DataFrame) -> list[str]:
    """Per (utility, control) pair: its common loads and the statement under each RMSE reading."""
    errors = list(dict.fromkeys(found["error"]))
    lines = ["| Utility | Control | Common loads | Load range | " + " | ".join(
        READING_LABELS.get(e, e) for e in errors) + " |",
        "|:---|:---|---:|:---|" + ":---|" * len(errors)]
    for (method, control), rows in found.groupby(["method", "control"], sort=False):
        by_error = rows.set_index("error")
        first = by_error.loc[errors[0]]
        span = "" if first["n_loads"] == 0 else f"{first['load_from']:.1f} to {first['load_to']:.1f}"
        statements = [by_error.loc[e, "statement"] for e in errors]
        lines.append(f"| {DISPLAY_NAMES.get(method, method)} | {DISPLAY_NAMES.get(control, control)} | "
                     f"{int(first['n_loads'])} | {span} | " + " | ".join(statements) + " |")
    return lines


CONTROLS_INTRO = (
    "Distance-only (u = 1: send when teammates are believed near) and Random (send with probability p) "
    "are controls, not in the paper. Distance-only's utility has an atom at U = 1/2, where every teammate "
    "is believed at or beyond r (eq. 13), and is never below it; between T at the atom (every message "
    "sent) and just above it, its curve is filled by sending at U = T with a probability s (column "
    "\"Sent at U = T\"), a device of the frontier only. Equal load: the utility method's error and CI are interpolated "
    "linearly in load at each control point inside the utility method's load range "
    "(docs/interpretations.md, \"Controls\"). At each such load the gap is every difference both "
    "95% CIs allow; *equivalent within ±δ* means every gap lies within the margin ±δ "
    "(`statistics.margins.rmse_pct`), *better* / *worse* that the CIs are apart at some load with the "
    "utility's error lower / higher and nowhere the other way, *undecided* that the CIs overlap at every "
    "load (*mixed*: better at some loads and worse at others, also undecided).\n"
)


CLAIMS_INTRO = ("Claims (no paper value; estimate: distance-only's error minus the method's at equal load, pp; "
                "its interval: the same mean of the CI gaps, not a 95% CI):")


COUNTED_ORDER = (controls.BETTER, controls.WORSE, controls.EQUIVALENT, controls.MIXED, controls.UNDECIDED,
                 controls.NO_COMMON_LOAD)
COUNTED = {controls.NO_COMMON_LOAD: "with no common load"}  # a statement as the summary counts it


def control_summary(environments: dict) -> list[str]:
    """One line per environment with a frontier: how many utility x control x reading
    comparisons fall under each statement (``controls.compare``; "undecided" counted
    apart from those with no common load), naming those that are decided other than equivalent."""
    lines = []
    for title, env in environments.items():
        if env["frontier"] is None:
            continue
        found = env["comparisons"]
        counts = found["statement"].value_counts()
        said = ", ".join(f"{counts[s]} {COUNTED.get(s, s)}" for s in COUNTED_ORDER if s in counts)
        told = [f"{DISPLAY_NAMES.get(r.method, r.method)} against "
                f"{DISPLAY_NAMES.get(r.control, r.control)} {r.statement} ({controls.READINGS[r.error]})"
                for r in found.itertuples()
                if r.statement not in (controls.UNDECIDED, controls.EQUIVALENT, controls.NO_COMMON_LOAD)]
        lines.append(f"- {title}: " + (f"of {len(found)} comparisons, {said}" if said else "no comparisons")
                     + (f"; {'; '.join(told)}." if told else "."))
    return lines


SUMMARY_CLAIMS = {
    "never_rmse_mean": "Never: mean-RMSE change %",
    "action_load": "Action: load cut %",
    "action_rmse_mean": "Action: mean-RMSE change %",
}


def _summary_table(environments: dict) -> list[str]:
    """One row per environment: the estimates and CIs of ``SUMMARY_CLAIMS``, each with its verdict."""
    lines = ["| Environment | " + " | ".join(SUMMARY_CLAIMS.values()) + " |",
             "|:---|" + "---:|" * len(SUMMARY_CLAIMS)]
    for title, env in environments.items():
        by_claim = env["claims"].set_index("claim")
        cells = []
        for claim in SUMMARY_CLAIMS:
            r = by_claim.loc[claim] if claim in by_claim.index else None
            cells.append("n/a" if r is None or math.isnan(r["estimate"]) else
                         f"{r['estimate']:.3g} [{r['ci_low']:.3g}, {r['ci_high']:.3g}] ({r['verdict']})")
        lines.append(f"| {title} (`{env['point']}`) | " + " | ".join(cells) + " |")
    return lines


def _costliest_silence(environments: dict) -> tuple[str, dict] | None:
    """The environment with a frontier where withholding every message costs most (Never's
    mean-RMSE change), or None when no environment has a frontier."""
    def never_cost(env):
        rows = env["claims"].loc[env["claims"]["claim"] == "never_rmse_mean", "estimate"]
        return -math.inf if rows.empty or math.isnan(rows.iloc[0]) else rows.iloc[0]
    with_frontier = [(title, env) for title, env in environments.items() if env["frontier"] is not None]
    return max(with_frontier, key=lambda item: never_cost(item[1]), default=None)


VERDICT_WORDS = {controls.MIXED: "undecided (mixed)"}  # a statement as the verdict tables say it, else itself


def _verdict_word(row) -> str:
    """A comparison's statement as the verdict tables say it, with the seeds an undecided one needs."""
    if row.statement == controls.EQUIVALENT:
        return f"equivalent within ±{row.margin:g} pp"
    word, seeds = VERDICT_WORDS.get(row.statement, row.statement), row.seeds_needed
    if math.isnan(seeds):
        return word
    if math.isinf(seeds):
        return f"{word}, no number of seeds decides it"
    reach = ", out of reach" if seeds > margins.SEEDS_OUT_OF_REACH else ""
    return f"{word} ({seeds:,.0f} seeds{reach})"


def frontier_verdicts(environments: dict, control: str) -> list[str]:
    """A Markdown table: each environment with a frontier x utility method, the verdict of the
    utility against ``control`` at equal load under every RMSE reading."""
    found = [(env["point"], env["comparisons"]) for env in environments.values() if env["frontier"] is not None]
    errors = list(dict.fromkeys(e for _, f in found for e in f["error"]))
    lines = ["| Point | Utility | " + " | ".join(READING_LABELS.get(e, e) for e in errors) + " |",
             "|:---|:---|" + ":---|" * len(errors)]
    for point, comparisons in found:
        rows = comparisons[comparisons["control"] == control]
        for method, by_method in rows.groupby("method", sort=False):
            by_error = {r.error: r for r in by_method.itertuples()}
            lines.append(f"| `{point}` | {DISPLAY_NAMES.get(method, method)} | "
                         + " | ".join(_verdict_word(by_error[e]) if e in by_error else "" for e in errors) + " |")
    return lines


def _paired_summary(paired_found: dict) -> list[str]:
    """Per frontier point with published per-seed data: the paired rule's verdicts beside the
    overlap rule's open count, and where a curve is below Always."""
    from msgutil.reports import paired as paired_report  # noqa: PLC0415 - it imports this module

    lines = ["The same comparisons by the paired rule (both curves on the same resampled seeds; the "
             "[paired report](paired.md) gives each), at the frontier points whose per-seed data is published:", ""]
    for point, (found, below) in paired_found.items():
        lines.append(f"- `{point}`: {paired_report.open_counts(found)} "
                     f"{paired_report.below_always_sentence(point, below)}")
    return lines + [""]


def _summary(environments: dict, paired_found: dict) -> list[str]:
    """The report's one screen: the environments' key estimates, the equal-load comparisons
    (paired where the per-seed data is published), and the frontier of the environment where
    communication matters most."""
    lines = ["## In one screen", "",
             "How much communication matters in each environment, and what Action buys (95% CIs over "
             "seeds, verdicts as in `study.md`):", "", *_summary_table(environments), ""]
    compared = control_summary(environments)
    if compared:
        lines += ["Does a utility beat the controls at equal load? Each utility method against each control "
                  "and RMSE reading on the frontier (the sections below give each comparison):", "",
                  *compared, ""]
        for control in controls.CONTROLS:
            lines += [f"The verdicts against {DISPLAY_NAMES.get(control, control)} at equal load (better / "
                      "worse: the 95% CIs are apart with the utility's error lower / higher; equivalent: every "
                      "difference both CIs allow lies within ±δ; undecided: neither, with the seeds that would "
                      "decide it):", "", *frontier_verdicts(environments, control), ""]
    if paired_found:
        lines += _paired_summary(paired_found)
    costliest = _costliest_silence(environments)
    if costliest is not None and costliest[1].get("figure"):
        title, env = costliest
        lines += [f"The frontier where withholding every message costs most, {title} (`{env['point']}`): "
                  "each method's mean load against its RMSE change vs Always as its threshold is swept, "
                  "the controls beside them.", "", f"![Load-accuracy frontier at `{env['point']}`]({env['figure']})",
                  ""]
    return lines


def _seeds_text(environments: dict) -> str:
    """'30' when every environment's claims have 30 seeds, else '30 (`team_matched` 126, ...)'."""
    seeds = {env["point"]: int(env["claims"]["n_seeds"].max()) for env in environments.values()}
    common = Counter(seeds.values()).most_common(1)[0][0]
    others = [f"`{p}` {n}" for p, n in seeds.items() if n != common]
    return f"{common} ({', '.join(others)})" if others else f"{common}"


def environments_markdown(environments: dict, reported: dict, max_load: float, second_stage: list[str] = (),
                          paired_found: dict | None = None) -> str:
    """results/environments.md: a section per environment (the synthetic default and the real
    scenes) with Table I and its CIs beside the paper's, every claim's verdict and, where one
    was run, the load-accuracy frontier and which method dominates where.

    ``environments``: {title: {"point": name, "table_ci": inference.table_one_ci output,
    "claims": that point's claims.csv frame, "frontier", "comparisons" and "frontier_claims":
    its frontier table, ``controls.comparisons`` and ``controls.frontier_claims`` frames, or None,
    and "figure": the frontier figure's path relative to the report, or None}};
    ``second_stage``: the lines of ``study.second_stage_lines`` when a second stage ran;
    ``paired_found``: {point: (frontier_paired, frontier_below_always frames)} of the frontier
    points whose per-seed data is published.
    """
    lines = [
        "# The replication in each environment",
        "",
        "The synthetic default scene, the synthetic scene and GP length scale matched to the "
        "paper's Always and Never rows (`team_matched`) and the default scene with the GP length scale "
        "held at 40 m (`gp_l40`), beside the real AVIRIS Jasper Ridge scene, whole and as its reservoir "
        f"alone (study points with {_seeds_text(environments)} seeds; verdicts as in `study.md`).",
        "",
    ]
    lines += _summary(environments, paired_found or {}) + list(second_stage)
    for title, env in environments.items():
        lines += [f"## {title} (`{env['point']}`)", ""]
        lines += [table_ci_section(env["table_ci"], reported, f"{title}: Table I with 95% CIs", level=3)]
        lines += [f"### {title}: claims", ""] + _claims_table(env["claims"]) + [""]
        if env["frontier"] is not None:
            lines += [f"### {title}: load-accuracy frontier", ""]
            if env.get("figure"):
                lines += [f"![Load-accuracy frontier at `{env['point']}`]({env['figure']})", ""]
            lines += [fr.dominance_text(env["frontier"], max_load)]
            lines += [f"How low each utility's curve goes (its sweep ends at its largest finite calibration "
                      "utility):", "", *_floors(env["frontier"]), ""]
            lines += [f"### {title}: the utilities against the controls (equal load)", "", CONTROLS_INTRO,
                      *_common_loads_table(env["comparisons"]), "", *_few_common_loads(env["comparisons"]), "",
                      controls.control_text(env["comparisons"], max_load)]
            found = env["frontier_claims"]
            if not found.empty:
                lines += [CLAIMS_INTRO, ""]
                lines += _claims_table(found, "mean CI gaps") + [""]
            lines += _frontier_table(env["frontier"]) + [""]
    return "\n".join(lines).rstrip("\n") + "\n"
