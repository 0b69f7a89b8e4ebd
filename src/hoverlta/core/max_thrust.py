"""Maximum total thrusts from the installed power (paper Table 1) of many vehicles.

The untrimmed maximum is the sum of each rotor's hover thrust limit
(:func:`hoverlta.core.rotor.power.hover_thrust_limit`,
:attr:`hoverlta.core.hover.HoverBatch.max_thrust_untrimmed`). The trimmed maxima
-- the largest total thrust with the pitching moment about the CG balanced and
no rolling moment, with the power shared between the rotors (cross-shafted) or
each rotor's own -- are optimisations
(:func:`hoverlta.core.rotor.trimmed_thrust.max_thrust_trimmed`), solved here once
per distinct rotor layout and power among the vehicles asked for (cheap when
they do not vary, as over a payload sweep); a layout without a trim gives NaN.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.rotor.trimmed_thrust import max_thrust_trimmed
from hoverlta.core.vehicle_arrays import FloatArray, VehicleArrays

__all__ = ["trimmed_max_thrusts"]


def _is_constant(a: np.ndarray) -> bool:
    """Whether every row of ``a`` (leading axis) equals the first."""
    if a.shape[0] <= 1 or all(s == 0 for s in a.strides[:1]):
        return True
    return bool(np.all(a == a[:1]))


def trimmed_max_thrusts(a: VehicleArrays, rows: NDArray[np.intp]) -> dict[str, FloatArray]:
    """Trimmed maximum total thrusts of the vehicles ``rows`` of a batch [N].

    Parameters
    ----------
    a : VehicleArrays
        The vehicles (hub positions [m], installed power [W], radius [m], figure
        of merit and transmission efficiency [-], density [kg/m^3], CB aft of the
        CG [m], buoyancy [N]).
    rows : numpy.ndarray of int
        The vehicles to compute.

    Returns
    -------
    dict of str to numpy.ndarray, shape (len(rows),)
        ``"shared"`` (one power pool) and ``"independent"`` (each rotor its own);
        NaN where no rotor thrusts within the power balance the moments.
    """
    N = a.size
    n = a.active.shape[-1]
    raw = {
        "x": (a.x, (N, n)), "y": (a.y, (N, n)), "installed": (a.installed_power, (N, n)),
        "radius": (a.radius, (N, n)), "fm": (a.figure_of_merit, (N, n)),
        "eta": (a.transmission_efficiency, (N, n)), "active": (a.active, (N, n)),
        "rho": (a.rho, (N,)), "X_B": (a.X_B, (N,)), "buoyancy": (a.buoyancy, (N,)),
    }  # fmt: skip
    views = {k: np.broadcast_to(np.asarray(v), shape) for k, (v, shape) in raw.items()}
    idx = np.asarray(rows)
    if idx.size == 0:
        return {"shared": np.zeros(0), "independent": np.zeros(0)}
    if all(v.strides[0] == 0 or _is_constant(v[idx]) for v in views.values()):
        uniq = {k: v[idx[:1]] for k, v in views.items()}
        inverse = np.zeros(idx.size, dtype=np.intp)
    else:
        flat = [
            np.ascontiguousarray(v[idx].reshape(idx.size, -1), dtype=float) for v in views.values()
        ]
        stacked = np.ascontiguousarray(np.concatenate(flat, axis=1))
        keys = stacked.view(np.dtype((np.void, stacked.dtype.itemsize * stacked.shape[1])))
        _, first, inverse = np.unique(keys.ravel(), return_index=True, return_inverse=True)
        inverse = inverse.ravel()
        uniq = {k: v[idx[first]] for k, v in views.items()}
    act = uniq["active"].astype(bool)
    p = {
        "x": np.where(act, uniq["x"], 0.0),
        "y": np.where(act, uniq["y"], 0.0),
        "installed": np.where(act, uniq["installed"], 0.0),
        "area": np.pi * uniq["radius"] ** 2,
        # padded rotors must not draw on the shared power pool: a vanishing figure of
        # merit makes any thrust on them infinitely expensive
        "fm": np.where(act, uniq["fm"], 1e-12),
        "eta": uniq["eta"],
        "rho": uniq["rho"][:, None],
        "moment": uniq["X_B"] * uniq["buoyancy"],
    }
    return {model: _robust(p, model)[inverse] for model in ("shared", "independent")}


def _robust(p: dict, model: str) -> FloatArray:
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
    return np.concatenate([_robust(lo, model), _robust(hi, model)])
