"""The cell stages after simulation: collect every cell file into Parquet tables, and choose
the paper-matched environment from candidate scenes' collected cells. (The cell jobs
themselves call ``msgutil.experiment.cells.simulate_batch``.)
"""

from __future__ import annotations

import pandas as pd

from msgutil.experiment import cells as experiment, collect as cell_files
from msgutil.files import atomic_path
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
    experiment.write_yaml(record, out_yaml)
