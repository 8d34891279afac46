"""Paired comparisons at equal load (msgutil.stats.paired): widths against closed forms, the
verdict at its boundaries, the simultaneous band, below Always."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from msgutil.stats import controls, frontier, paired

SETS = ("quartiles", "extrema")
Z = 1.959963984540054  # the standard normal's 97.5% quantile


def cells(method, seeds, attempted, rmse) -> pd.DataFrame:
    """One cell per (set, seed); the same per-seed RMSE in both sets."""
    return pd.DataFrame([
        {"method": method, "quantile_set": q, "seed": s, "handshake": False, "threshold": 0.0,
         "attempted": a, "successful": a // 2, "rmse": r, "field_rmse": r}
        for q in SETS for s, a, r in zip(seeds, attempted, rmse)
    ])


def correlated(n: int, rho: float, sd: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Two (n,) normal samples with correlation ``rho`` and standard deviation ``sd``."""
    rng = np.random.default_rng(seed)
    a, b = rng.standard_normal((2, n))
    return sd * a, sd * (rho * a + math.sqrt(1 - rho**2) * b)


def synthetic_frontier(x: np.ndarray, y: np.ndarray, n_resamples: int):
    """A frontier whose utility ``action`` has per-seed mean-RMSE change x (pp) at loads 40 and 80,
    and whose control ``distance`` has y at loads 50, 60 and 70; Always's RMSE is 1 in every cell,
    so each point's change of the mean RMSE is the mean of its per-seed values."""
    seeds = np.arange(len(x))
    point = pd.concat([cells("always", seeds, [120] * len(x), [1.0] * len(x)),
                       cells("never", seeds, [0] * len(x), [2.0] * len(x))])
    sweep = {}
    for pct, load in ((10, 80), (90, 40)):
        sweep[pct] = cells("action", seeds, [load] * len(x), 1 + x / 100)
    for pct, load in ((20, 70), (40, 60), (60, 50)):
        sweep[pct] = pd.concat([sweep.get(pct, cells("action", [], [], [])), cells("distance", seeds, [load] * len(x),
                                                                                       1 + y / 100)])
    thresholds = {pct: {"action": 0.5, "distance": 0.5} for pct in sweep}
    return frontier.frontier_rows(point, sweep, thresholds, n_resamples, 7)


@pytest.mark.parametrize("rho", [0.0, 0.8])
def test_paired_width_is_the_closed_form_width_of_a_difference_of_correlated_means(rho):
    n = 300
    x, y = correlated(n, rho, 4.0, seed=11)
    table, draws = synthetic_frontier(x, y, 4000)
    summary, _ = paired.compare(table, draws, "action", "distance", "rmse_mean_change_pct", margin=0.01)
    assert summary["n_loads"] == 3 and (summary["load_from"], summary["load_to"]) == (50, 70)
    assert summary["difference"] == pytest.approx(np.mean(y) - np.mean(x), abs=1e-4)
    # sd of the mean difference, sqrt(var(y - x) / n), with the sample's own moments
    closed = 2 * Z * np.std(y - x) / math.sqrt(n)
    # the percentile CI's width has a relative Monte Carlo error of about 1.5% at B = 4000
    assert summary["ci_high"] - summary["ci_low"] == pytest.approx(closed, rel=0.06)
    # the overlap interval adds the two marginal widths: its ratio is (sd x + sd y) / sd(y - x)
    overlap = controls.compare(table, "action", "distance", "rmse_mean_change_pct", 0.01, n)
    ratio = paired.width_ratio(overlap["difference_low"], overlap["difference_high"],
                               summary["ci_low"], summary["ci_high"])
    assert ratio == pytest.approx((np.std(x) + np.std(y)) / np.std(y - x), rel=0.08)
    assert ratio > (2.5 if rho == 0.8 else 1.2)


def test_a_common_shift_of_both_curves_cancels_seed_by_seed():
    # y = x + 1 exactly: the marginal CIs are wide, the difference is 1 in every resample
    x, _ = correlated(40, 0.0, 5.0, seed=3)
    table, draws = synthetic_frontier(x, x + 1.0, 500)
    summary, per_load = paired.compare(table, draws, "action", "distance", "rmse_mean_change_pct", margin=0.5)
    assert (summary["difference"], summary["ci_low"], summary["ci_high"]) == pytest.approx((1.0, 1.0, 1.0), abs=1e-4)
    assert summary["verdict"] == paired.BETTER and summary["n_better_loads"] == 3
    assert (per_load["band_low"] == per_load["difference"]).all()  # no spread: the band is the estimate
    assert controls.compare(table, "action", "distance", "rmse_mean_change_pct", 0.5, 40)["statement"] == controls.UNDECIDED


@pytest.mark.parametrize(("low", "high", "expected"), [
    (0.0, 2.0, paired.UNDECIDED),    # a bound exactly on 0 excludes nothing
    (1e-4, 3.0, paired.BETTER),
    (-3.0, -1e-4, paired.WORSE),
    (-3.0, 0.0, paired.UNDECIDED),
    (-1.0, 1.0, paired.EQUIVALENT),   # within (−δ, δ), δ = 1.84
    (0.1, 1.0, paired.EQUIVALENT),    # equivalence is judged before the direction
    (-1.84, 1.0, paired.UNDECIDED),  # a bound on −δ is not within
    (0.5, 1.84, paired.BETTER),       # on +δ: not equivalent, but it excludes 0
])
def test_verdict_at_its_boundaries(low, high, expected):
    assert paired.verdict(low, high, 1.84) == expected


def test_sup_t_band_covers_all_columns_jointly_and_contains_the_pointwise_band():
    rng = np.random.default_rng(5)
    replicates = rng.standard_normal((4000, 6)) * np.array([1, 2, 3, 1, 1, 0.5])
    low, high = paired.sup_t_band(np.zeros(6), replicates)
    inside = ((replicates >= low) & (replicates <= high)).all(axis=1).mean()
    assert inside == pytest.approx(0.95, abs=0.01)  # joint coverage of the resamples, by construction
    pointwise = np.percentile(replicates, 97.5, axis=0)
    assert (high > pointwise).all()  # wider than each pointwise band
    low1, high1 = paired.sup_t_band(np.zeros(1), replicates[:, :1])
    assert high1[0] == pytest.approx(np.percentile(np.abs(replicates[:, 0]) / replicates[:, 0].std(ddof=1), 95)
                                     * replicates[:, 0].std(ddof=1))


def test_interpolation_sorts_each_resample_by_its_own_loads():
    loads = np.array([[10.0, 30.0], [30.0, 10.0]])  # resample 1 has the points in the other order
    errors = np.array([[0.0, 4.0], [2.0, 0.0]])
    out = paired.interpolate(loads, errors, np.array([10.0, 50.0]), np.array([20.0, 40.0]))
    np.testing.assert_array_equal(out, [[1.0, 2.0], [2.0, 4.0]])  # held at the end point beyond 30


def test_no_common_load_is_said_so():
    x, y = correlated(20, 0.0, 1.0, seed=1)
    table, draws = synthetic_frontier(x, y, 200)
    far = table.assign(attempted_mean=np.where(table["method"] == "distance", 100.0 + table.index,
                                               table["attempted_mean"]))
    summary, per_load = paired.compare(far, draws, "action", "distance", "rmse_mean_change_pct", 1.84)
    assert summary["verdict"] == paired.NO_COMMON_LOAD and per_load.empty


def test_comparisons_keep_the_overlap_rule_beside_the_paired_one():
    x, y = correlated(60, 0.8, 3.0, seed=2)
    table, draws = synthetic_frontier(x, y, 1000)
    overlap = controls.comparisons(table, 1.84, 60)
    found, per_load = paired.comparisons(table, draws, overlap, 1.84)
    assert list(found[["method", "control", "error"]].itertuples(index=False)) == \
        list(overlap[["method", "control", "error"]].itertuples(index=False))
    assert (found["overlap_statement"] == overlap["statement"]).all()
    assert len(per_load) == found["n_loads"].sum()
    decided = found[found["verdict"] != paired.UNDECIDED]
    assert decided["seeds_needed"].isna().all()


def test_below_always_holds_jointly_over_a_curve():
    rng = np.random.default_rng(8)
    n = 200
    x = rng.normal(-3.0, 2.0, n)  # clearly lower error than Always
    y = rng.normal(0.0, 2.0, n)   # no change
    table, draws = synthetic_frontier(x, y, 2000)
    found = paired.below_always(table, draws, "rmse_mean_change_pct")
    action, distance = found[found["method"] == "action"], found[found["method"] == "distance"]
    assert len(action) == 2 and action["below"].all()
    assert not distance["below"].any() and (distance["band_high"] > 0).all()
    # Always and Never are no curve, and a point identical to Always in every seed has no spread
    assert set(found["method"]) == {"action", "distance"}


def found_rows(pairs) -> pd.DataFrame:
    """A frontier_paired frame with one comparison per (overlap statement, paired verdict,
    width ratio) of ``pairs``, every one with two common loads."""
    return pd.DataFrame([
        {"method": "action", "control": "distance", "error": "rmse_change_pct", "n_loads": 2, "load_from": 10.0,
         "load_to": 20.0, "difference": 0.5, "ci_low": -1.0, "ci_high": 2.0, "verdict": said, "n_better_loads": 0,
         "n_worse_loads": 0, "margin": 1.84, "n_seeds": 30, "seeds_needed": 90.0 if said == paired.UNDECIDED else math.nan,
         "overlap_statement": before, "overlap_low": -2.0, "overlap_high": 3.0, "overlap_seeds_needed": 200.0,
         "width_ratio": ratio}
        for before, said, ratio in pairs])


def test_the_paired_reports_counts_cross_the_two_rules():
    from msgutil.reports import paired as report

    found = found_rows([(controls.UNDECIDED, paired.BETTER, 2.0), (controls.UNDECIDED, paired.UNDECIDED, 1.0),
                        (controls.MIXED, paired.EQUIVALENT, 4.0), (controls.EQUIVALENT, paired.EQUIVALENT, math.nan)])
    table = report.counts_table(found)
    assert table[0] == "| Overlap rule \\ paired rule | better | equivalent | undecided | all |"
    assert "| undecided | 1 | 0 | 1 | 2 |" in table and "| mixed | 0 | 1 | 0 | 1 |" in table
    assert table[-1] == "| all | 1 | 2 | 1 | 4 |"
    said = report.open_counts(found)  # open: undecided or mixed before (3), undecided after (1)
    assert said.startswith("Of 4 comparisons with a common load, the overlap rule leaves 3 open")
    assert "the paired rule 1 undecided" in said and "2.00 times as wide" in said and "(1.00 to 4.00)" in said


def test_the_paired_report_says_where_a_curve_is_below_always_and_where_none_is():
    from msgutil.reports import paired as report

    below = pd.DataFrame({"method": ["distance"] * 3, "error": ["rmse_mean_change_pct"] * 3,
                          "percentile": [10.0, 20.0, 30.0], "send_at_atom": [math.nan] * 3,
                          "load": [40.0, 44.0, 60.0], "change": [-9.0, -10.5, -1.0],
                          "band_low": [-15.0, -16.0, -4.0], "band_high": [-1.0, -2.0, 2.0],
                          "below": [True, True, False]})
    assert report.below_always_lines(below, 120) == [
        "- Distance-only, Mean RMSE change: 2 of its 3 points, at loads (of 120) 40.0 (-9.00 %), 44.0 (-10.50 %)."]
    assert "Distance-only (Mean RMSE change, 2 points)" in report.below_always_sentence("gp_l40", below)
    none = below.assign(below=False)
    assert report.below_always_lines(none, 120) == []
    assert "no curve point is decided below Always" in report.below_always_sentence("gp_l40", none)
    text = report.paired_markdown({"gp_l40": (found_rows([(controls.UNDECIDED, paired.WORSE, 1.5)]), below),
                                   "default": (found_rows([(controls.EQUIVALENT, paired.EQUIVALENT, 1.0)]), none)}, 120)
    assert text.index("## `gp_l40` (30 seeds)") < text.index("## `default`")  # in the order given


def test_the_environments_summary_gives_each_published_points_paired_counts():
    from msgutil.reports.environments import _paired_summary  # noqa: PLC0415

    below = pd.DataFrame(columns=["method", "error", "percentile", "send_at_atom", "load", "change", "band_low",
                                  "band_high", "below"])
    lines = _paired_summary({"gp_l40": (found_rows([(controls.UNDECIDED, paired.WORSE, 1.5)]), below)})
    assert lines[-2] == ("- `gp_l40`: Of 1 comparisons with a common load, the overlap rule leaves 1 open "
                         "(undecided or mixed) and the paired rule 0 undecided; the overlap interval is 1.50 times "
                         "as wide as the paired CI in the median comparison (1.50 to 1.50). At `gp_l40` no curve "
                         "point is decided below Always under any reading (each band simultaneous over its "
                         "curve's points).")
