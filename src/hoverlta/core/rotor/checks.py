"""Argument checks shared by the rotor functions (plain ``ValueError`` messages)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["as_float", "check_positive", "check_root_cutout"]


def as_float(value: ArrayLike) -> NDArray[np.float64]:
    """``value`` as a float ndarray (no copy when already one)."""
    return np.asarray(value, dtype=float)


def check_positive(name: str, value: ArrayLike, unit: str = "") -> NDArray[np.float64]:
    """Return ``value`` as floats; raise ``ValueError`` unless finite and > 0."""
    v = as_float(value)
    if not (np.isfinite(v) & (v > 0.0)).all():
        bad = v[~(np.isfinite(v) & (v > 0.0))].ravel()[0] if v.ndim else v
        raise ValueError(f"{name} must be finite and positive, got {float(bad):g}{unit}")
    return v


def check_root_cutout(value: ArrayLike) -> NDArray[np.float64]:
    """Return the root cut-out x0 = r0/R [-]; raise ``ValueError`` unless 0 <= x0 < 1."""
    v = as_float(value)
    if not np.all((v >= 0.0) & (v < 1.0)):
        raise ValueError(f"root_cutout must satisfy 0 <= x0 < 1, got {v.ravel().tolist()[:4]}")
    return v
