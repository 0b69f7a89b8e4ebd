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
``w_b = R^T W``. The terms are computed by the compiled kernel
(:func:`hoverlta.core.nonlinear.kernel.derivative`), the one implementation that
:func:`evaluate`, the simulation, the trim and the linearization share.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear import kernel
from hoverlta.core.nonlinear.rigid_body import kinetic_energy, rotation_matrix
from hoverlta.core.nonlinear.rotor_forces import RotorLoads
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
        Per-rotor fields ``(B, n)``, ``force`` and ``moment`` ``(B, 3)``.
    tension : numpy.ndarray, shape (B,)
        Cable tension [N] (0 without a slung load).
    """

    derivative: FloatArray
    force: FloatArray
    applied: FloatArray
    saturated: NDArray[np.bool_]
    rotors: RotorLoads
    tension: FloatArray


def _rows(a, shape, dtype=float):
    """``a`` as a C-contiguous array of ``shape`` (zeros when None)."""
    if a is None:
        return np.zeros(shape, dtype=dtype)
    return kernel.arg(np.broadcast_to(np.asarray(a, dtype=dtype), shape), dtype)


def direct_coefficients(veh: NonlinearVehicle, x, command, has_wind, wind):
    """``C_T``, ``C_Q`` (B, n) of the rotor model evaluated directly (no table) at the
    collective and shaft inflow of states ``x`` (B, n_x) [-]."""
    nb, n = veh.size, veh.n_rotors
    theta0, wbar = np.empty((nb, n)), np.empty((nb, n))
    kernel.rotor_arguments(veh.packed, x, command, has_wind, wind, theta0, wbar,
                           kernel.workspace(n, veh.n_states))
    c = veh.rotors.coefficients(theta0, wbar)
    return kernel.arg(np.reshape(c.C_T, (nb, n))), kernel.arg(np.reshape(c.C_Q, (nb, n)))


def evaluate_rows(veh, x, command, has_wind, wind, wind_rate, working) -> Evaluation:
    """:func:`evaluate` of C-contiguous float arrays (``wind``, ``wind_rate`` (B, 3) zeros
    in calm air, ``working`` (B, n) bool)."""
    nb, n, m = veh.size, veh.n_rotors, veh.n_inputs
    P = veh.packed
    lookup = veh.rotors.table is not None
    if lookup:
        ct = cq = np.zeros((nb, n))
    else:
        ct, cq = direct_coefficients(veh, x, command, has_wind, wind)
    dx, tau = np.empty_like(x), np.empty((nb, 6))
    applied, sat = np.empty((nb, m)), np.empty((nb, m), dtype=bool)
    thrust, torque, power, c_t, c_q = (np.empty((nb, n)) for _ in range(5))
    limited, clipped = np.empty((nb, n), dtype=bool), np.empty((nb, n), dtype=bool)
    fm, tension = np.empty((nb, 6)), np.empty(nb)
    kernel.derivative_batch(P, x, command, has_wind, wind, wind_rate, working, lookup, ct, cq,
                            dx, tau, applied, sat, thrust, torque, power, c_t, c_q, limited,
                            clipped, fm, tension)  # fmt: skip
    loads = RotorLoads(thrust=thrust, torque=torque, power=power, force=fm[:, :3],
                       moment=fm[:, 3:], C_T=c_t, C_Q=c_q, thrust_limited=limited,
                       inflow_clipped=clipped)  # fmt: skip
    return Evaluation(derivative=dx, force=tau, applied=applied, saturated=sat, rotors=loads,
                      tension=tension)  # fmt: skip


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
        Arrays batch first; ``rotors`` per-rotor ``(B, n)``, ``force``/``moment`` ``(B, 3)``.
    """
    nb, n = veh.size, veh.n_rotors
    x = _rows(x, (nb, veh.n_states))
    command = _rows(command, (nb, veh.n_inputs))
    has_wind = wind is not None
    working = np.ones((nb, n), dtype=bool) if working is None else _rows(working, (nb, n), bool)
    return evaluate_rows(veh, x, command, has_wind, _rows(wind, (nb, 3)),
                         _rows(wind_rate, (nb, 3)), working)  # fmt: skip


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
