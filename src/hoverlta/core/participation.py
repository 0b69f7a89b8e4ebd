"""Modal participation factors of the states in the modes.

One reason: ``|V W|`` participation normalised per mode, with the origin
cluster (repeated eigenvalues at 0, often a Jordan block) handled through the
invariant subspace ``null(A^k)``; ``docs/modes.md`` section 8.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "participation_factors",
]


def _origin_basis(A: NDArray[np.float64], k: NDArray[np.intp]) -> NDArray[np.complex128]:
    """Orthonormal basis of null(A^k) per system, as the last k columns (n, n)."""
    n = A.shape[-1]
    power = np.broadcast_to(np.eye(n), A.shape)
    Ak = power
    for j in range(1, n + 1):  # A^j for the systems whose origin cluster has size j
        power = power @ A
        Ak = np.where((k == j)[..., None, None], power, Ak)
    _, _, vh = np.linalg.svd(Ak)
    return np.swapaxes(vh, -1, -2).astype(np.complex128)


def participation_factors(
    eigenvalues: ArrayLike,
    eigenvectors: ArrayLike,
    A: ArrayLike | None = None,
    origin_tol: float = 1e-9,
    max_cond: float = 1e10,
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Normalised modal participation of each state in each mode.

    ``P[k, i] = |V[k, i] W[i, k]|`` with ``W = V^-1`` (rows: left eigenvectors),
    normalised so that each mode's column sums to 1; independent of the
    states' units. With ``A`` and two or more eigenvalues at the origin, the
    origin eigenvectors (often parallel: a Jordan block) are replaced by an
    orthonormal basis of ``null(A^k)``, the origin's invariant subspace, and
    every origin mode gets the participation of the whole origin cluster.

    Parameters
    ----------
    eigenvalues : array_like of complex, shape (..., n)
        Eigenvalues [1/s].
    eigenvectors : array_like of complex, shape (..., n, n)
        Right eigenvectors as columns.
    A : array_like, shape (..., n, n), optional
        State matrix [1/s].
    origin_tol : float
        As in :func:`modal_properties` [1/s].
    max_cond : float
        Above this condition number of the (modified) ``V`` the participation
        falls back to ``|V[k, i]|`` normalised [-] and ``reliable`` is False.

    Returns
    -------
    participation : numpy.ndarray, shape (..., n, n)
        ``[state, mode]`` [-].
    reliable : numpy.ndarray of bool, shape (...)
    """
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    V = np.asarray(eigenvectors, dtype=np.complex128)
    n = V.shape[-1]
    origin = np.abs(lam) <= origin_tol
    cluster = origin & (origin.sum(axis=-1, keepdims=True) >= 2)
    if A is not None:
        k = origin.sum(axis=-1)
        basis = _origin_basis(np.asarray(A, dtype=float), k)
        col = np.clip(n - k[..., None] + np.cumsum(origin, axis=-1) - 1, 0, n - 1)
        sel = np.take_along_axis(basis, np.broadcast_to(col[..., None, :], V.shape), axis=-1)
        V = np.where(cluster[..., None, :], sel, V)
    sv = np.linalg.svd(V, compute_uv=False)
    reliable = sv[..., -1] * max_cond > sv[..., 0]
    Vs = np.where(reliable[..., None, None], V, np.eye(n))
    T = Vs * np.swapaxes(np.linalg.inv(Vs), -1, -2)
    if A is not None:  # the origin cluster's projector diagonal, for each origin mode
        Tc = np.sum(np.where(cluster[..., None, :], T, 0.0), axis=-1, keepdims=True)
        T = np.where(cluster[..., None, :], Tc, T)
    P = np.where(reliable[..., None, None], np.abs(T), np.abs(V))
    tot = P.sum(axis=-2, keepdims=True)
    return P / np.where(tot == 0.0, 1.0, tot), reliable
