"""Closed-form batched eigenvalues of real 2x2, 3x3 and 4x4 matrices.

The eigenvalue kernel of the hover models, from the characteristic polynomial
to sorted eigenvalues: coefficients, closed-form polynomial roots, Newton polish
with an error bound, LAPACK fallback and order.

``numpy.linalg.eigvals`` on a stack of small matrices is bound by per-matrix
call overhead (about 4e5 4x4 matrices/s on one core). The hover models are 4x4
(paper Eqs. 8-9; the sweep solves their 3x3 blocks), so this module computes
eigenvalues as the roots of the characteristic polynomial, one matrix at a time
in a loop kernel (:mod:`hoverlta.core.jit`: plain Python for a few matrices,
numba-compiled from the same source for many):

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
   ``numpy.linalg.eigvals`` outside the kernel.

The scalar helpers (``_quadratic``, ``_cubic_depressed``, ``_quartic``,
``_newton``, ...) are the one implementation of each formula; the kernels loop
over the batch and call them. Output order is that of :func:`sort_eigenvalues`.
Maths, branch choices and accuracy are in ``docs/modes.md``.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.jit import run_kernel
from hoverlta.core.matrix_check import check_square_stack

__all__ = [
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

_SQRT3 = math.sqrt(3.0)
_HALF_SQRT3 = 0.5 * _SQRT3
_TWO_27 = 2.0 / 27.0
_RESOLVENT_STEPS = 1  # guarded Newton steps on the resolvent cubic [-]
_EXTRA_STEPS = 2  # Newton steps more on a matrix whose bound fails [-]
_MAX_STEP = 1e-6  # largest Newton step taken, relative to 1 + |z| (scaled units) [-]
_GAMMA = 16.0 * sys.float_info.epsilon  # rounding of a coefficient, relative to its |terms| [-]
_MAX_EXPONENT = 1023  # largest power of two a matrix is scaled by (2^1024 overflows) [-]
_MAX_SCALE = 2.0**_MAX_EXPONENT


# Scalar arithmetic shared by the helpers (the numpy semantics of the formulas)


def _max0(x: float) -> float:
    """``numpy.maximum(x, 0.0)``: +0.0 for either zero and below, NaN kept."""
    return 0.0 if x <= 0.0 else x


def _clip1(x: float) -> float:
    """``numpy.clip(x, -1.0, 1.0)`` (NaN kept)."""
    return -1.0 if x < -1.0 else (1.0 if x > 1.0 else x)


def _cbrt(x: float) -> float:
    """Real cube root [unit of x^(1/3)]: ``|x|^(1/3)`` by ``pow``, one Newton step, sign of x.

    ``pow`` with the rounded exponent 1/3 errs by up to ``|ln x| eps / 3``
    relatively; the Newton step brings that to about one ulp. (numba has no
    ``math.cbrt``; this is the same arithmetic in both modes.)
    """
    ax = abs(x)
    y = ax ** (1.0 / 3.0)
    if 0.0 < y < math.inf:
        y = y - (y - ax / (y * y)) / 3.0
    return math.copysign(y, x)


def _cabs(re: float, im: float) -> float:
    """``|re + i im|`` without overflow or underflow: ``big sqrt(1 + (small/big)^2)``."""
    s = re * re + im * im
    if 1e-300 < s < 1e300:
        return math.sqrt(s)
    x = abs(re)
    y = abs(im)
    if x == math.inf or y == math.inf:
        return math.inf
    if x < y:
        x, y = y, x
    if x == 0.0:
        return 0.0
    r = y / x
    return math.sqrt(1.0 + r * r) * x


def _cdiv(ar: float, ai: float, br: float, bi: float) -> tuple[float, float]:
    """``(ar + i ai) / (br + i bi)`` for a nonzero divisor, as numpy divides (Smith's method)."""
    if abs(br) >= abs(bi):
        rat = bi / br
        scl = 1.0 / (br + bi * rat)
        return (ar + ai * rat) * scl, (ai - ar * rat) * scl
    rat = br / bi
    scl = 1.0 / (bi + br * rat)
    return (ar * rat + ai) * scl, (ai * rat - ar) * scl


# 1. Characteristic polynomial: principal-minor sums written out (docs/modes.md section 1)


Entries16 = tuple[float, ...]
"""The entries of an n x n matrix, n <= 4, row-major in a 4 x 4 layout: (i, j) at 4 i + j."""


def _m2(a: Entries16, i: int, j: int, k: int, l: int, sg: float) -> float:  # noqa: E741
    """2x2 minor of rows (i, j), columns (k, l) of the entries ``a``.

    ``sg = -1``: the minor; ``sg = +1``: the sum of the two products (entries ``|a_ij|``).
    """
    return a[4 * i + k] * a[4 * j + l] + sg * (a[4 * i + l] * a[4 * j + k])


def _m3(a: Entries16, i: int, j: int, k: int, sg: float) -> float:
    """Principal 3x3 minor (i, j, k), cofactor expansion on row i (signs as :func:`_m2`)."""
    t = a[5 * i] * _m2(a, j, k, j, k, sg) + sg * (a[4 * i + j] * _m2(a, j, k, i, k, sg))
    return t + a[4 * i + k] * _m2(a, j, k, i, j, sg)


def _charpoly(a: Entries16, n: int, sg: float) -> tuple[float, float, float, float]:
    """``(c1, c2, c3, c4)`` of ``det(s I - A)`` (zeros past ``c_n``), n x n entries ``a``.

    ``sg = -1``: the coefficients; ``sg = +1`` on entries ``|a_ij|``: the sums of
    the absolute values of their terms. Every term has one factor per column.
    """
    if n == 1:
        return sg * a[0], 0.0, 0.0, 0.0
    tr = a[0] + a[5]
    e2 = _m2(a, 0, 1, 0, 1, sg)
    if n == 2:
        return sg * tr, e2, 0.0, 0.0
    tr = tr + a[10]
    e2 = e2 + _m2(a, 0, 2, 0, 2, sg) + _m2(a, 1, 2, 1, 2, sg)
    if n == 3:
        return sg * tr, e2, sg * _m3(a, 0, 1, 2, sg), 0.0
    tr = tr + a[15]
    e2 = e2 + _m2(a, 0, 3, 0, 3, sg) + _m2(a, 1, 3, 1, 3, sg) + _m2(a, 2, 3, 2, 3, sg)
    e3 = _m3(a, 0, 1, 2, sg) + _m3(a, 0, 1, 3, sg) + _m3(a, 0, 2, 3, sg) + _m3(a, 1, 2, 3, sg)
    # Laplace expansion on rows (0, 1) x rows (2, 3): six complementary products
    det = _m2(a, 0, 1, 0, 1, sg) * _m2(a, 2, 3, 2, 3, sg) + sg * (
        _m2(a, 0, 1, 0, 2, sg) * _m2(a, 2, 3, 1, 3, sg)
    )
    det = det + _m2(a, 0, 1, 0, 3, sg) * _m2(a, 2, 3, 1, 2, sg)
    det = det + _m2(a, 0, 1, 1, 2, sg) * _m2(a, 2, 3, 0, 3, sg)
    det = det + sg * (_m2(a, 0, 1, 1, 3, sg) * _m2(a, 2, 3, 0, 2, sg))
    det = det + _m2(a, 0, 1, 2, 3, sg) * _m2(a, 2, 3, 0, 1, sg)
    return sg * tr, e2, sg * e3, det


def _entries(w: FloatArray) -> Entries16:
    """The 16 values of the scratch row ``w`` as a tuple (passed by value to the helpers)."""
    return (
        w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7],
        w[8], w[9], w[10], w[11], w[12], w[13], w[14], w[15],
    )  # fmt: skip


def _abs16(a: Entries16) -> Entries16:
    """``|a_ij|`` of the entries."""
    return (
        abs(a[0]), abs(a[1]), abs(a[2]), abs(a[3]), abs(a[4]), abs(a[5]), abs(a[6]), abs(a[7]),
        abs(a[8]), abs(a[9]), abs(a[10]), abs(a[11]),
        abs(a[12]), abs(a[13]), abs(a[14]), abs(a[15]),
    )  # fmt: skip


def _charpoly_kernel(
    entries: FloatArray, n: int, sg: float, work: FloatArray, out: FloatArray
) -> None:
    """Loop kernel: ``out[b, k - 1] = c_k`` of the row-major n x n ``entries[b]``.

    ``work`` is a zeroed (16,) scratch array.
    """
    for b in range(entries.shape[0]):
        for i in range(n):
            for j in range(n):
                work[4 * i + j] = entries[b, n * i + j]
        c = _charpoly(_entries(work), n, sg)
        for k in range(n):
            out[b, k] = c[k]


def charpoly_from_entries(a: list[list[FloatArray]], absolute: bool = False) -> list[FloatArray]:
    """Coefficients ``[c1, ..., cn]`` of ``det(s I - A)`` from entries ``a[i][j]``.

    Every term is a product with one factor from each column (Leibniz), so a
    zero column gives an exactly zero determinant. With ``absolute`` the
    entries must be ``|a_ij|`` and every sign is ``+``: the result is the sum
    of the absolute values of the terms of each coefficient.

    Parameters
    ----------
    a : list of list of numpy.ndarray
        ``a[i][j]`` the (i, j) entries over the batch (broadcast together),
        n x n lists, n in 1..4 [1/s for a state matrix].
    absolute : bool
        Sum absolute values of the terms (entries must be ``|a_ij|``).

    Returns
    -------
    list of numpy.ndarray
        ``[c1, ..., cn]`` of the monic polynomial, each of the entries' broadcast
        shape [1/s^k for ``c_k``].
    """
    n = len(a)
    if not 1 <= n <= 4 or any(len(row) != n for row in a):
        raise ValueError("charpoly_from_entries expects n x n entries, n in 1..4")
    flat = np.broadcast_arrays(*[np.asarray(x, dtype=np.float64) for row in a for x in row])
    shape = flat[0].shape
    entries = np.stack([x.ravel() for x in flat], axis=-1)
    out = np.empty((entries.shape[0], n))
    sg = 1.0 if absolute else -1.0
    with np.errstate(all="ignore"):
        run_kernel(_charpoly_kernel, entries.shape[0], entries, n, sg, np.zeros(16), out)
    return [out[:, k].reshape(shape) for k in range(n)]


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
    if not 1 <= n <= 4:
        raise ValueError("charpoly_coefficients supports 1 <= n <= 4")
    entries = np.require(A.reshape(-1, n * n), np.float64, ["C", "W"])
    c = np.empty((entries.shape[0], n))
    with np.errstate(all="ignore"):
        run_kernel(_charpoly_kernel, entries.shape[0], entries, n, -1.0, np.zeros(16), c)
    out = np.concatenate([np.ones((c.shape[0], 1)), c], axis=1)
    return out.reshape(*A.shape[:-2], n + 1)


# 2. Closed-form roots of monic polynomials of degree 1 to 4 (docs/modes.md section 2)


def _quadratic(b: float, c: float) -> tuple[float, float, float, float]:
    """Roots ``(re1, im1, re2, im2)`` of ``y^2 + b y + c`` without cancellation.

    Real roots are exactly real (larger magnitude first, the other as c / y1;
    imaginary parts +0.0 and -0.0); complex roots are exact conjugates, positive
    imaginary part first.
    """
    d = b * b - 4.0 * c
    sq = math.sqrt(abs(d))
    if d >= 0.0:
        k = -0.5 * (b + math.copysign(sq, b))
        return k, 0.0, c / (1.0 if k == 0.0 else k), -0.0  # k = 0 only if b = d = 0, c = 0
    half = -0.5 * b
    im = 0.5 * sq
    return half, im, half, -im


def _cubic_depressed(P: float, Q: float) -> tuple[float, float, float, float]:
    """Roots of ``x^3 + P x + Q``: ``(x1, re2, re3, im)``, roots x1, re2 + i im, re3 - i im.

    One real root (``D = (Q/2)^2 + (P/3)^3 > 0``): Cardano on the
    cancellation-free branch ``u = cbrt(-Q/2 - sign(Q) sqrt(D))``,
    ``v = -P / (3 u)``, roots ``u + v`` and ``-(u + v)/2 +/- i sqrt(3)/2 |u - v|``.
    Three real roots (``im = 0``): ``2 sqrt(-P/3) cos(theta/3 - 2 pi k/3)``,
    x1 (k = 0) the largest.
    """
    p3 = P / 3.0
    D = 0.25 * Q * Q + p3 * p3 * p3
    if D > 0.0:
        u = _cbrt(-0.5 * Q - math.copysign(math.sqrt(D), Q))
        if u == 0.0:
            u = 1.0
        v = -p3 / u
        return u + v, -0.5 * (u + v), -0.5 * (u + v), _HALF_SQRT3 * abs(u - v)
    rad = math.sqrt(_max0(-p3))
    den = rad * rad * rad
    ct = math.cos(math.acos(_clip1(-0.5 * Q / (1.0 if den == 0.0 else den))) / 3.0)
    st = _SQRT3 * math.sqrt(_max0(1.0 - ct * ct))
    return 2.0 * rad * ct, rad * (st - ct), -rad * (st + ct), 0.0


def _cubic(c2: float, c1: float, c0: float) -> tuple[float, float, float, float, float, float]:
    """Roots ``(re1, im1, re2, im2, re3, im3)`` of ``s^3 + c2 s^2 + c1 s + c0``; re1 real."""
    sh = c2 / 3.0
    x1, re2, re3, im = _cubic_depressed(c1 - c2 * sh, _TWO_27 * c2 * c2 * c2 - sh * c1 + c0)
    return x1 - sh, 0.0, re2 - sh, im, re3 - sh, -im


def _quartic(
    c3: float, c2: float, c1: float, c0: float
) -> tuple[float, float, float, float, float, float, float, float]:
    """Roots ``(re1, im1, ..., re4, im4)`` of the monic quartic (Ferrari, resolvent cubic).

    With ``s = y - c3/4``: ``y^4 + p y^2 + q y + r = (y^2 + m)^2 - (S y - T)^2``
    where m is the largest real root of ``8m^3 - 4p m^2 - 8r m + 4pr - q^2``,
    ``S^2 = 2m - p >= 0``, ``T^2 = m^2 - r`` and ``2 S T = q``.
    """
    sh = 0.25 * c3
    s2 = sh * sh
    p = c2 - 6.0 * s2
    q = c1 - 2.0 * c2 * sh + 8.0 * s2 * sh
    r = c0 - c1 * sh + c2 * s2 - 3.0 * s2 * s2
    b = -0.5 * p
    c = -r
    d = 0.5 * p * r - 0.125 * q * q
    bs = b / 3.0
    m = _cubic_depressed(c - b * bs, _TWO_27 * b * b * b - bs * c + d)[0] - bs
    for _ in range(_RESOLVENT_STEPS):  # guarded real Newton steps on the resolvent
        f = ((m + b) * m + c) * m + d
        df = (3.0 * m + 2.0 * b) * m + c
        m_new = m - (f if df != 0.0 else 0.0) / (df if df != 0.0 else 1.0)
        f_new = ((m_new + b) * m_new + c) * m_new + d
        if abs(f_new) <= abs(f):
            m = m_new
    S2 = _max0(2.0 * m - p)
    T2 = _max0(m * m - r)
    # compute directly whichever of S^2, T^2 suffers less cancellation, the other from q
    use_s = S2 * (m * m + abs(r)) >= T2 * (2.0 * abs(m) + abs(p))
    S = math.sqrt(S2)
    T = math.copysign(math.sqrt(T2), q)
    if use_s and S != 0.0:
        T = 0.5 * q / S
    if not use_s and T != 0.0:
        S = 0.5 * q / T
    y1, i1, y2, i2 = _quadratic(S, m - T)  # y^2 + m = -(S y - T)
    y3, i3, y4, i4 = _quadratic(-S, m + T)  # y^2 + m = +(S y - T)
    return y1 - sh, i1, y2 - sh, i2, y3 - sh, i3, y4 - sh, i4


Roots8 = tuple[float, float, float, float, float, float, float, float]
"""Up to four roots as (re1, im1, ..., re4, im4), zeros past the degree."""


def _poly_roots(c: tuple[float, float, float, float], n: int, deflate: bool) -> Roots8:
    """Unpolished roots of ``s^n + c1 s^(n-1) + ... + cn``, ``c = (c1, c2, c3, c4)``.

    With ``deflate`` (n >= 3) an exactly zero ``c_n`` gives the root 0 in the
    first slot and the roots of the degree n - 1 polynomial after it (twice
    where ``c_(n-1) == 0`` too).
    """
    c1, c2, c3, c4 = c
    k = 0
    if deflate and n > 2:
        last, before = (c4, c3) if n == 4 else (c3, c2)
        if last == 0.0:
            k = 2 if before == 0.0 else 1
    deg = n - k
    if deg == 4:
        return _quartic(c1, c2, c3, c4)
    if deg == 3:
        r1, i1, r2, i2, r3, i3 = _cubic(c1, c2, c3)
        if k == 0:
            return r1, i1, r2, i2, r3, i3, 0.0, 0.0
        return 0.0, 0.0, r1, i1, r2, i2, r3, i3
    if deg == 2:
        r1, i1, r2, i2 = _quadratic(c1, c2)
        if k == 0:
            return r1, i1, r2, i2, 0.0, 0.0, 0.0, 0.0
        if k == 1:
            return 0.0, 0.0, r1, i1, r2, i2, 0.0, 0.0
        return 0.0, 0.0, 0.0, 0.0, r1, i1, r2, i2
    if k == 0:
        return -c1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    return 0.0, 0.0, 0.0, 0.0, -c1, 0.0, 0.0, 0.0


def _roots_kernel(c: FloatArray, n: int, deflate: bool, z: FloatArray) -> None:
    """Loop kernel: roots of the monic polynomials ``c[b] = (c1, ..., cn)`` into ``z[b]``."""
    for b in range(c.shape[0]):
        c2 = c[b, 1] if n > 1 else 0.0
        c3 = c[b, 2] if n > 2 else 0.0
        c4 = c[b, 3] if n > 3 else 0.0
        r = _poly_roots((c[b, 0], c2, c3, c4), n, deflate)
        for j in range(2 * n):
            z[b, j] = r[j]


def _roots(coefficients: list[ArrayLike], deflate: bool) -> tuple[ComplexArray, tuple[int, ...]]:
    """Roots ``(m, n)`` of the broadcast coefficient arrays, and their batch shape."""
    flat = np.broadcast_arrays(*[np.asarray(x, dtype=np.float64) for x in coefficients])
    shape = flat[0].shape
    c = np.stack([x.ravel() for x in flat], axis=-1)
    n = c.shape[1]
    z = np.empty((c.shape[0], n), dtype=np.complex128)
    with np.errstate(all="ignore"):
        run_kernel(_roots_kernel, c.shape[0], c, n, deflate, z.view(np.float64))
    return z, shape


def _split(z: ComplexArray, shape: tuple[int, ...]) -> Roots:
    return (
        tuple(z.real[:, k].reshape(shape) for k in range(z.shape[1])),
        tuple(z.imag[:, k].reshape(shape) for k in range(z.shape[1])),
    )


def quadratic_roots(b: FloatArray, c: FloatArray) -> Roots:
    """Roots of ``y^2 + b y + c`` (real b, c) without cancellation.

    Real roots are exactly real (larger magnitude first, the other as c / y1);
    complex roots are exact conjugates, positive imaginary part first.
    """
    return _split(*_roots([b, c], False))


def cubic_roots(c2: FloatArray, c1: FloatArray, c0: FloatArray) -> Roots:
    """Unpolished roots of the monic cubic ``s^3 + c2 s^2 + c1 s + c0``; the first is real."""
    return _split(*_roots([c2, c1, c0], False))


def quartic_roots(c3: FloatArray, c2: FloatArray, c1: FloatArray, c0: FloatArray) -> Roots:
    """Unpolished roots of the monic quartic (Ferrari through the resolvent cubic).

    With ``s = y - c3/4``: ``y^4 + p y^2 + q y + r = (y^2 + m)^2 - (S y - T)^2``
    where m is the largest real root of ``8m^3 - 4p m^2 - 8r m + 4pr - q^2``,
    ``S^2 = 2m - p >= 0``, ``T^2 = m^2 - r`` and ``2 S T = q``.
    """
    return _split(*_roots([c3, c2, c1, c0], False))


def polynomial_roots(c: list[FloatArray]) -> ComplexArray:
    """Unpolished roots, shape (n, m), deflating exactly zero constant terms.

    Where ``c_n == 0`` one root is exactly 0 and the others are those of the
    polynomial of degree n - 1 (and likewise twice where ``c_(n-1) == 0`` too),
    for n >= 3.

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
    if not 1 <= len(c) <= 4:
        raise ValueError("polynomial_roots supports degrees 1 to 4")
    z, _ = _roots(list(c), True)
    return np.ascontiguousarray(z.T)


# 3. Newton polish and error bound (docs/modes.md section 3)


def _horner(
    zr: float, zi: float, n: int, c1: float, c2: float, c3: float, c4: float
) -> tuple[float, float, float, float]:
    """``p(z)`` and ``p'(z)`` (re, im, re, im) of the monic degree-n polynomial, n >= 2."""
    fr = zr + c1
    fi = zi + 0.0
    dr = zr + fr
    di = zi + fi
    for k in range(1, n):
        ck = c2 if k == 1 else (c3 if k == 2 else c4)
        fr, fi = (fr * zr - fi * zi) + ck, (fr * zi + fi * zr) + 0.0
        if k + 1 < n:
            dr, di = (dr * zr - di * zi) + fr, (dr * zi + di * zr) + fi
    return fr, fi, dr, di


def _newton(
    zr: float,
    zi: float,
    n: int,
    c: tuple[float, float, float, float],
    ca: tuple[float, float, float, float],
    step: bool,
) -> tuple[float, float, float]:
    """The error bound at ``z`` and, with ``step``, one Newton step: ``(zr', zi', bound)``.

    ``bound = (2 |p(z)| + gamma sum_k ca_k |z|^(n-k)) / |p'(z)|`` (``ca_0 = 1``)
    [unit of z]: twice the Newton correction plus the effect of the rounding
    errors of the coefficients, an over-estimate for the returned root
    ``z - p(z)/p'(z)``. It is 0 where the numerator is exactly 0 (structural
    zero roots) and ``inf`` where ``p'(z) = 0`` otherwise. The step is ``p`` itself
    where ``p' = 0`` (exact multiple roots, where ``p = 0`` too) and skipped where
    it exceeds ``_MAX_STEP (1 + |z|)`` (rounding noise over a tiny ``p'``).
    """
    fr, fi, dr, di = _horner(zr, zi, n, c[0], c[1], c[2], c[3])
    az = _cabs(zr, zi)
    s = az + ca[0]
    for k in range(1, n):
        s = s * az + ca[k]
    num = 2.0 * _cabs(fr, fi) + _GAMMA * s
    adf = _cabs(dr, di)
    bound = 0.0 if num == 0.0 else (num / adf if adf != 0.0 else num * math.inf)
    if not step:
        return zr, zi, bound
    sr, si = fr, fi
    q = dr * dr + di * di
    if 1e-300 < q < 1e300:  # p / p' = p conj(p') / |p'|^2
        sr, si = (fr * dr + fi * di) / q, (fi * dr - fr * di) / q
    elif dr != 0.0 or di != 0.0:
        sr, si = _cdiv(fr, fi, dr, di)
    lim = _MAX_STEP * (1.0 + az)
    if sr * sr + si * si > lim * lim:
        sr = 0.0
        si = 0.0
    return zr - sr, zi - si, bound


# 4. Order (docs/modes.md section 5)


def _compare_swap(ar: float, ai: float, br: float, bi: float) -> tuple[float, float, float, float]:
    """Two roots in order: descending imaginary part, ties by ascending real part."""
    if bi > ai or (bi == ai and br < ar):
        return br, bi, ar, ai
    return ar, ai, br, bi


def _sorted(r: Roots8, n: int) -> Roots8:
    """Sorting network on the first n <= 4 roots (order of :func:`sort_eigenvalues`)."""
    r0, i0, r1, i1, r2, i2, r3, i3 = r
    if n == 2:
        r0, i0, r1, i1 = _compare_swap(r0, i0, r1, i1)
    elif n == 3:
        r0, i0, r1, i1 = _compare_swap(r0, i0, r1, i1)
        r1, i1, r2, i2 = _compare_swap(r1, i1, r2, i2)
        r0, i0, r1, i1 = _compare_swap(r0, i0, r1, i1)
    elif n == 4:
        r0, i0, r1, i1 = _compare_swap(r0, i0, r1, i1)
        r2, i2, r3, i3 = _compare_swap(r2, i2, r3, i3)
        r0, i0, r2, i2 = _compare_swap(r0, i0, r2, i2)
        r1, i1, r3, i3 = _compare_swap(r1, i1, r3, i3)
        r1, i1, r2, i2 = _compare_swap(r1, i1, r2, i2)
    return r0, i0, r1, i1, r2, i2, r3, i3


def _sort_row(z: FloatArray, b: int, n: int) -> None:
    """Sort the n roots of row b of ``z`` (re, im pairs) in place."""
    r = _sorted(
        (
            z[b, 0],
            z[b, 1],
            z[b, 2] if n > 1 else 0.0,
            z[b, 3] if n > 1 else 0.0,
            z[b, 4] if n > 2 else 0.0,
            z[b, 5] if n > 2 else 0.0,
            z[b, 6] if n > 3 else 0.0,
            z[b, 7] if n > 3 else 0.0,
        ),
        n,
    )
    for j in range(2 * n):
        z[b, j] = r[j]


def _sort_kernel(z: FloatArray, rows: NDArray[np.intp], n: int) -> None:
    """Loop kernel: sort the roots of the given rows of ``z``."""
    for j in range(rows.shape[0]):
        _sort_row(z, rows[j], n)


# 5. The eigenvalue kernel: scale, coefficients, roots, polish, bound, flag, order


def _eig_kernel(
    A: FloatArray,
    n: int,
    polish: int,
    tol: float,
    sort: bool,
    work: FloatArray,
    z: FloatArray,
    bound: FloatArray,
    failed: NDArray[np.bool_],
) -> None:
    """Loop kernel: eigenvalues of the row-major n x n matrices ``A[b]`` (n <= 4).

    Writes the roots into ``z[b]`` (re, im pairs) [1/s], their bounds into
    ``bound[b]`` [1/s] and ``failed[b]`` where a bound exceeds
    ``tol (1 + |lambda|)``, sorted with ``sort`` (:func:`_sorted`); ``work`` is a
    zeroed (16,) scratch array.
    """
    for b in range(A.shape[0]):
        # exact power-of-two scaling to max |a_ij| in [0.5, 1): no under/overflow
        big = 0.0
        for k in range(n * n):
            x = abs(A[b, k])
            if x > big:
                big = x
        mant, e = math.frexp(big)  # big = mant 2^e, mant in [0.5, 1)
        scale = 1.0 if mant == 0.0 else (big / mant if e <= _MAX_EXPONENT else _MAX_SCALE)
        inv = 1.0 / scale  # exact unless scale < 2^-1023 (inf): then divide
        for i in range(n):
            for j in range(n):
                x = A[b, n * i + j]
                work[4 * i + j] = x * inv if inv < math.inf else x / scale
        a = _entries(work)
        c = _charpoly(a, n, -1.0)
        r = _poly_roots(c, n, True)
        for j in range(2 * n):
            z[b, j] = r[j]
        ok = True
        if n >= 3:
            ca = _charpoly(_abs16(a), n, 1.0)
            # a root that is the exact conjugate of the one before gets the conjugate of
            # its polished value (the same arithmetic, mirrored: bit for bit equal)
            for it in range(1 + _EXTRA_STEPS):  # polish, then more steps where a bound fails
                if it > 0 and ok:
                    break
                ok = True
                pr = pi = pzr = pzi = pb = 0.0
                for k in range(n):
                    zr, zi = z[b, 2 * k], z[b, 2 * k + 1]
                    if k > 0 and zi != 0.0 and zi == -pi and zr == pr:
                        zr, zi, bk = pzr, -pzi, pb
                    else:
                        pr, pi = zr, zi
                        if it == 0:
                            for _ in range(polish - 1):
                                zr, zi, bk = _newton(zr, zi, n, c, ca, True)
                            zr, zi, bk = _newton(zr, zi, n, c, ca, polish != 0)
                        else:
                            zr, zi, bk = _newton(zr, zi, n, c, ca, True)
                        pzr, pzi, pb = zr, zi, bk
                    z[b, 2 * k], z[b, 2 * k + 1], bound[b, k] = zr, zi, bk
                    ok = ok and bk <= tol * (inv + _cabs(zr, zi))
        else:
            for k in range(n):
                zr, zi = z[b, 2 * k], z[b, 2 * k + 1]
                finite = abs(zr) < math.inf and abs(zi) < math.inf
                bound[b, k] = 0.0 if finite else math.inf
                ok = ok and finite
        for k in range(n):  # back to the matrix's units, as z * (scale + 0j)
            zr, zi = z[b, 2 * k], z[b, 2 * k + 1]
            z[b, 2 * k] = zr * scale - zi * 0.0
            z[b, 2 * k + 1] = zr * 0.0 + zi * scale
            bound[b, k] = bound[b, k] * scale
        failed[b] = not ok
        if sort:
            _sort_row(z, b, n)


def _run(
    A: FloatArray, polish: int, tol: float, fallback: bool, sort: bool
) -> tuple[ComplexArray, FloatArray]:
    """Eigenvalues and bounds of a stack (..., n, n), n <= 4, with the LAPACK fallback."""
    n = A.shape[-1]
    shape = A.shape[:-2]
    rows = A.reshape(-1, n * n)
    if not (rows.dtype == np.float64 and rows.flags.c_contiguous and rows.flags.writeable):
        rows = np.require(rows, np.float64, ["C", "W"])
    m = rows.shape[0]
    z = np.empty((m, n), dtype=np.complex128)
    zf = z.view(np.float64)
    bound = np.empty((m, n))
    failed = np.empty(m, dtype=np.bool_)
    with np.errstate(all="ignore"):  # overflow etc. show up as a failed bound
        run_kernel(
            _eig_kernel,
            m,
            rows,
            n,
            int(polish),
            float(tol),
            bool(sort),
            np.zeros(16),
            zf,
            bound,
            failed,
        )
    if fallback and failed.any():
        bad = np.flatnonzero(failed)
        if bad.size:
            z[bad] = np.linalg.eigvals(rows[bad].reshape(-1, n, n))
            if sort:
                run_kernel(_sort_kernel, bad.size, zf, bad, n)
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
        up to two more are taken for the matrices with a root whose bound
        exceeds ``tol``.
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
        Matrices with a root whose bound exceeds ``tol * (1 + |lambda|)`` get up
        to two more Newton steps [1/s]; ``numpy.inf``: none.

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
    if 1 <= n <= 4:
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
