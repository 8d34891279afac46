"""The load-accuracy frontier: which utility gives the lowest error at a given bandwidth.

The threshold T of each utility method is swept over percentiles of the utilities
observed on the calibration runs; each (method, percentile) is simulated on every
quantile set and evaluation seed without handshake. A frontier row gives the mean
attempted transmissions (the network load) and the error change against Always under
every RMSE reading (``analysis.RMSE_READINGS``: the median of the paired changes and the
change of the mean, of the quantile RMSE and of the added field RMSE), each with a 95% CI from the cluster bootstrap over
seeds (``msgutil.stats.inference``). Always and Never are the frontier's end points.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from msgutil.numerics import commit_columns
from msgutil.sim.controls import CONTROL_NAMES, family, send_at_atom
from msgutil.sim.utility import threshold_for
from msgutil.stats import inference
from msgutil.stats.analysis import DISPLAY_NAMES, READING_PARTS, method_order, no_handshake, rmse_pairs

ENDPOINTS = ("always", "never")
COLUMNS = [
    "method",
    "percentile",
    "threshold",
    "send_at_atom",
    "attempted_mean",
    "attempted_ci_low",
    "attempted_ci_high",
    "attempted_infinite_mean",
    "rmse_change_pct",
    "rmse_change_ci_low",
    "rmse_change_ci_high",
    "rmse_mean_change_pct",
    "rmse_mean_change_ci_low",
    "rmse_mean_change_ci_high",
    "field_rmse_change_pct",
    "field_rmse_change_ci_low",
    "field_rmse_change_ci_high",
    "field_rmse_mean_change_pct",
    "field_rmse_mean_change_ci_low",
    "field_rmse_mean_change_ci_high",
    "n_cells",
]
# reading (analysis.RMSE_READINGS) -> its error column and CI columns
ERROR_COLUMNS = {
    "median": ("rmse_change_pct", "rmse_change_ci_low", "rmse_change_ci_high"),
    "mean": ("rmse_mean_change_pct", "rmse_mean_change_ci_low", "rmse_mean_change_ci_high"),
    "field_median": ("field_rmse_change_pct", "field_rmse_change_ci_low", "field_rmse_change_ci_high"),
    "field_mean": ("field_rmse_mean_change_pct", "field_rmse_mean_change_ci_low", "field_rmse_mean_change_ci_high"),
}
LOAD_GRID_POINTS = 101  # loads at which two methods are compared (dominance)


def _row(method: str, own: pd.DataFrame, always: pd.DataFrame, boot: inference.SeedBootstrap) -> tuple[dict, dict]:
    """Load and error of one method's no-handshake cells ``own`` against Always's, with CIs, and
    their (estimate, (B,) replicates) by column ("attempted_mean" and each reading's error column)."""
    load, load_draws = inference.reduce_resampled(
        inference.seed_matrix(own, "attempted", ["quantile_set"], boot.seeds), boot, np.nanmean
    )
    row = {
        "method": method,
        "attempted_mean": load,
        **dict(zip(("attempted_ci_low", "attempted_ci_high"), inference.percentile_ci(load, load_draws))),
    }
    draws = {"attempted_mean": (load, load_draws)}
    both = pd.concat([own, always])
    pairs = {} if method == "always" else {metric: rmse_pairs(both, metric) for metric, _ in READING_PARTS.values()}
    for reading, (column, low, high) in ERROR_COLUMNS.items():
        metric, statistic = READING_PARTS[reading]
        if method == "always":  # Always against itself: no change
            error, error_draws = 0.0, np.zeros(len(boot.draws))
        else:
            error, error_draws = inference.rmse_change(pairs[metric], statistic, boot)
        row |= {column: error, **dict(zip((low, high), inference.percentile_ci(error, error_draws)))}
        draws[column] = (error, error_draws)
    return row | {"n_cells": len(own)}, draws


def infinite_load(steps: pd.DataFrame, method: str, n_cells: int) -> float:
    """Mean attempted transmissions per cell of ``method``'s messages of infinite utility in
    ``steps`` (a root's collected step log): the part of its load that no threshold removes,
    since the paper's rule always sends them."""
    own = steps[(steps["method"] == method) & ~steps["handshake"].astype(bool)]
    return float(own.loc[np.isinf(own["utility"].to_numpy(dtype=float)), "attempted"].sum() / n_cells)


@dataclass(frozen=True)
class FrontierDraws:
    """A frontier table's rows on the original seeds and on every seed resample, unrounded.

    ``estimate`` {column: (n_rows,)} and ``replicates`` {column: (n_rows, B)} for
    "attempted_mean" and each error column of ``ERROR_COLUMNS``, in the table's row order;
    every row was evaluated on the same B resamples of the same seeds (``n_seeds``).
    """

    estimate: dict
    replicates: dict
    n_seeds: int


def frontier_table(point_cells: pd.DataFrame, sweep: dict, thresholds: dict, n_resamples: int, seed: int,
                   percentile_of: dict | None = None, sweep_steps: dict | None = None) -> pd.DataFrame:
    """``frontier_rows``' table."""
    return frontier_rows(point_cells, sweep, thresholds, n_resamples, seed, percentile_of, sweep_steps)[0]


def frontier_rows(point_cells: pd.DataFrame, sweep: dict, thresholds: dict, n_resamples: int, seed: int,
                  percentile_of: dict | None = None,
                  sweep_steps: dict | None = None) -> tuple[pd.DataFrame, FrontierDraws]:
    """(table, its ``FrontierDraws``). The table's rows (``COLUMNS``): Always and Never from
    ``point_cells`` (the point's collected cells), then every method of every ``sweep[percentile]`` frame (that
    percentile's collected cells) with its threshold ``threshold_for(method,
    thresholds[percentile])`` (that root's ``read_thresholds``). The random control's
    rows (random_p<100 p> cells) are method ``random`` with T = 1 - p; the dense control
    settings (percentile None, the controls root) are ``distance`` and ``random`` rows at
    their own percentiles ``percentile_of[None][method]``, distance at its atom with its
    probability of sending there in ``send_at_atom``. With ``sweep_steps`` (each root's
    collected step log) a swept row's ``attempted_infinite_mean`` is ``infinite_load``.
    Rows are sorted by method (paper order), then percentile. Every row is evaluated on the
    same seed resamples. Loads and errors are at their committed resolution
    (``numerics.commit``); thresholds are the snapped ones.
    """
    base = no_handshake(point_cells)
    always = base[base["method"] == "always"]
    boot = inference.seed_bootstrap(always["seed"], n_resamples, seed)
    endpoint = {"percentile": np.nan, "threshold": np.nan, "send_at_atom": np.nan, "attempted_infinite_mean": np.nan}
    rows, draws = [], []
    for m in ENDPOINTS:
        row, row_draws = _row(m, base[base["method"] == m], always, boot)
        rows.append(row | endpoint)
        draws.append(row_draws)
    for pct, cells in sweep.items():
        swept = no_handshake(cells)
        for method in method_order(swept["method"]):
            own = swept[swept["method"] == method]
            atom = send_at_atom(method)
            setting = {
                "percentile": pct if pct is not None else (percentile_of or {})[pct][method],
                "threshold": threshold_for(method, thresholds[pct]),
                "send_at_atom": np.nan if atom is None else atom,
                "attempted_infinite_mean": (np.nan if sweep_steps is None
                                            else infinite_load(sweep_steps[pct], method, len(own))),
            }
            row, row_draws = _row(family(method), own, always, boot)
            rows.append(row | setting)
            draws.append(row_draws)
    table = pd.DataFrame(rows)[COLUMNS]
    rank = {m: i for i, m in enumerate(method_order(table["method"]))}
    ordered = table.assign(_rank=table["method"].map(rank)).sort_values(["_rank", "percentile"], kind="stable")
    order = ordered.index.to_numpy()
    columns = list(draws[0])
    kept = FrontierDraws(
        {c: np.array([draws[i][c][0] for i in order], dtype=float) for c in columns},
        {c: np.array([draws[i][c][1] for i in order], dtype=float).reshape(len(order), -1) for c in columns},
        len(boot.seeds),
    )
    ordered = commit_columns(
        ordered, ["attempted_mean", "attempted_ci_low", "attempted_ci_high", "attempted_infinite_mean"], "count")
    ordered = commit_columns(ordered, [c for columns in ERROR_COLUMNS.values() for c in columns], "pct")
    return ordered.drop(columns="_rank").reset_index(drop=True), kept


def _curve(table: pd.DataFrame, method: str) -> pd.DataFrame:
    """A swept method's rows sorted by load (ties: by percentile)."""
    rows = table[(table["method"] == method) & table["percentile"].notna()]
    return rows.sort_values(["attempted_mean", "percentile"], kind="stable")


def dominance(table: pd.DataFrame) -> list[dict]:
    """Where one swept method has lower RMSE change than another at equal load, CIs apart
    (the controls are compared by ``msgutil.stats.controls``).

    Each method's RMSE change and its CI bounds are interpolated linearly in load
    between its percentile points; on ``LOAD_GRID_POINTS`` loads of the range both
    methods cover, method A dominates B where A's upper bound is below B's lower bound.
    Returns one dict per maximal load interval: ``better, worse, load_from, load_to``.
    """
    methods = [m for m in method_order(table["method"]) if m not in ENDPOINTS + CONTROL_NAMES]
    out = []
    for a in methods:
        for b in methods:
            if a == b:
                continue
            ca, cb = _curve(table, a), _curve(table, b)
            lo = max(ca["attempted_mean"].min(), cb["attempted_mean"].min())
            hi = min(ca["attempted_mean"].max(), cb["attempted_mean"].max())
            if not lo < hi:
                continue
            loads = np.linspace(lo, hi, LOAD_GRID_POINTS)
            upper_a = np.interp(loads, ca["attempted_mean"], ca["rmse_change_ci_high"])
            lower_b = np.interp(loads, cb["attempted_mean"], cb["rmse_change_ci_low"])
            out.extend({"better": a, "worse": b, "load_from": float(loads[i]), "load_to": float(loads[j])}
                       for i, j in _runs(upper_a < lower_b))
    return out


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) indices of every maximal run of True in a 1D bool array."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    return [(int(i), int(j) - 1) for i, j in zip(edges[::2], edges[1::2])]


def dominance_text(table: pd.DataFrame, max_load: float) -> str:
    """The dominance intervals in words (Markdown list), or a sentence saying there are none."""
    found = dominance(table)
    if not found:
        return ("No swept method has a lower RMSE change than another at equal load with "
                "non-overlapping 95% CIs anywhere on their common load range.\n")
    lines = [
        f"- {DISPLAY_NAMES.get(d['better'], d['better'])} has a lower RMSE change than "
        f"{DISPLAY_NAMES.get(d['worse'], d['worse'])} at loads "
        f"{d['load_from']:.1f}-{d['load_to']:.1f} of {max_load:g} attempted transmissions (CIs apart)."
        for d in found
    ]
    return "\n".join(lines) + "\n"
