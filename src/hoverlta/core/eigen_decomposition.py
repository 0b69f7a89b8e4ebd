"""Sorted eigenvalues and normalised right eigenvectors of stacks of real matrices.

One reason: LAPACK eigen-decomposition in the order of
:func:`hoverlta.core.eig4.sort_eigenvalues`, with a deterministic eigenvector
normalisation (unit 2-norm, largest component real and positive).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.eig4 import eigenvalue_order

__all__ = [
    "eigen_decomposition",
]


def eigen_decomposition(A: ArrayLike) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Eigenvalues and right eigenvectors of a stack of real matrices, sorted.

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        Real, finite matrices [1/s].

    Returns
    -------
    eigenvalues : numpy.ndarray of complex, shape (..., n)
        In the order of :func:`hoverlta.core.eig4.sort_eigenvalues` [1/s].
    eigenvectors : numpy.ndarray of complex, shape (..., n, n)
        Column k belongs to eigenvalue k; unit 2-norm, phase such that the
        largest component (first of equals) is real and positive, so conjugate
        eigenvalues have exactly conjugate eigenvectors. Units: those of the
        states (a direction only).
    """
    A = np.asarray(A, dtype=float)
    if A.ndim < 2 or A.shape[-1] != A.shape[-2] or not np.isfinite(A).all():
        raise ValueError("expected finite square matrices of shape (..., n, n)")
    lam, vec = np.linalg.eig(A)
    lam = lam.astype(np.complex128)
    vec = vec.astype(np.complex128)
    order = eigenvalue_order(lam)
    lam = np.take_along_axis(lam, order, axis=-1)
    vec = np.take_along_axis(vec, order[..., None, :], axis=-1)
    big = np.argmax(np.abs(vec), axis=-2)[..., None, :]
    phase = np.take_along_axis(vec, big, axis=-2)
    vec = vec * (np.abs(phase) / phase) / np.linalg.norm(vec, axis=-2, keepdims=True)
    return lam, vec
