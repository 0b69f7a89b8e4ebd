"""Helpers for the tests of the loop kernels (hoverlta.core.jit): one mode, bit comparison."""

from __future__ import annotations

import numpy as np


def same_bits(a, b) -> bool:
    """Equal arrays bit for bit (NaN where NaN, the sign of zero too), same shape and dtype."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind not in "fc":
        return bool(np.array_equal(a, b))
    return bool(np.array_equal(np.atleast_1d(a).view(np.uint8), np.atleast_1d(b).view(np.uint8)))


def in_mode(monkeypatch, mode: str, fn):
    """``fn()`` with ``HOVERLTA_JIT=mode`` (``never``: Python, ``always``: compiled)."""
    monkeypatch.setenv("HOVERLTA_JIT", mode)
    try:
        return fn()
    finally:
        monkeypatch.delenv("HOVERLTA_JIT")
