"""The quantile-standard-error objective (eq. 2-3) and the planner's fast path."""

import math
from collections import Counter

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from scipy.stats import norm

from conftest import SIM_HYPER, corner_invalid, kde_exponents, make_field
from msgutil.sim import kernels, objective
from msgutil.sim.gp import Lattice, LatticeGP, SampleMeanGP
from msgutil.sim.mission import grid_of
from msgutil.sim.objective import EXP_TINY_BELOW, INV_SQRT_2PI, Objective, _quantiles, _std_ddof1, quantile_se
from msgutil.sim.planner import MOVES, best_moves, plan, planning_scores
from msgutil.sim.reference import D_ROUNDING_RTOL, DenseGP, ReferenceObjective, reference_quantile_se
from msgutil.sim.streams import stream

QUANTILE_SETS = [(0.25, 0.5, 0.75), (0.5, 0.9, 0.99), (0.9, 0.95, 0.99)]


@pytest.mark.parametrize("seed", range(5))
@pytest.mark.parametrize("q", QUANTILE_SETS)
def test_quantile_se_equals_scipy_kde(seed, q):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(50, 3000))
    values = [rng.normal(size=n), rng.lognormal(0, 1, n), rng.uniform(size=n), rng.integers(0, 4, n) * 1.0][seed % 4]
    assert_allclose(quantile_se(values, q), reference_quantile_se(values, q), rtol=1e-10)


def test_quantile_se_normal_quasi_samples():
    """n quasi-samples Phi^-1((i + 1/2) / n) of N(0, 1).

    The KDE of such a sample is a midpoint quadrature of the N(0, 1) density
    convolved with the kernel N(0, h^2), i.e. of the N(0, 1 + h^2) density, whose
    error is exponentially small because the spacing (< 1e-3 where it matters)
    is far below h ~ 0.14; the quantile is exact to O(1/n). So se_q equals
    sqrt(q(1-q)/n) / phi_{sqrt(1+h^2)}(v_q) to rounding (1e-9 relative), and
    differs from the textbook sqrt(q(1-q)/n) / phi(z_q) by the KDE's smoothing
    bias, h^2 (1 - z^2) / 2 to first order, second order bounded by h^4 (1 + z^2)^2.
    """
    n = 20000
    z = norm.ppf((np.arange(n) + 0.5) / n)
    q = np.array([0.05, 0.25, 0.5, 0.75, 0.9, 0.99])
    se = quantile_se(z, q)
    h = np.std(z, ddof=1) * n ** (-0.2)
    vq = np.quantile(z, q)
    smoothed = np.sqrt(q * (1 - q) / n) / norm.pdf(vq, scale=np.sqrt(1 + h * h))
    assert_allclose(se, smoothed, rtol=1e-9)

    zq = norm.ppf(q)
    textbook = np.sqrt(q * (1 - q) / n) / norm.pdf(zq)
    first_order_bias = h * h * (1 - zq**2) / 2
    assert np.all(np.abs(se / textbook - 1 - first_order_bias) <= h**4 * (1 + zq**2) ** 2)


def test_quantile_se_hand_computation():
    """values 0, 1, 2, 3, 10: mean 3.2, squared deviations sum 62.8, sample variance 15.7.

    np.quantile (linear): q = 0.3 at position 1.2 -> 1.2; q = 0.5 -> 2; q = 0.9 at 3.6 -> 3 + 0.6 * 7 = 7.2.
    Scott: h = sqrt(15.7) * 5^(-1/5); p(x) = sum_i exp(-(x - v_i)^2 / (2 h^2)) / (5 h sqrt(2 pi)).
    """
    values = np.array([0.0, 1.0, 2.0, 3.0, 10.0])
    h = math.sqrt(15.7) * 5 ** (-0.2)
    expected = []
    for q, at in [(0.3, 1.2), (0.5, 2.0), (0.9, 7.2)]:
        p = sum(math.exp(-((at - v) ** 2) / (2 * h * h)) for v in values) / (5 * h * math.sqrt(2 * math.pi))
        expected.append(math.sqrt(q * (1 - q) / 5) / p)
    assert_allclose(quantile_se(values, [0.3, 0.5, 0.9]), expected, rtol=1e-12)
    assert_allclose(reference_quantile_se(values, [0.3, 0.5, 0.9]), expected, rtol=1e-12)


@pytest.mark.parametrize("value", [0.3, 0.1, 0.7, 0.123456, -2.5])
@pytest.mark.parametrize("n", [576, 1000, 15625])
def test_quantile_se_zero_for_constant(value, n):
    values = np.full(n, value)
    assert_array_equal(quantile_se(values, [0.25, 0.5, 0.99]), 0.0)
    assert_array_equal(reference_quantile_se(values, [0.25, 0.5, 0.99]), 0.0)


def test_empty_model_se_is_zero():
    field = make_field(8, 3, seed=0, invalid=corner_invalid(8))
    for mean in (0.4, 0.3, 0.7, 0.1):
        hyper = SIM_HYPER.__class__(SIM_HYPER.length_scale_m, SIM_HYPER.signal_var, mean, SIM_HYPER.noise_var)
        prior = LatticeGP(Lattice(field.x_m, field.y_m, hyper))
        objective = Objective((0.5, 0.9, 0.99), field.valid_points(), 1e-6)
        assert_array_equal(objective.se(prior), 0.0)



def direct_quantile_se(values, q):
    """quantile_se written out: np.std, np.quantile and every kernel term exp(-0.5 z z) computed in full."""
    n = len(values)
    h = np.std(values, ddof=1) * n ** (-1.0 / 5.0)
    sums = []
    for at in np.quantile(values, q):
        z = (at - values) / h
        sums.append(np.exp(z * -0.5 * z).sum())
    return np.sqrt(np.asarray(q) * (1.0 - np.asarray(q)) / n) / (np.array(sums) * (INV_SQRT_2PI / (n * h)))


@pytest.mark.parametrize("q", QUANTILE_SETS)
@pytest.mark.parametrize("kind", ["normal", "lognormal", "outlier"])
def test_quantile_se_bit_for_bit_with_and_without_tiny_terms(kind, q):
    """The shortcuts (no tiny term decided at the extremes, bounds of the tiny terms, the quantiles'
    and the deviation's own arithmetic) give exactly the direct computation's bits."""
    rng = np.random.default_rng(len(kind))
    values = {"normal": rng.normal(size=2000), "lognormal": rng.lognormal(0, 1.5, 15625),
              "outlier": np.r_[rng.normal(size=999), 60.0]}[kind]
    h = np.std(values, ddof=1) * len(values) ** (-0.2)
    lowest = min((((at - values) / h) ** 2 * -0.5).min() for at in np.quantile(values, q))
    assert (lowest < EXP_TINY_BELOW) == (kind != "normal")  # both branches are exercised
    assert_array_equal(quantile_se(values, q), direct_quantile_se(values, q))



@pytest.mark.parametrize("q", [0.9993, 0.99929])
def test_quantile_se_where_tiny_terms_decide_the_sum(q):
    """999 zeros and a one: the quantile sits 37-38 bandwidths from the zeros, so the tiny terms
    are all the density (0.9993) or move its last bit (0.99929); the bounds disagree and the
    terms are computed in full."""
    values = np.r_[np.zeros(999), 1.0]
    assert_array_equal(quantile_se(values, [q]), direct_quantile_se(values, [q]))


@pytest.mark.parametrize("seed", range(4))
def test_quantiles_and_std_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    values = rng.lognormal(0, 1, int(rng.integers(2, 3000)))
    q = np.r_[0.0, rng.uniform(size=40), 0.5, 1.0]
    assert_array_equal(_quantiles(values, q), np.quantile(values, q))
    assert _std_ddof1(values) == np.std(values, ddof=1)


def test_whole_lattice_se_is_the_gathered_se():
    """With every lattice point valid, se reads the mean lattice as a view: the same values in the same order."""
    field = make_field(8, 3, seed=2)
    lattice = Lattice(field.x_m, field.y_m, SIM_HYPER)
    gp = random_model(np.random.default_rng(3), field, lattice, 4)
    assert field.valid_points().all()
    for valid in (field.valid_points(), corner_invalid(8).repeat(3, 0).repeat(3, 1) == 0):
        assert_array_equal(Objective((0.5, 0.9, 0.99), valid, 1e-6).se(gp),
                           quantile_se(gp.mean_lattice[valid], (0.5, 0.9, 0.99)))


def random_model(rng, field, lattice, n_cells, gp_class=LatticeGP):
    """A model holding noisy footprints at n_cells random valid cells (repeats allowed)."""
    grid = grid_of(field)
    valid = np.argwhere(field.cell_valid)
    gp = gp_class(lattice)
    for idx in rng.integers(len(valid), size=n_cells):
        rows, cols = grid.points(tuple(valid[idx]))
        gp = gp.extend(rows, cols, field.values[rows, cols] + rng.normal(0, 0.05, len(rows)))
    return gp


@pytest.fixture(scope="module")
def scene():
    field = make_field(8, 3, extent=(40.0, 40.0), seed=4, invalid=corner_invalid(8))
    return field, Lattice(field.x_m, field.y_m, SIM_HYPER), grid_of(field)


@pytest.mark.parametrize("seed", range(6))
def test_planning_d_is_zero(scene, seed):
    """With Y = mu_before(X) the posterior mean does not move, so d = 0 (to rounding)."""
    field, lattice, grid = scene
    rng = np.random.default_rng(seed)
    gp = random_model(rng, field, lattice, int(rng.integers(0, 8)))
    objective = Objective(QUANTILE_SETS[seed % 3], field.valid_points(), 1e-6)
    valid = np.argwhere(field.cell_valid)
    for idx in rng.integers(len(valid), size=5):
        rows, cols = grid.points(tuple(valid[idx]))
        after = gp.extend(rows, cols, gp.mean_lattice[rows, cols])
        assert np.abs(after.mean_lattice - gp.mean_lattice).max() < 1e-12
        d = np.abs(objective.se(gp) - objective.se(after)).sum()
        assert d < 1e-12  # rounding only: se ~ 1e-3, f's variance term ~ 1e-9 .. 5e-7
        value = objective.value(gp, after, rows, cols)
        assert value - objective.variance_term(gp, rows, cols) == pytest.approx(d / len(objective.quantiles), abs=1e-20)


def tie_set(scores, candidates, rtol, atol=0.0):
    best = np.max(scores)
    return [c for c, s in zip(candidates, scores) if abs(s - best) <= rtol * abs(best) + atol]


def d_rounding(objective, gp):
    """Absolute rounding allowance of the exact formula's d (msgutil.sim.reference.D_ROUNDING_RTOL)."""
    return 2 * D_ROUNDING_RTOL * float(np.mean(objective.se(gp)))


@pytest.mark.parametrize("seed", range(10))
def test_exact_and_fast_planning_agree(scene, seed):
    field, lattice, grid = scene
    rng = np.random.default_rng(50 + seed)
    gp = random_model(rng, field, lattice, int(rng.integers(0, 10)))
    objective = Objective(QUANTILE_SETS[seed % 3], field.valid_points(), 1e-6)
    valid = np.argwhere(field.cell_valid)
    cells = [tuple(valid[i]) for i in rng.integers(len(valid), size=6)]
    if gp.n:  # a cell next to the data, where variances differ most between moves
        cells.append((int(gp.rows[0]) // field.footprint, int(gp.cols[0]) // field.footprint))
    for cell in cells:
        candidates = grid.neighbours(cell)
        fast = planning_scores(gp, candidates, grid, objective, exact=False)
        exact = planning_scores(gp, candidates, grid, objective, exact=True)
        # exact - fast = d / |Q|, zero up to rounding of the se's (~1e-17 absolute); the
        # variance terms themselves differ between moves by far more (> 1e-12 unless tied)
        assert np.abs(exact - fast).max() < 1e-14
        assert (exact >= fast - 1e-14).all()
        ties = tie_set(fast, candidates, 1e-9)
        assert tie_set(exact, candidates, 1e-9, d_rounding(objective, gp)) == ties
        assert best_moves(gp, cell, grid, objective, 1e-9) == ties
        assert candidates[int(np.argmax(fast))] in ties


def test_exact_and_fast_planning_agree_on_symmetric_ties(scene):
    """Robot at (3, 4) between two pairs of mirror-image measured cells: the moves tie in pairs.

    The fast path sees the exact tie; the exact formula's scores carry d's
    absolute rounding (~1e-17), which at variance terms of ~3e-9 is ~1e-9
    relative: the tie survives only with the rounding allowance.
    """
    field, lattice, grid = scene
    rng = np.random.default_rng(0)
    gp = LatticeGP(lattice)
    for cell in [(3, 3), (3, 5), (3, 3), (3, 5), (2, 4), (4, 4)]:
        rows, cols = grid.points(cell)
        gp = gp.extend(rows, cols, field.values[rows, cols] + rng.normal(0, 0.05, len(rows)))
    objective = Objective((0.5, 0.9, 0.99), field.valid_points(), 1e-6)
    candidates = grid.neighbours((3, 4))
    fast = planning_scores(gp, candidates, grid, objective, exact=False)
    exact = planning_scores(gp, candidates, grid, objective, exact=True)
    assert np.abs(exact - fast).max() < 1e-14
    ties = best_moves(gp, (3, 4), grid, objective, 1e-9)
    assert sorted(ties) == [(2, 4), (4, 4)]
    assert tie_set(fast, candidates, 1e-9) == ties
    assert tie_set(exact, candidates, 1e-9, d_rounding(objective, gp)) == ties


def test_empty_model_ties_every_move(scene):
    """With no data every footprint has the prior variance: all valid moves tie."""
    field, lattice, grid = scene
    objective = Objective((0.25, 0.5, 0.75), field.valid_points(), 1e-6)
    cell = (4, 4)
    candidates = grid.neighbours(cell)
    assert len(candidates) == len(MOVES)
    assert best_moves(LatticeGP(lattice), cell, grid, objective, 1e-9) == candidates
    exact = planning_scores(LatticeGP(lattice), candidates, grid, objective, exact=True)
    assert tie_set(exact, candidates, 1e-9) == candidates


@pytest.mark.parametrize("seed", range(8))
def test_objective_value_equals_reference(scene, seed):
    """f(X; Y, GP) on real (noisy) messages: fast Objective + LatticeGP vs reference + DenseGP."""
    field, lattice, grid = scene
    rng = np.random.default_rng(80 + seed)
    n_cells = int(rng.integers(0, 6))
    state = rng.bit_generator.state
    fast_gp = random_model(rng, field, lattice, n_cells)
    rng.bit_generator.state = state
    slow_gp = random_model(rng, field, lattice, n_cells, gp_class=DenseGP)
    q = QUANTILE_SETS[seed % 3]
    c = [1e-6, 1e-3, 0.0][seed % 3]
    fast_obj = Objective(q, field.valid_points(), c)
    slow_obj = ReferenceObjective(q, field.valid_points(), c)
    valid = np.argwhere(field.cell_valid)
    for idx in rng.integers(len(valid), size=3):
        rows, cols = grid.points(tuple(valid[idx]))
        y = field.values[rows, cols] + rng.normal(0, 0.05, len(rows))
        fast = fast_obj.value(fast_gp, fast_gp.extend(rows, cols, y), rows, cols)
        slow = slow_obj.value(slow_gp, slow_gp.extend(rows, cols, y), rows, cols)
        assert fast > 0
        assert fast == pytest.approx(slow, rel=1e-8, abs=0)
        assert_allclose(fast_obj.se(fast_gp), slow_obj.se(slow_gp), rtol=1e-8, atol=0)
        assert fast_obj.variance_term(fast_gp, rows, cols) == pytest.approx(
            slow_obj.variance_term(slow_gp, rows, cols), rel=1e-8
        )


def test_plan_breaks_ties_uniformly_with_the_robot_rng(scene):
    field, lattice, grid = scene
    objective = Objective((0.25, 0.5, 0.75), field.valid_points(), 1e-6)
    cell = (4, 4)
    candidates = grid.neighbours(cell)
    prior = LatticeGP(lattice)
    trials = 400
    picks = Counter()
    for seed in range(trials):
        choice = plan(prior, cell, grid, objective, 1e-9, lambda: stream(seed, "ties", 0, 0))
        assert choice == candidates[int(stream(seed, "ties", 0, 0).integers(len(candidates)))]
        picks[choice] += 1
    assert set(picks) == set(candidates)
    p, sigma = 1 / len(candidates), math.sqrt(trials * 0.25 * 0.75)
    assert all(abs(picks[c] - trials * p) <= 4 * sigma for c in candidates)


def test_plan_draws_no_random_number_without_a_tie(scene):
    field, lattice, grid = scene
    objective = Objective((0.25, 0.5, 0.75), field.valid_points(), 1e-6)
    rows, cols = grid.points((4, 5))
    gp = LatticeGP(lattice).extend(rows, cols, field.values[rows, cols])

    def no_draw():
        raise AssertionError("the tie-break stream was drawn without a tie")

    choice = plan(gp, (4, 4), grid, objective, 1e-9, no_draw)
    scores = planning_scores(gp, grid.neighbours((4, 4)), grid, objective)
    assert choice == grid.neighbours((4, 4))[int(np.argmax(scores))]
    assert choice != (4, 5)  # away from the data


def test_planning_reads_values_under_the_sample_mean_prior(scene):
    """The mirror-image case above under SampleMeanGP: the same data and variances, but adding
    Y = mu(X) moves the sample mean, so d is not 0 and breaks the variance term's tie."""
    field, lattice, grid = scene
    objective = Objective((0.5, 0.9, 0.99), field.valid_points(), 1e-6)
    models = {}
    for cls in (LatticeGP, SampleMeanGP):
        rng = np.random.default_rng(0)
        gp = cls(lattice)
        for cell in [(3, 3), (3, 5), (3, 3), (3, 5), (2, 4), (4, 4)]:
            rows, cols = grid.points(cell)
            gp = gp.extend(rows, cols, field.values[rows, cols] + rng.normal(0, 0.05, len(rows)))
        models[cls] = gp
    candidates = grid.neighbours((3, 4))
    variance_only = objective.variance_terms(models[LatticeGP], [grid.points(c) for c in candidates])
    assert_allclose(objective.variance_terms(models[SampleMeanGP], [grid.points(c) for c in candidates]),
                    variance_only, rtol=1e-12)
    scores = planning_scores(models[SampleMeanGP], candidates, grid, objective)
    assert_array_equal(scores, planning_scores(models[SampleMeanGP], candidates, grid, objective, exact=True))
    assert (scores - variance_only).min() > 10 * variance_only.max()  # d / |Q| dominates
    before = sorted(best_moves(models[LatticeGP], (3, 4), grid, objective, 1e-9))
    after = best_moves(models[SampleMeanGP], (3, 4), grid, objective, 1e-9)
    assert before == [(2, 4), (4, 4)] and after != before and len(after) == 1
    assert after[0] == candidates[int(np.argmax(scores))]


# --- the windowed KDE -----------------------------------------------------------------------------

def _direct(at, values, bandwidth):
    return np.exp(kde_exponents(at, values, bandwidth)).sum()


@pytest.mark.parametrize("seed", range(6))
def test_the_windowed_kernel_sum_equals_the_whole_array_sum(seed):
    """Posterior-mean-like values (most of them one common value), quantiles inside and at the
    edges: the windowed sum has the whole-array sum's bits, with and without the common hint."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(100, 20000))
    values = rng.normal(0.3, 0.05, n)
    values[rng.random(n) < 0.55] = 0.3
    values[: int(rng.integers(0, 5))] = rng.normal(0.3, 2.0)  # outliers give tiny terms
    h = np.std(values, ddof=1) * n ** -0.2
    for at in [*np.quantile(values, [0.01, 0.5, 0.9, 0.99]), values.max(), values.min(), 0.3]:
        for common in (0.3, math.nan, float(values[-1])):
            assert objective._kernel_sum(float(at), values, h, common) == _direct(float(at), values, h)


def test_the_fall_back_computes_the_tiny_terms_when_the_bounds_disagree(monkeypatch):
    """999 zeros and a one at the 0.9993 quantile: every term's exponent is below the window, so the
    bounds disagree and the fall-back computes the terms; its bits are the whole-array sum's."""
    used = []
    real = objective.kde_tiny_terms
    monkeypatch.setattr(objective, "kde_tiny_terms", lambda *a: used.append(1) or real(*a))
    values = np.r_[np.zeros(999), 1.0]
    h = np.std(values, ddof=1) * len(values) ** -0.2
    for q, common in [(0.9993, 0.0), (0.99929, math.nan), (0.9995, 0.0)]:
        at = float(np.quantile(values, q))
        assert objective._kernel_sum(at, values, h, common) == _direct(at, values, h)
    assert used


def test_kde_window_classes_and_terms():
    values = np.array([0.0, 1.0, 0.0, 50.0, np.nan, 0.5])
    exps, classes, tiny = kernels.kde_window(0.2, values, 0.1, 0.0, -80.0)
    assert classes.tolist() == [1, 0, 1, 2, 0, 0] and tiny == 1
    w = kde_exponents(0.2, values, 0.1)
    assert_array_equal(exps, np.r_[w[[1, 4, 5]], w[0]])
    e = np.exp(exps)
    assert np.isnan(kernels.kde_sum(classes, e, 7.0))  # the NaN value's term
    finite = np.r_[e[0], 0.125, e[2:]]  # the NaN term replaced: each term's place shows in the sum
    assert kernels.kde_sum(classes, finite, 7.0) == np.r_[finite[3], finite[0], finite[3], 7.0, 0.125, finite[2]].sum()
    full = kernels.kde_tiny_terms(0.2, values, 0.1, classes, e)
    assert_array_equal(full, np.exp(w))


@pytest.mark.parametrize("n", [1, 3, 7, 8, 9, 15, 16, 17, 31, 33, 127, 129, 1000])
def test_numpys_exp_of_an_element_does_not_depend_on_its_place(n):
    """What the windowed KDE rests on, checked on this machine's numpy: exp of a contiguous array
    gives each element what exp of any other contiguous array holding it gives (heads, tails,
    offsets, in place or not)."""
    rng = np.random.default_rng(n)
    w = -np.abs(rng.normal(0, 30, 4 * n + 11))
    full = np.exp(w)
    for start in range(0, 9):
        part = w[start:start + n].copy()
        assert_array_equal(np.exp(part), full[start:start + n])
        np.exp(part, out=part)
        assert_array_equal(part, full[start:start + n])
    assert_array_equal(np.exp(w[::-1].copy())[::-1], full)
