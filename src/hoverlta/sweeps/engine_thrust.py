"""The trimmed maximum thrust columns (paper Table 1) of all variants of a sweep.

From :func:`hoverlta.core.max_thrust.trimmed_max_thrusts` (once per distinct rotor
layout and power), where the variant is feasible or failed only for power or
collective; layouts without a trim give null.
"""

from __future__ import annotations

import numpy as np

from hoverlta.core.hover import COLLECTIVE, OK, POWER
from hoverlta.core.max_thrust import trimmed_max_thrusts
from hoverlta.core.vehicle_arrays import VehicleArrays

__all__ = ["put_max_thrust"]


def put_max_thrust(
    a: VehicleArrays,
    out: dict[str, np.ndarray],
    valid: dict[str, np.ndarray],
    status: np.ndarray,
    enabled: bool,
    trimmed: dict[str, np.ndarray] | None = None,
) -> None:
    """Write the trimmed maximum thrusts (Table 1) and the thrust margin of all variants.

    Parameters
    ----------
    a : VehicleArrays
        The N variants (SI).
    out, valid : dict of str to numpy.ndarray, shape (N,)
        The result columns and their validity; reads ``rotor_load`` [N], writes
        ``max_thrust_trimmed``, ``max_thrust_trimmed_independent`` and
        ``thrust_margin`` [N] (in place: the arrays stay the caller's).
    status : numpy.ndarray of int8, shape (N,)
        Status codes: the maximum thrusts are computed where the variant is
        feasible or failed only for power or collective; the margin where feasible.
    enabled : bool
        False: leave the three columns null.
    trimmed : dict of str to numpy.ndarray, optional
        The trimmed maxima of every variant if computed already (``"shared"``,
        ``"independent"``, shape (N,)).
    """
    for name in ("max_thrust_trimmed", "max_thrust_trimmed_independent", "thrust_margin"):
        valid[name][:] = False
    usable = np.isin(status, (OK, POWER, COLLECTIVE))
    if not enabled or not np.any(usable):
        return
    idx = np.flatnonzero(usable)
    trimmed = (
        trimmed_max_thrusts(a, idx)
        if trimmed is None
        else {k: np.asarray(v)[idx] for k, v in trimmed.items()}
    )
    rows = slice(None) if idx.size == status.size else idx  # all: no fancy indexing
    for name, model in (
        ("max_thrust_trimmed", "shared"),
        ("max_thrust_trimmed_independent", "independent"),
    ):
        v = trimmed[model]
        out[name][rows] = v
        valid[name][rows] = np.isfinite(v)
    np.subtract(out["max_thrust_trimmed"], out["rotor_load"], out=out["thrust_margin"])
    np.logical_and(status == OK, valid["max_thrust_trimmed"], out=valid["thrust_margin"])
