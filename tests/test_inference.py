"""Seed-level inference: cluster bootstrap, sign-flip and Wilcoxon over seeds, step trends, Holm."""

import itertools

import numpy as np
import pandas as pd
import pytest

from msgutil.numerics import commit
from msgutil.stats import analysis, inference

SETS = ("quartiles", "median_extrema", "extrema")
METHODS = ("action", "always", "ego_reward", "never", "reward")


def make_cells(seeds, rng=None, hs_shift=None) -> pd.DataFrame:
    """Synthetic cells, both handshake arms; random per-cell values if ``rng`` else seed-independent ones.

    ``hs_shift(method, seed)`` is added to the handshake arm's RMSE (default 0).
    """
    rows = []
    for seed, (k, qset), m in itertools.product(seeds, enumerate(SETS), range(len(METHODS))):
        method = METHODS[m]
        noise = rng.normal(size=3) if rng is not None else np.zeros(3)
        attempted = 0.0 if method == "never" else 120.0 if method == "always" else 60 + 5 * m + k + 8 * noise[0]
        successful = 0.0 if method == "never" else 40 + 3 * m - k + 6 * noise[1]
        rmse = 0.1 * (1 + 0.1 * m + 0.02 * k) + 0.01 * noise[2]
        field_rmse = 0.05 * (1 + 0.03 * m - 0.01 * k) + 0.002 * noise[0]
        for handshake in (False, True):
            shift = hs_shift(method, seed) if (handshake and hs_shift) else 0.0
            rows.append({"method": method, "quantile_set": qset, "seed": seed, "handshake": handshake,
                         "threshold": 0.0, "attempted": attempted, "successful": successful,
                         "rmse": rmse + shift, "field_rmse": field_rmse})
    return pd.DataFrame(rows)


def make_steps(seeds, n_steps=12, value=lambda method, seed, step: 3.0) -> pd.DataFrame:
    """Synthetic per-step rows (no-handshake and handshake) with attempted = successful = ``value``."""
    rows = []
    for seed, qset, method, handshake, step in itertools.product(
            seeds, SETS, METHODS, (False, True), range(n_steps)):
        v = value(method, seed, step)
        rows.append({"method": method, "quantile_set": qset, "seed": seed, "handshake": handshake,
                     "step": step, "attempted": v, "successful": v})
    return pd.DataFrame(rows)


@pytest.fixture(scope="module")
def random_cells():
    return make_cells(range(6), np.random.default_rng(3))


def test_estimates_equal_table_one(random_cells):
    ci = inference.table_one_ci(random_cells, 200, 0)
    table = analysis.table_one(random_cells)
    wide = ci.pivot(index="method", columns="entry", values="estimate").loc[table.index, table.columns]
    committed = table.apply(lambda col: commit(col.to_numpy(), inference.entry_unit(col.name)))
    np.testing.assert_array_equal(wide.to_numpy(), committed.to_numpy())  # table_one at the committed resolution
    np.testing.assert_allclose(wide.to_numpy(), table.to_numpy(), atol=5e-5, equal_nan=True)
    assert list(ci.columns) == ["method", "entry", "estimate", "ci_low", "ci_high"]
    assert list(ci["method"].unique()) == list(table.index)


def test_field_entries_are_the_changes_of_the_field_rmse(random_cells):
    """The added field-error entries: the median of the paired % changes of field_rmse against
    Always and the % change of its mean, computed directly; Table I's entries are untouched."""
    ci = inference.table_one_ci(random_cells, 200, 0).set_index(["method", "entry"])
    base = random_cells[~random_cells["handshake"]]
    for method, name in (("action", "Action"), ("never", "Never")):
        own = base[base["method"] == method].merge(base[base["method"] == "always"], on=["quantile_set", "seed"])
        change = 100 * (own["field_rmse_x"] - own["field_rmse_y"]) / own["field_rmse_y"]
        mean = 100 * (own["field_rmse_x"].mean() / own["field_rmse_y"].mean() - 1)
        assert ci.loc[(name, "field_rmse_median_increase_pct"), "estimate"] == pytest.approx(change.median(), abs=5e-5)
        assert ci.loc[(name, "field_rmse_mean_increase_pct"), "estimate"] == pytest.approx(mean, abs=5e-5)
        quantile = 100 * (own["rmse_x"] - own["rmse_y"]) / own["rmse_y"]
        assert ci.loc[(name, "rmse_median_increase_pct"), "estimate"] == pytest.approx(quantile.median(), abs=5e-5)


def test_identical_seeds_give_zero_width_intervals():
    ci = inference.table_one_ci(make_cells(range(5)), 500, 1)
    defined = ci.dropna(subset=["estimate"])
    # Always's seven changes (three medians, the mean RMSE, the share, the two field-RMSE changes) are undefined
    assert len(defined) == 5 * 11 - 7
    np.testing.assert_array_equal(defined["ci_low"], defined["estimate"])
    np.testing.assert_array_equal(defined["ci_high"], defined["estimate"])
    assert ci.loc[ci["method"] == "Always", ["ci_low", "ci_high"]].iloc[0].tolist() == [120.0, 120.0]


def test_replicates_are_table_one_of_the_resampled_clusters(random_cells):
    boot = inference.seed_bootstrap(random_cells["seed"], 8, 5)
    reps = inference.table_one_replicates(random_cells, boot)
    n = len(analysis.TABLE_COLUMNS)
    for b, draw in enumerate(boot.draws):
        frame = inference.resample_clusters(random_cells, boot.seeds, draw)
        resampled = analysis.table_one(frame).reindex(index=reps.estimate.index)
        np.testing.assert_allclose(reps.replicates[b][:, :n], resampled.to_numpy(), rtol=1e-12, equal_nan=True)
        # the field entries are Table I's two RMSE readings of the field RMSE
        field = analysis.table_one(frame.assign(rmse=frame["field_rmse"])).reindex(index=reps.estimate.index)
        np.testing.assert_allclose(reps.replicates[b][:, n:], field[["rmse_median_increase_pct",
                                   "rmse_mean_increase_pct"]].to_numpy(), rtol=1e-12, equal_nan=True)
    assert any(len(set(d)) < len(d) for d in boot.draws)  # some seed drawn twice: duplicates exercised


def test_resampling_keeps_each_seed_whole():
    """Action's RMSE is Always's times 1.1 in every (set, seed) while Always's varies wildly by seed:
    any resample that split a seed or paired across copies would move the median off 10%."""
    cells = make_cells(range(7), np.random.default_rng(0))
    base = cells[cells["method"] == "always"].set_index(["quantile_set", "seed", "handshake"])["rmse"]
    base = base * np.exp(3 * np.random.default_rng(1).normal(size=len(base)))
    cells.loc[cells["method"] == "always", "rmse"] = base.to_numpy()
    is_action = cells["method"] == "action"
    keys = pd.MultiIndex.from_frame(cells.loc[is_action, ["quantile_set", "seed", "handshake"]])
    cells.loc[is_action, "rmse"] = 1.1 * base.reindex(keys).to_numpy()
    ci = inference.table_one_ci(cells, 2000, 2).set_index(["method", "entry"])
    low, high = ci.loc[("Action", "rmse_median_increase_pct"), ["ci_low", "ci_high"]]
    assert low == pytest.approx(10.0, abs=1e-9) and high == pytest.approx(10.0, abs=1e-9)
    assert ci.loc[("Always", "successful_sd"), "ci_high"] > ci.loc[("Always", "successful_sd"), "ci_low"]


def test_bootstrap_is_seeded():
    a = inference.seed_bootstrap([3, 1, 2, 1], 50, 7)
    b = inference.seed_bootstrap([1, 2, 3], 50, 7)
    c = inference.seed_bootstrap([1, 2, 3], 50, 8)
    np.testing.assert_array_equal(a.seeds, [1, 2, 3])
    np.testing.assert_array_equal(a.draws, b.draws)
    assert not np.array_equal(a.draws, c.draws)
    np.testing.assert_array_equal(a.weights.sum(axis=1), 3)
    np.testing.assert_array_equal(a.weights[0], np.bincount(a.draws[0], minlength=3))
    with pytest.raises(ValueError, match="no seeds"):
        inference.seed_bootstrap([], 10, 0)


def test_handshake_ci_covers_the_closed_form_interval():
    """Per-seed differences 0 and -1 (two seeds): resample means are 0, -0.5, -1 with
    probabilities 1/4, 1/2, 1/4, so the 95% percentile interval is exactly [-1, 0]."""
    cells = make_cells([0, 1], hs_shift=lambda m, s: -float(s) if m in ("action", "reward") else 5.0)
    boot = inference.seed_bootstrap(cells["seed"], 4000, 0)
    hs, reps = inference.handshake_over_seeds(cells, boot, 0)
    assert hs["per_seed_difference"] == {0: 0.0, 1: -1.0}  # Always's +5 is ignored
    assert hs["mean_difference"] == -0.5
    assert (hs["ci_low"], hs["ci_high"]) == (-1.0, 0.0)
    assert hs["sign_flip_exact"] and hs["sign_flip_p"] == 0.5  # flipped means -0.5, 0.5, -0.5, 0.5
    assert hs["paper_pairs"]["n_pairs"] == 2 * 3 * 4
    assert set(np.unique(reps)) == {-1.0, -0.5, 0.0}


def test_sign_flip_p_equals_brute_force():
    d = np.array([0.3, -0.1, 0.7, 0.2, -0.4])
    observed = d.mean()
    flips = [np.mean(np.array(s) * d) for s in itertools.product((1, -1), repeat=len(d))]
    for alternative, brute in (("less", np.mean(np.array(flips) <= observed + 1e-15)),
                               ("greater", np.mean(np.array(flips) >= observed - 1e-15))):
        p, exact = inference.sign_flip_p(d, alternative)
        assert exact and p == pytest.approx(brute, abs=1e-12)
    assert inference.sign_flip_p(np.array([1.0, -2.0, 3.0]), "less") == (0.75, True)  # 6 of 8 sums <= 2


def test_sign_flip_monte_carlo_is_seeded():
    d = np.random.default_rng(0).normal(0.2, 1, size=24)
    p1, exact = inference.sign_flip_p(d, "greater", 5000, seed=1)
    assert not exact and 0 < p1 < 1
    assert inference.sign_flip_p(d, "greater", 5000, seed=1)[0] == p1


def test_wilcoxon_over_seeds_uses_only_reward_and_action():
    shift = {0: -0.02, 1: -0.01, 2: -0.03, 3: 0.005, 4: -0.04}
    cells = make_cells(range(5), hs_shift=lambda m, s: shift[s] if m in ("action", "reward") else 1.0)
    hs, _ = inference.handshake_over_seeds(cells, inference.seed_bootstrap(cells["seed"], 200, 0), 0)
    np.testing.assert_allclose(list(hs["per_seed_difference"].values()), list(shift.values()), atol=1e-12)
    # signed ranks: the only positive difference has rank 1 -> R+ = 1, exact p = 2 / 32
    assert hs["wilcoxon_p"] == pytest.approx(2 / 32)
    assert hs["sign_flip_p"] == pytest.approx(2 / 32)  # only the observed and the all-negative signs


def test_step_trend_matches_ols_and_is_exact_on_a_line():
    seeds = range(4)
    line = make_steps(seeds, value=lambda m, s, t: 5.0 - 0.25 * t)
    boot = inference.seed_bootstrap(line["seed"], 300, 0)
    est, reps = inference.step_trend(line, "attempted", inference.UTILITY_METHODS, boot)
    assert est == pytest.approx(-0.25) and np.allclose(reps, -0.25)
    rng = np.random.default_rng(4)
    noisy = make_steps(seeds, value=lambda m, s, t: rng.normal(3 - 0.1 * t))
    est, reps = inference.step_trend(noisy, "successful", ("always", "reward"), boot)
    rows = noisy[~noisy["handshake"] & noisy["method"].isin(["always", "reward"])]
    means = rows.groupby("step")["successful"].mean()
    assert est == pytest.approx(np.polyfit(means.index, means.to_numpy(), 1)[0], rel=1e-12)
    resampled = inference.resample_clusters(noisy, boot.seeds, boot.draws[0])
    one = inference.seed_bootstrap(resampled["seed"], 1, 0)
    assert reps[0] == pytest.approx(inference.step_trend(resampled, "successful", ("always", "reward"), one)[0])


def test_holm_matches_hand_computation():
    # sorted 0.01, 0.03, 0.04 -> x3, x2, x1 = 0.03, 0.06, 0.04 -> running max 0.03, 0.06, 0.06
    np.testing.assert_allclose(inference.holm([0.01, 0.04, 0.03, np.nan]), [0.03, 0.06, 0.06, np.nan])
    assert np.isnan(inference.holm([np.nan])).all()


def test_bootstrap_p_and_percentile_ci():
    reps = np.array([-1.0, 0.0, 1.0, 2.0, np.nan])
    assert inference.bootstrap_p(reps, +1) == pytest.approx(3 / 5)  # -1 and 0 are on the wrong side
    assert inference.bootstrap_p(reps, +1, strict=False) == pytest.approx(2 / 5)
    assert inference.bootstrap_p(reps, -1) == pytest.approx(4 / 5)
    assert np.isnan(inference.bootstrap_p(np.array([np.nan]), +1))
    draws = np.linspace(0, 1, 1001)
    assert inference.percentile_ci(0.5, draws) == pytest.approx((0.025, 0.975))
    assert inference.percentile_ci(2.0, draws) == pytest.approx((0.025, 2.0))  # widened to the estimate
    assert all(np.isnan(inference.percentile_ci(np.nan, draws)))


def test_seed_matrix_rejects_duplicate_cells(random_cells):
    with pytest.raises(ValueError, match="duplicate"):
        inference.seed_matrix(random_cells, "rmse", ["quantile_set"], np.arange(6))


def test_table_ci_markdown_renders_value_and_interval(random_cells):
    ci = inference.table_one_ci(random_cells, 100, 0)
    text = inference.table_ci_markdown(ci)
    lines = text.strip().splitlines()
    assert len(lines) == 2 + 5
    action = ci[(ci["method"] == "Action") & (ci["entry"] == "attempted_mean")].iloc[0]
    assert f"{action['estimate']:.2f} [{action['ci_low']:.2f}, {action['ci_high']:.2f}]" in lines[2]
    assert lines[3].count("--") == 7  # Always's undefined changes, the two field-RMSE changes among them
