"""The cell stages after simulation: collect every cell file, and a root's published cells, into
Parquet tables, and choose the paper-matched environment (from candidate scenes' Always
cells) and the team-matched one (from candidate scenes and GP length scales' Always and
Never cells). (The cell jobs themselves call ``msgutil.experiment.cells.simulate_batch``.)
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from msgutil.config import TEAM_METHODS
from msgutil.experiment import cells as experiment_cells, collect as cell_files, published as published_data
from msgutil.files import atomic_path, read_yaml, write_json, write_yaml
from msgutil.numerics import commit
from msgutil.stats import analysis


def collect(json_paths, steps_paths, out_cells, out_steps, published=(), experiment: dict | None = None,
            provenance: tuple | None = None) -> None:
    """Collect every cell into Parquet tables (see ``msgutil.experiment.collect.collect``); with
    ``published`` (a root's published cells and steps tables) those rows join the simulated
    cells, in the order of ``cells(experiment)`` (the root's {"experiment": section}). With
    ``provenance`` (JSON path, config hash) the tables' provenance, which ``msgutil publish``
    records, is written beside them (``published.provenance``)."""
    cells_df, steps_df = cell_files.collect(json_paths, steps_paths) if json_paths else (None, None)
    if published:
        tables = tuple(pd.read_parquet(path) for path in published)
        simulated = (cells_df, steps_df) if json_paths else tuple(t.iloc[:0] for t in tables)
        cells_df, steps_df = published_data.merge(tables, simulated, experiment_cells.cells(experiment))
    for frame, out in ((cells_df, out_cells), (steps_df, out_steps)):
        with atomic_path(out) as tmp:
            frame.to_parquet(tmp, index=False)
    if provenance is not None:
        path, config_sha256 = provenance
        write_json(published_data.provenance(config_sha256, cells_df), path)


def match_environment(grid: dict, cells_parquets, target: float, out_yaml) -> None:
    """The paper-matched scene: of the candidate scenes ``grid`` ({name: scene overrides},
    in the order of ``cells_parquets``, their Always-only collected cells), the one whose
    mean successful transmissions of Always is closest to ``target`` (first on a tie)."""
    rows = {}
    for (name, scene_overrides), path in zip(grid.items(), cells_parquets, strict=True):
        mean = commit(analysis.always_successful_mean(pd.read_parquet(path)), "count")
        rows[name] = {"scene": scene_overrides, "always_successful_mean": mean, "distance": commit(abs(mean - target), "count")}
    chosen = min(rows, key=lambda name: rows[name]["distance"])
    record = {"target_successful": target, "candidates": rows, "chosen": chosen, "scene": rows[chosen]["scene"]}
    write_yaml(record, out_yaml)


def match_team(grid: dict, cells_parquets, gp_yamls, team: dict, out_yaml) -> None:
    """The team-matched environment: of the candidates ``grid`` ({name: overrides with scene and
    gp.fixed}, aligned with ``cells_parquets``, their Always and Never collected cells, and
    ``gp_yamls``, their GP files), the one nearest ``team``'s targets by its distance.

    Each candidate's values are Always's mean successful transmissions S and Never's median
    RMSE increase R (Table I's reading), at their committed resolution; the distance is
    |S / S* - 1| + |R / R* - 1| (relative_l1) or the root of their squares (relative_l2).
    Raises ValueError if a candidate's cells hold another method.
    """
    targets = (team["target_successful"], team["target_never_rmse_pct"])
    rows = {}
    for (name, overrides), cells_path, gp_path in zip(grid.items(), cells_parquets, gp_yamls, strict=True):
        cells = pd.read_parquet(cells_path)
        extra = sorted(set(cells["method"]) - set(TEAM_METHODS))
        if extra:
            raise ValueError(f"{cells_path}: match_team reads Always and Never cells only, found {extra}")
        values = (
            commit(analysis.always_successful_mean(cells), "count"),
            commit(analysis.table_one(cells).loc["Never", "rmse_median_increase_pct"], "pct"),
        )
        gaps = np.array([v / t - 1 for v, t in zip(values, targets)])
        distance = np.abs(gaps).sum() if team["distance"] == "relative_l1" else np.sqrt((gaps**2).sum())
        hyper = read_yaml(gp_path)
        rows[name] = {
            **overrides,
            "always_successful_mean": values[0],
            "never_rmse_median_increase_pct": values[1],
            "distance": commit(distance, "count"),
            "gp_hyperparameters": {k: hyper[k] for k in ("length_scale_m", "signal_var", "mean")},
        }
    chosen = min(rows, key=lambda name: rows[name]["distance"])
    record = {
        "targets": {"always_successful_mean": targets[0], "never_rmse_median_increase_pct": targets[1]},
        "distance": team["distance"],
        "candidates": rows,
        "chosen": chosen,
        "scene": rows[chosen]["scene"],
        "gp_fixed": rows[chosen]["gp"]["fixed"],
    }
    write_yaml(record, out_yaml)
