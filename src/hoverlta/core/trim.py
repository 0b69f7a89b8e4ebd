"""Hover trim of the whole vehicle: rotor thrust distribution and torque trim.

Thrusts ``T_i`` (up, along -z) at hub positions ``(x_i, y_i)`` must carry the
load and leave no moment about the CG:

    sum T_i = M g - F_B,   sum x_i T_i = X_B F_B,   sum y_i T_i = 0

(the buoyancy acts at the CB, ``X_B`` aft of the CG). With more rotors than
independent equations the distribution is redundant; hoverlta then takes the
least-norm solution (minimum ``sum T_i^2``, which for equal rotors is also the
distribution closest to equal induced power). Two or three rotors in a row make
one equation dependent; then the load is still carried if the moment equation
is consistent, else trim is impossible and that is an error.

Unbalanced rotor torque ``sum spin_i Q_i`` (the trirotor's tail rotor) is trimmed
by longitudinal cyclic: in-plane force ``T_i B1_i`` at the hub gives yaw moment
``-y_i T_i B1_i``; hoverlta takes the least-norm cyclics with no net X force and
no pitching moment (for the trirotor: equal and opposite fore-aft cyclic on the
front rotors, as the paper says).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: [-] a torque-trim cyclic below this fraction of its scale (the cyclic that would cancel
#: the sum of every rotor's torque magnitude) is rounding, not torque: the torques, the
#: thrust distribution and the least-norm solve each carry ~1e-16 relative error
ROUNDING_RTOL = 1e-12


@dataclass(frozen=True)
class ThrustTrim:
    """Rotor thrust distribution in hover.

    Attributes
    ----------
    thrust : numpy.ndarray, shape (n, ...)
        Rotor thrusts [N] (positive up), rotor-major.
    residual : numpy.ndarray, shape (...)
        Largest violation of the three equations (rows scaled by the rotor span)
        relative to the largest right-hand side [-].
    feasible : numpy.ndarray of bool, shape (...)
        Whether the equations are satisfied (residual below 1e-9).
    """

    thrust: NDArray[np.float64]
    residual: NDArray[np.float64]
    feasible: NDArray[np.bool_]


def thrust_distribution(
    x: ArrayLike,
    y: ArrayLike,
    rotor_load: ArrayLike,
    pitch_moment: ArrayLike = 0.0,
    active: ArrayLike | None = None,
) -> ThrustTrim:
    """Least-norm thrust distribution with zero moment about the CG.

    ``sum T = rotor_load``, ``sum x T = pitch_moment``, ``sum y T = 0`` with the
    least ``sum T^2``: modified Gram-Schmidt (twice, for orthogonality to
    rounding) on the rows ``[1, x / s, y / s]``, ``s`` the largest hub distance
    (so that the rank decision does not depend on units); a row dependent on the
    earlier ones to 1e-10 (rotors in a line) is dropped, which is the
    pseudo-inverse's least-norm solution. The scaled residual decides feasibility.

    Parameters
    ----------
    x, y : array_like, shape (n, ...)
        Hub positions, body axes from the CG [m], rotor-major (the batch after
        the rotor axis); 0 for rotors that do not exist.
    rotor_load : array_like, shape (...)
        Thrust the rotors must carry, ``M g - F_B`` [N].
    pitch_moment : array_like, shape (...)
        Required ``sum x_i T_i`` [N m] (``X_B F_B``; zero when the CB is above
        the CG).
    active : array_like of bool, shape (n, ...), optional
        Rotors that exist; others (padding in batches of mixed rotor counts)
        carry no thrust. Default: all.

    Returns
    -------
    ThrustTrim
        An inconsistent moment equation (e.g. a CB off the CG of a birotor
        abeam the CG) is infeasible.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    load = np.asarray(rotor_load, dtype=float)
    moment = np.asarray(pitch_moment, dtype=float)
    actf = np.ones_like(x) if active is None else np.asarray(active, dtype=float)
    batch = np.broadcast_shapes(x.shape[1:], y.shape[1:], actf.shape[1:], load.shape, moment.shape)
    span = np.maximum(np.maximum(np.abs(x).max(axis=0), np.abs(y).max(axis=0)), 1e-12)
    inv = 1.0 / span
    rows = [actf, x * inv, y * inv]
    rhs = [load, np.broadcast_to(moment * inv, batch), np.zeros(batch)]
    q, lmat, keep = [], [], []
    for i, r in enumerate(rows):
        v = np.array(r)
        coef = []
        for qj in q:
            c = (v * qj).sum(axis=0)
            v -= c * qj
            coef.append(c)
        for j, qj in enumerate(q):  # reorthogonalise
            c = (v * qj).sum(axis=0)
            v -= c * qj
            coef[j] = coef[j] + c
        norm = np.sqrt((v * v).sum(axis=0))
        ref = np.sqrt((r * r).sum(axis=0))
        kept = norm > 1e-10 * np.maximum(ref, 1e-300) if i else norm > 0
        q.append(np.where(kept, v / np.where(kept, norm, 1.0), 0.0))
        lmat.append((coef, norm))
        keep.append(kept)
    ysol = []
    for i in range(3):
        coef, diag = lmat[i]
        acc = np.array(np.broadcast_to(rhs[i], batch), dtype=float)
        for j, c in enumerate(coef):
            acc -= c * ysol[j]
        ysol.append(np.where(keep[i], acc / np.where(keep[i], diag, 1.0), 0.0))
    t = ysol[0] * q[0] + ysol[1] * q[1] + ysol[2] * q[2]  # (n, ...) even for a fixed layout
    res = [np.abs((r * t).sum(axis=0) - b) for r, b in zip(rows, rhs, strict=True)]
    ref = np.maximum(np.maximum(np.abs(rhs[0]), np.abs(rhs[1])), 1e-300)
    residual = np.maximum(np.maximum(res[0], res[1]), res[2]) / ref
    return ThrustTrim(thrust=t, residual=residual, feasible=residual < 1e-9)


def torque_trim_cyclic(
    x: ArrayLike, y: ArrayLike, z: ArrayLike, thrust: ArrayLike, torque_reaction: ArrayLike
) -> NDArray[np.float64]:
    """Longitudinal cyclic that cancels an unbalanced rotor torque.

    Parameters
    ----------
    x, y, z : array_like, shape (..., n)
        Hub positions [m].
    thrust : array_like, shape (..., n)
        Trim thrusts [N].
    torque_reaction : array_like, shape (..., n)
        Each rotor's torque reaction on the vehicle ``spin_i Q_i`` [N m]; their
        sum is the yaw moment to cancel.

    Returns
    -------
    numpy.ndarray, shape (..., n)
        Longitudinal cyclic ``B1_i`` [rad], least norm, with zero net X force
        and zero pitching moment. Rotors at zero thrust get zero cyclic; if no
        combination can cancel the torque (e.g. all rotors on the centre line),
        the result leaves the residual and the caller reports it. A cyclic that
        is zero to rounding is exactly zero (see :data:`ROUNDING_RTOL`): the
        torques of a symmetric pair cancel, and a rotor on the centre line of a
        trirotor takes none.
    """
    x, y, z, t, q = (np.asarray(v, dtype=float) for v in (x, y, z, thrust, torque_reaction))
    x, y, z, t, q = np.broadcast_arrays(x, y, z, t, q)
    # rows: X force, pitching moment (z F_x), yaw moment (-y F_x) per unit B1
    a = np.stack([t, z * t, -y * t], axis=-2)
    zero = np.zeros(t.shape[:-1])
    b = np.stack([zero, zero, -np.sum(q, axis=-1)], axis=-1)
    # the scale: the cyclic that would cancel every rotor's torque at once
    b_scale = np.stack([zero, zero, np.sum(np.abs(q), axis=-1)], axis=-1)
    pinv = np.linalg.pinv(a, rcond=1e-10)
    b1 = np.einsum("...ij,...j->...i", pinv, b)
    scale = np.max(np.abs(np.einsum("...ij,...j->...i", pinv, b_scale)), axis=-1, keepdims=True)
    return np.where(np.abs(b1) <= ROUNDING_RTOL * scale, 0.0, b1)
