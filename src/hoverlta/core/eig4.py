"""Closed-form batched eigenvalues of real 2x2, 3x3 and 4x4 matrices.

The eigenvalue kernel of the hover models, from the characteristic polynomial
to sorted eigenvalues: coefficients, closed-form polynomial roots, Newton polish
with an error bound, LAPACK fallback, blocking and order.

``numpy.linalg.eigvals`` on a stack of small matrices is bound by per-matrix
call overhead (about 4e5 4x4 matrices/s on one core). The hover models are 4x4
(paper Eqs. 8-9), so this module computes eigenvalues as the roots of the
characteristic polynomial with whole-array arithmetic:

1. coefficients from the entries (principal-minor sums, written out), and the
   same sums of absolute values of the terms, for an error bound
   (:func:`charpoly_from_entries`, :func:`charpoly_coefficients`);
2. roots in closed form (:func:`polynomial_roots`): quadratic formula,
   Cardano/trigonometric cubic, and Ferrari's factorisation of the quartic
   into two real quadratics through the largest real root of the resolvent
   cubic; an exactly zero determinant (a state without feedback) is deflated,
   giving an exact zero eigenvalue;
3. Newton steps on the polynomial, then a first-order error bound per root;
   matrices whose bound exceeds the tolerance (multiple or nearly multiple
   eigenvalues, strongly non-normal matrices) are recomputed with
   ``numpy.linalg.eigvals``.

The batch is processed in blocks of :data:`BLOCK` matrices so that the
temporaries stay in cache; inside a block everything is vectorised. Output
order is that of :func:`sort_eigenvalues`. Maths, branch choices and accuracy
are in ``docs/modes.md``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.matrix_check import check_square_stack

__all__ = [
    "BLOCK",
    "ComplexArray",
    "FloatArray",
    "Roots",
    "charpoly_coefficients",
    "charpoly_from_entries",
    "cubic_roots",
    "eigenvalue_order",
    "eigvals3",
    "eigvals4",
    "eigvals4_bound",
    "eigvals_batched",
    "polynomial_roots",
    "quadratic_roots",
    "quartic_roots",
    "sort_eigenvalues",
]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
Roots = tuple[tuple[FloatArray, ...], tuple[FloatArray | float, ...]]
"""Real and imaginary parts of the roots of a batch of polynomials."""


# 1. Characteristic polynomial: principal-minor sums written out (docs/modes.md section 1)


def charpoly_from_entries(a: list[list[FloatArray]], absolute: bool = False) -> list[FloatArray]:
    """Coefficients ``[c1, ..., cn]`` of ``det(s I - A)`` from entries ``a[i][j]``.

    Every term is a product with one factor from each column (Leibniz), so a
    zero column gives an exactly zero determinant. With ``absolute`` the
    entries must be ``|a_ij|`` and every sign is ``+``: the result is the sum
    of the absolute values of the terms of each coefficient.

    Parameters
    ----------
    a : list of list of numpy.ndarray
        ``a[i][j]`` the (i, j) entries over the batch, n x n lists, n in 1..4
        [1/s for a state matrix].
    absolute : bool
        Sum absolute values of the terms (entries must be ``|a_ij|``).

    Returns
    -------
    list of numpy.ndarray
        ``[c1, ..., cn]`` of the monic polynomial [1/s^k for ``c_k``].
    """
    n = len(a)
    sub = np.add if absolute else np.subtract
    sgn = 1.0 if absolute else -1.0
    if n == 1:
        return [sgn * a[0][0]]

    memo: dict[tuple[int, int, int, int], FloatArray] = {}

    def m2(i: int, j: int, k: int, l: int) -> FloatArray:  # rows i, j; columns k, l
        if (i, j, k, l) not in memo:  # 20 distinct 2x2 minors for n = 4
            memo[i, j, k, l] = sub(a[i][k] * a[j][l], a[i][l] * a[j][k])
        return memo[i, j, k, l]

    def m3(i: int, j: int, k: int) -> FloatArray:  # principal minor (i, j, k)
        t = sub(a[i][i] * m2(j, k, j, k), a[i][j] * m2(j, k, i, k))
        return t + a[i][k] * m2(j, k, i, j)

    tr = a[0][0] + a[1][1]
    e2 = m2(0, 1, 0, 1)
    if n == 2:
        return [sgn * tr, e2]
    tr = tr + a[2][2]
    e2 = e2 + m2(0, 2, 0, 2) + m2(1, 2, 1, 2)
    if n == 3:
        return [sgn * tr, e2, sgn * m3(0, 1, 2)]
    tr = tr + a[3][3]
    e2 = e2 + m2(0, 3, 0, 3) + m2(1, 3, 1, 3) + m2(2, 3, 2, 3)
    e3 = m3(0, 1, 2) + m3(0, 1, 3) + m3(0, 2, 3) + m3(1, 2, 3)
    det = sub(m2(0, 1, 0, 1) * m2(2, 3, 2, 3), m2(0, 1, 0, 2) * m2(2, 3, 1, 3))
    det = det + m2(0, 1, 0, 3) * m2(2, 3, 1, 2) + m2(0, 1, 1, 2) * m2(2, 3, 0, 3)
    det = sub(det, m2(0, 1, 1, 3) * m2(2, 3, 0, 2)) + m2(0, 1, 2, 3) * m2(2, 3, 0, 1)
    return [sgn * tr, e2, sgn * e3, det]


def charpoly_coefficients(A: ArrayLike) -> FloatArray:
    """Characteristic polynomial ``det(s I - A)`` of real n x n matrices, n <= 4.

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        Real matrices [1/s for a state matrix]; n in 1..4.

    Returns
    -------
    numpy.ndarray, shape (..., n + 1)
        Coefficients, highest power first, leading 1 (``numpy.poly`` order):
        ``s^n + c[1] s^(n-1) + ... + c[n]``, ``c[k] = (-1)^k E_k``, ``E_k`` the
        sum of the k x k principal minors [1/s^k].
    """
    A = check_square_stack(A)
    n = A.shape[-1]
    if n > 4:
        raise ValueError("charpoly_coefficients supports n <= 4")
    a = [[A[..., i, j] for j in range(n)] for i in range(n)]
    c = charpoly_from_entries(a)
    return np.stack([np.ones(A.shape[:-2]), *np.broadcast_arrays(*c)], axis=-1)


# 2. Closed-form roots of monic polynomials of degree 1 to 4 (docs/modes.md section 2)

_RESOLVENT_STEPS = 1  # guarded Newton steps on the resolvent cubic [-]


def quadratic_roots(b: FloatArray, c: FloatArray) -> Roots:
    """Roots of ``y^2 + b y + c`` (real b, c) without cancellation.

    Real roots are exactly real (larger magnitude first, the other as c / y1);
    complex roots are exact conjugates, positive imaginary part first.
    """
    d = b * b - 4.0 * c
    real = d >= 0.0
    sq = np.sqrt(np.abs(d))
    k = -0.5 * (b + np.copysign(sq, b))
    r2 = c / np.where(k == 0.0, 1.0, k)  # k = 0 only if b = d = 0, then c = 0
    half = -0.5 * b
    im = np.where(real, 0.0, 0.5 * sq)
    return (np.where(real, k, half), np.where(real, r2, half)), (im, -im)


def _cubic_depressed(
    P: FloatArray, Q: FloatArray, largest_only: bool = False
) -> FloatArray | Roots:
    """Roots of ``x^3 + P x + Q``: the largest real root first, then the other two.

    One real root (``D = (Q/2)^2 + (P/3)^3 > 0``): Cardano on the
    cancellation-free branch ``u = cbrt(-Q/2 - sign(Q) sqrt(D))``,
    ``v = -P / (3 u)``, roots ``u + v`` and ``-(u + v)/2 +/- i sqrt(3)/2 |u - v|``.
    Three real roots: ``2 sqrt(-P/3) cos(theta/3 - 2 pi k/3)``, k = 0 largest.
    Returns the largest real root only, or :data:`Roots`.
    """
    p3 = P / 3.0
    D = 0.25 * Q * Q + p3 * p3 * p3
    one = D > 0.0
    u = np.cbrt(-0.5 * Q - np.copysign(np.sqrt(np.where(one, D, 0.0)), Q))
    u = np.where(u == 0.0, 1.0, u)  # u = 0 only where three real roots are taken
    v = -p3 / u
    rad = np.sqrt(np.maximum(-p3, 0.0))
    den = rad * rad * rad
    ct = np.cos(np.arccos(np.clip(-0.5 * Q / np.where(den == 0.0, 1.0, den), -1.0, 1.0)) / 3.0)
    x1 = np.where(one, u + v, 2.0 * rad * ct)
    if largest_only:
        return x1
    st = np.sqrt(3.0) * np.sqrt(np.maximum(1.0 - ct * ct, 0.0))
    re2 = np.where(one, -0.5 * (u + v), rad * (st - ct))
    im = np.where(one, 0.5 * np.sqrt(3.0) * np.abs(u - v), 0.0)
    re3 = np.where(one, re2, -rad * (st + ct))
    return (x1, re2, re3), (0.0, im, -im)


def cubic_roots(c2: FloatArray, c1: FloatArray, c0: FloatArray) -> Roots:
    """Unpolished roots of the monic cubic ``s^3 + c2 s^2 + c1 s + c0``."""
    sh = c2 / 3.0
    re, im = _cubic_depressed(c1 - c2 * sh, (2.0 / 27.0) * c2 * c2 * c2 - sh * c1 + c0)
    return tuple(x - sh for x in re), im


def quartic_roots(c3: FloatArray, c2: FloatArray, c1: FloatArray, c0: FloatArray) -> Roots:
    """Unpolished roots of the monic quartic (Ferrari through the resolvent cubic).

    With ``s = y - c3/4``: ``y^4 + p y^2 + q y + r = (y^2 + m)^2 - (S y - T)^2``
    where m is the largest real root of ``8m^3 - 4p m^2 - 8r m + 4pr - q^2``,
    ``S^2 = 2m - p >= 0``, ``T^2 = m^2 - r`` and ``2 S T = q``.
    """
    sh = 0.25 * c3
    s2 = sh * sh
    p = c2 - 6.0 * s2
    q = c1 - 2.0 * c2 * sh + 8.0 * s2 * sh
    r = c0 - c1 * sh + c2 * s2 - 3.0 * s2 * s2
    b, c, d = -0.5 * p, -r, 0.5 * p * r - 0.125 * q * q
    bs = b / 3.0
    m = _cubic_depressed(c - b * bs, (2.0 / 27.0) * b * b * b - bs * c + d, True) - bs
    for _ in range(_RESOLVENT_STEPS):  # guarded real Newton steps on the resolvent
        f = ((m + b) * m + c) * m + d
        df = (3.0 * m + 2.0 * b) * m + c
        m_new = m - np.where(df != 0.0, f, 0.0) / np.where(df != 0.0, df, 1.0)
        f_new = ((m_new + b) * m_new + c) * m_new + d
        m = np.where(np.abs(f_new) <= np.abs(f), m_new, m)
    S2 = np.maximum(2.0 * m - p, 0.0)
    T2 = np.maximum(m * m - r, 0.0)
    # compute directly whichever of S^2, T^2 suffers less cancellation, the other from q
    use_s = S2 * (m * m + np.abs(r)) >= T2 * (2.0 * np.abs(m) + np.abs(p))
    S = np.sqrt(S2)
    T = np.copysign(np.sqrt(T2), q)
    T = np.where(use_s & (S != 0.0), 0.5 * q / np.where(S == 0.0, 1.0, S), T)
    S = np.where(~use_s & (T != 0.0), 0.5 * q / np.where(T == 0.0, 1.0, T), S)
    (y1, y2), (i1, i2) = quadratic_roots(S, m - T)  # y^2 + m = -(S y - T)
    (y3, y4), (i3, i4) = quadratic_roots(-S, m + T)  # y^2 + m = +(S y - T)
    return (y1 - sh, y2 - sh, y3 - sh, y4 - sh), (i1, i2, i3, i4)


def _linear(c0: FloatArray) -> Roots:
    return (-c0,), (0.0,)


def polynomial_roots(c: list[FloatArray]) -> ComplexArray:
    """Unpolished roots, shape (n, m), deflating exactly zero constant terms.

    Where ``c_n == 0`` one root is exactly 0 and the others are those of the
    polynomial of degree n - 1 (and likewise twice where ``c_(n-1) == 0`` too).

    Parameters
    ----------
    c : list of numpy.ndarray
        ``[c1, ..., cn]``, each of shape (m,), of ``s^n + c1 s^(n-1) + ... + cn``,
        n in 1..4 [1/s^k for ``c_k``].

    Returns
    -------
    numpy.ndarray of complex, shape (n, m)
        The roots, unpolished and in the solver's order [1/s].
    """
    n, m = len(c), c[0].size
    solvers = {1: _linear, 2: quadratic_roots, 3: cubic_roots, 4: quartic_roots}
    z = np.zeros((n, m), dtype=np.complex128)
    zeros = (c[-1] == 0.0).astype(np.int8)
    if n > 2:
        zeros += (c[-1] == 0.0) & (c[-2] == 0.0)
    else:
        zeros[:] = 0
    for k in (0, 1, 2):
        idx = np.flatnonzero(zeros == k)
        if idx.size == 0:
            continue
        full = idx.size == m
        re, im = solvers[n - k](*(ci if full else ci[idx] for ci in c[: n - k]))
        for i, (x, y) in enumerate(zip(re, im, strict=True)):
            if full:
                z.real[k + i], z.imag[k + i] = x, y
            else:
                z.real[k + i, idx], z.imag[k + i, idx] = x, y
    return z


# 3. The kernel: polish, error bound, fallback, blocking and order (docs/modes.md sections 3-6)

BLOCK = 8192
"""Matrices per block [-]: temporaries of one block fit in the L2 cache."""

_EXTRA_STEPS = 2
_MAX_STEP = 1e-6  # relative to 1 + |z| (scaled units)
_GAMMA = 16.0 * np.finfo(float).eps


def _polish(
    z: ComplexArray, c: list[FloatArray], ca: list[FloatArray], steps: int
) -> tuple[ComplexArray, FloatArray]:
    """Newton steps on the monic polynomial with a first-order error bound.

    ``z`` has shape (n, m); ``c`` and ``ca`` hold (m,) coefficients and
    absolute-term sums. At the last iterate ``s`` before the last step the
    bound is ``(2 |p(s)| + gamma sum_k ca_k |s|^(n-k)) / |p'(s)|`` (``ca_0 = 1``)
    [unit of z]: twice the Newton correction plus the effect of the rounding
    errors of the coefficients, an over-estimate for the returned root
    ``s - p(s)/p'(s)``. It is 0 where the numerator is exactly 0 (structural
    zero roots) and ``inf`` where ``p'(s) = 0`` otherwise. With ``steps = 0``
    the roots are returned unchanged with their bound.
    """
    cc = [ci.astype(np.complex128) for ci in c]

    def horner(z: ComplexArray) -> tuple[ComplexArray, ComplexArray]:
        f = z + cc[0]
        df = np.ones_like(z) if len(cc) == 1 else z + f
        for k, ck in enumerate(cc[1:]):
            f *= z
            f += ck
            if k + 2 < len(cc):
                df *= z
                df += f
        return f, df

    for i in range(max(steps, 1)):
        f, df = horner(z)
        if i == max(steps, 1) - 1:
            az = np.abs(z)
            s = az + ca[0]
            for cak in ca[1:]:
                s *= az
                s += cak
            num = 2.0 * np.abs(f) + _GAMMA * s
            bound = np.where(num == 0.0, 0.0, num / np.abs(df))
        if steps == 0:
            break
        # p' = 0 only at exact multiple roots (structural zeros), where p = 0 too
        np.divide(f, df, out=f, where=df != 0.0)
        # a step larger than _MAX_STEP is rounding noise divided by a near-zero
        # p' (multiple root) or a poor start: skip it; the bound then decides
        np.copyto(f, 0.0, where=np.abs(f) > _MAX_STEP * (1.0 + np.abs(z)))
        z = z - f
    return z, bound


def _sort_rows(z: ComplexArray) -> ComplexArray:
    """Sorting network on the rows of ``z`` (n, m), n <= 4; order of :func:`sort_eigenvalues`."""
    n = z.shape[0]
    r = [z[i] for i in range(n)]
    pairs = {2: [(0, 1)], 3: [(0, 1), (1, 2), (0, 1)], 4: [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)]}
    for i, j in pairs.get(n, []):
        a, b = r[i], r[j]
        swap = (b.imag > a.imag) | ((b.imag == a.imag) & (b.real < a.real))
        r[i], r[j] = np.where(swap, b, a), np.where(swap, a, b)
    return np.stack(r)


def _block(
    A: FloatArray, polish: int, tol: float, fallback: bool, sort: bool
) -> tuple[ComplexArray, FloatArray]:
    """Eigenvalues (m, n) and bounds (m, n) of one block of matrices (m, n, n)."""
    m, n = A.shape[0], A.shape[-1]
    rows = A.reshape(m, n * n).T.copy()  # (n*n, m), never a view of the input
    absr = np.abs(rows)
    # exact power-of-two scaling to max |a_ij| in [0.5, 1): no under/overflow
    scale = np.ldexp(1.0, np.frexp(absr.max(axis=0))[1])
    rows /= scale
    absr /= scale
    with np.errstate(all="ignore"):  # overflow etc. show up as a failed bound
        c = charpoly_from_entries([[rows[n * i + j] for j in range(n)] for i in range(n)])
        z = polynomial_roots(c)
        if n >= 3:
            ca = charpoly_from_entries(
                [[absr[n * i + j] for j in range(n)] for i in range(n)], absolute=True
            )
            z, bound = _polish(z, c, ca, polish)
            ok = bound <= tol * (1.0 / scale + np.abs(z))  # False for NaN
            for _ in range(_EXTRA_STEPS):  # more Newton steps where the bound fails
                bad = np.flatnonzero(~ok.all(axis=0))
                if bad.size == 0:
                    break
                zb, bb = _polish(z[:, bad], [x[bad] for x in c], [x[bad] for x in ca], 1)
                z[:, bad], bound[:, bad] = zb, bb
                ok[:, bad] = bb <= tol * (1.0 / scale[bad] + np.abs(zb))
        else:
            bound = np.where(np.isfinite(z), 0.0, np.inf)
            ok = bound == 0.0
        z *= scale
        bound *= scale
    if fallback:
        bad = np.flatnonzero(~ok.all(axis=0))
        if bad.size:
            z[:, bad] = np.linalg.eigvals(A[bad]).T
    if sort:
        z = _sort_rows(z)
    return z.T, bound.T


def _run(
    A: FloatArray, polish: int, tol: float, fallback: bool, sort: bool
) -> tuple[ComplexArray, FloatArray]:
    """Blocked driver: eigenvalues and bounds of a stack (..., n, n)."""
    n = A.shape[-1]
    shape = A.shape[:-2]
    A = A.reshape(-1, n, n)
    z = np.empty((A.shape[0], n), dtype=np.complex128)
    bound = np.empty((A.shape[0], n))
    for start in range(0, A.shape[0], BLOCK):  # blocks for cache; vectorised inside
        sl = slice(start, start + BLOCK)
        z[sl], bound[sl] = _block(A[sl], polish, tol, fallback, sort)
    return z.reshape(*shape, n), bound.reshape(*shape, n)


def eigvals4(
    A: ArrayLike, sort: bool = True, polish: int = 1, tol: float = 1e-10, fallback: bool = True
) -> ComplexArray:
    """Eigenvalues of real 4x4 matrices in closed form.

    Parameters
    ----------
    A : array_like, shape (..., 4, 4)
        Real, finite matrices [1/s for a state matrix].
    sort : bool
        Order of :func:`sort_eigenvalues` (default) or the solver's own order.
    polish : int
        Newton steps on the characteristic polynomial for every matrix [-];
        up to two more are taken for the roots whose bound exceeds ``tol``.
    tol : float
        Matrices with a root whose error bound exceeds ``tol * (1 + |lambda|)``
        [1/s] are recomputed with ``numpy.linalg.eigvals`` (if ``fallback``).
    fallback : bool
        Enable that recomputation.

    Returns
    -------
    numpy.ndarray of complex, shape (..., 4)
        Eigenvalues [1/s]; real ones exactly real, complex ones in exact
        conjugate pairs; an exactly zero determinant gives an exact 0.
    """
    z, _ = _run(check_square_stack(A, 4), polish, tol, fallback, sort)
    return z


def eigvals4_bound(
    A: ArrayLike, polish: int = 1, tol: float = 1e-10
) -> tuple[ComplexArray, FloatArray]:
    """Closed-form eigenvalues of 4x4 matrices with their error bounds, no fallback.

    The same computation as :func:`eigvals4` without the LAPACK fallback:
    :func:`eigvals4` recomputes exactly the matrices with a root whose
    ``bound > tol * (1 + |lambda|)``.

    Parameters
    ----------
    A : array_like, shape (..., 4, 4)
        Real, finite matrices [1/s].
    polish : int
        Newton steps for every matrix [-].
    tol : float
        Roots whose bound exceeds ``tol * (1 + |lambda|)`` get up to two more
        Newton steps [1/s]; ``numpy.inf``: none.

    Returns
    -------
    eigenvalues : numpy.ndarray of complex, shape (..., 4)
        Unsorted closed-form eigenvalues [1/s].
    bound : numpy.ndarray, shape (..., 4)
        First-order error estimate of each [1/s] (see ``docs/modes.md``);
        ``inf`` at a multiple root.
    """
    return _run(check_square_stack(A, 4), polish, tol, False, False)


def eigvals3(
    A: ArrayLike, sort: bool = True, polish: int = 1, tol: float = 1e-10, fallback: bool = True
) -> ComplexArray:
    """Eigenvalues of real 3x3 matrices in closed form, shape (..., 3) [1/s].

    Parameters and conventions as :func:`eigvals4`.
    """
    z, _ = _run(check_square_stack(A, 3), polish, tol, fallback, sort)
    return z


def eigvals_batched(A: ArrayLike, sort: bool = True) -> ComplexArray:
    """Eigenvalues of a stack of real square matrices, shape (..., n) [1/s].

    Closed form for n <= 4 (:func:`eigvals4`, :func:`eigvals3`; quadratic
    formula for n = 2), ``numpy.linalg.eigvals`` for n > 4. With ``sort`` the
    order is that of :func:`sort_eigenvalues` whatever the method.
    """
    A = check_square_stack(A)
    n = A.shape[-1]
    if n <= 4:
        z, _ = _run(A, 1, 1e-10, True, sort)
        return z
    z = np.linalg.eigvals(A).astype(np.complex128)
    return sort_eigenvalues(z) if sort else z


def eigenvalue_order(eigenvalues: ArrayLike) -> NDArray[np.intp]:
    """Indices that sort along the last axis in the order of :func:`sort_eigenvalues`."""
    lam = np.asarray(eigenvalues)
    return np.argsort(-lam.imag + 1j * lam.real, axis=-1, kind="stable")


def sort_eigenvalues(eigenvalues: ArrayLike) -> ComplexArray:
    """Sort along the last axis: descending imaginary part, ties by ascending real part.

    A conjugate pair ``sigma +/- i omega`` therefore brackets the real
    eigenvalues: ``[sigma + i omega, r_1 <= r_2, sigma - i omega]`` for a 4x4
    with one oscillation. The order is stable only if real eigenvalues are
    exactly real, as they are from this module and from LAPACK.
    """
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    key = np.sort(-lam.imag + 1j * lam.real, axis=-1)
    return key.imag - 1j * key.real
