"""Aggregate simulated cells into the paper's Table I, the handshake test and time series.

Inputs are the simulator's frames:

- ``cells``: one row per simulated cell with columns ``method, quantile_set, seed,
  handshake, threshold, attempted, successful, rmse, field_rmse``.
- ``steps``: one row per (cell, global planning step) with the cell keys
  ``method, quantile_set, seed, handshake`` plus ``step, robot, row, col, utility,
  sent, attempted, successful``.

Percent changes compare a method's cell with Always's cell of the same
(quantile_set, seed), both without handshake (docs/interpretations.md, "Table I"). A change
against an Always value of 0 is undefined (NaN) and every median skips NaN, so
such pairs are excluded from the medians.
"""

from __future__ import annotations

import json
import math
import warnings

import numpy as np
import pandas as pd

from msgutil.experiment.cells import CELL_KEYS
from msgutil.files import atomic_path, write_text
from msgutil.numerics import commit, paired_difference
from msgutil.sim.controls import random_probability
from msgutil.sim.utility import UTILITIES

METHODS = tuple(UTILITIES)  # registry order: action, always, ego_reward, never, reward
DISPLAY_NAMES = {
    "action": "Action",
    "always": "Always",
    "ego_reward": "Ego-reward",
    "never": "Never",
    "reward": "Reward",
    "distance": "Distance-only",
    "random": "Random",
}
PAIR_KEYS = ["quantile_set", "seed"]
TABLE_COLUMNS = [
    "attempted_mean",
    "attempted_sd",
    "attempted_median_decrease_pct",
    "successful_mean",
    "successful_sd",
    "successful_median_decrease_pct",
    "rmse_median_increase_pct",
    "rmse_mean_increase_pct",
    "rmse_changed_share_pct",
]
# The added field-error reading's two entries, in the CI tables beside Table I's columns,
# never in Table I itself (docs/interpretations.md, "Field error (an added reading)").
FIELD_COLUMNS = ["field_rmse_median_increase_pct", "field_rmse_mean_increase_pct"]
CI_COLUMNS = TABLE_COLUMNS + FIELD_COLUMNS
# The readings of the RMSE comparison (docs/interpretations.md, "Table I"): Table I's "median"
# (of the paired % changes) and the text's "mean" (% change of the mean RMSE) of the paper's
# quantile RMSE, then the same two statistics of the added field RMSE. Reading -> its column.
RMSE_READINGS = {
    "median": "rmse_median_increase_pct",
    "mean": "rmse_mean_increase_pct",
    "field_median": FIELD_COLUMNS[0],
    "field_mean": FIELD_COLUMNS[1],
}
# reading -> (cell column of its error, its statistic: "median" or "mean")
READING_PARTS = {
    "median": ("rmse", "median"),
    "mean": ("rmse", "mean"),
    "field_median": ("field_rmse", "median"),
    "field_mean": ("field_rmse", "mean"),
}
ZERO_METHODS = ("wilcox", "zsplit")
HEADLINE_ZERO_METHOD = "wilcox"
# Units (msgutil.numerics.UNITS) of the handshake statistics' JSON keys; other keys are RMSE differences.
HANDSHAKE_UNITS = {"T": "count", "r_plus": "count", "r_minus": "count", "p": "p", "wilcoxon_p": "p", "sign_flip_p": "p"}


def method_order(methods) -> list[str]:
    """The given method names in the paper's order (unknown names last, sorted)."""
    present = set(methods)
    known = [m for m in METHODS if m in present]

    def rank(name):  # the controls: distance, random, random_p<..> by p; then users' methods
        p = random_probability(name)
        return (0 if name == "distance" else 1 if name == "random" else 2 if p is not None else 3, p or 0.0, name)

    return known + sorted(present - set(METHODS), key=rank)


def paper_cells(frame: pd.DataFrame) -> pd.DataFrame:
    """The rows (cells or steps) of the paper's five methods: the controls and users' methods
    (``msgutil.sim.controls``) never enter Table I, its figures or the paper's tests."""
    return frame[frame["method"].isin(METHODS)]


def _sort_by_method(frame: pd.DataFrame, then: list[str]) -> pd.DataFrame:
    """``frame`` sorted by method (paper order) and then by the ``then`` columns."""
    rank = {m: i for i, m in enumerate(method_order(frame["method"]))}
    keyed = frame.assign(_rank=frame["method"].map(rank))
    return keyed.sort_values(["_rank", *then], kind="stable").drop(columns="_rank").reset_index(drop=True)


def no_handshake(cells: pd.DataFrame) -> pd.DataFrame:
    """The rows of ``cells`` (or steps) run without the oracle handshake."""
    return cells[~cells["handshake"].astype(bool)]


def percent_change_vs_always(
    cells: pd.DataFrame, column: str, decrease: bool = False
) -> pd.DataFrame:
    """Per-pair percent change of ``column`` against Always, no-handshake cells only.

    Returns one row per (method != always, quantile_set, seed) that has an Always
    twin, sorted by method order, set, seed; columns ``method, quantile_set, seed,
    value, always, pct_change`` with ``pct_change = 100 * (value - always) / always``,
    or ``100 * (always - value) / always`` when ``decrease`` is true.
    ``pct_change`` is NaN where ``always == 0`` (undefined; medians skip it) and exactly 0
    where the two are tied (``numerics.paired_difference``).
    """
    base = no_handshake(cells)
    always = base.loc[base["method"] == "always", PAIR_KEYS + [column]]
    always = always.rename(columns={column: "always"})
    others = base.loc[base["method"] != "always", ["method"] + PAIR_KEYS + [column]]
    pairs = others.rename(columns={column: "value"}).merge(always, on=PAIR_KEYS, how="inner")
    value = pairs["value"].to_numpy(dtype=float)
    ref = pairs["always"].to_numpy(dtype=float)
    change = paired_difference(ref, value) if decrease else paired_difference(value, ref)
    with np.errstate(divide="ignore", invalid="ignore"):
        pct = np.where(ref == 0, np.nan, 100.0 * change / ref)
    pairs["pct_change"] = pct
    return _sort_by_method(pairs, PAIR_KEYS)


def rmse_pairs(cells: pd.DataFrame, metric: str = "rmse") -> pd.DataFrame:
    """``percent_change_vs_always`` of an error ``metric`` (``rmse``, the paper's quantile RMSE,
    or ``field_rmse``), only the pairs with a defined change."""
    pairs = percent_change_vs_always(cells, metric)
    return pairs[np.isfinite(pairs["pct_change"].to_numpy(dtype=float))]


def mean_change_pct(value, always, axis=None):
    """100 (mean(value) / mean(always) - 1) over the finite pairs of ``value`` and ``always``
    (same shape), along ``axis``; a tie of the two means (``numerics.paired_difference``) is 0."""
    value, always = np.asarray(value, dtype=float), np.asarray(always, dtype=float)
    paired = np.isfinite(value) & np.isfinite(always)
    value, always = np.where(paired, value, np.nan), np.where(paired, always, np.nan)
    with warnings.catch_warnings(), np.errstate(divide="ignore", invalid="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN resamples give NaN
        mean_value, mean_always = np.nanmean(value, axis=axis), np.nanmean(always, axis=axis)
        return 100.0 * paired_difference(mean_value, mean_always) / mean_always


def changed_share_pct(pct_change, axis=None):
    """Percentage of the finite ``pct_change`` values that are not 0 (ties are 0), along ``axis``."""
    pct_change = np.asarray(pct_change, dtype=float)
    changed = np.where(np.isfinite(pct_change), (pct_change != 0).astype(float), np.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return 100.0 * np.nanmean(changed, axis=axis)


def table_one(cells: pd.DataFrame) -> pd.DataFrame:
    """The paper's Table I from the no-handshake cells.

    Index ``method`` (display names, paper order, only methods present); columns
    ``TABLE_COLUMNS``. Mean and sample sd (ddof=1) are over all (set, seed) cells
    of a method; each ``*_median_*_pct`` is the median over (set, seed) pairs of the
    per-pair percent change against Always (NaN changes skipped);
    ``rmse_mean_increase_pct`` is the percent change of the method's mean RMSE against
    Always's over the same pairs (``mean_change_pct``) and ``rmse_changed_share_pct`` the
    percentage of those pairs whose RMSE changed at all (``changed_share_pct``). Always's
    change columns are NaN (the paper prints "--").
    """
    base = no_handshake(cells)
    order = method_order(base["method"])
    stats = base.groupby("method")[["attempted", "successful"]].agg(["mean", "std"])
    table = pd.DataFrame(index=pd.Index(order, name="method"), columns=TABLE_COLUMNS, dtype=float)
    for col in ("attempted", "successful"):
        table[f"{col}_mean"] = stats[(col, "mean")].astype(float)
        table[f"{col}_sd"] = stats[(col, "std")].astype(float)
    changes = {
        "attempted_median_decrease_pct": ("attempted", True),
        "successful_median_decrease_pct": ("successful", True),
        "rmse_median_increase_pct": ("rmse", False),
    }
    for name, (col, decrease) in changes.items():
        medians = percent_change_vs_always(base, col, decrease).groupby("method")["pct_change"].median()
        table[name] = medians.reindex(order).astype(float)
    pairs = rmse_pairs(base)
    for method, rows in pairs.groupby("method"):
        table.loc[method, "rmse_mean_increase_pct"] = mean_change_pct(rows["value"], rows["always"])
        table.loc[method, "rmse_changed_share_pct"] = changed_share_pct(rows["pct_change"])
    table.index = pd.Index([DISPLAY_NAMES.get(m, m) for m in order], name="method")
    return table


def _paper_number(x: float) -> str:
    """A number as the paper prints it: rounded to 2 decimals, shortest repr."""
    return str(round(float(x), 2) + 0.0)


def format_table_cells(table: pd.DataFrame, percent: str = "%") -> pd.DataFrame:
    """Table I as display strings in the paper's five columns, then the text's mean RMSE
    reading beside them; NaN shows as ``--``.

    ``percent`` is the percent sign to append (``"\\%"`` for LaTeX).
    """

    def number(x):
        return "--" if pd.isna(x) else _paper_number(x)

    def pair(mean, sd):
        return "--" if pd.isna(mean) else f"({number(mean)}, {number(sd)})"

    def pct(x):
        return "--" if pd.isna(x) else f"{_paper_number(x)}{percent}"

    out = pd.DataFrame(index=table.index)
    out["Attempted (μ, σ)"] = [pair(m, s) for m, s in zip(table["attempted_mean"], table["attempted_sd"])]
    out["Median Decrease (attempted)"] = table["attempted_median_decrease_pct"].map(pct)
    out["Successful (μ, σ)"] = [pair(m, s) for m, s in zip(table["successful_mean"], table["successful_sd"])]
    out["Median Decrease (successful)"] = table["successful_median_decrease_pct"].map(pct)
    out["Median RMSE Increase"] = table["rmse_median_increase_pct"].map(pct)
    out["Mean RMSE Increase"] = table["rmse_mean_increase_pct"].map(pct)  # the text's reading, beside
    return out


def table_markdown(table: pd.DataFrame) -> str:
    """Table I as a Markdown table (paper formatting), ending in a newline."""
    cells = format_table_cells(table)
    header = ["Method", *cells.columns]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join([":---"] + ["---:"] * len(cells.columns)) + "|"]
    for method, row in cells.iterrows():
        lines.append("| " + " | ".join([str(method), *row]) + " |")
    return "\n".join(lines) + "\n"


def table_latex(table: pd.DataFrame) -> str:
    """Table I as a LaTeX ``tabular`` with the paper's layout (``c||cc|cc|c``) and the
    mean RMSE reading in a column of its own (``|c``)."""
    cells = format_table_cells(table, percent="\\%")
    lines = [
        "\\begin{tabular}{c||cc|cc|c|c}",
        "  \\textit{Method} & \\textit{Attempted} & \\textit{Median} & \\textit{Successful}"
        " & \\textit{Median} & \\textit{Median} & \\textit{Mean} \\\\",
        "   & \\textit{($\\mu, \\sigma$)} & \\textit{Decrease} & \\textit{($\\mu, \\sigma$)}"
        " & \\textit{Decrease} & \\textit{RMSE Increase} & \\textit{RMSE Increase} \\\\",
        "  \\hline",
    ]
    for method, row in cells.iterrows():
        lines.append("  " + " & ".join([str(method), *row]) + " \\\\")
    lines.append("\\end{tabular}")
    return "\n".join(lines) + "\n"


def write_table(table: pd.DataFrame, csv_path, md_path, tex_path) -> None:
    """Write Table I as CSV (4 decimals, the committed unit ``table_one``; empty for NaN),
    Markdown and LaTeX."""
    with atomic_path(csv_path) as tmp:
        committed = table.apply(lambda column: commit(column.to_numpy(), "table_one"))
        committed.to_csv(tmp, float_format="%.4f", na_rep="", lineterminator="\n")
    write_text(md_path, table_markdown(table))
    write_text(tex_path, table_latex(table))


def _rank_sums(d: np.ndarray, zero_method: str) -> tuple[float, float]:
    """Wilcoxon rank sums (R+, R-) of differences ``d`` (1D).

    ``wilcox`` drops zeros before ranking; ``zsplit`` ranks them and splits their
    ranks equally between R+ and R-. Ties share the average rank.
    """
    if zero_method == "wilcox":
        d = d[d != 0]
    import scipy.stats  # noqa: PLC0415 - 1.5 s to import; collect and match_environment never need it

    ranks = scipy.stats.rankdata(np.abs(d))
    zero_half = ranks[d == 0].sum() / 2
    return float(ranks[d > 0].sum() + zero_half), float(ranks[d < 0].sum() + zero_half)


def _direction(median_difference: float) -> str:
    if median_difference < 0:
        return "handshake lower"
    if median_difference > 0:
        return "handshake higher"
    return "no difference"


def handshake_pairs(cells: pd.DataFrame) -> pd.DataFrame:
    """Paired RMSE with and without handshake for every (method != never, set, seed).

    Columns ``method, quantile_set, seed, rmse_handshake, rmse_no_handshake,
    difference`` (handshake minus no handshake, ties exactly 0: ``numerics.paired_difference``),
    sorted by method order, set, seed.
    """
    keys = ["method", *PAIR_KEYS]
    arms = cells.loc[cells["method"] != "never", keys + ["handshake", "rmse"]]
    hs = arms[arms["handshake"].astype(bool)].drop(columns="handshake")
    no = arms[~arms["handshake"].astype(bool)].drop(columns="handshake")
    pairs = hs.rename(columns={"rmse": "rmse_handshake"}).merge(
        no.rename(columns={"rmse": "rmse_no_handshake"}), on=keys, how="inner"
    )
    pairs["difference"] = paired_difference(pairs["rmse_handshake"], pairs["rmse_no_handshake"])
    return _sort_by_method(pairs, PAIR_KEYS)


def handshake_wilcoxon(cells: pd.DataFrame) -> dict:
    """One-sided Wilcoxon signed-rank test, H1: RMSE with handshake is lower.

    ``scipy.stats.wilcoxon(d, alternative="less")`` of the differences d = x - y (x = RMSE
    with handshake, y = without) of ``handshake_pairs``, ties exactly 0. Its statistic ``T`` is R+ (the rank sum
    of positive hs - no_hs differences), so a small ``T`` favours the handshake.
    Returns a JSON-ready dict; its ``note`` field explains the headline zero
    handling and where ``direction`` comes from.
    """
    import scipy.stats  # noqa: PLC0415 - see _rank_sums

    pairs = handshake_pairs(cells)
    d = pairs["difference"].to_numpy(dtype=float)
    nonzero = d[d != 0]
    median_nonzero = float(np.median(nonzero)) if len(nonzero) else math.nan  # JSON null: no such pair
    out = {
        "n_pairs": len(d),
        "n_zero_differences": int(np.sum(d == 0)),
        "alternative": "less (x = rmse with handshake, y = rmse without)",
        "headline": HEADLINE_ZERO_METHOD,
        "note": (
            "Headline uses scipy's default zero_method='wilcox', which drops zero "
            "differences: they are exact ties from Always, which ignores beliefs, so "
            "the handshake cannot change it and those pairs carry no evidence either way. "
            "zsplit is reported as a sensitivity check. direction comes from the median "
            "of the non-zero differences (the ones the headline test ranks): with many "
            "exact ties the median over all pairs is often exactly 0."
        ),
        "median_difference": float(np.median(d)) if len(d) else math.nan,
        "median_nonzero_difference": median_nonzero,
        "direction": _direction(median_nonzero),
        "median_difference_by_method": {
            m: float(g.median()) for m, g in pairs.groupby("method")["difference"]
        },
    }
    for zero_method in ZERO_METHODS:
        result = scipy.stats.wilcoxon(d, zero_method=zero_method, alternative="less")
        r_plus, r_minus = _rank_sums(d, zero_method)
        out[zero_method] = {
            "T": float(result.statistic),
            "r_plus": r_plus,
            "r_minus": r_minus,
            "p": float(result.pvalue),
        }
    out["significant_at_0.05"] = bool(out[HEADLINE_ZERO_METHOD]["p"] <= 0.05)
    return out


def _json_ready(obj, units: dict, unit: str):
    """Plain Python types, each float at the committed resolution (``numerics.commit``) of
    its key's unit in ``units`` (a key not listed inherits ``unit``, its parent's); NaN -> None."""
    if isinstance(obj, dict):
        return {str(k): _json_ready(v, units, units.get(str(k), unit)) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_ready(v, units, unit) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        x = float(obj)
        return None if not math.isfinite(x) else commit(x, unit)
    return obj


def format_number(value, spec: str = "g") -> str:
    """``format(value, spec)``, or "n/a" for an undefined statistic (None or NaN, JSON null)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return format(value, spec)


def write_rounded_json(obj, path, units: dict = HANDSHAKE_UNITS, unit: str = "rmse") -> None:
    """Write ``obj`` as byte-stable JSON: sorted keys, floats at their unit's committed
    resolution (see ``_json_ready``; default: the handshake statistics'), NaN/inf as null."""
    text = json.dumps(_json_ready(obj, units, unit), sort_keys=True, indent=2, allow_nan=False)
    write_text(path, text + "\n")


def always_successful_mean(cells: pd.DataFrame) -> float:
    """Mean successful transmissions of Always over its no-handshake cells (Table I's row)."""
    always = no_handshake(cells)
    always = always[always["method"] == "always"]
    if always.empty:
        raise ValueError("no Always cells without handshake")
    return float(always["successful"].mean())


def step_series(steps: pd.DataFrame) -> pd.DataFrame:
    """Mean per-step transmissions over the no-handshake cells.

    Returns one row per (method, step), sorted by method order then step; columns
    ``method, step, attempted, successful, cumulative_attempted`` (means over cells;
    the cumulative sum is taken per cell before averaging).
    """
    base = no_handshake(steps).sort_values([*CELL_KEYS, "step"])
    base = base.assign(cumulative_attempted=base.groupby(CELL_KEYS)["attempted"].cumsum())
    series = (
        base.groupby(["method", "step"])[["attempted", "successful", "cumulative_attempted"]]
        .mean()
        .astype(float)
        .reset_index()
    )
    return _sort_by_method(series, ["step"])
