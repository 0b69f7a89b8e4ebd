"""Characteristic polynomial coefficients of real n x n matrices, n <= 4.

One reason: the coefficients of ``det(s I - A)`` written out as principal-minor
sums over whole arrays (``docs/modes.md`` section 1), and the same sums of the
absolute values of the terms, which the error bound of :mod:`hoverlta.core.eig4`
needs.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.matrix_check import check_square_stack

__all__ = ["charpoly_coefficients", "charpoly_from_entries"]

FloatArray = NDArray[np.float64]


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
