"""Collect the cell files (one JSON summary and one CSV step log per cell) into tables.

Every cell is validated as it is read (``read_cell``), so a hand-edited, truncated or
inconsistent file fails with its name instead of entering the statistics.
"""

from __future__ import annotations

import math

import pandas as pd

from msgutil.experiment.cells import CELL_KEYS
from msgutil.files import read_json
from msgutil.sim.mission import check_counts


class CellFileError(ValueError):
    """A cell file read back by ``collect`` is unreadable or inconsistent; the message names it."""


# Summary keys ``collect`` uses and their JSON types (float also accepts an integer).
CELL_SCHEMA = {
    "method": str,
    "quantile_set": str,
    "seed": int,
    "handshake": bool,
    "threshold": float,
    "attempted": int,
    "successful": int,
    "rmse": float,
    "field_rmse": float,
    "n_robots": int,
    "budget": int,
}
STEP_COLUMNS = ["step", "robot", "row", "col", "utility", "sent", "attempted", "successful", "reached"]


def _type_ok(value, kind) -> bool:
    if isinstance(value, bool):
        return kind is bool
    return isinstance(value, (int, float) if kind is float else kind)


def read_cell(json_path, steps_path) -> tuple[dict, pd.DataFrame]:
    """(summary, steps frame) of one cell, validated; raises CellFileError naming the bad file.

    Checks the summary's keys and types, a finite non-negative RMSE, the message counts
    (``mission.check_counts``), and that the step log has N * B rows whose attempted and
    successful sums equal the summary's (a hand-edited or truncated file fails).
    """
    try:
        summary = read_json(json_path)
    except (OSError, ValueError) as err:
        raise CellFileError(f"{json_path}: not a readable cell summary ({err})") from None
    if not isinstance(summary, dict):
        raise CellFileError(f"{json_path}: a cell summary must be a JSON object")
    for key, kind in CELL_SCHEMA.items():
        if not _type_ok(summary.get(key), kind):
            raise CellFileError(f"{json_path}: key {key!r} is {summary.get(key)!r}, expected a {kind.__name__}")
    for key in ("rmse", "field_rmse"):
        if not (math.isfinite(summary[key]) and summary[key] >= 0):
            raise CellFileError(f"{json_path}: {key} {summary[key]!r} is not a finite non-negative number")
    try:
        check_counts(summary, summary["method"])
    except RuntimeError as err:
        raise CellFileError(f"{json_path}: {err}") from None
    try:
        frame = pd.read_csv(steps_path, keep_default_na=False, na_values=["", "nan", "NaN"], dtype={"reached": str})
    except (OSError, ValueError) as err:
        raise CellFileError(f"{steps_path}: not a readable step log ({' '.join(str(err).split())})") from None
    missing = [c for c in STEP_COLUMNS if c not in frame.columns]
    n_steps = summary["n_robots"] * summary["budget"]
    if missing or len(frame) != n_steps:
        raise CellFileError(
            f"{steps_path}: expected {n_steps} steps with columns {', '.join(STEP_COLUMNS)}; "
            f"found {len(frame)} rows" + (f", missing {', '.join(missing)}" if missing else "")
        )
    for key in ("attempted", "successful"):
        total = pd.to_numeric(frame[key], errors="coerce").sum()
        if total != summary[key]:
            raise CellFileError(f"{steps_path}: its {key} steps sum to {total}, but {json_path} says {summary[key]}")
    return summary, frame


def collect(json_paths, steps_paths) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(cells, steps): one row per cell and one row per (cell, step), in the given order.

    Every cell is validated first (``read_cell``); a bad file raises CellFileError.
    """
    if len(json_paths) != len(steps_paths):
        raise ValueError(f"{len(json_paths)} cell summaries but {len(steps_paths)} step logs")
    cells = [read_cell(j, s) for j, s in zip(json_paths, steps_paths)]
    summaries = [summary for summary, _ in cells]
    cells_df = pd.DataFrame({key: [s[key] for s in summaries] for key in [*CELL_KEYS, "threshold", "attempted", "successful", "rmse", "field_rmse"]})
    frames = [frame.assign(**{key: summary[key] for key in CELL_KEYS})[CELL_KEYS + list(frame.columns)] for summary, frame in cells]
    return cells_df, pd.concat(frames, ignore_index=True)
