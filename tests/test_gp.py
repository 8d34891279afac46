"""LatticeGP against a dense numpy solve, scikit-learn and its own invariants."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel

from msgutil.sim import gp as gp_module
from msgutil.sim import kernels
from msgutil.sim.gp import Hyper, Lattice, LatticeGP, SampleMeanGP
from msgutil.sim.reference import DenseGP


def random_lattice(rng, mean=0.4):
    ny, nx = rng.integers(5, 11, 2)
    hyper = Hyper(
        length_scale_m=float(rng.uniform(1.5, 6.0)),
        signal_var=float(rng.uniform(0.02, 1.5)),
        mean=mean,
        noise_var=float(rng.uniform(0.01, 0.2) ** 2),
    )
    x = np.sort(rng.uniform(0, 25, nx))
    y = np.sort(rng.uniform(0, 18, ny))
    return Lattice(x, y, hyper)


def random_data(rng, lattice, n, duplicates=True):
    ny, nx = lattice.shape
    rows = rng.integers(0, ny, n)
    cols = rng.integers(0, nx, n)
    if duplicates:  # revisits: repeat a few points exactly
        rows[-3:], cols[-3:] = rows[:3], cols[:3]
    y = lattice.hyper.mean + rng.normal(0, 0.5, n)
    return rows, cols, y


def coords(lattice, rows, cols):
    return np.column_stack([lattice.x_m[cols], lattice.y_m[rows]])


def dense_kernel(lattice, a, b):
    """s2 exp(-|a - b|^2 / (2 l^2)) on (m, 2) metre coordinates, written from scratch."""
    h = lattice.hyper
    sq = ((a[:, None, :] - b[None, :, :]) ** 2).sum(-1)
    return h.signal_var * np.exp(-0.5 * sq / h.length_scale_m**2)


def dense_posterior(lattice, rows, cols, y):
    """(mean, variance) over the whole lattice by np.linalg.solve."""
    h = lattice.hyper
    ny, nx = lattice.shape
    rr, cc = np.meshgrid(np.arange(ny), np.arange(nx), indexing="ij")
    star = coords(lattice, rr.ravel(), cc.ravel())
    train = coords(lattice, rows, cols)
    k = dense_kernel(lattice, train, train) + h.noise_var * np.eye(len(y))
    ks = dense_kernel(lattice, star, train)
    mean = h.mean + ks @ np.linalg.solve(k, y - h.mean)
    var = h.signal_var - np.einsum("ij,ji->i", ks, np.linalg.solve(k, ks.T))
    return mean.reshape(ny, nx), var.reshape(ny, nx)


def sklearn_gpr(lattice, rows, cols, y):
    h = lattice.hyper
    kernel = ConstantKernel(h.signal_var, "fixed") * RBF(h.length_scale_m, "fixed")
    gpr = GaussianProcessRegressor(kernel=kernel, alpha=h.noise_var, optimizer=None, normalize_y=False)
    return gpr.fit(coords(lattice, rows, cols), y - h.mean)


def all_points(lattice):
    ny, nx = lattice.shape
    rr, cc = np.meshgrid(np.arange(ny), np.arange(nx), indexing="ij")
    return rr.ravel(), cc.ravel()


@pytest.mark.parametrize("seed", range(6))
def test_posterior_equals_dense_solve_and_sklearn(seed):
    rng = np.random.default_rng(seed)
    lat = random_lattice(rng)
    rows, cols, y = random_data(rng, lat, int(rng.integers(5, 40)))
    gp = LatticeGP(lat).extend(rows, cols, y)
    mean, var = dense_posterior(lat, rows, cols, y)
    rr, cc = all_points(lat)

    assert_allclose(gp.mean_lattice, mean, rtol=1e-9, atol=1e-12)
    assert_allclose(gp.predict(rr, cc), mean.ravel(), rtol=1e-9, atol=1e-12)
    assert_allclose(gp.variance(rr, cc), var.ravel(), rtol=1e-8, atol=1e-13)

    gpr = sklearn_gpr(lat, rows, cols, y)
    mu, sd = gpr.predict(coords(lat, rr, cc), return_std=True)
    assert_allclose(gp.mean_lattice.ravel(), lat.hyper.mean + mu, rtol=1e-9, atol=1e-12)
    assert_allclose(gp.variance(rr, cc), sd**2, rtol=1e-8, atol=1e-13)


@pytest.mark.parametrize("seed", range(6))
def test_pooled_mean_equals_dense_solve(seed):
    """The conjugate-gradient pooled model (eq. 5) matches the direct solve, revisited points included."""
    rng = np.random.default_rng(200 + seed)
    lat = random_lattice(rng)
    rows, cols, y = random_data(rng, lat, int(rng.integers(5, 60)))
    mean, _ = dense_posterior(lat, rows, cols, y)
    pooled = LatticeGP.pooled_mean_lattice(lat, rows, cols, y)
    assert pooled.shape == lat.shape
    assert_allclose(pooled, mean, rtol=1e-9, atol=1e-12)
    assert_allclose(DenseGP.pooled_mean_lattice(lat, rows, cols, y), mean, rtol=1e-9, atol=1e-12)


def test_pooled_mean_matches_cholesky_on_many_footprints():
    """At mission size (hundreds of 3 x 3 footprints, many revisited) CG agrees with the block Cholesky."""
    rng = np.random.default_rng(7)
    x = np.arange(60) * 0.64
    lat = Lattice(x, x, Hyper(length_scale_m=3.2, signal_var=0.015, mean=0.23, noise_var=0.0025))
    cells = rng.integers(0, 20, (300, 2))
    offsets = np.arange(3)
    rows = (cells[:, :1] * 3 + np.repeat(offsets, 3)[None, :]).ravel()
    cols = (cells[:, 1:] * 3 + np.tile(offsets, 3)[None, :]).ravel()
    y = 0.23 + rng.normal(0, 0.12, len(rows))
    chol = LatticeGP(lat).extend(rows, cols, y).mean_lattice
    assert_allclose(LatticeGP.pooled_mean_lattice(lat, rows, cols, y), chol, rtol=1e-9, atol=1e-12)


def test_pooled_mean_of_data_at_the_prior_mean_is_the_prior(small_lattice):
    rows, cols = np.array([0, 3, 3]), np.array([2, 5, 5])
    y = np.full(3, small_lattice.hyper.mean)
    pooled = LatticeGP.pooled_mean_lattice(small_lattice, rows, cols, y)
    assert_array_equal(pooled, np.full(small_lattice.shape, small_lattice.hyper.mean))
    assert not pooled.flags.writeable


def test_memo_keys_tell_point_sets_of_other_dtypes_and_lengths_apart(small_lattice):
    gp = LatticeGP(small_lattice).extend(np.array([1, 4]), np.array([2, 6]), np.array([0.3, 0.5]))
    one = gp.variance(np.array([1], dtype=np.int64), np.array([5], dtype=np.int64))
    two = gp.variance(np.array([1, 0], dtype=np.int32), np.array([5, 0], dtype=np.int32))
    assert len(one) == 1 and len(two) == 2
    assert_allclose(two[0], one[0], rtol=1e-12)
    assert_allclose(two[1], gp.variance(np.array([0]), np.array([0]))[0], rtol=1e-12)


def test_pooled_mean_without_convergence_raises(monkeypatch, small_lattice):
    monkeypatch.setattr("msgutil.sim.gp.cg", lambda *args, **kwargs: (np.zeros(3), 30))
    with pytest.raises(RuntimeError, match="conjugate gradients"):
        LatticeGP.pooled_mean_lattice(small_lattice, np.array([0, 1, 2]), np.array([0, 1, 2]), np.ones(3))


@pytest.mark.parametrize("seed", range(3))
def test_dense_reference_gp_equals_lattice_gp(seed):
    rng = np.random.default_rng(100 + seed)
    lat = random_lattice(rng)
    rows, cols, y = random_data(rng, lat, 25)
    fast, slow = LatticeGP(lat), DenseGP(lat)
    for block in np.array_split(np.arange(25), 3):
        fast = fast.extend(rows[block], cols[block], y[block])
        slow = slow.extend(rows[block], cols[block], y[block])
        rr, cc = all_points(lat)
        assert slow.n == fast.n
        assert_allclose(slow.mean_lattice, fast.mean_lattice, rtol=1e-9, atol=1e-12)
        assert_allclose(slow.variance(rr, cc), fast.variance(rr, cc), rtol=1e-8, atol=1e-13)


def test_empty_model_is_the_prior(small_lattice):
    gp = LatticeGP(small_lattice)
    rr, cc = all_points(small_lattice)
    assert gp.n == 0
    assert_array_equal(gp.mean_lattice, np.full(small_lattice.shape, small_lattice.hyper.mean))
    assert_array_equal(gp.variance(rr, cc), np.full(len(rr), small_lattice.hyper.signal_var))
    assert_array_equal(gp.predict(rr, cc), np.full(len(rr), small_lattice.hyper.mean))


@pytest.mark.parametrize("seed", range(4))
def test_incremental_extend_equals_one_shot(seed):
    rng = np.random.default_rng(200 + seed)
    lat = random_lattice(rng)
    n = 30
    rows, cols, y = random_data(rng, lat, n)
    one_shot = LatticeGP(lat).extend(rows, cols, y)
    cuts = np.sort(rng.choice(np.arange(1, n), 4, replace=False))
    inc = LatticeGP(lat)
    for block in np.split(np.arange(n), cuts):
        inc = inc.extend(rows[block], cols[block], y[block])
    rr, cc = all_points(lat)
    assert inc.n == one_shot.n == n
    assert_allclose(inc.chol, one_shot.chol, rtol=1e-9, atol=1e-12)
    assert_allclose(inc.mean_lattice, one_shot.mean_lattice, rtol=1e-10, atol=1e-12)
    assert_allclose(inc.variance(rr, cc), one_shot.variance(rr, cc), rtol=1e-9, atol=1e-13)
    assert_allclose(inc.log_marginal_likelihood(), one_shot.log_marginal_likelihood(), rtol=1e-11)


def test_extend_does_not_mutate(small_lattice):
    rng = np.random.default_rng(3)
    rows, cols, y = random_data(rng, small_lattice, 12)
    base = LatticeGP(small_lattice).extend(rows[:6], cols[:6], y[:6])
    rr, cc = all_points(small_lattice)
    snapshot = {
        "rows": base.rows.copy(), "cols": base.cols.copy(), "y": base.y.copy(),
        "chol": base.chol.copy(), "white": base.white.copy(),
        "mean": base.mean_lattice.copy(), "var": base.variance(rr, cc),
    }  # fmt: skip
    child = base.extend(rows[6:], cols[6:], y[6:])
    assert child is not base and child.n == 12 and base.n == 6
    assert_array_equal(base.rows, snapshot["rows"])
    assert_array_equal(base.cols, snapshot["cols"])
    assert_array_equal(base.y, snapshot["y"])
    assert_array_equal(base.chol, snapshot["chol"])
    assert_array_equal(base.white, snapshot["white"])
    assert_array_equal(base.mean_lattice, snapshot["mean"])
    assert_array_equal(base.variance(rr, cc), snapshot["var"])
    # and the base still equals a model built directly on its six points
    fresh = LatticeGP(small_lattice).extend(rows[:6], cols[:6], y[:6])
    assert_allclose(base.mean_lattice, fresh.mean_lattice, rtol=0, atol=0)
    with pytest.raises(ValueError):
        base.mean_lattice[0, 0] = 1.0  # read-only


@pytest.mark.parametrize("seed", range(4))
def test_log_marginal_likelihood_equals_sklearn(seed):
    rng = np.random.default_rng(300 + seed)
    lat = random_lattice(rng, mean=0.0)
    rows, cols, y = random_data(rng, lat, int(rng.integers(3, 30)))
    gp = LatticeGP(lat).extend(rows, cols, y)
    gpr = sklearn_gpr(lat, rows, cols, y)
    assert_allclose(gp.log_marginal_likelihood(), gpr.log_marginal_likelihood_value_, rtol=1e-10)
    # and in closed form
    k = dense_kernel(lat, coords(lat, rows, cols), coords(lat, rows, cols)) + lat.hyper.noise_var * np.eye(len(y))
    closed = -0.5 * y @ np.linalg.solve(k, y) - 0.5 * np.linalg.slogdet(k)[1] - 0.5 * len(y) * np.log(2 * np.pi)
    assert_allclose(gp.log_marginal_likelihood(), closed, rtol=1e-10)


@pytest.mark.parametrize("seed", range(4))
def test_variance_bounds(seed):
    rng = np.random.default_rng(400 + seed)
    lat = random_lattice(rng)
    rows, cols, y = random_data(rng, lat, 60)
    gp = LatticeGP(lat)
    rr, cc = all_points(lat)
    previous = gp.variance(rr, cc)
    for block in np.array_split(np.arange(60), 5):
        gp = gp.extend(rows[block], cols[block], y[block])
        var = gp.variance(rr, cc)
        assert (var >= 0).all()
        assert (var <= lat.hyper.signal_var).all()
        assert (var <= previous + 1e-12).all()  # more data never increases the variance
        previous = var


def test_duplicate_points_revisits(small_lattice):
    """Measuring one point twice equals one measurement of the mean with half the noise variance."""
    h = small_lattice.hyper
    rows, cols = np.array([2, 2, 5]), np.array([3, 3, 7])
    y = np.array([0.9, 0.5, 0.1])
    gp = LatticeGP(small_lattice).extend(rows, cols, y)
    rr, cc = all_points(small_lattice)
    mean, var = dense_posterior(small_lattice, rows, cols, y)
    assert_allclose(gp.mean_lattice, mean, rtol=1e-10, atol=1e-12)
    assert_allclose(gp.variance(rr, cc), var.ravel(), rtol=1e-9, atol=1e-13)

    # the same posterior from the averaged observation with noise_var / 2 at the revisited point
    train = coords(small_lattice, np.array([2, 5]), np.array([3, 7]))
    k = dense_kernel(small_lattice, train, train) + np.diag([h.noise_var / 2, h.noise_var])
    ks = dense_kernel(small_lattice, coords(small_lattice, rr, cc), train)
    merged = h.mean + ks @ np.linalg.solve(k, np.array([0.7, 0.1]) - h.mean)
    assert_allclose(gp.mean_lattice.ravel(), merged, rtol=1e-9, atol=1e-12)

    # revisiting again after the fact (a later extend) gives the same model as one shot
    again = LatticeGP(small_lattice).extend(rows[:2], cols[:2], y[:2]).extend(rows[2:], cols[2:], y[2:])
    assert_allclose(again.mean_lattice, gp.mean_lattice, rtol=1e-10, atol=1e-12)


def test_whitened_sets_equal_separate_solves(small_lattice):
    """Sets solved together, derived from the parent's memo or repeated equal L^-1 K(X, P) solved alone."""
    rng = np.random.default_rng(11)
    rows, cols, y = random_data(rng, small_lattice, 12)
    parent = LatticeGP(small_lattice).extend(rows[:8], cols[:8], y[:8])
    sets = [(np.array([0, 1, 2]), np.array([3, 3, 4])), (np.array([5, 6]), np.array([1, 2])),
            (np.array([4]), np.array([4]))]
    parent.whitened(*sets[1])  # known to the parent: the child continues it
    child = parent.extend(rows[8:], cols[8:], y[8:])
    together = child.whitened_sets(sets + [sets[0]])
    chol = child.chol
    for (rr, cc), got in zip(sets + [sets[0]], together):
        alone = np.linalg.solve(chol, small_lattice.kernel(child.rows, child.cols, rr, cc))
        assert got.shape == (child.n, len(rr))
        assert_allclose(got, alone, rtol=1e-10, atol=1e-13)
    for (rr, cc), var in zip(sets, child.variances(sets)):
        assert_allclose(var, child.variance(rr, cc), rtol=1e-12, atol=0)
    _, dense_var = dense_posterior(small_lattice, child.rows, child.cols, child.y)
    assert_allclose(child.variances(sets)[0], dense_var[sets[0]], rtol=1e-8, atol=1e-13)


def test_extend_parts_equals_extending_by_their_concatenation(small_lattice):
    rng = np.random.default_rng(12)
    rows, cols, y = random_data(rng, small_lattice, 14)
    base = LatticeGP(small_lattice).extend(rows[:6], cols[:6], y[:6])
    base.whitened(rows[6:9], cols[6:9])  # one part is memoised, the other is solved
    parts = [(rows[6:9], cols[6:9], y[6:9]), (rows[9:], cols[9:], y[9:])]
    together = base.extend_parts(parts)
    concatenated = base.extend(rows[6:], cols[6:], y[6:])
    assert len(together.blocks) == len(base.blocks) + 1
    assert_array_equal(together.y, y)
    assert_allclose(together.chol, concatenated.chol, rtol=1e-12, atol=1e-14)
    assert_allclose(together.white, concatenated.white, rtol=1e-12, atol=1e-14)
    mean, _ = dense_posterior(small_lattice, rows, cols, y)
    assert_allclose(together.mean_lattice, mean, rtol=1e-9, atol=1e-12)


def test_whitened_continues_from_a_grandparents_memo(small_lattice, monkeypatch):
    """L^-1 K(X, P) known to an ancestor two generations up is continued, not re-solved, and is exact."""
    rng = np.random.default_rng(13)
    rows, cols, y = random_data(rng, small_lattice, 15)
    target = (np.array([1, 2, 3]), np.array([4, 4, 5]))
    grandparent = LatticeGP(small_lattice).extend(rows[:7], cols[:7], y[:7])
    grandparent.whitened(*target)
    child = grandparent.extend(rows[7:11], cols[7:11], y[7:11]).extend(rows[11:], cols[11:], y[11:])
    asked = []  # the rows each substitution gathers and solves: those below the known ones

    def forward_points(blocks, s2_ky, kx, rows_x, cols_x, rows, cols, known):
        asked.append(len(rows_x) - (0 if known is None else len(known)))
        return kernels.forward_points(blocks, s2_ky, kx, rows_x, cols_x, rows, cols, known)

    monkeypatch.setattr(gp_module, "forward_points", forward_points)
    got = child.whitened(*target)
    assert asked == [child.n - grandparent.n]  # only the rows added since the grandparent
    assert_allclose(got, np.linalg.solve(child.chol, small_lattice.kernel(child.rows, child.cols, *target)),
                    rtol=1e-10, atol=1e-13)


def sample_mean_posterior(lattice, rows, cols, y):
    """(mean, variance) over the lattice with prior mean mean(y), by np.linalg.solve."""
    h = lattice.hyper
    return dense_posterior(Lattice(lattice.x_m, lattice.y_m, Hyper(h.length_scale_m, h.signal_var,
                                                                     float(np.mean(y)), h.noise_var)), rows, cols, y)


@pytest.mark.parametrize("seed", range(6))
def test_sample_mean_gp_equals_dense_solve_at_the_sample_mean(seed):
    rng = np.random.default_rng(100 + seed)
    lat = random_lattice(rng)
    rows, cols, y = random_data(rng, lat, int(rng.integers(6, 40)))
    y = y + rng.uniform(-1, 1)  # a sample mean away from hyper.mean
    cut = [0, int(rng.integers(1, len(y) // 2)), int(rng.integers(len(y) // 2, len(y))), len(y)]
    gp = SampleMeanGP(lat)  # three blocks, the second of two parts
    gp = gp.extend(rows[:cut[1]], cols[:cut[1]], y[:cut[1]])
    half = (cut[1] + cut[2]) // 2
    gp = gp.extend_parts([(rows[cut[1]:half], cols[cut[1]:half], y[cut[1]:half]),
                          (rows[half:cut[2]], cols[half:cut[2]], y[half:cut[2]])])
    gp = gp.extend(rows[cut[2]:], cols[cut[2]:], y[cut[2]:])
    mean, var = sample_mean_posterior(lat, rows, cols, y)
    rr, cc = all_points(lat)
    assert isinstance(gp, SampleMeanGP) and gp.prior_mean == pytest.approx(np.mean(y), rel=1e-14)
    assert_allclose(gp.mean_lattice, mean, rtol=1e-9, atol=1e-12)
    assert_allclose(gp.predict(rr, cc), mean.ravel(), rtol=1e-9, atol=1e-12)
    assert_allclose(gp.variance(rr, cc), var.ravel(), rtol=1e-8, atol=1e-13)
    fixed = LatticeGP(lat).extend(rows, cols, y)  # the same data under the constant prior mean
    assert np.abs(gp.mean_lattice - fixed.mean_lattice).max() > 1e-3
    assert_allclose(gp.variance(rr, cc), fixed.variance(rr, cc), rtol=1e-12, atol=1e-15)


def test_empty_sample_mean_gp_keeps_the_mission_prior_mean(small_lattice):
    gp = SampleMeanGP(small_lattice)
    assert gp.prior_mean == small_lattice.hyper.mean
    assert_array_equal(gp.mean_lattice, np.full(small_lattice.shape, small_lattice.hyper.mean))
    one = gp.extend(np.array([1]), np.array([2]), np.array([0.9]))
    assert one.prior_mean == 0.9 and gp.n == 0  # extend leaves the parent alone
    assert one.predict(np.array([1]), np.array([2]))[0] == pytest.approx(0.9)  # m = y: no residual


def test_own_prediction_moves_the_sample_mean_gp_only(small_lattice):
    """Adding Y = mu(X) changes nothing under a constant prior mean; under the sample mean it
    moves the posterior mean over X# (planning's d is then not 0)."""
    rng = np.random.default_rng(3)
    rows, cols, y = random_data(rng, small_lattice, 12, duplicates=False)
    new_rows, new_cols = np.array([0, 0, 1]), np.array([0, 1, 0])
    for cls, moves in ((LatticeGP, False), (SampleMeanGP, True)):
        gp = cls(small_lattice).extend(rows, cols, y + 0.3)
        after = gp.extend(new_rows, new_cols, gp.mean_lattice[new_rows, new_cols])
        shift = np.abs(after.mean_lattice - gp.mean_lattice).max()
        assert bool(shift > 1e-6) == moves, (cls.__name__, shift)
        assert gp.fixed_prior_mean is not moves
