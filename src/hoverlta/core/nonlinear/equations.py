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
    cross_rows,
    kinetic_energy,
    kirchhoff_forces,
    matvec_rows,
    rotation_matrix,
)
from hoverlta.core.nonlinear.rotor_forces import RotorLoads, rotor_loads
from hoverlta.core.nonlinear.slung_load import cable_forces
from hoverlta.core.nonlinear.vehicle import NonlinearVehicle

__all__ = ["Evaluation", "Rates", "evaluate", "mechanical_energy", "rates"]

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
        Batch first here: per-rotor fields ``(B, n)``, ``force`` and ``moment`` ``(B, 3)``.
    tension : numpy.ndarray, shape (B,)
        Cable tension [N] (0 without a slung load).
    """

    derivative: FloatArray
    force: FloatArray
    applied: FloatArray
    saturated: NDArray[np.bool_]
    rotors: RotorLoads
    tension: FloatArray


@dataclass(frozen=True)
class Rates:
    """:func:`rates`' result, batch last.

    Attributes
    ----------
    derivative : numpy.ndarray, shape (n_x, B)
    force : numpy.ndarray, shape (6, B)
        ``tau`` [N, N m].
    applied, saturated : numpy.ndarray, shape (3 n, B)
    rotors : RotorLoads
        Rotor-major ``(n, B)``.
    tension : numpy.ndarray, shape (B,)
    """

    derivative: FloatArray
    force: FloatArray
    applied: FloatArray
    saturated: NDArray[np.bool_]
    rotors: RotorLoads
    tension: FloatArray


def _rotation_rows(q: FloatArray) -> FloatArray:
    """``R(q)`` with the batch last, shape (3, 3, B), from ``q`` (4, B)."""
    q0, q1, q2, q3 = q
    r = np.empty((3, 3) + q0.shape)
    r[0, 0] = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3
    r[0, 1] = 2.0 * (q1 * q2 - q0 * q3)
    r[0, 2] = 2.0 * (q1 * q3 + q0 * q2)
    r[1, 0] = 2.0 * (q1 * q2 + q0 * q3)
    r[1, 1] = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3
    r[1, 2] = 2.0 * (q2 * q3 - q0 * q1)
    r[2, 0] = 2.0 * (q1 * q3 - q0 * q2)
    r[2, 1] = 2.0 * (q2 * q3 + q0 * q1)
    r[2, 2] = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3
    return r


def _to_body(rot: FloatArray, v: FloatArray) -> FloatArray:
    """``R^T v`` (batch last: ``rot`` (3, 3, B), ``v`` (3, B))."""
    return rot[0] * v[0] + rot[1] * v[1] + rot[2] * v[2]


def _to_earth(rot: FloatArray, v: FloatArray) -> FloatArray:
    """``R v`` (batch last)."""
    return rot[:, 0] * v[0] + rot[:, 1] * v[1] + rot[:, 2] * v[2]


def rates(
    veh: NonlinearVehicle,
    x: FloatArray,
    command: FloatArray,
    wind: FloatArray | None = None,
    wind_rate: FloatArray | None = None,
    working: NDArray[np.bool_] | None = None,
) -> Rates:
    """The state derivative of B vehicles, batch last (the simulation's form).

    Parameters
    ----------
    veh : NonlinearVehicle
    x : numpy.ndarray, shape (n_x, B)
    command : numpy.ndarray, shape (3 n, B)
        [rad].
    wind, wind_rate : numpy.ndarray, shape (3, B), optional
        Earth axes [m/s], [m/s^2].
    working : numpy.ndarray of bool, shape (n, B), optional

    Returns
    -------
    Rates
    """
    c = veh.component_major
    n = veh.n_rotors
    q = x[3:7]
    nu = x[7:13]
    u, v, w, p, qq, r = nu
    rot = _rotation_rows(q)
    down = rot[2]  # earth z (down) in body axes, (3, B)
    omega = nu[3:]
    w_b = None
    vr, wr = v, w
    ur = u
    if wind is not None:
        w_b = _to_body(rot, wind)
        ur, vr, wr = u - w_b[0], v - w_b[1], w - w_b[2]
    # ---- inputs
    lo, hi = c.input_lower, c.input_upper
    limited = np.clip(command, lo, hi)
    saturated = (command < lo) | (command > hi)
    deriv = np.empty_like(x)
    if c.actuator_time_constant is not None:
        applied = x[veh.actuator_slice]
        want = (limited - applied) / c.actuator_time_constant
        rate = c.actuator_rate_limit
        deriv[veh.actuator_slice] = np.clip(want, -rate, rate)
        saturated = saturated | (np.abs(want) > rate)
    else:
        applied = limited
    # ---- rotors: the hub's velocity along the shaft, w_r + p y - q x
    rr = c.rotors
    px, py, pz = rr.position
    shaft = wr + p * py - qq * px
    in_plane = None
    if rr.flapping:  # the hubs' in-plane velocities, u_r + q z - r y and v_r + r x - p z
        in_plane = (ur + qq * pz - r * py, vr + r * px - p * pz)
    lagged = None
    if c.inflow_time_constant is not None:
        lag = x[veh.inflow_slice].reshape(n, 2, -1)
        lagged = (lag[:, 0], lag[:, 1])
    loads = rotor_loads(
        rr, c.rho, applied[0::3], applied[1::3], applied[2::3], shaft, r, working=working,
        lagged=lagged, limits=veh.thrust_limits, in_plane_velocity=in_plane,
    )  # fmt: skip
    if lagged is not None:
        target = np.stack([loads.C_T, loads.C_Q], axis=1)
        deriv[veh.inflow_slice] = ((target - lag) / c.inflow_time_constant[:, None]).reshape(
            2 * n, -1
        )
    if veh.thrust_limits:
        saturated[0::3] |= loads.thrust_limited
    # ---- gravity, buoyancy, rotors
    f_g = (c.mass * veh.g) * down
    f_b = -c.buoyancy * down
    tau = np.empty((6,) + u.shape)
    tau[:3] = f_g + f_b + loads.force
    tau[3:] = cross_rows(c.cg, f_g) + cross_rows(c.cb, f_b) + loads.moment
    tau += kirchhoff_forces(c.mass_matrix, c.added_mass, nu, w_b)
    if wind is not None:
        w_b_rate = np.zeros_like(w_b) if wind_rate is None else _to_body(rot, wind_rate)
        air = w_b_rate - cross_rows(omega, w_b)
        tau += matvec_rows(c.added_mass[:, :3], air)
        fk = (c.buoyancy / veh.g) * w_b_rate
        tau[:3] += fk
        tau[3:] += cross_rows(c.cb, fk)
    if c.drag_x is not None:
        nu_r = nu if w_b is None else np.stack([ur, vr, wr, p, qq, r])
        tau += hull_drag(c.drag_x, c.drag_z, c.drag_area, c.axial_drag_area, c.rho, nu_r)
    tension = np.zeros(u.shape)
    if veh.slung is not None:
        sl, ls = veh.slung, veh.load_slice
        p_l, v_l = x[ls.start : ls.start + 3], x[ls.start + 3 : ls.stop]
        hook_pos = x[:3] + _to_earth(rot, c.hook)
        hook_vel = _to_earth(rot, nu[:3] + cross_rows(omega, c.hook))
        tension, f_cable = cable_forces(sl, hook_pos, hook_vel, p_l, v_l)
        f_cable_b = _to_body(rot, f_cable)
        tau[:3] += f_cable_b
        tau[3:] += cross_rows(c.hook, f_cable_b)
        acc = -f_cable / sl.mass
        acc[2] += veh.g
        if np.any(sl.drag_area > 0.0):
            v_rel = v_l if wind is None else v_l - wind
            speed = np.sqrt(np.sum(v_rel * v_rel, axis=0))
            acc -= (0.5 * c.rho * sl.drag_area * speed / sl.mass) * v_rel
        deriv[ls.start : ls.start + 3] = v_l
        deriv[ls.start + 3 : ls.stop] = acc
    deriv[0:3] = _to_earth(rot, nu[:3])
    q0, q1, q2, q3 = q
    deriv[3] = -0.5 * (q1 * p + q2 * qq + q3 * r)
    deriv[4] = 0.5 * (q0 * p + q2 * r - q3 * qq)
    deriv[5] = 0.5 * (q0 * qq + q3 * p - q1 * r)
    deriv[6] = 0.5 * (q0 * r + q1 * qq - q2 * p)
    deriv[7:13] = matvec_rows(c.mass_inverse, tau)
    return Rates(deriv, tau, applied, saturated, loads, tension)


def evaluate(
    veh: NonlinearVehicle,
    x: FloatArray,
    command: FloatArray,
    wind: FloatArray | None = None,
    wind_rate: FloatArray | None = None,
    working: NDArray[np.bool_] | None = None,
) -> Evaluation:
    """The state derivative of B vehicles, batch first (:func:`rates` transposed).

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
        Batch-first arrays; ``rotors`` per-rotor ``(B, n)``, ``force``/``moment`` ``(B, 3)``.
    """

    def t(a):
        return None if a is None else np.ascontiguousarray(np.asarray(a).T)

    r = rates(veh, t(x), t(command), t(wind), t(wind_rate), t(working))
    lo = r.rotors
    loads = RotorLoads(**{f: getattr(lo, f).T for f in lo.__dataclass_fields__})
    return Evaluation(
        derivative=r.derivative.T, force=r.force.T, applied=r.applied.T,
        saturated=r.saturated.T, rotors=loads, tension=r.tension,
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
