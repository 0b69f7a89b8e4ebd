"""Closed-form batched eigenvalues of real 2x2, 3x3 and 4x4 matrices.

One reason: the public eigenvalue kernel (polish, error bound, LAPACK fallback,
blocking and order); coefficients and closed-form roots are in their own
modules and re-exported here for compatibility.

``numpy.linalg.eigvals`` on a stack of small matrices is bound by per-matrix
call overhead (about 4e5 4x4 matrices/s on one core). The hover models are 4x4
(paper Eqs. 8-9), so this module computes eigenvalues as the roots of the
characteristic polynomial with whole-array arithmetic:

1. coefficients from the entries (principal-minor sums, written out), and the
   same sums of absolute values of the terms, for an error bound
   (:mod:`hoverlta.core.charpoly`);
2. roots in closed form (:mod:`hoverlta.core.polyroots`): quadratic formula,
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

from hoverlta.core.charpoly import charpoly_coefficients, charpoly_from_entries
from hoverlta.core.matrix_check import check_square_stack
from hoverlta.core.polyroots import (
    ComplexArray,
    FloatArray,
    Roots,  # noqa: F401  (re-exported)
    polynomial_roots,
)

__all__ = [
    "BLOCK",
    "charpoly_coefficients",
    "eigenvalue_order",
    "eigvals3",
    "eigvals4",
    "eigvals4_bound",
    "eigvals_batched",
    "sort_eigenvalues",
]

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
