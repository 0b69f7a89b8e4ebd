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


class TrimError(ValueError):
    """No trim exists for the request."""


@dataclass(frozen=True)
class ThrustTrim:
    """Rotor thrust distribution in hover.

    Attributes
    ----------
    thrust : numpy.ndarray, shape (..., n)
        Rotor thrusts [N] (positive up).
    residual : numpy.ndarray, shape (...)
        Largest violation of the force and moment equations [N or N m, scaled].
    feasible : numpy.ndarray of bool, shape (...)
        Whether the equations are satisfied (to 1e-9 relative).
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

    Parameters
    ----------
    x, y : array_like, shape (..., n)
        Hub positions, body axes from the CG [m].
    rotor_load : array_like, shape (...)
        Thrust the rotors must carry, ``M g - F_B`` [N].
    pitch_moment : array_like, shape (...)
        Required ``sum x_i T_i`` [N m] (``X_B F_B``; zero when the CB is above
        the CG).
    active : array_like of bool, shape (..., n), optional
        Rotors that exist; others (padding in batches of mixed rotor counts)
        carry no thrust.

    Returns
    -------
    ThrustTrim
        Check ``feasible`` (or use :func:`require_trim`): an inconsistent moment
        equation (e.g. a CB off the CG of a birotor abeam the CG) is infeasible.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    x, y = np.broadcast_arrays(x, y)
    load = np.asarray(rotor_load, dtype=float)
    mom = np.asarray(pitch_moment, dtype=float)
    batch = np.broadcast_shapes(x.shape[:-1], load.shape, mom.shape)
    x = np.broadcast_to(x, batch + x.shape[-1:])
    y = np.broadcast_to(y, batch + y.shape[-1:])
    a = np.stack([np.ones_like(x), x, y], axis=-2)  # (..., 3, n)
    if active is not None:
        a = a * np.broadcast_to(np.asarray(active, dtype=float), x.shape)[..., None, :]
    b = np.stack(np.broadcast_arrays(load, mom, np.zeros(batch)), axis=-1)  # (..., 3)
    # scale rows so that the rank decision does not depend on units
    span = np.maximum(np.max(np.abs(np.concatenate([x, y], axis=-1)), axis=-1), 1e-12)
    scale = np.stack([np.ones(batch), 1 / span, 1 / span], axis=-1)
    a_s = a * scale[..., :, None]
    b_s = b * scale
    t = np.einsum("...ij,...j->...i", np.linalg.pinv(a_s, rcond=1e-10), b_s)
    res = np.einsum("...ij,...j->...i", a_s, t) - b_s
    ref = np.maximum(np.max(np.abs(b_s), axis=-1), 1e-300)
    residual = np.max(np.abs(res), axis=-1) / ref
    return ThrustTrim(thrust=t, residual=residual, feasible=residual < 1e-9)


def require_trim(trim: ThrustTrim) -> NDArray[np.float64]:
    """The thrusts of a :class:`ThrustTrim`, or :class:`TrimError` if infeasible."""
    if not np.all(trim.feasible):
        raise TrimError(
            "the rotors cannot trim the pitching moment about the CG (their positions give "
            "no pitch control, or the CB is off the CG)"
        )
    return trim.thrust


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
