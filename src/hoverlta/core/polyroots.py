"""Closed-form roots of batches of monic real polynomials of degree 1 to 4.

One reason: the unpolished roots in closed form over whole arrays
(``docs/modes.md`` section 2): quadratic formula without cancellation,
Cardano/trigonometric cubic, Ferrari's quartic through the largest real root of
the resolvent cubic, and deflation of exactly zero constant terms.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "ComplexArray",
    "FloatArray",
    "Roots",
    "cubic_roots",
    "polynomial_roots",
    "quadratic_roots",
    "quartic_roots",
]

_RESOLVENT_STEPS = 1  # guarded Newton steps on the resolvent cubic [-]
FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


Roots = tuple[tuple[FloatArray, ...], tuple[FloatArray | float, ...]]
"""Real and imaginary parts of the roots of a batch of polynomials."""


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
