"""Trimmed maximum thrusts (paper Table 1) of all variants of a sweep.

One reason: the largest total thrust the rotors give while trimmed (pitching
moment about the CG balanced, no rolling moment), with the power shared
between the rotors or each rotor's own, by
:func:`hoverlta.core.rotor.trimmed_thrust.max_thrust_trimmed`. That is an
optimisation, so it is solved once per distinct rotor layout and power (cheap
when they do not vary over the sweep); layouts without a trim give null.
"""

from __future__ import annotations

import numpy as np

from hoverlta.core.hover import COLLECTIVE, OK, POWER
from hoverlta.core.rotor.trimmed_thrust import max_thrust_trimmed
from hoverlta.core.vehicle_arrays import FloatArray, VehicleArrays

__all__ = ["put_max_thrust"]


def _is_constant(a: np.ndarray) -> bool:
    """Whether every row of ``a`` (leading axis) equals the first."""
    if a.shape[0] <= 1 or all(s == 0 for s in a.strides[:1]):
        return True
    return bool(np.all(a == a[:1]))


def put_max_thrust(
    a: VehicleArrays,
    out: dict[str, np.ndarray],
    valid: dict[str, np.ndarray],
    status: np.ndarray,
    enabled: bool,
) -> None:
    """Write the trimmed maximum thrusts (Table 1) and the thrust margin of all variants.

    Parameters
    ----------
    a : VehicleArrays
        The N variants (SI).
    out, valid : dict of str to numpy.ndarray, shape (N,)
        The result columns and their validity; reads ``rotor_load`` [N], writes
        ``max_thrust_trimmed``, ``max_thrust_trimmed_independent`` and
        ``thrust_margin`` [N].
    status : numpy.ndarray of int8, shape (N,)
        Status codes: the maximum thrusts are computed where the variant is
        feasible or failed only for power or collective; the margin where feasible.
    enabled : bool
        False: leave the three columns null.
    """
    N = a.size
    n = a.active.shape[-1]
    for name in ("max_thrust_trimmed", "max_thrust_trimmed_independent", "thrust_margin"):
        valid[name][:] = False
    usable = np.isin(status, (OK, POWER, COLLECTIVE))
    if not enabled or not np.any(usable):
        return
    raw = {
        "x": (a.x, (N, n)),
        "y": (a.y, (N, n)),
        "installed": (a.installed_power, (N, n)),
        "radius": (a.radius, (N, n)),
        "fm": (a.figure_of_merit, (N, n)),
        "eta": (a.transmission_efficiency, (N, n)),
        "active": (a.active, (N, n)),
        "rho": (a.rho, (N,)),
        "X_B": (a.X_B, (N,)),
        "buoyancy": (a.buoyancy, (N,)),
    }
    views = {k: np.broadcast_to(np.asarray(v), shape) for k, (v, shape) in raw.items()}
    idx = np.flatnonzero(usable)
    if all(v.strides[0] == 0 or _is_constant(v[idx]) for v in views.values()):
        rows = {k: v[idx[:1]] for k, v in views.items()}
        inverse = np.zeros(idx.size, dtype=np.intp)
    else:
        flat = [
            np.ascontiguousarray(v[idx].reshape(idx.size, -1), dtype=float) for v in views.values()
        ]
        stacked = np.ascontiguousarray(np.concatenate(flat, axis=1))
        keys = stacked.view(np.dtype((np.void, stacked.dtype.itemsize * stacked.shape[1])))
        _, first, inverse = np.unique(keys.ravel(), return_index=True, return_inverse=True)
        inverse = inverse.ravel()
        rows = {k: v[idx[first]] for k, v in views.items()}
    act = rows["active"].astype(bool)
    p = {
        "x": np.where(act, rows["x"], 0.0),
        "y": np.where(act, rows["y"], 0.0),
        "installed": np.where(act, rows["installed"], 0.0),
        "area": np.pi * rows["radius"] ** 2,
        "fm": np.where(act, rows["fm"], 1e-12),
        "eta": rows["eta"],
        "rho": rows["rho"][:, None],
        "moment": rows["X_B"] * rows["buoyancy"],
    }
    for name, model in (
        ("max_thrust_trimmed", "shared"),
        ("max_thrust_trimmed_independent", "independent"),
    ):
        v = _robust_max_thrust(p, model)[inverse]
        good = np.isfinite(v)
        out[name][idx] = v
        valid[name][idx] = good
    ok = status == OK
    margin_ok = ok & valid["max_thrust_trimmed"]
    out["thrust_margin"] = out["max_thrust_trimmed"] - out["rotor_load"]
    valid["thrust_margin"] = margin_ok


def _robust_max_thrust(p: dict, model: str) -> FloatArray:
    """``max_thrust_trimmed`` on rows; rows that fail (no trim) give NaN, found by bisection."""
    m = p["x"].shape[0]
    try:
        return max_thrust_trimmed(
            p["x"],
            p["y"],
            power_model=model,
            installed_power=p["installed"],
            rho=p["rho"],
            disk_area=p["area"],
            figure_of_merit=p["fm"],
            transmission_efficiency=p["eta"],
            pitching_moment=p["moment"],
        ).total
    except ValueError:
        if m == 1:
            return np.full(1, np.nan)
    h = m // 2
    lo = {k: v[:h] for k, v in p.items()}
    hi = {k: v[h:] for k, v in p.items()}
    return np.concatenate([_robust_max_thrust(lo, model), _robust_max_thrust(hi, model)])
