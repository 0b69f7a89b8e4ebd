"""Validation of state-space matrices ``x' = A x + B u`` for the response solvers.

Shared by :mod:`hoverlta.core.responses` and :mod:`hoverlta.core.steady_state`:
real, finite float arrays of shape ``(..., rows, columns)`` with matching
dimensions and broadcastable batches, or a ``ValueError`` naming the matrix.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["as_matrix", "check_system"]


def as_matrix(name: str, value: ArrayLike, rows: int | None = None) -> NDArray[np.float64]:
    """Return ``value`` as a finite real float array of shape (..., r, c)."""
    arr = np.asarray(value)
    if np.iscomplexobj(arr):
        raise ValueError(f"{name} must be real, got a complex array")
    arr = arr.astype(float)
    if arr.ndim < 2:
        raise ValueError(f"{name} must have shape (..., rows, columns), got shape {arr.shape}")
    if rows is not None and arr.shape[-2] != rows:
        raise ValueError(f"{name} must have {rows} rows to match A, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or infinite entries")
    return arr


def check_system(A: ArrayLike, B: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Validate ``A`` (..., n, n) and ``B`` (..., n, m); return float arrays."""
    A = as_matrix("A", A)
    if A.shape[-1] != A.shape[-2]:
        raise ValueError(f"A must be square (..., n, n), got shape {A.shape}")
    B = as_matrix("B", B, rows=A.shape[-1])
    np.broadcast_shapes(A.shape[:-2], B.shape[:-2])
    return A, B
