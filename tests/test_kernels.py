"""The compiled inner loops (msgutil.sim.kernels) against the numpy code they replace.

Each oracle is the obvious numpy form of the same operations in the same order, so the
compiled result must equal it bit for bit, not only to a tolerance; a dense triangular
solve checks that the substitution solves the right system at all.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.linalg import LinAlgError, solve_triangular
from scipy.linalg.lapack import dpotrf, dtrtrs

from conftest import kde_exponents
from msgutil.sim import gp, kernels, objective
from msgutil.sim.gp import Hyper, Lattice, LatticeGP


def test_the_module_is_compiled():
    """The package has no Python fallback: the module is the built extension."""
    assert kernels.__file__.endswith((".so", ".pyd"))


def _lattice(rng, ny=9, nx=7):
    hyper = Hyper(length_scale_m=3.0, signal_var=0.7, mean=0.4, noise_var=0.01)
    return Lattice(np.sort(rng.uniform(0, 20, nx)), np.sort(rng.uniform(0, 30, ny)), hyper)


@given(st.integers(0, 2**32 - 1), st.integers(0, 12), st.integers(0, 12))
@settings(max_examples=40, deadline=None)
def test_gather_kernel_equals_two_takes_and_a_product(seed, na, nb):
    rng = np.random.default_rng(seed)
    lattice = _lattice(rng)
    ny, nx = lattice.shape
    ra, ca, rb, cb = (rng.integers(0, size, n) for size, n in ((ny, na), (nx, na), (ny, nb), (nx, nb)))
    oracle = (lattice.hyper.signal_var * lattice.Ky).take(rb, 1).take(ra, 0) * lattice.Kx.take(cb, 1).take(ca, 0)
    got = kernels.gather_kernel(lattice.hyper.signal_var * lattice.Ky, lattice.Kx, ra, ca, rb, cb)
    assert got.shape == (na, nb)
    np.testing.assert_array_equal(got, oracle)


def test_gather_kernel_rejects_an_index_outside_the_lattice():
    rng = np.random.default_rng(0)
    lattice = _lattice(rng)
    s2_ky, kx = lattice.hyper.signal_var * lattice.Ky, lattice.Kx
    good = np.array([0, 1], dtype=np.intp)
    with pytest.raises(IndexError, match="rows index 9 outside"):
        kernels.gather_kernel(s2_ky, kx, np.array([0, 9], dtype=np.intp), good, good, good)
    with pytest.raises(IndexError, match="cols index -1 outside"):
        kernels.gather_kernel(s2_ky, kx, good, good, good, np.array([-1, 0], dtype=np.intp))
    with pytest.raises(ValueError, match="differ in length"):
        kernels.gather_kernel(s2_ky, kx, good, good[:1], good, good)


def _blocks(rng, sizes):
    """Random SPD matrix (n, n) and its lower Cholesky factor as block rows (lower, corner)."""
    n = sum(sizes)
    a = rng.normal(size=(n, n))
    spd = a @ a.T + n * np.eye(n)
    chol, info = dpotrf(spd, lower=1, clean=1)
    assert info == 0
    blocks, start = [], 0
    for m in sizes:
        lower = np.ascontiguousarray(chol[start:start + m, :start])
        corner = np.asfortranarray(chol[start:start + m, start:start + m])
        blocks.append((lower, corner))
        start += m
    return chol, tuple(blocks)


def _forward_numpy(blocks, rhs, known):
    """The block forward substitution as numpy and scipy's LAPACK wrapper compute it."""
    done = len(known)
    out = np.empty((done + len(rhs), rhs.shape[1]))
    out[:done] = known
    for lower, corner in blocks:
        start, stop = lower.shape[1], lower.shape[1] + len(corner)
        if start >= done:
            b = rhs[start - done:stop - done]
            x, info = dtrtrs(corner, b - lower @ out[:start] if start else b, lower=1)
            assert info == 0
            out[start:stop] = x
    return out


@given(st.integers(0, 2**32 - 1), st.lists(st.integers(1, 30), min_size=1, max_size=6), st.integers(1, 40),
       st.integers(0, 5))
@settings(max_examples=40, deadline=None)
def test_forward_blocks_equals_the_numpy_substitution_and_solves_the_system(seed, sizes, m, known_blocks):
    rng = np.random.default_rng(seed)
    chol, blocks = _blocks(rng, sizes)
    done = sum(sizes[:min(known_blocks, len(sizes))])
    full_rhs = rng.normal(size=(sum(sizes), m))
    exact = solve_triangular(chol, full_rhs, lower=True)
    known = exact[:done]
    rhs = full_rhs[done:]
    out = np.full((sum(sizes), m), np.nan)
    out[:done] = known
    kernels.forward_blocks(blocks, rhs, out, done)
    np.testing.assert_array_equal(out, _forward_numpy(blocks, rhs, known))
    np.testing.assert_allclose(out, exact, rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize(
    ("sizes", "m", "known_blocks"),
    [
        ([25, 25, 25], 100, 0),  # the simulator's shapes: 25-point footprints, 4 candidate cells
        ([25, 25, 25], 100, 2),  # continued from an ancestor's rows
        ([3, 1, 4], 5, 0),  # a one-row block: numpy's matmul is a gemv there
        ([3, 4], 1, 0),  # one column: a gemv too
        ([1, 4, 2], 6, 1),  # a product with an inner dimension of 1: numpy's plain loop
    ],
)
def test_forward_blocks_equals_the_numpy_substitution_on_fixed_shapes(sizes, m, known_blocks):
    """Each branch of the product (dgemm, or numpy where its matmul calls no gemm), without
    relying on the random search to draw it."""
    rng = np.random.default_rng(sum(sizes) * 100 + m)
    chol, blocks = _blocks(rng, sizes)
    done = sum(sizes[:known_blocks])
    full_rhs = rng.normal(size=(sum(sizes), m))
    known = _forward_numpy(blocks, full_rhs, np.empty((0, m)))[:done]
    out = np.full((sum(sizes), m), np.nan)
    out[:done] = known
    kernels.forward_blocks(blocks, full_rhs[done:], out, done)
    np.testing.assert_array_equal(out, _forward_numpy(blocks, full_rhs[done:], known))


def test_forward_blocks_rejects_arrays_that_do_not_fit():
    rng = np.random.default_rng(4)
    _, blocks = _blocks(rng, [3, 3])
    with pytest.raises(ValueError, match="rhs 6 x 1 does not fit out 6 x 2"):
        kernels.forward_blocks(blocks, rng.normal(size=(6, 1)), np.empty((6, 2)), 0)
    with pytest.raises(ValueError, match="row 2 is inside the block of rows 0 to 3"):
        kernels.forward_blocks(blocks, rng.normal(size=(4, 2)), np.empty((6, 2)), 2)
    lower, corner = blocks[0]
    with pytest.raises(ValueError, match="Fortran contiguous"):
        kernels.forward_blocks(((lower, np.ascontiguousarray(corner)),), rng.normal(size=(3, 2)), np.empty((3, 2)), 0)


def test_gather_kernel_rejects_factors_that_are_not_square():
    good = np.array([0], dtype=np.intp)
    with pytest.raises(ValueError, match="must be square"):
        kernels.gather_kernel(np.ones((4, 1)), np.ones((2, 2)), good, good, good, good)


def test_lattice_kernel_rejects_indices_that_are_not_integers():
    lattice = _lattice(np.random.default_rng(5))
    with pytest.raises(TypeError, match="must be integers, not float64"):
        lattice.kernel(np.array([0.5]), np.array([0]), np.array([0]), np.array([0]))
    small = lattice.kernel(np.array([1], dtype=np.int32), np.array([2], dtype=np.uint8), [0, 3], [1, 1])
    np.testing.assert_array_equal(small, lattice.kernel(np.array([1]), np.array([2]), np.array([0, 3]), np.array([1, 1])))


def test_forward_blocks_on_a_model_equals_a_dense_solve():
    """Through LatticeGP: L^-1 K(X, P) for a model of three blocks, with and without an ancestor's memo."""
    rng = np.random.default_rng(3)
    lattice = _lattice(rng, 12, 12)
    gp = LatticeGP(lattice)
    for _ in range(3):
        rows, cols = rng.integers(0, 12, 8), rng.integers(0, 12, 8)
        gp = gp.extend(rows, cols, rng.normal(0.4, 0.2, 8))
    pr, pc = rng.integers(0, 12, 5), rng.integers(0, 12, 5)
    dense = solve_triangular(gp.chol, lattice.kernel(gp.rows, gp.cols, pr, pc), lower=True)
    np.testing.assert_allclose(gp.whitened(pr, pc), dense, rtol=1e-10, atol=1e-12)
    child = gp.extend(*(rng.integers(0, 12, 4) for _ in range(2)), rng.normal(0.4, 0.2, 4))
    dense_child = solve_triangular(child.chol, lattice.kernel(child.rows, child.cols, pr, pc), lower=True)
    np.testing.assert_allclose(child.whitened(pr, pc), dense_child, rtol=1e-10, atol=1e-12)


def test_forward_blocks_reports_a_singular_corner():
    rng = np.random.default_rng(1)
    _, blocks = _blocks(rng, [3, 3])
    lower, corner = blocks[1]
    corner = corner.copy(order="F")
    corner[1, 1] = 0.0
    out = np.empty((6, 2))
    with pytest.raises(LinAlgError, match="resolution failed at diagonal 1"):
        kernels.forward_blocks((blocks[0], (lower, corner)), rng.normal(size=(6, 2)), out, 0)


def test_forward_blocks_rejects_blocks_that_do_not_fit():
    rng = np.random.default_rng(2)
    _, blocks = _blocks(rng, [3, 3])
    with pytest.raises(ValueError, match="do not fit"):
        kernels.forward_blocks(blocks, rng.normal(size=(5, 2)), np.empty((5, 2)), 0)


@given(st.integers(0, 2**32 - 1), st.integers(0, 300), st.floats(1e-3, 10.0), st.floats(-200.0, -1.0))
@settings(max_examples=40, deadline=None)
def test_kde_window_exponents_equal_numpys_four_operations(seed, n, bandwidth, below):
    """The exponents the window keeps (in order, the common value's last) and its classes,
    against the exponents numpy computed for the whole array."""
    rng = np.random.default_rng(seed)
    values = rng.normal(size=n)
    values[rng.random(n) < 0.5] = 0.25
    at = float(rng.normal())
    exps, classes, tiny = kernels.kde_window(at, values, bandwidth, 0.25, below)
    w, common = kde_exponents(at, values, bandwidth), kde_exponents(at, np.array([0.25]), bandwidth)
    shared = (values == 0.25) & (common[0] >= below)
    assert classes.tolist() == np.where(shared, 1, np.where(w >= below, 0, 2)).tolist()
    assert tiny == int((classes == 2).sum())
    assert _same_bits(exps, np.r_[w[classes == 0], common])


def _terms_numpy(classes, exps, tiny):
    """The array of KDE terms ``kde_sum`` adds: class 0 the exponentials in order, 1 the last, 2 ``tiny``."""
    terms = np.where(classes == 1, exps[-1], tiny)
    terms[classes == 0] = exps[:-1]
    return terms


@given(st.integers(0, 2**32 - 1), st.integers(0, 20000), st.floats(0.0, 1.0), st.floats(0.0, 1.0),
       st.sampled_from([0.0, 1e-34, 7.0]))
@settings(max_examples=80, deadline=None)
def test_kde_sum_equals_numpys_sum_of_the_terms(seed, n, share_common, share_tiny, tiny):
    """Any mix of the three classes and any length, across the pairwise sum's block of 128 and its
    halvings: the sum has the bits of numpy's sum over the array of terms."""
    rng = np.random.default_rng(seed)
    classes = np.where(rng.random(n) < share_common, 1, np.where(rng.random(n) < share_tiny, 2, 0)).astype(np.uint8)
    exps = rng.exponential(size=int((classes == 0).sum()) + 1) * rng.choice([1e-30, 1e-3, 1.0, 1e3], size=1)
    assert _same_bits(np.float64(kernels.kde_sum(classes, exps, tiny)), _terms_numpy(classes, exps, tiny).sum())


@pytest.mark.parametrize("n", [0, 1, 7, 8, 9, 127, 128, 129, 136, 255, 256, 257, 15625])
def test_kde_sum_equals_numpys_sum_at_the_block_edges(n):
    rng = np.random.default_rng(n)
    classes = rng.integers(0, 3, n).astype(np.uint8)
    exps = rng.exponential(size=int((classes == 0).sum()) + 1)
    assert _same_bits(np.float64(kernels.kde_sum(classes, exps, 1e-34)), _terms_numpy(classes, exps, 1e-34).sum())


def test_kde_sum_rejects_exponentials_that_do_not_fit_the_classes():
    with pytest.raises(ValueError, match="2 exponentials for 1 terms of class 0"):
        kernels.kde_sum(np.array([0, 1], dtype=np.uint8), np.ones(3), 0.0)
    with pytest.raises(ValueError, match="no exponential of the common value"):
        kernels.kde_sum(np.array([1], dtype=np.uint8), np.ones(0), 0.0)


def _gather_numpy(lattice, ra, ca, rb, cb):
    """K(a, b) = s^2 Ky[ra, rb] * Kx[ca, cb] by two takes and a product (the gather's oracle)."""
    return (lattice.hyper.signal_var * lattice.Ky).take(rb, 1).take(ra, 0) * lattice.Kx.take(cb, 1).take(ca, 0)


def _points(rng, lattice, n):
    ny, nx = lattice.shape
    return rng.integers(0, ny, n).astype(np.intp), rng.integers(0, nx, n).astype(np.intp)


def _forward_points_numpy(lattice, blocks, rows_x, cols_x, rows, cols, known):
    """L^-1 K(X, P) as the model computed it in numpy: the gather below the known rows, then the substitution."""
    done = 0 if known is None else len(known)
    rhs = _gather_numpy(lattice, rows_x[done:], cols_x[done:], rows, cols)
    return _forward_numpy(blocks, rhs, np.empty((0, len(rows))) if known is None else known)


def _same_bits(a, b):
    return a.shape == b.shape and a.dtype == b.dtype and np.ascontiguousarray(a).tobytes() == np.ascontiguousarray(b).tobytes()


@given(st.integers(0, 2**32 - 1), st.lists(st.integers(1, 30), min_size=1, max_size=5), st.integers(0, 40),
       st.integers(0, 5))
@settings(max_examples=40, deadline=None)
def test_forward_points_equals_the_gather_and_the_numpy_substitution(seed, sizes, m, known_blocks):
    rng = np.random.default_rng(seed)
    lattice = _lattice(rng, 11, 13)
    _, blocks = _blocks(rng, sizes)
    rows_x, cols_x = _points(rng, lattice, sum(sizes))
    rows, cols = _points(rng, lattice, m)
    done = sum(sizes[:min(known_blocks, len(sizes))])
    full = _forward_points_numpy(lattice, blocks, rows_x, cols_x, rows, cols, None)
    known = None if known_blocks == 0 else full[:done].copy()
    got = kernels.forward_points(blocks, lattice.hyper.signal_var * lattice.Ky, lattice.Kx, rows_x, cols_x, rows, cols,
                                 known)
    assert _same_bits(got, _forward_points_numpy(lattice, blocks, rows_x, cols_x, rows, cols, known))
    assert _same_bits(got, full)  # continuing from the known rows changes nothing


@pytest.mark.parametrize(
    ("sizes", "m", "known_blocks"),
    [
        ([25, 25, 25], 100, 0),  # the simulator's shapes: 25-point footprints, 4 candidate cells
        ([25, 25, 25], 25, 2),  # continued from an ancestor's rows
        ([25], 25, 1),  # every row known: nothing left to substitute
        ([4, 1], 3, 0),  # a one-row block
        ([5], 0, 0),  # no points P
        ([3, 4], 1, 0),  # one point P
    ],
)
def test_forward_points_equals_the_numpy_substitution_on_fixed_shapes(sizes, m, known_blocks):
    rng = np.random.default_rng(sum(sizes) * 100 + m)
    lattice = _lattice(rng, 11, 13)
    _, blocks = _blocks(rng, sizes)
    rows_x, cols_x = _points(rng, lattice, sum(sizes))
    rows, cols = _points(rng, lattice, m)
    known = None
    if known_blocks:
        known = _forward_points_numpy(lattice, blocks, rows_x, cols_x, rows, cols, None)[:sum(sizes[:known_blocks])]
    got = kernels.forward_points(blocks, lattice.hyper.signal_var * lattice.Ky, lattice.Kx, rows_x, cols_x, rows, cols,
                                 known)
    assert _same_bits(got, _forward_points_numpy(lattice, blocks, rows_x, cols_x, rows, cols, known))


def test_forward_points_rejects_points_that_do_not_fit():
    rng = np.random.default_rng(6)
    lattice = _lattice(rng)
    _, blocks = _blocks(rng, [3, 3])
    s2_ky, kx = lattice.hyper.signal_var * lattice.Ky, lattice.Kx
    rows_x, cols_x = _points(rng, lattice, 6)
    rows, cols = _points(rng, lattice, 2)
    with pytest.raises(ValueError, match="differ in length"):
        kernels.forward_points(blocks, s2_ky, kx, rows_x, cols_x[:5], rows, cols, None)
    with pytest.raises(ValueError, match="7 known rows for a model of 6 points"):
        kernels.forward_points(blocks, s2_ky, kx, rows_x, cols_x, rows, cols, np.zeros((7, 2)))
    with pytest.raises(ValueError, match="row 2 is inside the block"):
        kernels.forward_points(blocks, s2_ky, kx, rows_x, cols_x, rows, cols, np.zeros((2, 2)))


def _extend_factor_numpy(cross, k_new, noise_var, y, mean, white):
    """The block row of ``LatticeGP.extend_parts`` as numpy and scipy's LAPACK wrappers computed it."""
    corner, info = dpotrf(k_new + noise_var * np.eye(len(y)) - cross.T @ cross, lower=1, clean=1)
    if info > 0:
        raise LinAlgError(f"{info}-th leading minor of the array is not positive definite")
    tail, info = dtrtrs(corner, y - mean - cross.T @ white, lower=1)
    assert info == 0
    return np.ascontiguousarray(cross.T), corner, tail


def _extension(rng, n, m, noise_var=0.01):
    """(cross (n, m), k_new (m, m)) of an SPD covariance of n old and m new points, whitened by
    the old points' factor, as ``extend_parts`` hands them over."""
    a = rng.normal(size=(n + m, n + m))
    cov = a @ a.T / (n + m) + 0.1 * np.eye(n + m)
    chol, info = dpotrf(cov[:n, :n] + noise_var * np.eye(n), lower=1, clean=1)
    assert info == 0
    cross = np.ascontiguousarray(solve_triangular(chol, cov[:n, n:], lower=True)) if n else np.zeros((0, m))
    return cross, np.ascontiguousarray(cov[n:, n:])


def _check_extend_factor(seed, n, m):
    rng = np.random.default_rng(seed)
    cross, k_new = _extension(rng, n, m)
    y, white, mean = rng.normal(size=m), rng.normal(size=n), float(rng.normal())
    got = kernels.extend_factor(cross, k_new, 0.01, y, mean, white)
    for part, oracle in zip(got, _extend_factor_numpy(cross, k_new, 0.01, y, mean, white)):
        assert _same_bits(part, oracle)
    lower, corner, tail = got
    assert corner.flags.f_contiguous and lower.flags.c_contiguous
    np.testing.assert_allclose(corner @ corner.T, k_new + 0.01 * np.eye(m) - cross.T @ cross, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(corner @ tail, y - mean - cross.T @ white, rtol=1e-10, atol=1e-10)


@given(st.integers(0, 2**32 - 1), st.integers(0, 60), st.integers(1, 30))
@settings(max_examples=60, deadline=None)
def test_extend_factor_equals_the_numpy_steps_and_factors_the_update(seed, n, m):
    _check_extend_factor(seed, n, m)


@pytest.mark.parametrize(
    ("n", "m"),
    [
        (800, 25),  # the simulator's shapes: a 25-point footprint on a model of 800 points
        (75, 100),  # four footprints in one block (a robot's messages of a round)
        (0, 25),  # the first data of a model: no product at all
        (1, 25),  # one old point: numpy's plain loop, not a BLAS call
        (40, 1),  # one new point: numpy's dot
        (2, 2),  # the smallest shape numpy hands to dsyrk and dgemv
    ],
)
def test_extend_factor_equals_the_numpy_steps_on_fixed_shapes(n, m):
    """Each branch of the products (BLAS, or numpy where its matmul calls none)."""
    _check_extend_factor(n * 1000 + m, n, m)


def test_extend_factor_rejects_what_it_cannot_factor_or_fit():
    rng = np.random.default_rng(3)
    cross, k_new = _extension(rng, 4, 3)
    with pytest.raises(LinAlgError, match="leading minor of the array is not positive definite"):
        kernels.extend_factor(cross, -k_new, 0.01, np.zeros(3), 0.0, np.zeros(4))
    with pytest.raises(ValueError, match="does not fit cross 4 x 3"):
        kernels.extend_factor(cross, k_new, 0.01, np.zeros(2), 0.0, np.zeros(4))
    with pytest.raises(ValueError, match="no new observations"):
        kernels.extend_factor(np.zeros((4, 0)), np.zeros((0, 0)), 0.01, np.zeros(0), 0.0, np.zeros(4))


def _back_numpy(blocks, rhs):
    """The block back substitution L^-T rhs as numpy and scipy's LAPACK wrapper computed it."""
    out = np.empty(len(rhs))
    pending = np.zeros(len(rhs))
    for lower, corner in reversed(blocks):
        start, stop = lower.shape[1], lower.shape[1] + len(corner)
        x, info = dtrtrs(corner, rhs[start:stop] - pending[start:stop], lower=1, trans=1)
        assert info == 0
        out[start:stop] = x
        pending[:start] += lower.T @ out[start:stop]
    return out


@given(st.integers(0, 2**32 - 1), st.lists(st.integers(1, 30), min_size=1, max_size=6))
@settings(max_examples=40, deadline=None)
def test_back_substitute_equals_the_numpy_substitution_and_solves_the_system(seed, sizes):
    rng = np.random.default_rng(seed)
    chol, blocks = _blocks(rng, sizes)
    rhs = rng.normal(size=sum(sizes))
    got = kernels.back_substitute(blocks, rhs)
    assert _same_bits(got, _back_numpy(blocks, rhs))
    np.testing.assert_allclose(got, solve_triangular(chol, rhs, lower=True, trans="T"), rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("sizes", [[25] * 8, [1, 4, 1, 3], [2, 1], [1], [5]])
def test_back_substitute_equals_the_numpy_substitution_on_fixed_shapes(sizes):
    """The dgemv, and numpy's dot (a block below one row) and plain loop (a one-row block)."""
    rng = np.random.default_rng(sum(sizes))
    _, blocks = _blocks(rng, sizes)
    rhs = rng.normal(size=sum(sizes))
    assert _same_bits(kernels.back_substitute(blocks, rhs), _back_numpy(blocks, rhs))


def test_back_substitute_rejects_blocks_that_do_not_fit():
    _, blocks = _blocks(np.random.default_rng(5), [3, 2])
    with pytest.raises(ValueError, match="do not fit the factor"):
        kernels.back_substitute(blocks, np.zeros(4))


def _variances_numpy(v, prior):
    return prior - np.einsum("ij,ij->j", v, v)


@given(st.integers(0, 2**32 - 1), st.integers(0, 120), st.integers(0, 40), st.integers(0, 40), st.floats(0.01, 5.0))
@settings(max_examples=60, deadline=None)
def test_variances_equal_numpys_einsum(seed, n, m, offset, scale):
    """On the whitened arrays as the model hands them over: whole C-contiguous arrays and
    slices of their columns (``whitened_sets``), including one column, one row and none."""
    rng = np.random.default_rng(seed)
    whole = rng.normal(size=(n, m + offset)) * scale
    prior = float(rng.uniform(0.1, 2.0))
    for v in (whole, whole[:, offset:], whole[:, :m], whole[:, offset // 2:offset // 2 + 1]):
        got = kernels.variances(v, prior)
        assert _same_bits(got, _variances_numpy(v, prior))


@pytest.mark.parametrize("layout", ["C", "F", "one column", "one row", "empty", "every other column", "reversed"])
def test_variances_equal_numpys_einsum_on_every_layout(layout):
    """The elementwise loop where numpy's einsum runs it; numpy's own reduction elsewhere."""
    rng = np.random.default_rng(7)
    a = rng.normal(size=(50, 30))
    v = {"C": a, "F": np.asfortranarray(a), "one column": a[:, 3:4], "one row": a[4:5], "empty": a[:0],
         "every other column": a[:, ::2], "reversed": a[::-1]}[layout]
    assert _same_bits(kernels.variances(v, 0.7), _variances_numpy(v, 0.7))


def _numpy_forward(self, rows, cols, known=None):
    """LatticeGP._forward as numpy computed it: np.empty, the known rows, the gather, the substitution."""
    done = 0 if known is None else len(known)
    out = np.empty((self.n, len(rows)))
    if done:
        out[:done] = known
    kernels.forward_blocks(self.blocks, self.lattice.kernel(self.rows[done:], self.cols[done:], rows, cols), out, done)
    return out


def _numpy_variances(self, point_sets):
    """LatticeGP.variances with numpy's einsum."""
    prior = self.lattice.hyper.signal_var
    if not self.n:
        return [np.full(len(rows), prior) for rows, _ in point_sets]
    return [_variances_numpy(v, prior) for v in self.whitened_sets(point_sets)]


@pytest.mark.parametrize(("method", "n_robots", "handshake"),
                         [("action", 2, False), ("action", 4, True), ("reward", 3, False), ("ego_reward", 3, True)])
def test_a_mission_is_bit_for_bit_the_one_the_numpy_steps_give(monkeypatch, method, n_robots, handshake):
    """Every step (every utility, evaluated or not) and the summary of a mission, with one teammate
    and more, are the same with the compiled steps as with the numpy ones they replace."""
    from conftest import SIM_HYPER, corner_invalid, make_field
    from msgutil.sim.mission import MissionSpec, run_mission

    field = make_field(10, 3, extent=(50.0, 50.0), seed=23, invalid=corner_invalid(10))
    spec = MissionSpec(n_robots=n_robots, budget=6)

    def run():
        result = run_mission(field, SIM_HYPER, spec, method, (0.1, 0.5, 0.9), 5, handshake, 0.01, evaluate="all")
        return repr(result.summary), repr(result.steps)

    compiled = run()
    monkeypatch.setattr(LatticeGP, "_forward", _numpy_forward)
    monkeypatch.setattr(LatticeGP, "variances", _numpy_variances)
    monkeypatch.setattr(gp, "extend_factor", _extend_factor_numpy)
    monkeypatch.setattr(gp, "back_substitute", _back_numpy)
    monkeypatch.setattr(objective, "kde_sum", lambda classes, exps, tiny: _terms_numpy(classes, exps, tiny).sum())
    assert run() == compiled
