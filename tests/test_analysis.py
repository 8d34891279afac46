"""Table I, percent changes, the handshake Wilcoxon test, writers and step series."""

import json
import math

import numpy as np
import pandas as pd
import pytest
import scipy.stats

from msgutil.stats import analysis


def _cells(rows):
    """rows: (method, quantile_set, seed, handshake, attempted, successful, rmse)."""
    cols = ["method", "quantile_set", "seed", "handshake", "attempted", "successful", "rmse"]
    frame = pd.DataFrame(rows, columns=cols)
    return frame.assign(threshold=2.8e-4)


@pytest.fixture
def tiny():
    """One set, two seeds; handshake cells carry absurd values that must be ignored."""
    return _cells([
        ("always", "q", 0, False, 120, 60, 0.10),
        ("always", "q", 1, False, 120, 40, 0.20),
        ("action", "q", 0, False, 60, 45, 0.09),
        ("action", "q", 1, False, 90, 20, 0.25),
        ("never", "q", 0, False, 0, 0, 0.20),
        ("never", "q", 1, False, 0, 0, 0.30),
        ("action", "q", 0, True, 3, 3, 9.0),
        ("always", "q", 0, True, 999, 999, 9.0),
    ])


def test_table_one_hand_computed(tiny):
    table = analysis.table_one(tiny)
    assert list(table.index) == ["Action", "Always", "Never"]
    assert list(table.columns) == analysis.TABLE_COLUMNS
    action = table.loc["Action"]
    assert action["attempted_mean"] == 75.0
    assert action["attempted_sd"] == pytest.approx(np.sqrt(450.0))  # ddof=1 of (60, 90)
    assert action["successful_mean"] == 32.5
    assert action["successful_sd"] == pytest.approx(np.sqrt(312.5))
    # per pair: attempted decrease 50%, 25%; successful decrease 25%, 50%; RMSE -10%, +25%
    assert action["attempted_median_decrease_pct"] == pytest.approx(37.5)
    assert action["successful_median_decrease_pct"] == pytest.approx(37.5)
    assert action["rmse_median_increase_pct"] == pytest.approx(7.5)
    never = table.loc["Never"]
    assert never["attempted_median_decrease_pct"] == 100.0
    assert never["rmse_median_increase_pct"] == pytest.approx(75.0)  # +100%, +50%
    # the text's reading: mean RMSE over the same pairs, (0.09 + 0.25) / 2 = 0.17 against 0.15
    assert action["rmse_mean_increase_pct"] == pytest.approx(100 * (0.17 / 0.15 - 1))
    assert never["rmse_mean_increase_pct"] == pytest.approx(100 * (0.25 / 0.15 - 1))
    assert action["rmse_changed_share_pct"] == never["rmse_changed_share_pct"] == 100.0
    assert np.isnan(table.loc["Always", "rmse_mean_increase_pct"])


def test_mean_change_and_changed_share_by_hand():
    """Reading (b) is not the mean of the paired changes, and ties count as unchanged."""
    value, always = np.array([0.1, 0.3, 0.2, np.nan]), np.array([0.1, 0.1, 0.2 + 1e-12, 0.5])
    # pairs 1-3 (the 4th has no value): means 0.2 and 0.4/3; paired changes 0, +200 %, tie
    assert analysis.mean_change_pct(value, always[:4]) == pytest.approx(100 * (0.2 / ((0.4 + 1e-12) / 3) - 1))
    assert np.nanmean(100 * (value - always) / always) == pytest.approx(200 / 3)  # the other, wrong reading
    pct = 100 * analysis.paired_difference(value, always) / always
    assert analysis.changed_share_pct(pct) == pytest.approx(100 / 3)
    assert analysis.mean_change_pct([0.2, 0.1], [0.1, 0.2]) == 0.0  # equal means: exactly no change
    rows = np.array([[0.1, 0.2], [0.3, 0.3]])
    assert analysis.mean_change_pct(rows, np.full((2, 2), 0.2), axis=1).tolist() == pytest.approx([-25.0, 50.0])


def test_always_row_is_full_load_with_no_change():
    rows = [("always", s, seed, False, 120, 50 + seed, 0.1) for s in ("a", "b") for seed in range(3)]
    table = analysis.table_one(_cells(rows))
    always = table.loc["Always"]
    assert (always["attempted_mean"], always["attempted_sd"]) == (120.0, 0.0)
    change = ["attempted_median_decrease_pct", "successful_median_decrease_pct", "rmse_median_increase_pct"]
    assert always[change].isna().all()


def test_percent_change_sign_convention(tiny):
    up = analysis.percent_change_vs_always(tiny, "attempted")
    down = analysis.percent_change_vs_always(tiny, "attempted", decrease=True)
    action = up[up["method"] == "action"]
    assert list(action["pct_change"]) == [-50.0, -25.0]  # fewer messages: negative change
    np.testing.assert_allclose(down["pct_change"], -up["pct_change"])
    assert set(up["method"]) == {"action", "never"}  # Always is the reference, not a row


def test_division_by_zero_is_nan_and_excluded_from_median(tiny):
    cells = tiny.copy()
    cells.loc[(cells["method"] == "always") & (cells["seed"] == 1) & ~cells["handshake"], "successful"] = 0
    changes = analysis.percent_change_vs_always(cells, "successful", decrease=True)
    action = changes[changes["method"] == "action"].set_index("seed")["pct_change"]
    assert action[0] == pytest.approx(25.0) and np.isnan(action[1])
    table = analysis.table_one(cells)
    assert table.loc["Action", "successful_median_decrease_pct"] == pytest.approx(25.0)


def _handshake_cells(differences):
    """Cells whose (method, seed) pairs have the given hs - no_hs RMSE differences."""
    rows = []
    for i, d in enumerate(differences):
        method = "always" if d == 0 else "action"
        rows += [(method, "q", i, False, 10, 5, 1.0), (method, "q", i, True, 10, 5, 1.0 + d)]
    rows.append(("never", "q", 0, False, 0, 0, 3.0))
    return _cells(rows)


DIFFS = [0, 0, -1.0, -2.0, -3.0, 0.5, -4.0, -5.0, 1.5, -6.0]


def test_wilcoxon_rank_sums_by_hand():
    stats = analysis.handshake_wilcoxon(_handshake_cells(DIFFS))
    assert stats["n_pairs"] == 10  # Never has no handshake twin and is excluded
    assert stats["n_zero_differences"] == 2
    # wilcox: |d| of the 8 non-zero ranks 0.5->1, 1->2, 1.5->3, 2->4, ..., 6->8; positives 0.5, 1.5
    assert (stats["wilcox"]["r_plus"], stats["wilcox"]["r_minus"]) == (4.0, 32.0)
    # zsplit: zeros take ranks 1 and 2, split half/half; positives get ranks 3 and 5
    assert (stats["zsplit"]["r_plus"], stats["zsplit"]["r_minus"]) == (9.5, 45.5)
    for zero_method, n in (("wilcox", 8), ("zsplit", 10)):
        r = stats[zero_method]
        assert r["T"] == r["r_plus"]  # scipy's one-sided statistic is R+
        assert r["r_plus"] + r["r_minus"] == n * (n + 1) / 2
    assert stats["zsplit"]["T"] != stats["wilcox"]["T"]
    assert stats["zsplit"]["p"] != stats["wilcox"]["p"]


def test_wilcoxon_matches_scipy_and_direction():
    stats = analysis.handshake_wilcoxon(_handshake_cells(DIFFS))
    expected = scipy.stats.wilcoxon(np.array(DIFFS), alternative="less")
    assert stats["wilcox"]["p"] == pytest.approx(expected.pvalue)
    assert stats["headline"] == "wilcox"
    assert stats["direction"] == "handshake lower"
    assert stats["median_difference"] == pytest.approx(-1.5)
    assert stats["median_nonzero_difference"] == pytest.approx(-2.5)
    assert stats["median_difference_by_method"] == {"action": pytest.approx(-2.5), "always": 0.0}
    assert stats["significant_at_0.05"] == (stats["wilcox"]["p"] <= 0.05)
    flipped = analysis.handshake_wilcoxon(_handshake_cells([-d for d in DIFFS]))
    assert flipped["direction"] == "handshake higher"
    assert flipped["wilcox"]["p"] > 0.5 and not flipped["significant_at_0.05"]


def test_wilcoxon_average_ranks_for_ties():
    stats = analysis.handshake_wilcoxon(_handshake_cells([1.0, -1.0, -2.0]))
    assert (stats["wilcox"]["r_plus"], stats["wilcox"]["r_minus"]) == (1.5, 4.5)
    assert stats["wilcox"]["T"] == 1.5


def test_direction_ignores_exact_ties_from_always():
    # median over all pairs is 0 (many Always ties), the non-zero ones lean lower
    stats = analysis.handshake_wilcoxon(_handshake_cells([0, 0, 0, 0, -1.0, -2.0, 0.5]))
    assert stats["median_difference"] == 0.0
    assert stats["direction"] == "handshake lower"


@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")  # scipy's z for all ties
def test_all_pairs_tied_leave_the_non_zero_median_undefined(tmp_path):
    stats = analysis.handshake_wilcoxon(_handshake_cells([0.0, 0.0, 0.0]))
    assert stats["n_zero_differences"] == 3 and stats["median_difference"] == 0.0
    assert math.isnan(stats["median_nonzero_difference"])
    assert stats["direction"] == "no difference"
    analysis.write_rounded_json(stats, tmp_path / "stats.json")
    assert json.loads((tmp_path / "stats.json").read_text())["median_nonzero_difference"] is None


def test_write_rounded_json_is_stable_and_rounded(tmp_path):
    obj = {"b": 0.1 + 0.2, "a": [np.float64(1 / 3), np.int64(2), np.bool_(True)], "c": float("nan")}
    analysis.write_rounded_json(obj, tmp_path / "one.json")
    analysis.write_rounded_json(dict(reversed(list(obj.items()))), tmp_path / "two.json")
    text = (tmp_path / "one.json").read_text()
    assert text == (tmp_path / "two.json").read_text()
    data = json.loads(text)
    assert list(data) == ["a", "b", "c"]
    assert data == {"a": [0.333333333, 2, True], "b": 0.3, "c": None}  # RMSE units: 9 decimals


def test_write_rounded_json_rounds_each_key_by_its_unit(tmp_path):
    """p-values keep 6 significant digits, ranks 6 decimals, RMSE differences 9 decimals;
    a key's unit reaches its nested values, and a difference below the resolution is 0."""
    obj = {"p": 1.23456789e-7, "T": 10.5000000001, "per_seed": {"1": -7.1e-16, "2": 1.2345678912e-5},
           "wilcox": {"p": 0.0123456789}}
    analysis.write_rounded_json(obj, tmp_path / "x.json")
    text = (tmp_path / "x.json").read_text()
    assert json.loads(text) == {"p": 1.23457e-7, "T": 10.5, "per_seed": {"1": 0.0, "2": 1.2346e-5},
                                "wilcox": {"p": 0.0123457}}
    assert "-0.0" not in text


def test_write_table_formats_and_is_byte_identical(tiny, tmp_path):
    table = analysis.table_one(tiny)
    outputs = []
    for run in ("one", "two"):
        paths = [tmp_path / f"{run}.{ext}" for ext in ("csv", "md", "tex")]
        analysis.write_table(analysis.table_one(tiny.sample(frac=1, random_state=3)), *paths)
        outputs.append([p.read_bytes() for p in paths])
    assert outputs[0] == outputs[1]
    csv, md, tex = (b.decode() for b in outputs[0])
    lines = csv.splitlines()
    assert lines[0] == "method," + ",".join(analysis.TABLE_COLUMNS)
    assert lines[1] == "Action,75.0000,21.2132,37.5000,32.5000,17.6777,37.5000,7.5000,13.3333,100.0000"
    assert lines[2].startswith("Always,120.0000,0.0000,,")
    assert pd.read_csv(tmp_path / "one.csv", index_col="method").round(4).equals(table.round(4))
    assert "| Action | (75.0, 21.21) | 37.5% | (32.5, 17.68) | 37.5% | 7.5% | 13.33% |" in md
    assert "\\begin{tabular}{c||cc|cc|c|c}" in tex
    assert "Action & (75.0, 21.21) & 37.5\\% & (32.5, 17.68) & 37.5\\% & 7.5\\% & 13.33\\% \\\\" in tex
    assert "Always & (120.0, 0.0) & -- & (50.0, 14.14) & -- & -- & -- \\\\" in tex


def test_step_series_hand_computed():
    rows = []
    for seed, attempted in ((0, [3, 0, 3]), (1, [3, 3, 0])):
        for step, a in enumerate(attempted):
            rows.append(dict(method="reward", quantile_set="q", seed=seed, handshake=False, step=step,
                             robot=step % 2, row=0, col=0, utility=1.0, sent=a > 0, attempted=a,
                             successful=a // 3))
    rows.append(dict(method="reward", quantile_set="q", seed=0, handshake=True, step=0, robot=0, row=0,
                     col=0, utility=1.0, sent=True, attempted=300, successful=300))
    series = analysis.step_series(pd.DataFrame(rows).sample(frac=1, random_state=0))
    assert list(series.columns) == ["method", "step", "attempted", "successful", "cumulative_attempted"]
    assert list(series["step"]) == [0, 1, 2]
    assert list(series["attempted"]) == [3.0, 1.5, 1.5]
    assert list(series["successful"]) == [1.0, 0.5, 0.5]
    assert list(series["cumulative_attempted"]) == [3.0, 4.5, 6.0]


def test_step_series_always_reaches_full_load():
    steps = pd.DataFrame(dict(method="always", quantile_set="q", seed=0, handshake=False, step=range(40),
                              robot=0, row=0, col=0, utility=np.inf, sent=True, attempted=3, successful=1))
    series = analysis.step_series(steps)
    assert series["cumulative_attempted"].iloc[-1] == 120.0
