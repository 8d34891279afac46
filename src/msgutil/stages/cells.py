"""The cell stages after simulation: collect every cell file into Parquet tables, and choose
the paper-matched environment (from candidate scenes' Always cells) and the team-matched one
(from candidate scenes and GP length scales' Always and Never cells). (The cell jobs
themselves call ``msgutil.experiment.cells.simulate_batch``.)
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from msgutil.config import TEAM_METHODS
from msgutil.experiment import collect as cell_files
from msgutil.files import atomic_path, read_yaml, write_yaml
from msgutil.numerics import commit
from msgutil.stats import analysis


def collect(json_paths, steps_paths, out_cells, out_steps) -> None:
    """Collect every cell into Parquet tables (see ``msgutil.experiment.collect.collect``)."""
    cells_df, steps_df = cell_files.collect(json_paths, steps_paths)
    for frame, out in ((cells_df, out_cells), (steps_df, out_steps)):
        with atomic_path(out) as tmp:
            frame.to_parquet(tmp, index=False)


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
