"""The state derivative of the nonlinear model: every force assembled once.

``M nu' = tau``, with ``M = M_RB + M_A`` and the generalised force about the body
origin (``docs/nonlinear.md`` section 2)

    tau = gravity at the CG + buoyancy at the CB + rotors (:mod:`.rotor_forces`)
          + hull drag (:mod:`.hull_drag`) + cable (:mod:`.slung_load`)
          + Kirchhoff's velocity terms (:func:`.rigid_body.kirchhoff_forces`)
          + M_A [R^T W' - omega x w_b; 0] + rho V [R^T W'; r_B x R^T W'],

the last two terms the air's acceleration: the added mass of the air moving with
the wind, and the pressure gradient that accelerates it (Froude-Krylov, acting on
the displaced air ``rho V = F_B / g`` at the CB). ``W`` is the wind in earth axes,
``w_b = R^T W``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear.hull_drag import hull_drag
from hoverlta.core.nonlinear.rigid_body import (
    cross,
    kinetic_energy,
    kirchhoff_forces,
    quaternion_derivative,
    rotation_matrix,
)
from hoverlta.core.nonlinear.rotor_forces import RotorLoads, rotor_loads
from hoverlta.core.nonlinear.slung_load import cable_forces
from hoverlta.core.nonlinear.vehicle import NonlinearVehicle

__all__ = ["Evaluation", "evaluate", "mechanical_energy"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Evaluation:
    """The state derivative and what goes with it, at one instant.

    Attributes
    ----------
    derivative : numpy.ndarray, shape (B, n_x)
    force : numpy.ndarray, shape (B, 6)
        ``tau`` about the body origin [N, N m] (``M nu' = tau``).
    applied : numpy.ndarray, shape (B, 3 n)
        Inputs as applied, after position limits or the actuators [rad].
    saturated : numpy.ndarray of bool, shape (B, 3 n)
        Command beyond a position limit, actuator at its rate limit, or (collective)
        the rotor at its thrust limit.
    rotors : RotorLoads
    tension : numpy.ndarray, shape (B,)
        Cable tension [N] (0 without a slung load).
    """

    derivative: FloatArray
    force: FloatArray
    applied: FloatArray
    saturated: NDArray[np.bool_]
    rotors: RotorLoads
    tension: FloatArray


def _to_body(rot: FloatArray, v: FloatArray) -> FloatArray:
    """``R^T v``: earth-axis vectors (B, 3) in body axes."""
    return np.einsum("bji,bj->bi", rot, v)


def evaluate(
    veh: NonlinearVehicle,
    x: FloatArray,
    command: FloatArray,
    wind: FloatArray | None = None,
    wind_rate: FloatArray | None = None,
    working: NDArray[np.bool_] | None = None,
) -> Evaluation:
    """The state derivative of B vehicles.

    Parameters
    ----------
    veh : NonlinearVehicle
    x : numpy.ndarray, shape (B, n_x)
        States (:attr:`NonlinearVehicle.state_names`).
    command : numpy.ndarray, shape (B, 3 n)
        Commanded inputs, rotor-major (collective, longitudinal, lateral cyclic) [rad].
    wind, wind_rate : numpy.ndarray, shape (B, 3), optional
        Wind velocity [m/s] and its rate of change [m/s^2], earth axes (default calm).
    working : numpy.ndarray of bool, shape (B, n), optional
        False for failed rotors.

    Returns
    -------
    Evaluation
    """
    nb, n = x.shape[0], veh.n_rotors
    q = x[:, 3:7]
    nu = x[:, 7:13]
    rot = rotation_matrix(q)
    down = rot[:, 2, :]  # earth z (down) in body axes
    omega = nu[:, 3:]
    nu_r = nu
    if wind is not None:
        w_b = _to_body(rot, wind)
        nu_r = nu.copy()
        nu_r[:, :3] -= w_b
    # ---- inputs
    lo, hi = veh.input_lower, veh.input_upper
    limited = np.clip(command, lo, hi)
    saturated = (command < lo) | (command > hi)
    deriv = np.empty_like(x)
    if veh.actuator_time_constant is not None:
        applied = x[:, veh.actuator_slice]
        want = (limited - applied) / veh.actuator_time_constant
        rate = veh.actuator_rate_limit
        deriv[:, veh.actuator_slice] = np.clip(want, -rate, rate)
        saturated = saturated | (np.abs(want) > rate)
    else:
        applied = limited
    u3 = applied.reshape(nb, n, 3)
    # ---- rotors
    pos = veh.rotors.position
    hub = nu_r[:, None, :3] + cross(omega[:, None, :], pos)
    lagged = None
    if veh.inflow_time_constant is not None:
        lag = x[:, veh.inflow_slice].reshape(nb, n, 2)
        lagged = (lag[..., 0], lag[..., 1])
    loads = rotor_loads(
        veh.rotors, veh.rho, u3[..., 0], u3[..., 1], u3[..., 2], hub, omega[:, 2],
        working=working, lagged=lagged, limits=veh.thrust_limits,
    )  # fmt: skip
    if lagged is not None:
        target = np.stack([loads.C_T, loads.C_Q], axis=-1)
        lag_rate = (target - lag) / veh.inflow_time_constant[..., None]
        deriv[:, veh.inflow_slice] = lag_rate.reshape(nb, 2 * n)
    sat3 = saturated.reshape(nb, n, 3).copy()
    sat3[..., 0] |= loads.thrust_limited
    # ---- gravity, buoyancy, rotors
    weight = veh.mass * veh.g
    f_g = weight[:, None] * down
    f_b = -veh.buoyancy[:, None] * down
    force = f_g + f_b + loads.force
    moment = cross(veh.cg, f_g) + cross(veh.cb, f_b) + loads.moment
    tau = np.concatenate([force, moment], axis=-1)
    tau += kirchhoff_forces(veh.rigid_mass, veh.added_mass, nu, nu_r, veh.mass_matrix)
    if wind is not None:
        w_b_rate = np.zeros_like(w_b) if wind_rate is None else _to_body(rot, wind_rate)
        air = w_b_rate - cross(omega, w_b)
        tau += np.einsum("bij,bj->bi", veh.added_mass[:, :, :3], air)
        fk = (veh.buoyancy / veh.g)[:, None] * w_b_rate
        tau[:, :3] += fk
        tau[:, 3:] += cross(veh.cb, fk)
    if veh.drag is not None:
        tau += hull_drag(veh.drag, veh.rho, nu_r)
    tension = np.zeros(nb)
    if veh.slung is not None:
        sl = veh.slung
        ls = veh.load_slice
        p_l, v_l = x[:, ls.start : ls.start + 3], x[:, ls.start + 3 : ls.stop]
        hook_b_vel = nu[:, :3] + cross(omega, sl.hook)
        hook_pos = x[:, :3] + np.einsum("bij,bj->bi", rot, sl.hook)
        hook_vel = np.einsum("bij,bj->bi", rot, hook_b_vel)
        tension, f_cable = cable_forces(sl, hook_pos, hook_vel, p_l, v_l)
        f_cable_b = _to_body(rot, f_cable)
        tau[:, :3] += f_cable_b
        tau[:, 3:] += cross(sl.hook, f_cable_b)
        acc = -f_cable / sl.mass[:, None]
        acc[:, 2] += veh.g
        if np.any(sl.drag_area > 0.0):
            v_rel = v_l if wind is None else v_l - wind
            speed = np.sqrt(np.sum(v_rel * v_rel, axis=-1))
            acc -= (0.5 * veh.rho * sl.drag_area * speed / sl.mass)[:, None] * v_rel
        deriv[:, ls.start : ls.start + 3] = v_l
        deriv[:, ls.start + 3 : ls.stop] = acc
    deriv[:, 0:3] = np.einsum("bij,bj->bi", rot, nu[:, :3])
    deriv[:, 3:7] = quaternion_derivative(q, omega)
    deriv[:, 7:13] = np.einsum("bij,bj->bi", veh.mass_inverse, tau)
    return Evaluation(
        derivative=deriv, force=tau, applied=applied, saturated=sat3.reshape(nb, 3 * n),
        rotors=loads, tension=tension,
    )  # fmt: skip


def mechanical_energy(veh: NonlinearVehicle, x: FloatArray) -> FloatArray:
    """Kinetic plus potential energy in calm air [J], shape (B,).

    ``nu M nu / 2 - m g z_CG + F_B z_CB`` (earth ``z`` down), plus the slung load's
    kinetic, potential and cable strain energy; conserved with the rotors and the
    drag off.
    """
    rot = rotation_matrix(x[:, 3:7])
    nu = x[:, 7:13]
    e = kinetic_energy(veh.rigid_mass, veh.added_mass, nu, nu)
    z_cg = x[:, 2] + np.einsum("bj,bj->b", rot[:, 2, :], veh.cg)
    z_cb = x[:, 2] + np.einsum("bj,bj->b", rot[:, 2, :], veh.cb)
    e = e - veh.mass * veh.g * z_cg + veh.buoyancy * z_cb
    if veh.slung is not None:
        sl, ls = veh.slung, veh.load_slice
        p_l, v_l = x[:, ls.start : ls.start + 3], x[:, ls.start + 3 : ls.stop]
        hook = x[:, :3] + np.einsum("bij,bj->bi", rot, sl.hook)
        stretch = np.maximum(np.sqrt(np.sum((p_l - hook) ** 2, axis=-1)) - sl.length, 0.0)
        e = e + 0.5 * sl.mass * np.sum(v_l * v_l, axis=-1) - sl.mass * veh.g * p_l[:, 2]
        e = e + 0.5 * sl.stiffness * stretch * stretch
    return e
