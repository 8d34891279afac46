# cython: language_level=3, boundscheck=False, wraparound=False, initializedcheck=False, cdivision=True
"""The compiled inner loops of the GP and the objective.

Each function does what its numpy counterpart in ``msgutil.sim.gp`` or
``msgutil.sim.objective`` did, with the same floating-point operations in the same
order, without Python's cost per call:

- ``gather_kernel``: the separable kernel s^2 Ky[r, r'] * Kx[c, c'] between two point sets;
- ``forward_blocks``: block forward substitution L^-1 K(X, P), each block one BLAS dgemm
  (the product ``lower @ solved``, as numpy's matmul calls it) and one LAPACK dtrtrs
  (as scipy.linalg.lapack.dtrtrs calls it), both through scipy's Cython interface;
- ``forward_points``: the gather of K(X, P) and ``forward_blocks`` in one call, continued
  from an ancestor's rows where they are known;
- ``extend_factor``: the block row that conditioning on m new points adds to the Cholesky
  factor and to L^-1 (y - mean): the products ``cross.T @ cross`` and ``cross.T @ white`` by
  the BLAS dsyrk and dgemv numpy's matmul calls for them, dpotrf and dtrtrs as scipy's
  wrappers call them;
- ``back_substitute``: block back substitution L^-T b, per block a dtrtrs and, above the
  first block, the product numpy's matmul makes (a dgemv, or numpy's own where it calls none);
- ``variances``: s^2 - sum_i v[i, j]^2 per column, the sum in numpy's einsum order;
- ``kde_window``, ``kde_sum``, ``kde_tiny_terms``: the windowed KDE of
  ``msgutil.sim.objective._kernel_sum``, its exponents -0.5 z z with z = (at - v) / h, and
  the sum of its terms in the order of numpy's pairwise sum.

Arrays are float64 and C-contiguous unless a docstring says otherwise; index arrays
are intp. The module is built by ``pip install`` (setup.py); nothing falls back to a
Python path when it is missing.
"""

from scipy.linalg.cython_blas cimport dgemm, dgemv, dsyrk
from scipy.linalg.cython_lapack cimport dpotrf, dtrtrs

import numpy as np
from scipy.linalg import LinAlgError


def gather_kernel(const double[:, ::1] s2_ky, const double[:, ::1] kx,
                  const Py_ssize_t[::1] rows_a, const Py_ssize_t[::1] cols_a,
                  const Py_ssize_t[::1] rows_b, const Py_ssize_t[::1] cols_b):
    """(len(a), len(b)) s2_ky[rows_a[i], rows_b[j]] * kx[cols_a[i], cols_b[j]].

    s2_ky: (ny, ny) s^2 Ky; kx: (nx, nx) Kx; the index arrays are lattice rows and
    columns of the points a and b (checked against the lattice's bounds).
    """
    cdef Py_ssize_t na = rows_a.shape[0], nb = rows_b.shape[0], i, j, ra, ca
    if s2_ky.shape[0] != s2_ky.shape[1] or kx.shape[0] != kx.shape[1]:
        raise ValueError("gather_kernel: the kernel factors must be square")
    _check_indices(rows_a, s2_ky.shape[0], "rows")
    _check_indices(rows_b, s2_ky.shape[0], "rows")
    _check_indices(cols_a, kx.shape[0], "cols")
    _check_indices(cols_b, kx.shape[0], "cols")
    if cols_a.shape[0] != na or cols_b.shape[0] != nb:
        raise ValueError("gather_kernel: rows and cols of a point set differ in length")
    out = np.empty((na, nb))
    cdef double[:, ::1] o = out
    with nogil:
        for i in range(na):
            ra, ca = rows_a[i], cols_a[i]
            for j in range(nb):
                o[i, j] = s2_ky[ra, rows_b[j]] * kx[ca, cols_b[j]]
    return out


cdef _check_solved(int info):
    """Raise LinAlgError, with the message of scipy.linalg.solve_triangular, where dtrtrs
    reported a zero on the diagonal (info > 0)."""
    if info:
        raise LinAlgError(f"singular matrix: resolution failed at diagonal {info - 1}")


cdef _check_indices(const Py_ssize_t[::1] index, Py_ssize_t size, str what):
    cdef Py_ssize_t i
    for i in range(index.shape[0]):
        if index[i] < 0 or index[i] >= size:
            raise IndexError(f"gather_kernel: lattice {what} index {index[i]} outside [0, {size})")


def forward_blocks(blocks, rhs, out, Py_ssize_t done):
    """Fill out[done:] (n, m) with L^-1 K(X, P), by block forward substitution.

    blocks: the block rows of L, each (lower (m_b, s_b) C-contiguous, corner (m_b, m_b)
    lower triangular, Fortran-contiguous) with s_b the block's first row; rhs: (n - done, m)
    K(X[done:], P); out: (n, m), whose first done rows already hold the solved rows (done
    is a block boundary). Per block: b - lower @ out[:s_b], the product by dgemm as numpy's
    matmul computes it (by numpy itself where its matmul does not call gemm: m_b = 1 or
    m = 1, a gemv, and s_b = 1, a plain loop); then corner^-1 of it by dtrtrs on a Fortran
    copy, as scipy's wrapper makes.
    """
    cdef const double[:, ::1] r = rhs
    cdef double[:, ::1] o = out
    cdef Py_ssize_t m = o.shape[1], start, stop, size, i, j
    cdef const double[:, ::1] lower, vector_product
    cdef const double[::1, :] corner
    cdef int n_p = <int>m, n_b, n_k, info = 0
    cdef double one = 1.0, zero = 0.0
    cdef char no = b'N', low = b'L'
    cdef bint by_numpy
    if r.shape[1] != m or r.shape[0] != o.shape[0] - done or done < 0:
        raise ValueError(f"forward_blocks: rhs {r.shape[0]} x {r.shape[1]} does not fit out "
                         f"{o.shape[0]} x {m} below row {done}")
    if m == 0:
        return
    largest = max((len(c) for _, c in blocks), default=0)
    cdef double[::1] product = np.empty(largest * m), solve = np.empty(largest * m)
    for block in blocks:
        lower, corner = block
        start, size = lower.shape[1], corner.shape[0]
        stop = start + size
        if corner.shape[1] != size or lower.shape[0] != size or stop > o.shape[0]:
            raise ValueError("forward_blocks: a block's shapes do not fit the factor")
        if start < done < stop:
            raise ValueError(f"forward_blocks: row {done} is inside the block of rows {start} to {stop}")
        if start < done:
            continue
        n_b, n_k = <int>size, <int>start
        by_numpy = start > 0 and (size == 1 or m == 1 or start == 1)
        if by_numpy:
            vector_product = block[0] @ out[:start]
        with nogil:
            if start:  # row-major C (size, m) = lower (size, start) @ out[:start] (start, m)
                if not by_numpy:
                    dgemm(&no, &no, &n_p, &n_b, &n_k, &one, &o[0, 0], &n_p, &lower[0, 0], &n_k,
                          &zero, &product[0], &n_p)
                for i in range(size):  # Fortran copy of b - C
                    for j in range(m):
                        solve[i + j * size] = r[start - done + i, j] - (
                            vector_product[i, j] if by_numpy else product[i * m + j])
            else:
                for i in range(size):
                    for j in range(m):
                        solve[i + j * size] = r[start - done + i, j]
            dtrtrs(&low, &no, &no, &n_b, &n_p, &corner[0, 0], &n_b, &solve[0], &n_b, &info)
            if info == 0:
                for i in range(size):
                    for j in range(m):
                        o[start + i, j] = solve[i + j * size]
        _check_solved(info)


def forward_points(blocks, const double[:, ::1] s2_ky, const double[:, ::1] kx,
                   const Py_ssize_t[::1] rows_x, const Py_ssize_t[::1] cols_x,
                   const Py_ssize_t[::1] rows, const Py_ssize_t[::1] cols, known):
    """(n, m) L^-1 K(X, P) for the n points X = (rows_x, cols_x) of a model with block rows
    ``blocks`` and the m points P = (rows, cols); known: None, or (d, m) its first d rows
    (d a block boundary), of which only the blocks below are substituted.

    The numpy steps it replaces, in their order: out = np.empty((n, m)); out[:d] = known;
    the gather of K(X[d:], P) (``gather_kernel``); ``forward_blocks(blocks, rhs, out, d)``.
    """
    cdef Py_ssize_t n = rows_x.shape[0], m = rows.shape[0]
    cdef Py_ssize_t done = 0 if known is None else len(known)
    if cols_x.shape[0] != n:
        raise ValueError("forward_points: rows and cols of the model's points differ in length")
    if done > n:
        raise ValueError(f"forward_points: {done} known rows for a model of {n} points")
    out = np.empty((n, m))
    if done:
        out[:done] = known
    rhs = gather_kernel(s2_ky, kx, rows_x[done:], cols_x[done:], rows, cols)
    forward_blocks(blocks, rhs, out, done)
    return out


def extend_factor(const double[:, ::1] cross, const double[:, ::1] k_new, double noise_var,
                  const double[::1] y, double mean, const double[::1] white):
    """(lower (m, n), corner (m, m), tail (m,)): the block row that m new observations add.

    cross: (n, m) L^-1 K(X, new); k_new: (m, m) K(new, new); y: (m,) the new values; white:
    (n,) L^-1 (y_X - mean). lower = cross.T (C-contiguous); corner: the lower Cholesky factor
    of k_new + noise_var I - cross.T @ cross (Fortran-contiguous, zero above the diagonal);
    tail = corner^-1 ((y - mean) - cross.T @ white). The numpy steps it replaces, in their
    order: ``k_new + noise_var * np.eye(m)``, the product, the difference, scipy's
    ``dpotrf(a, lower=1, clean=1)``, ``y - mean - cross.T @ white`` and ``dtrtrs(corner, b,
    lower=1)``. The products are numpy's matmul's BLAS calls, made through scipy's BLAS: a
    dsyrk of the upper triangle (row-major, the lower one column-major) mirrored below it,
    and a dgemv; where numpy's matmul calls neither (n < 2 or m < 2: a dot or a plain loop)
    numpy computes them. m must be at least 1. A factorisation that fails raises LinAlgError
    with the message of scipy.linalg.cholesky, a failed solve ``_check_solved``'s.
    """
    cdef Py_ssize_t n = cross.shape[0], m = cross.shape[1], i, j
    cdef int n_m = <int>m, n_n = <int>n, info = 0, solve_info = 0, inc = 1
    cdef double one = 1.0, zero = 0.0
    cdef char no = b'N', low = b'L'
    if k_new.shape[0] != m or k_new.shape[1] != m or y.shape[0] != m or white.shape[0] != n:
        raise ValueError(f"extend_factor: k_new {k_new.shape[0]} x {k_new.shape[1]}, y ({y.shape[0]},) or "
                         f"white ({white.shape[0]},) does not fit cross {n} x {m}")
    if m == 0:
        raise ValueError("extend_factor: no new observations")
    lower_out = np.empty((m, n))
    corner_out = np.empty((m, m), order="F")
    tail_out = np.empty(m)
    cdef double[:, ::1] lower = lower_out
    cdef double[::1, :] corner = corner_out
    cdef double[::1] tail = tail_out
    cdef double[:, ::1] square
    cdef double[::1] product
    cdef bint by_numpy = n < 2 or m < 2
    if by_numpy:
        square = np.asarray(cross).T @ np.asarray(cross)
        product = np.asarray(cross).T @ np.asarray(white)
    else:
        square = np.zeros((m, m))
        product = np.zeros(m)
    with nogil:
        if not by_numpy:  # column-major: square = cross.T cross (lower triangle), product = cross.T white
            dsyrk(&low, &no, &n_m, &n_n, &one, &cross[0, 0], &n_m, &zero, &square[0, 0], &n_m)
            for i in range(m):  # numpy's copy of its upper (row-major) triangle below the diagonal
                for j in range(i + 1, m):
                    square[j, i] = square[i, j]
            dgemv(&no, &n_m, &n_n, &one, &cross[0, 0], &n_m, &white[0], &inc, &zero, &product[0], &inc)
        for i in range(m):
            for j in range(m):
                corner[i, j] = (k_new[i, j] + noise_var * (1.0 if i == j else 0.0)) - square[i, j]
        dpotrf(&low, &n_m, &corner[0, 0], &n_m, &info)
        if info == 0:
            for j in range(m):  # clean=1: zero above the diagonal
                for i in range(j):
                    corner[i, j] = 0.0
            for i in range(m):
                tail[i] = (y[i] - mean) - product[i]
            dtrtrs(&low, &no, &no, &n_m, &inc, &corner[0, 0], &n_m, &tail[0], &n_m, &solve_info)
            for i in range(m):
                for j in range(n):
                    lower[i, j] = cross[j, i]
    if info > 0:
        raise LinAlgError(f"{info}-th leading minor of the array is not positive definite")
    if info < 0:
        raise ValueError(f'LAPACK reported an illegal value in {-info}-th argument on entry to "POTRF".')
    _check_solved(solve_info)
    return lower_out, corner_out, tail_out


def back_substitute(blocks, const double[::1] rhs):
    """(n,) L^-T rhs for rhs (n,), by block back substitution over the block rows ``blocks``
    (as ``forward_blocks`` takes them), last block first.

    The numpy steps it replaces, per block: b = rhs[s:t] - pending[s:t]; x =
    ``dtrtrs(corner, b, lower=1, trans=1)``; pending[:s] += lower.T @ x, the product by the
    dgemv numpy's matmul calls (by numpy itself where it calls none: a one-row block, or s = 1).
    """
    cdef Py_ssize_t n = rhs.shape[0], start, stop, size, i
    cdef const double[:, ::1] lower
    cdef const double[::1, :] corner
    cdef const double[::1] vector_product
    cdef int n_b, n_k, info = 0, inc = 1
    cdef double one = 1.0, zero = 0.0
    cdef char no = b'N', low = b'L', tr = b'T'
    cdef bint by_numpy
    out_array = np.empty(n)
    cdef double[::1] out = out_array, pending = np.zeros(n)
    largest = max((len(c) for _, c in blocks), default=0)
    cdef double[::1] solve = np.empty(largest), product = np.empty(n)
    for block in reversed(blocks):
        lower, corner = block
        start, size = lower.shape[1], corner.shape[0]
        stop = start + size
        if corner.shape[1] != size or lower.shape[0] != size or stop > n:
            raise ValueError("back_substitute: a block's shapes do not fit the factor")
        n_b, n_k = <int>size, <int>start
        with nogil:
            for i in range(size):
                solve[i] = rhs[start + i] - pending[start + i]
            dtrtrs(&low, &tr, &no, &n_b, &inc, &corner[0, 0], &n_b, &solve[0], &n_b, &info)
        _check_solved(info)
        out[start:stop] = solve[:size]
        if start == 0:
            continue
        by_numpy = size == 1 or start == 1
        if by_numpy:
            vector_product = block[0].T @ out_array[start:stop]
        with nogil:
            if not by_numpy:  # column-major: product = lower.T out[start:stop]
                dgemv(&no, &n_k, &n_b, &one, &lower[0, 0], &n_k, &out[start], &inc, &zero, &product[0], &inc)
            for i in range(start):
                pending[i] = pending[i] + (vector_product[i] if by_numpy else product[i])
    return out_array


def variances(v, double prior):
    """(m,) prior - sum_i v[i, j]^2 for v (n, m), bit for bit ``prior - np.einsum("ij,ij->j", v, v)``.

    Where each row is contiguous and the rows do not overlap (a C-contiguous array, or a
    slice of its columns), numpy's einsum runs its elementwise loop along the columns and
    adds the products row after row into each column's sum, starting from 0, one multiply
    and one add each (that loop is built without fused multiply-adds); so does this loop.
    Otherwise (one column, or other strides) numpy reduces along the rows in an order of its
    own: those cases are left to numpy.
    """
    cdef const double[:, :] a = v
    if a.shape[1] < 2 or a.strides[1] != sizeof(double) or (a.shape[0] > 1 and a.strides[0] < a.shape[1] * sizeof(double)):
        return prior - np.einsum("ij,ij->j", v, v)
    cdef Py_ssize_t n = a.shape[0], m = a.shape[1], i, j
    out = np.zeros(m)
    cdef double[::1] o = out
    with nogil:
        for i in range(n):
            for j in range(m):
                o[j] = o[j] + a[i, j] * a[i, j]
        for j in range(m):
            o[j] = prior - o[j]
    return out


def kde_window(double at, const double[::1] values, double bandwidth, double common, double below):
    """The KDE terms of one quantile sorted by what they need: (exponents (k + 1,), classes (n,), tiny).

    For each value v_i the exponent w_i = -0.5 z z, z = (at - v_i) / bandwidth, is
    computed as numpy computed it (at - v, / bandwidth, * -0.5, * z), and its class is 0 if w_i >= below or is NaN (its
    exponential is needed: exponents[j] is the j-th such w_i, in order), 1 if v_i == common
    and w_c >= below (the exponent w_c of ``common`` itself, which every such v_i shares,
    is exponents[k]) and 2 if its exponent is below ``below`` (``tiny`` counts them).
    exponents is a C-contiguous view of a fresh array.
    """
    cdef Py_ssize_t i, k = 0, n = values.shape[0], tiny = 0
    cdef double z, w, common_w
    cdef bint common_tiny
    buffer = np.empty(n + 1)
    classes = np.empty(n, dtype=np.uint8)
    cdef double[::1] e = buffer
    cdef unsigned char[::1] c = classes
    z = (at - common) / bandwidth
    common_w = z * -0.5 * z
    common_tiny = common_w < below
    with nogil:
        for i in range(n):
            if values[i] == common:  # the same exponent as common's (+0 and -0 give -0)
                if common_tiny:
                    c[i] = 2
                    tiny += 1
                else:
                    c[i] = 1
            else:
                z = (at - values[i]) / bandwidth
                w = z * -0.5 * z
                if w < below:
                    c[i] = 2
                    tiny += 1
                else:
                    c[i] = 0
                    e[k] = w
                    k += 1
        e[k] = common_w
    return buffer[:k + 1], classes, tiny


cdef inline double _term(unsigned char cls, const double* exps, Py_ssize_t last, double tiny,
                         Py_ssize_t* k) noexcept nogil:
    """The next KDE term of ``kde_window``'s classes: class 0 the next of ``exps`` in order
    (k: how many are taken), class 1 exps[last] (the common value's), class 2 ``tiny``."""
    if cls == 0:
        k[0] += 1
        return exps[k[0] - 1]
    return exps[last] if cls == 1 else tiny


cdef void _fill_terms(const unsigned char[::1] classes, const double[::1] exps, const double[::1] tiny,
                      double[::1] out) noexcept nogil:
    """Fill ``out`` (n,) with the KDE terms of ``kde_window``'s classes, as ``_term`` gives
    them, except that class 2 takes the next of ``tiny``."""
    cdef Py_ssize_t i, k = 0, j = 0, last = exps.shape[0] - 1
    for i in range(classes.shape[0]):
        if classes[i] == 2:
            out[i] = tiny[j]
            j += 1
        else:
            out[i] = _term(classes[i], &exps[0], last, 0.0, &k)


# numpy's pairwise summation (``DOUBLE_pairwise_sum``): blocks of at most PAIRWISE_BLOCK
# terms summed by eight accumulators, longer runs split in two at a multiple of eight.
DEF PAIRWISE_BLOCK = 128


cdef double _pairwise_terms(const unsigned char* classes, Py_ssize_t n, const double* exps, Py_ssize_t last,
                            double tiny, Py_ssize_t* k) noexcept nogil:
    """numpy's pairwise sum of the next n terms (``_term``), in its order of additions."""
    cdef double r[8]
    cdef double res
    cdef Py_ssize_t i, j, n2
    if n < 8:
        res = -0.0
        for i in range(n):
            res += _term(classes[i], exps, last, tiny, k)
        return res
    if n <= PAIRWISE_BLOCK:
        for j in range(8):
            r[j] = _term(classes[j], exps, last, tiny, k)
        i = 8
        while i < n - n % 8:
            for j in range(8):
                r[j] += _term(classes[i + j], exps, last, tiny, k)
            i += 8
        res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
        while i < n:
            res += _term(classes[i], exps, last, tiny, k)
            i += 1
        return res
    n2 = n // 2
    n2 -= n2 % 8
    res = _pairwise_terms(classes, n2, exps, last, tiny, k)  # the left half takes its terms first
    return res + _pairwise_terms(classes + n2, n - n2, exps, last, tiny, k)


def kde_sum(const unsigned char[::1] classes, const double[::1] exps, double tiny):
    """The sum of the KDE terms of ``kde_window``'s classes (n,): class 0 the next of ``exps``
    in order, class 1 exps[-1] (the common value's), class 2 ``tiny``; bit for bit
    ``terms.sum()`` of the array of those terms, numpy's pairwise sum (from 0, over the whole
    array at once), without making the array."""
    cdef Py_ssize_t k = 0, last = exps.shape[0] - 1, n = classes.shape[0]
    cdef double total
    if last < 0:
        raise ValueError("kde_sum: no exponential of the common value")
    with nogil:
        total = 0.0 + (_pairwise_terms(&classes[0], n, &exps[0], last, tiny, &k) if n else 0.0)
    if k != last:
        raise ValueError(f"kde_sum: {last} exponentials for {k} terms of class 0")
    return total


def kde_tiny_terms(double at, const double[::1] values, double bandwidth, const unsigned char[::1] classes,
                   const double[::1] exps):
    """(n,) every KDE term in full: those of ``kde_sum``, each class-2 term its own exponential.

    Its exponents are recomputed as ``kde_window`` computed them and exponentiated
    together, by numpy's ``exp`` on one contiguous array (the fall-back path)."""
    cdef Py_ssize_t i, j = 0, n = values.shape[0]
    cdef double z
    tiny = np.empty(n)
    cdef double[::1] t = tiny
    with nogil:
        for i in range(n):
            if classes[i] == 2:
                z = (at - values[i]) / bandwidth
                t[j] = z * -0.5 * z
                j += 1
    cdef const double[::1] te = np.exp(tiny[:j])
    out = np.empty(n)
    cdef double[::1] o = out
    with nogil:
        _fill_terms(classes, exps, te, o)
    return out
