"""Seed-level inference: cluster bootstrap over seeds, the handshake over seeds, time trends, Holm.

The seed is the unit of replication: every cell of one seed (all quantile sets,
methods and handshake arms) shares its launch and draws, so resampling takes
whole seeds. A ``SeedBootstrap`` holds the draws (B resamples of n seed indices,
with replacement) and every statistic of a point is evaluated on the same draws.
A seed drawn twice counts twice: per-seed blocks are stacked (or weighted by
their multiplicity), which is ``statistic(resample_clusters(frame, ...))`` with the
copies relabelled as distinct seeds (tested against that definition).

Confidence intervals are percentile 95% intervals over the resamples (NaN
replicates skipped), widened to contain the point estimate where a skewed
bootstrap distribution (a median or a max at few seeds) leaves it outside, so
``ci_low <= estimate <= ci_high`` always holds. One-sided p-values:

- ``bootstrap_p``: the percentile-bootstrap test, ``(1 + #{replicates on the
  wrong side of 0}) / (B + 1)``; it rejects at level a exactly when the one-sided
  (1 - a) percentile bound excludes 0, so it agrees with the CI verdicts.
- ``sign_flip_p``: a sign-flip permutation test of a mean of per-seed values
  (scipy.stats.permutation_test; exact when 2^n <= the resample budget).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy.stats
from statsmodels.stats.multitest import multipletests

from msgutil.stats.analysis import (
    CI_COLUMNS,
    DISPLAY_NAMES,
    METHODS,
    READING_PARTS,
    RMSE_READINGS,
    changed_share_pct,
    handshake_wilcoxon,
    mean_change_pct,
    method_order,
    no_handshake,
    percent_change_vs_always,
    rmse_pairs,
)
from msgutil.numerics import commit, commit_columns, paired_difference
from msgutil.sim.streams import stream

N_RESAMPLES = 2000
SIGN_FLIP_RESAMPLES = 2**16  # exact up to 16 seeds, seeded Monte Carlo beyond
CI_LEVEL = 0.95
HANDSHAKE_METHODS = ("action", "reward")  # the methods whose beliefs the handshake can change
TRANSMITTING_METHODS = ("action", "always", "ego_reward", "reward")  # trend (a); Never sends nothing
UTILITY_METHODS = ("action", "ego_reward", "reward")  # trend (b): the methods with a send rule
ENTRY_LABELS = {
    "attempted_mean": "Attempted μ",
    "attempted_sd": "Attempted σ",
    "attempted_median_decrease_pct": "Median decrease attempted (%)",
    "successful_mean": "Successful μ",
    "successful_sd": "Successful σ",
    "successful_median_decrease_pct": "Median decrease successful (%)",
    "rmse_median_increase_pct": "Median RMSE increase (%)",
    "rmse_mean_increase_pct": "Mean RMSE increase (%)",
    "rmse_changed_share_pct": "Pairs with RMSE changed (%)",
    "field_rmse_median_increase_pct": "Median field-RMSE increase (%, added reading)",
    "field_rmse_mean_increase_pct": "Mean field-RMSE increase (%, added reading)",
}


@dataclass(frozen=True)
class SeedBootstrap:
    """``draws`` (B, n) indices into ``seeds`` (n,), one row per resample."""

    seeds: np.ndarray
    draws: np.ndarray

    @property
    def weights(self) -> np.ndarray:
        """(B, n) multiplicity of each seed in each resample (rows sum to n)."""
        n_resamples, n = self.draws.shape
        out = np.zeros((n_resamples, n))
        np.add.at(out, (np.arange(n_resamples)[:, None], self.draws), 1.0)
        return out


def seed_bootstrap(seeds, n_resamples: int = N_RESAMPLES, seed: int = 0) -> SeedBootstrap:
    """B = ``n_resamples`` draws of the sorted unique ``seeds`` with replacement (stream "bootstrap")."""
    unique = np.unique(np.asarray(seeds))
    if len(unique) == 0:
        raise ValueError("seed bootstrap: no seeds in the data")
    if n_resamples < 1:
        raise ValueError(f"seed bootstrap: n_resamples must be >= 1, got {n_resamples}")
    draws = stream(seed, "bootstrap").integers(0, len(unique), size=(n_resamples, len(unique)))
    return SeedBootstrap(unique, draws)


def resample_clusters(frame: pd.DataFrame, seeds: np.ndarray, draw: np.ndarray) -> pd.DataFrame:
    """One resample as a frame: the rows of ``seeds[draw[k]]`` for each k, ``seed`` relabelled to k.

    The definition the vectorised statistics implement: clusters stay whole and a
    seed drawn twice becomes two distinct seeds, so pairing by (set, seed) stays
    within one copy.
    """
    parts = [frame[frame["seed"] == seeds[i]].assign(seed=k) for k, i in enumerate(draw)]
    return pd.concat(parts, ignore_index=True)


def seed_matrix(frame: pd.DataFrame, value: str, columns: list[str], seeds: np.ndarray) -> np.ndarray:
    """(n_seeds, m) values of ``value``, one row per seed of ``seeds``, one column per ``columns`` key.

    Missing (seed, key) combinations are NaN; each (seed, key) must be unique.
    """
    if frame.duplicated(["seed", *columns]).any():
        raise ValueError(f"seed_matrix: duplicate rows for (seed, {', '.join(columns)})")
    wide = frame.set_index(["seed", *columns])[value].astype(float).unstack(columns)
    return wide.reindex(seeds).to_numpy(dtype=float).reshape(len(seeds), -1)


def _quiet(fn, *args, **kwargs):
    """``fn(...)`` without numpy's all-NaN / ddof RuntimeWarnings (NaN is the intended answer)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return fn(*args, **kwargs)


def reduce_resampled(matrix: np.ndarray, boot: SeedBootstrap, reduce) -> tuple[float, np.ndarray]:
    """(estimate, (B,) replicates) of ``reduce(values (k, m'), axis=1)`` over whole seed rows of ``matrix``."""
    estimate = _quiet(reduce, matrix.reshape(1, -1), axis=1)[0]
    stacked = matrix[boot.draws].reshape(len(boot.draws), -1)
    return float(estimate), _quiet(reduce, stacked, axis=1)


def percentile_ci(estimate: float, replicates: np.ndarray, level: float = CI_LEVEL) -> tuple[float, float]:
    """Percentile interval of the finite ``replicates``, widened to contain ``estimate``; NaN if undefined."""
    finite = replicates[np.isfinite(replicates)]
    if not np.isfinite(estimate) or len(finite) == 0:
        return np.nan, np.nan
    tail = 100 * (1 - level) / 2
    low, high = np.percentile(finite, [tail, 100 - tail])
    return float(min(low, estimate)), float(max(high, estimate))


def bootstrap_p(replicates: np.ndarray, side: int, strict: bool = True) -> float:
    """One-sided percentile-bootstrap p for H1: ``side * theta > 0`` (or ``>= 0`` if not ``strict``).

    ``(1 + #{wrong side}) / (B + 1)`` over the finite replicates, where the wrong
    side is ``side * theta <= 0`` (strict) or ``side * theta < 0``; NaN without replicates.
    """
    finite = replicates[np.isfinite(replicates)] * side
    if len(finite) == 0:
        return np.nan
    wrong = np.sum(finite <= 0) if strict else np.sum(finite < 0)
    return float((1 + wrong) / (1 + len(finite)))


def sign_flip_p(values: np.ndarray, alternative: str, n_resamples: int = SIGN_FLIP_RESAMPLES,
                seed: int = 0) -> tuple[float, bool]:
    """(p, exact) of a sign-flip test of mean(``values``) (n,), ``alternative`` "less" or "greater".

    scipy.stats.permutation_test with one sample flips signs; the test is exact
    when 2^n <= ``n_resamples``, otherwise a Monte Carlo test from stream "sign_flip".
    """
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    if len(values) == 0:
        return np.nan, False
    result = scipy.stats.permutation_test(
        (values,), lambda x, axis: np.mean(x, axis=axis), vectorized=True, permutation_type="samples",
        alternative=alternative, n_resamples=n_resamples, rng=stream(seed, "sign_flip"),
    )
    return float(result.pvalue), bool(2 ** len(values) <= n_resamples)


def holm(p_values) -> np.ndarray:
    """Holm-adjusted p-values (statsmodels ``multipletests``); NaN entries stay NaN and are not counted."""
    p = np.asarray(p_values, dtype=float)
    out = np.full_like(p, np.nan)
    finite = np.isfinite(p)
    if finite.any():
        out[finite] = multipletests(p[finite], method="holm")[1]
    return out


@dataclass(frozen=True)
class TableReplicates:
    """Table I and the added field-error entries on the original seeds and on every resample.

    ``estimate``: ``analysis.table_one`` rows (display-name index), columns ``CI_COLUMNS``;
    ``replicates``: (B, n_methods, n_columns) in the same order.
    """

    estimate: pd.DataFrame
    replicates: np.ndarray

    def entry(self, method: str, column: str) -> tuple[float, np.ndarray]:
        """(estimate, (B,) replicates) of one entry; NaN if the method (display name) is absent."""
        if method not in self.estimate.index:
            return np.nan, np.full(len(self.replicates), np.nan)
        i, j = self.estimate.index.get_loc(method), CI_COLUMNS.index(column)
        return float(self.estimate.iloc[i, j]), self.replicates[:, i, j]


def _nanstd1(x, axis):
    return np.nanstd(x, axis=axis, ddof=1)


def rmse_change(pairs: pd.DataFrame, statistic: str, boot: SeedBootstrap) -> tuple[float, np.ndarray]:
    """(estimate, (B,) replicates) of the error change of one method's ``pairs``
    (``analysis.rmse_pairs``) under ``statistic``: "median" of the paired % changes, or "mean",
    the % change of the mean error over the same pairs."""
    if statistic == "median":
        return reduce_resampled(seed_matrix(pairs, "pct_change", ["quantile_set"], boot.seeds), boot, np.nanmedian)
    value, always = (seed_matrix(pairs, c, ["quantile_set"], boot.seeds) for c in ("value", "always"))
    return reduce_resampled(np.hstack([value, always]), boot, _mean_change_of_halves(value.shape[1]))


def _mean_change_of_halves(m: int):
    """reduce(values (k, n 2m)) -> (k,): ``mean_change_pct`` of each row's seeds, every seed's
    2m values being its m method RMSEs, then the m Always RMSEs of the same pairs."""

    def reduce(values: np.ndarray, axis: int = 1) -> np.ndarray:
        halves = values.reshape(len(values), -1, 2 * m)
        return mean_change_pct(halves[..., :m], halves[..., m:], axis=(1, 2))

    return reduce


def table_one_replicates(cells: pd.DataFrame, boot: SeedBootstrap) -> TableReplicates:
    """Every Table I entry (as ``analysis.table_one``) and the field-error entries on the original
    seeds and each resample."""
    base = no_handshake(cells)
    order = method_order(base["method"])
    estimate = np.full((len(order), len(CI_COLUMNS)), np.nan)
    replicates = np.full((len(boot.draws), len(order), len(CI_COLUMNS)), np.nan)

    def put(i, column, result):
        j = CI_COLUMNS.index(column)
        estimate[i, j], replicates[:, i, j] = result

    errors = {metric: rmse_pairs(base, metric) for metric, _ in READING_PARTS.values()}
    count_changes = {
        "attempted_median_decrease_pct": percent_change_vs_always(base, "attempted", decrease=True),
        "successful_median_decrease_pct": percent_change_vs_always(base, "successful", decrease=True),
    }
    for i, method in enumerate(order):
        rows = base[base["method"] == method]
        for col in ("attempted", "successful"):
            matrix = seed_matrix(rows, col, ["quantile_set"], boot.seeds)
            put(i, f"{col}_mean", reduce_resampled(matrix, boot, np.nanmean))
            put(i, f"{col}_sd", reduce_resampled(matrix, boot, _nanstd1))
        if method == "always":
            continue
        for column, pairs in count_changes.items():
            matrix = seed_matrix(pairs[pairs["method"] == method], "pct_change", ["quantile_set"], boot.seeds)
            put(i, column, reduce_resampled(matrix, boot, np.nanmedian))
        for reading, column in RMSE_READINGS.items():
            metric, statistic = READING_PARTS[reading]
            put(i, column, rmse_change(errors[metric][errors[metric]["method"] == method], statistic, boot))
        own = errors["rmse"][errors["rmse"]["method"] == method]
        changed = seed_matrix(own, "pct_change", ["quantile_set"], boot.seeds)
        put(i, "rmse_changed_share_pct", reduce_resampled(changed, boot, changed_share_pct))
    index = pd.Index([DISPLAY_NAMES.get(m, m) for m in order], name="method")
    return TableReplicates(pd.DataFrame(estimate, index=index, columns=CI_COLUMNS), replicates)


def entry_unit(column: str) -> str:
    """The committed unit (``numerics.UNITS``) of a Table I column: percent or count."""
    return "pct" if column.endswith("_pct") else "count"


def table_one_ci(cells: pd.DataFrame, n_resamples: int = N_RESAMPLES, seed: int = 0) -> pd.DataFrame:
    """Table I with 95% seed-bootstrap CIs, one row per (method, entry), then the added
    field-error entries.

    Columns ``method`` (display name, paper order), ``entry`` (``CI_COLUMNS``
    order), ``estimate`` (= ``analysis.table_one``), ``ci_low``, ``ci_high``, each at
    its entry's committed resolution (``entry_unit``); NaN where the entry is
    undefined (Always's changes).
    """
    reps = table_one_replicates(cells, seed_bootstrap(cells["seed"], n_resamples, seed))
    rows = []
    for method in reps.estimate.index:
        for column in CI_COLUMNS:
            value, draws = reps.entry(method, column)
            rows.append((method, column, value, *percentile_ci(value, draws)))
    frame = pd.DataFrame(rows, columns=["method", "entry", "estimate", "ci_low", "ci_high"])
    return commit_columns(frame, ["estimate", "ci_low", "ci_high"], frame["entry"].map(entry_unit))


def controls_table_ci(cells: pd.DataFrame, n_resamples: int = N_RESAMPLES, seed: int = 0) -> pd.DataFrame:
    """The controls table: ``table_one_ci`` rows of every method outside the paper's five
    (controls and users' methods, one per random_p<100 p>), changes against Always, on the
    same seed resamples as Table I's CIs (the seeds of the collected cells)."""
    base = no_handshake(cells)
    extra = base[~base["method"].isin(METHODS)]
    table = table_one_ci(pd.concat([base[base["method"] == "always"], extra]), n_resamples, seed)
    return table[table["method"] != DISPLAY_NAMES["always"]].reset_index(drop=True)


def format_ci(value: float, low: float, high: float, undefined: str = "--") -> str:
    """"value [low, high]" with 2 decimals, or ``undefined`` for a NaN value."""
    if not np.isfinite(value):
        return undefined
    return f"{value:.2f} [{low:.2f}, {high:.2f}]"


def table_ci_markdown(table_ci: pd.DataFrame) -> str:
    """``table_one_ci`` output as a Markdown table, each entry "value [lo, hi]" ("--" if undefined)."""
    header = ["Method", *(ENTRY_LABELS[c] for c in CI_COLUMNS)]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join([":---"] + ["---:"] * len(CI_COLUMNS)) + "|"]
    for method, rows in table_ci.groupby("method", sort=False):
        by_entry = rows.set_index("entry")
        cells = [format_ci(*by_entry.loc[c, ["estimate", "ci_low", "ci_high"]]) for c in CI_COLUMNS]
        lines.append("| " + " | ".join([str(method), *cells]) + " |")
    return "\n".join(lines) + "\n"


def handshake_seed_differences(cells: pd.DataFrame, seeds: np.ndarray | None = None) -> pd.Series:
    """Per-seed mean paired RMSE difference, handshake minus no handshake, over (set, Action/Reward);
    tied pairs count 0 (``numerics.paired_difference``).

    Index ``seed`` (``seeds`` if given, NaN for a seed without pairs).
    """
    keys = ["method", "quantile_set", "seed"]
    arms = cells.loc[cells["method"].isin(HANDSHAKE_METHODS), keys + ["handshake", "rmse"]]
    hs = arms[arms["handshake"].astype(bool)].drop(columns="handshake")
    no = arms[~arms["handshake"].astype(bool)].drop(columns="handshake")
    pairs = hs.merge(no, on=keys, suffixes=("_hs", "_no"))
    difference = pd.Series(paired_difference(pairs["rmse_hs"], pairs["rmse_no"]), index=pairs.index)
    per_seed = difference.groupby(pairs["seed"]).mean()
    return per_seed.reindex(seeds) if seeds is not None else per_seed


def handshake_over_seeds(cells: pd.DataFrame, boot: SeedBootstrap, seed: int = 0,
                         n_sign_flips: int = SIGN_FLIP_RESAMPLES) -> tuple[dict, np.ndarray]:
    """The handshake test over seeds, H1: the handshake lowers RMSE (Reward, Action only).

    The per-seed differences enter at the committed RMSE resolution (``numerics.commit``),
    so the tests over seeds see no last-bit noise.

    Returns (summary, (B,) bootstrap replicates of ``mean_difference``). The
    JSON-ready summary holds ``mean_difference`` (mean over seeds of
    ``handshake_seed_differences``) with its CI, ``wilcoxon_p`` (scipy's one-sided
    signed-rank test over the seeds; NaN if every difference is 0), ``sign_flip_p``
    (sign-flip test of the mean; ``sign_flip_exact`` says whether exact) and
    ``paper_pairs``, the paper's 60-pair test (``analysis.handshake_wilcoxon``).
    """
    d = commit(handshake_seed_differences(cells, boot.seeds).to_numpy(dtype=float), "rmse")
    estimate, replicates = reduce_resampled(d[:, None], boot, np.nanmean)
    finite = d[np.isfinite(d)]
    wilcoxon_p = np.nan
    if np.any(finite != 0):
        wilcoxon_p = float(scipy.stats.wilcoxon(finite, alternative="less").pvalue)
    p, exact = sign_flip_p(finite, "less", n_sign_flips, seed)
    low, high = percentile_ci(estimate, replicates)
    summary = {
        "n_seeds": int(len(finite)),
        "methods": list(HANDSHAKE_METHODS),
        "alternative": "less (handshake minus no handshake < 0)",
        "per_seed_difference": dict(zip(boot.seeds.tolist(), d.tolist())),
        "mean_difference": estimate,
        "ci_low": low,
        "ci_high": high,
        "wilcoxon_p": wilcoxon_p,
        "sign_flip_p": p,
        "sign_flip_exact": exact,
        "paper_pairs": handshake_wilcoxon(cells),
    }
    return summary, replicates


def _ols_slopes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """(k,) OLS slopes of each row of ``y`` (k, T) against ``x`` (T,), NaN points skipped."""
    mask = np.isfinite(y)
    y0 = np.where(mask, y, 0.0)
    n = mask.sum(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_bar = (mask * x).sum(axis=1) / n
        y_bar = y0.sum(axis=1) / n
        dx = mask * (x - x_bar[:, None])
        sxx = (dx**2).sum(axis=1)
        return np.where(sxx > 0, (dx * (y0 - y_bar[:, None])).sum(axis=1) / sxx, np.nan)


def step_trend(steps: pd.DataFrame, column: str, methods, boot: SeedBootstrap) -> tuple[float, np.ndarray]:
    """(estimate, (B,) replicates) of the OLS slope of the per-step mean of ``column`` against step.

    The per-step mean is over the no-handshake cells of ``methods`` (all seeds and
    sets pooled); a resample weights each seed's per-step sums and counts by its
    multiplicity. Units: ``column`` per step, per step.
    """
    rows = no_handshake(steps)
    rows = rows[rows["method"].isin(methods)]
    if rows.empty:
        return np.nan, np.full(len(boot.draws), np.nan)
    grouped = rows.groupby(["seed", "step"])[column].agg(["sum", "count"])
    step_values = np.sort(rows["step"].unique())
    full = pd.MultiIndex.from_product([boot.seeds, step_values], names=["seed", "step"])
    grouped = grouped.reindex(full, fill_value=0)
    sums = grouped["sum"].to_numpy(dtype=float).reshape(len(boot.seeds), -1)
    counts = grouped["count"].to_numpy(dtype=float).reshape(len(boot.seeds), -1)
    weights = np.vstack([np.ones(len(boot.seeds)), boot.weights])
    with np.errstate(divide="ignore", invalid="ignore"):
        means = (weights @ sums) / (weights @ counts)
    slopes = _ols_slopes(step_values.astype(float), means)
    return float(slopes[0]), slopes[1:]
