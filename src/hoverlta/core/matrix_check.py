"""Validation of stacks of real square matrices, the input of the closed-form kernels.

One reason: turn user input into a float64 stack ``(..., n, n)`` or raise a
clear ``ValueError`` (shape, dtype, finiteness).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["check_square_stack"]


def check_square_stack(A: ArrayLike, n: int | None = None) -> NDArray[np.float64]:
    """Validate a stack of real, finite, square matrices; return float64.

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        Real, finite matrices [any unit, e.g. 1/s for a state matrix].
    n : int, optional
        Required size [-]; any size if omitted.

    Returns
    -------
    numpy.ndarray, shape (..., n, n)
        ``A`` as float64 (no copy if it already is) [unit of ``A``].
    """
    A = np.asarray(A)
    if A.ndim < 2 or A.shape[-1] != A.shape[-2]:
        raise ValueError(f"expected square matrices of shape (..., n, n), got {A.shape}")
    if n is not None and A.shape[-1] != n:
        raise ValueError(f"expected {n}x{n} matrices, got {A.shape[-2]}x{A.shape[-1]}")
    if A.dtype != np.float64:
        if np.iscomplexobj(A) or not np.issubdtype(A.dtype, np.number):
            raise ValueError("expected real matrices")
        A = A.astype(np.float64)
    if not np.isfinite(A).all():
        raise ValueError("matrix entries must be finite (no NaN or inf)")
    return A
