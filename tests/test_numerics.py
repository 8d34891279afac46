"""The numerical contract's three rules: snapping, the tie rule, committed precision."""

import math

import numpy as np
import pandas as pd
import pytest

from msgutil.numerics import TIE_RTOL, commit, commit_columns, paired_difference, snap
from msgutil.stats import analysis, inference


def test_snap_rounds_to_six_significant_digits_and_absorbs_last_bit_noise():
    assert snap(3.027649420098668) == snap(3.027649419981919) == 3.02765  # the two CPUs' fits
    assert snap(2.8e-4) == 2.8e-4 and snap(0.0) == 0.0 and snap(-1.234567e-5) == -1.23457e-5
    assert snap(123456789.0) == 123457000.0
    assert math.isnan(snap(float("nan")))


def test_tie_rule_sets_differences_within_1e9_relative_to_zero():
    a = np.array([0.1, 0.1, 0.1, 0.0, 5.0])
    b = a + np.array([-4.3e-14, 0.1 * TIE_RTOL, 0.1 * 2 * TIE_RTOL, 0.0, -1.0])
    d = paired_difference(a, b)
    assert d[0] == 0.0 and d[1] == 0.0 and d[3] == 0.0  # a patch_5m-sized tie, the boundary, equal
    assert d[2] == pytest.approx(-0.2 * TIE_RTOL) and d[4] == 1.0  # beyond the tie: kept exactly
    assert paired_difference(1.0, 1.0 + 2e-9) == pytest.approx(-2e-9)


def test_commit_rounds_by_unit_and_writes_tiny_values_as_zero():
    assert commit(-7.1e-16, "rmse") == 0.0 and math.copysign(1, commit(-7.1e-16, "rmse")) == 1.0
    assert commit(12.345678, "pct") == 12.3457 and commit(-0.00004, "pct") == 0.0
    assert commit(41.7107361, "count") == 41.710736
    assert commit(-8.848302111e-06, "rmse") == commit(-8.848302106e-06, "rmse") == -8.848e-06
    assert commit(0.000123456789, "p") == 0.000123457
    assert np.array_equal(commit(np.array([[1.23456, np.nan]]), "pct"), np.array([[1.2346, np.nan]]), equal_nan=True)
    with pytest.raises(KeyError):
        commit(1.0, "metres")


def test_commit_columns_uses_each_rows_unit():
    frame = pd.DataFrame({"x": [1.234567891, 1.234567891], "u": ["pct", "rmse"]})
    assert commit_columns(frame, ["x"], frame["u"])["x"].tolist() == [1.2346, 1.234567891]
    assert frame["x"].tolist() == [1.234567891, 1.234567891]  # a copy


def _cells(always_rmse: float, method_rmse: float) -> pd.DataFrame:
    rows = []
    for method, rmse in (("always", always_rmse), ("reward", method_rmse)):
        for handshake in (False, True):
            rows.append({"method": method, "quantile_set": "q", "seed": 0, "handshake": handshake,
                         "threshold": 0.0, "attempted": 3, "successful": 2, "rmse": rmse})
    return pd.DataFrame(rows)


def test_a_last_bit_difference_is_no_change_in_table_one_or_the_handshake_tests():
    """A -4.3e-14 RMSE difference (two orders of the same sums) is a tie everywhere."""
    cells = _cells(0.1, 0.1 - 4.3e-14)
    cells.loc[(cells["method"] == "reward") & cells["handshake"], "rmse"] = 0.1 - 8.6e-14
    pairs = analysis.percent_change_vs_always(cells, "rmse")
    assert pairs["pct_change"].tolist() == [0.0]
    assert analysis.table_one(cells).loc["Reward", "rmse_median_increase_pct"] == 0.0
    hs = analysis.handshake_pairs(cells)
    assert hs["difference"].tolist() == [0.0, 0.0]
    assert analysis.handshake_wilcoxon(cells)["n_zero_differences"] == 2
    per_seed = inference.handshake_seed_differences(cells)
    assert per_seed.tolist() == [0.0]


def test_a_real_difference_is_kept():
    pairs = analysis.percent_change_vs_always(_cells(0.1, 0.11), "rmse")
    assert pairs["pct_change"].tolist() == [pytest.approx(10.0)]
