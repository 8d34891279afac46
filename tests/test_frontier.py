"""The load-accuracy frontier: table rows, bootstrap bounds, dominance, thresholds."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from msgutil.experiment import cells as experiment
from msgutil.numerics import snap
from msgutil.stats import frontier
from msgutil.stages import calibration as pipeline

SETS = ("quartiles", "extrema")


def cells(method: str, seeds, attempted, rmse, handshake=False) -> pd.DataFrame:
    """One cell per (set, seed) with the given per-seed attempted counts and RMSEs."""
    rows = [
        {"method": method, "quantile_set": q, "seed": s, "handshake": handshake, "threshold": 0.0,
         "attempted": a, "successful": a // 2, "rmse": r, "field_rmse": r**0.5}
        for q in SETS for s, a, r in zip(seeds, attempted, rmse)
    ]
    return pd.DataFrame(rows)


SEEDS = [0, 1, 2, 3]
POINT = pd.concat([
    cells("always", SEEDS, [120] * 4, [1.0, 2.0, 4.0, 8.0]),
    cells("never", SEEDS, [0] * 4, [1.5, 3.0, 6.0, 12.0]),            # +50% in every pair
    cells("always", SEEDS, [120] * 4, [9.0] * 4, handshake=True),      # ignored: handshake arm
])


def test_rows_give_exact_loads_and_errors_against_always():
    sweep = {0: cells("action", SEEDS, [120] * 4, [1.0, 2.0, 4.0, 8.0]),
             50: cells("action", SEEDS, [60, 62, 64, 66], [1.1, 2.2, 4.4, 8.8])}  # +10% everywhere
    thresholds = {0: {"action": 0.0}, 50: {"action": 1e-4}}
    table = frontier.frontier_table(POINT, sweep, thresholds, 2000, 0)
    assert list(table.columns) == frontier.COLUMNS
    assert list(table["method"]) == ["action", "action", "always", "never"]
    rows = table.set_index(["method", "percentile"], drop=False)
    assert rows.loc[("action", 50), "attempted_mean"] == pytest.approx(63.0)
    assert rows.loc[("action", 50), "rmse_change_pct"] == pytest.approx(10.0)
    assert rows.loc[("action", 50), "threshold"] == 1e-4
    assert rows.loc[("action", 0), "attempted_mean"] == 120.0
    always = table[table["method"] == "always"].iloc[0]
    never = table[table["method"] == "never"].iloc[0]
    assert always["attempted_mean"] == 120 and always["rmse_change_pct"] == 0
    assert never["attempted_mean"] == 0 and never["rmse_change_pct"] == pytest.approx(50.0)
    # a constant per-pair change has a zero-width CI whatever seeds are drawn
    assert never["rmse_change_ci_low"] == pytest.approx(50.0) and never["rmse_change_ci_high"] == pytest.approx(50.0)
    # a varying load: the CI lies within the per-seed range and holds the estimate
    a50 = rows.loc[("action", 50)]
    assert 60 <= a50["attempted_ci_low"] <= a50["attempted_mean"] <= a50["attempted_ci_high"] <= 66
    assert a50["attempted_ci_low"] < a50["attempted_ci_high"]
    assert (table["n_cells"] == 8).all()


def test_table_is_seeded_and_deterministic():
    sweep = {10: cells("reward", SEEDS, [100, 90, 80, 70], [1.2, 2.0, 4.4, 8.0])}
    one = frontier.frontier_table(POINT, sweep, {10: {"reward": 1.0}}, 2000, 3)
    two = frontier.frontier_table(POINT, sweep, {10: {"reward": 1.0}}, 2000, 3)
    pd.testing.assert_frame_equal(one, two)


def curve(method, loads, errors, half_width):
    n = len(loads)
    return pd.DataFrame({
        "method": method, "percentile": np.arange(n) * 10.0, "threshold": 0.0,
        "attempted_mean": loads, "attempted_ci_low": loads, "attempted_ci_high": loads,
        "rmse_change_pct": errors, "rmse_change_ci_low": np.asarray(errors) - half_width,
        "rmse_change_ci_high": np.asarray(errors) + half_width, "n_cells": 1,
    })


def test_dominance_finds_the_load_range_where_cis_are_apart():
    # Action: error 0 everywhere (+-1); Reward: error falls from 10 at load 20 to 0 at load 100 (+-1)
    table = pd.concat([curve("action", [20.0, 100.0], [0.0, 0.0], 1.0),
                       curve("reward", [20.0, 100.0], [10.0, 0.0], 1.0)])
    found = frontier.dominance(table)
    assert [(d["better"], d["worse"]) for d in found] == [("action", "reward")]
    # apart while 10 - 10 (x - 20) / 80 - 1 > 1, i.e. below load 84
    assert found[0]["load_from"] == pytest.approx(20.0)
    assert 83.0 <= found[0]["load_to"] < 84.0
    assert "Action has a lower RMSE change than Reward" in frontier.dominance_text(table, 120)


def test_no_dominance_when_cis_overlap_or_loads_do_not():
    overlapping = pd.concat([curve("action", [20.0, 100.0], [0.0, 0.0], 5.0),
                             curve("reward", [20.0, 100.0], [4.0, 4.0], 5.0)])
    assert frontier.dominance(overlapping) == []
    disjoint_loads = pd.concat([curve("action", [0.0, 10.0], [0.0, 0.0], 0.1),
                                curve("reward", [50.0, 60.0], [9.0, 9.0], 0.1)])
    assert frontier.dominance(disjoint_loads) == []
    assert "No swept method" in frontier.dominance_text(overlapping, 120)


def test_runs_of_true():
    assert frontier._runs(np.array([1, 1, 0, 1, 0, 0, 1, 1, 1], dtype=bool)) == [(0, 1), (3, 3), (6, 8)]
    assert frontier._runs(np.zeros(4, dtype=bool)) == []


def test_frontier_thresholds_are_percentiles_and_zero_at_percentile_zero(tmp_path):
    utilities = pd.DataFrame({
        "quantile_set": "extrema",
        "utility": ["reward"] * 5 + ["ego_reward"] * 5,
        "value": [1.0, 2.0, 3.0, 4.0, 5.0, 10.0, 20.0, 30.0, 40.0, 50.0],
    })
    csv = tmp_path / "utilities.csv"
    utilities.to_csv(csv, index=False)
    pipeline.frontier_thresholds(csv, 50, tmp_path / "p50.yaml")
    pipeline.frontier_thresholds(csv, 0, tmp_path / "p0.yaml")
    p50 = experiment.read_thresholds(tmp_path / "p50.yaml")
    p0 = experiment.read_thresholds(tmp_path / "p0.yaml")
    assert p50 == {"reward": 3.0, "ego_reward": 30.0}
    assert p0 == {"reward": 0.0, "ego_reward": 0.0}


def test_the_controls_root_thresholds_distance_at_its_percentiles_and_its_atom(tmp_path):
    # distance's calibration utilities: 4 of 10 at the atom 0.5, the others above it
    distance = [0.5, 0.5, 0.5, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99]
    utilities = pd.DataFrame({"quantile_set": "extrema", "utility": ["distance"] * 10 + ["reward"] * 2,
                              "value": distance + [1.0, 2.0]})
    csv = tmp_path / "utilities.csv"
    utilities.to_csv(csv, index=False)
    settings = ["distance_q70", "distance_a25", "random_p85"]
    pipeline.frontier_control_thresholds(csv, settings, tmp_path / "controls.yaml")
    thresholds = experiment.read_thresholds(tmp_path / "controls.yaml")
    assert thresholds == {"distance_q70": snap(float(np.percentile(distance, 70))), "distance_a25": 0.5}
    # at the atom with s = 0.25 it sends, in expectation, the 6 above plus a quarter of the 4 at it:
    # 7 of 10 calibration utilities, so the setting sits at their 30th percentile
    percentile_of = pipeline.read_yaml(tmp_path / "controls.yaml")["percentile_of"]
    assert percentile_of == {"distance_q70": 70, "distance_a25": 30.0, "random_p85": 15.0}


def test_the_dense_control_settings_are_distance_and_random_rows_at_their_percentiles():
    sweep = {0: cells("action", SEEDS, [120] * 4, [1.0, 2.0, 4.0, 8.0]),
             None: pd.concat([cells("distance_a25", SEEDS, [90] * 4, [1.0, 2.0, 4.0, 8.0]),
                              cells("distance_q70", SEEDS, [30] * 4, [1.5, 3.0, 6.0, 12.0]),
                              cells("random_p85", SEEDS, [100] * 4, [1.0, 2.0, 4.0, 8.0])])}
    thresholds = {0: {"action": 0.0}, None: {"distance_a25": 0.5, "distance_q70": 0.8}}
    percentile_of = {0: {}, None: {"distance_a25": 30.0, "distance_q70": 70, "random_p85": 15.0}}
    table = frontier.frontier_table(POINT, sweep, thresholds, 200, 0, percentile_of)
    rows = table.set_index(["method", "percentile"])
    assert rows.loc[("distance", 30.0), "threshold"] == 0.5 and rows.loc[("distance", 30.0), "send_at_atom"] == 0.25
    assert rows.loc[("distance", 70.0), "threshold"] == 0.8 and np.isnan(rows.loc[("distance", 70.0), "send_at_atom"])
    assert rows.loc[("distance", 70.0), "rmse_change_pct"] == pytest.approx(50.0)
    assert rows.loc[("random", 15.0), "threshold"] == pytest.approx(0.15)
    assert rows.loc[("random", 15.0), "attempted_mean"] == 100
