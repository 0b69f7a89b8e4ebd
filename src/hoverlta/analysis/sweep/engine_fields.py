"""Block access to a sweep's variants for the sweep engine.

One reason: how the engine reads a block of :class:`hoverlta.core.vehicle_arrays.VehicleArrays`
-- per-variant fields as ``(B,)``, 3-vectors as ``(3, B)``, per-rotor fields
rotor-major as ``(n, B)`` -- without copying the fields that do not vary over
the batch (broadcast views come back as ``(1,)``, ``(3, 1)`` or ``(n, 1)``), and
how the engine's steps write their columns (:data:`Put`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.vehicle_arrays import VehicleArrays

__all__ = ["FloatArray", "Put", "VariantBlock"]

FloatArray = NDArray[np.float64]

Put = Callable[[str, np.ndarray, np.ndarray], None]
"""``put(column, values, mask)``: a block's values of a result column and where they are valid."""


class VariantBlock:
    """Block access to a :class:`VehicleArrays`: per-variant ``(B,)``, per-rotor ``(n, B)``.

    A field that does not vary over the batch (a broadcast view) is returned as
    ``(1,)`` or ``(n, 1)`` without a copy, so that constant inputs cost nothing.

    Parameters
    ----------
    a : VehicleArrays
        The N variants (SI units, as in :class:`VehicleArrays`).
    B : slice
        The variants of the block.
    """

    def __init__(self, a: VehicleArrays, B: slice):
        self.a, self.B, self.N = a, B, a.size
        self.n = a.active.shape[-1]

    def _constant(self, v: np.ndarray) -> bool:
        return v.shape[0] == 1 or v.strides[0] == 0

    def s(self, name: str) -> FloatArray:
        """A per-variant field as ``(B,)`` or ``(1,)`` (units of the field)."""
        v = np.broadcast_to(np.asarray(getattr(self.a, name), dtype=float), (self.N,))
        return v[:1].copy() if self._constant(v) else v[self.B].copy()

    def v3(self, name: str) -> FloatArray:
        """A 3-vector field as ``(3, B)`` or ``(3, 1)`` (units of the field)."""
        v = np.broadcast_to(np.asarray(getattr(self.a, name), dtype=float), (self.N, 3))
        return v[:1].T.copy() if self._constant(v) else v[self.B].T.copy()

    def twist_table(self) -> FloatArray | None:
        """The tabulated twist of the block's rotors, ``(n, B, m)`` [rad] (None: no table)."""
        a = self.a
        if a.twist_table is None:
            return None
        tab = np.broadcast_to(a.twist_table, (self.N, self.n, a.twist_table.shape[-1]))
        return np.swapaxes(tab[self.B], 0, 1)

    def r(self, name: str, dtype=float) -> np.ndarray:
        """A per-rotor field, rotor-major, as ``(n, B)`` or ``(n, 1)`` (units of the field)."""
        v = np.broadcast_to(np.asarray(getattr(self.a, name), dtype=dtype), (self.N, self.n))
        return v[:1].T.copy() if self._constant(v) else v[self.B].T.copy()
