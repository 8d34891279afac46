"""The README's findings, written from the committed results so that no number is copied by hand.

``findings_markdown`` turns the study's claims (results/study/claims.csv, one row per point x
claim), the default Table I (results/tables/comms.csv), the handshake test, the paper's
numbers (paper/reported.yaml), the frontier comparisons ({point: frontier_comparisons.csv}) and,
where they are committed, the paired ones (frontier_paired.csv, frontier_below_always.csv) into
Markdown. A document holds such generated blocks between named markers (``start``,
``end``); ``replace_block`` rewrites one (``msgutil findings``; docs/results.md's blocks come
from ``msgutil.reports.results_doc``).
"""

from __future__ import annotations

import re

import pandas as pd

from msgutil.reports import paired as paired_report

PAPER_READINGS = ("median", "mean")  # Table I's reading and the mean reading (claims.csv's ``reading``)


def start(name: str) -> str:
    """The marker that opens the generated block ``name``."""
    return f"<!-- {name}: written by `msgutil findings` from the committed results; do not edit by hand -->"


def end(name: str) -> str:
    """The marker that closes the generated block ``name``."""
    return f"<!-- /{name} -->"


def paper_metric(claims: pd.DataFrame) -> pd.DataFrame:
    """The judged claims on the paper's quantile RMSE (no field reading), matched ones left out."""
    rows = claims[claims["reading"].isna() | claims["reading"].isin(PAPER_READINGS)]
    return rows[rows["verdict"] != "matched by construction"]


def _pct(x: float) -> str:
    """A percentage as the findings print it: 3 significant digits, no trailing zeros."""
    return f"{x:.3g}"


def _range(values: pd.Series) -> str:
    return f"{values.min():,.0f} to {values.max():,.0f}"


def _claim(claims: pd.DataFrame, claim: str) -> pd.DataFrame:
    return claims[claims["claim"] == claim]


def _count(rows: pd.DataFrame, column: str, value: str) -> int:
    return int((rows[column] == value).sum())


def _names(rows: pd.DataFrame) -> str:
    """'at `a`, `b`' for the rows' points, 'nowhere' without any."""
    return "at " + ", ".join(f"`{p}`" for p in rows["point"]) if len(rows) else "nowhere"


def _verdicts(claims: pd.DataFrame) -> str:
    margin = {c: _claim(claims, c)["margin"].iloc[0] for c in ("action_rmse", "action_load")}
    paper = paper_metric(claims)
    undecided = _count(paper, "verdict", "inconclusive")
    return (
        f"Each claim is judged at {claims['point'].nunique()} study points by its 95% confidence interval "
        "(CI) over seeds: *reproduced* (it holds the paper's value), *direction holds*, *negligible* "
        f"(within ±δ: {margin['action_rmse']:g} percentage points, pp, of RMSE change, "
        f"{margin['action_load']:g} pp of load), *contradicted* or *inconclusive*. RMSE changes are read as "
        "Table I does (the median of the seeds' paired changes against Always) and as the change of the "
        f"mean RMSE (*the mean reading*). Of the {len(paper)} verdicts under these readings, {undecided} "
        f"({100 * undecided / len(paper):.1f}%) are inconclusive, each with the seeds that would decide it.")


def _table_one(table: pd.DataFrame, reported: dict) -> str:
    rows, paper = table.set_index("method"), reported["table_one"]
    always, action, never = rows.loc["Always"], rows.loc["Action"], rows.loc["Never"]
    return (
        f"**Table I at the paper's 5 seeds.** Always delivers {always['successful_mean']:.1f} of its "
        f"{always['attempted_mean']:.0f} messages (paper {paper['Always']['successful_mean']:g}). Action "
        f"attempts {action['attempted_mean']:.1f}, a median cut of {_pct(action['attempted_median_decrease_pct'])}% "
        f"(paper {paper['Action']['attempted_median_decrease_pct']:g}%). Never's median RMSE rises "
        f"{_pct(never['rmse_median_increase_pct'])}% (paper {paper['Never']['rmse_median_increase_pct']:g}%).")


def _action(claims: pd.DataFrame) -> str:
    median, mean = _claim(claims, "action_rmse"), _claim(claims, "action_rmse_mean")
    zero = int(((median["estimate"] == 0) & (median["ci_low"] == 0) & (median["ci_high"] == 0)).sum())
    open_ = mean[mean["verdict"] == "inconclusive"]
    load = _claim(claims, "action_load")
    paper_cut = load["paper_value"].iloc[0]
    held = load[load["verdict"] == "direction holds"]
    above = held[held["estimate"] > paper_cut]
    return (
        f"**Action does not worsen the error: supported.** Its median RMSE change is 0 [0, 0] at {zero} of "
        f"{len(median)} points; its mean-RMSE change is negligible at {_count(mean, 'verdict', 'negligible')} "
        f"and inconclusive at {len(open_)} ({_range(open_['seeds_needed'])} seeds would decide).\n\n"
        f"**Action cuts the load by about {paper_cut:g}%: contradicted** (reproduced at "
        f"{_count(load, 'verdict', 'reproduced')} points). The cut is real at {len(held)} "
        f"({_pct(held['estimate'].min())} to {_pct(held['estimate'].max())}%; above {paper_cut:g}% only "
        f"{_names(above)}), negligible at {_count(load, 'verdict', 'negligible')}, inconclusive "
        f"{_names(load[load['verdict'] == 'inconclusive'])}.")


def _never(claims: pd.DataFrame, length_scale_m: float) -> str:
    largest, largest_mean = _claim(claims, "never_rmse_largest"), _claim(claims, "never_rmse_largest_mean")
    reward = _claim(claims, "reward_tradeoff_load")
    at = claims.set_index(["point", "claim"])

    def ci(point):
        r = at.loc[(point, "never_rmse")]
        return f"+{r['estimate']:.2g}% [{r['ci_low']:.2g}, {r['ci_high']:.2g}]"
    return (
        f"**Reward cuts the load most: contradicted** at {_count(reward, 'verdict', 'contradicted')} points. "
        f"**Never has the largest error increase: supported** at {_count(largest, 'bearing', 'supports')} "
        f"(inconclusive at {_count(largest, 'verdict', 'inconclusive')}; "
        f"{_count(largest_mean, 'bearing', 'supports')} under the mean reading). Its size follows the GP's "
        f"length scale ℓ: {ci('default')} at the default's fitted ℓ = {length_scale_m:.2f} m, {ci('gp_l40')} "
        f"with ℓ held at 40 m ({at.loc[('gp_l40', 'never_rmse'), 'n_seeds']:.0f} seeds; the paper's value "
        "reproduced).")


def _handshake(claims: pd.DataFrame, wilcoxon: dict) -> str:
    rows = _claim(claims, "handshake")
    open_ = rows[rows["verdict"] == "inconclusive"]
    lowers = rows[rows["bearing"] == "supports"]
    where = "".join(
        f", lowers it at `{r['point']}` by {-r['estimate']:.2g} [{-r['ci_high']:.2g}, {-r['ci_low']:.2g}] "
        f"({r['n_seeds']:.0f} seeds; Holm-adjusted p = {r['p_holm']:.2g})" for _, r in lowers.iterrows())
    headline = f"only {_names(lowers)}" if len(lowers) else "contradicted"
    return (
        f"**The oracle handshake lowers the error: {headline}.** Its RMSE change lies within "
        f"±{rows['margin'].iloc[0]:g} (field units) at {_count(rows, 'verdict', 'negligible')} points{where} "
        f"and is inconclusive at {len(open_)} ({int((open_['seeds_needed'] > 1000).sum())} of them would need "
        f"more than 1,000 seeds). The paper's own Wilcoxon test at 5 seeds gives p = "
        f"{wilcoxon['wilcox']['p']:.2g}.")


def _controls(comparisons: dict[str, pd.DataFrame]) -> str:
    found = pd.concat([f.assign(point=p) for p, f in comparisons.items()], ignore_index=True)
    counts = found.groupby(["control", "statement"]).size()

    def said(control):
        c = counts.get(control, pd.Series(dtype=int))
        return ", ".join(f"{n} {s}" for s, n in c.items())
    seeds = {p: int(f["n_seeds"].iloc[0]) for p, f in comparisons.items()}
    more = [f"`{p}` {n}" for p, n in seeds.items() if n > min(seeds.values())]
    return (
        "**Does a utility beat a cheap rule at the same load?** Against distance-only (send when teammates "
        f"are believed near) and random sending, at {len(comparisons)} frontier points (seeds: "
        f"{', '.join(more)}, elsewhere {min(seeds.values())}), overlapping CIs give {said('distance')} against "
        f"distance-only and {said('random')} against random.")


def _paired(paired_found: dict[str, tuple[pd.DataFrame, pd.DataFrame]], n_points: int) -> str:
    found = pd.concat([f for f, _ in paired_found.values()], ignore_index=True)
    compared = found[found["n_loads"] > 0]
    verdicts = compared["verdict"].value_counts()
    said = ", ".join(f"{int(verdicts[v])} {v}" for v in paired_report.VERDICTS if v in verdicts)
    before = int(compared["overlap_statement"].isin(paired_report.OVERLAP_OPEN).sum())
    below = {p: b for p, (_, b) in paired_found.items() if b["below"].astype(bool).any()}
    below_text = (" ".join(paired_report.below_always_sentence(p, b) for p, b in below.items()) if below else
                  "No curve point is decided below Always.")
    rest = n_points - len(paired_found)
    return (
        " Paired on the same seeds ([the rule](docs/interpretations.md#paired-comparisons-at-equal-load)), at "
        f"the points with published per-seed data ({', '.join(f'`{p}`' for p in paired_found)}"
        + (f"; {rest} not yet" if rest else "")
        + f") the {len(compared)} comparisons are {said} (the overlap rule leaves {before} open). "
        f"{below_text} ([paired report](results/paired.md))")


def findings_markdown(claims: pd.DataFrame, table: pd.DataFrame, wilcoxon: dict, reported: dict,
                      comparisons: dict[str, pd.DataFrame], length_scale_m: float,
                      paired_found: dict[str, tuple[pd.DataFrame, pd.DataFrame]] | None = None) -> str:
    """The findings (Markdown paragraphs) from the study's claims, Table I, the handshake test,
    the paper's numbers, {frontier point: comparisons}, the default fitted GP length scale and
    {frontier point: (frontier_paired, frontier_below_always frames)} where they are committed."""
    parts = [_verdicts(claims), _table_one(table, reported), _action(claims), _never(claims, length_scale_m),
             _handshake(claims, wilcoxon),
             _controls(comparisons) + (_paired(paired_found, len(comparisons)) if paired_found else "")]
    return "\n\n".join(parts) + "\n"


def _pattern(name: str) -> re.Pattern:
    return re.compile(re.escape(start(name)) + r"\n(.*?)" + re.escape(end(name)), re.S)


def replace_block(text: str, name: str, block: str) -> str:
    """``text`` with the generated block ``name`` replaced by ``block``; ValueError when its
    markers are missing."""
    if not _pattern(name).search(text):
        raise ValueError(f"the markers {start(name)!r} ... {end(name)!r} are missing")
    return _pattern(name).sub(lambda _: f"{start(name)}\n{block}{end(name)}", text, count=1)


def block_of(text: str, name: str) -> str:
    """The generated block ``name`` of ``text`` ('' without its markers)."""
    found = _pattern(name).search(text)
    return found.group(1) if found else ""
