"""Hover trim of the nonlinear model: zero accelerations at rest, by weighted Newton steps.

The unknowns are the ``3 n`` inputs and the attitude ``(phi, theta)`` (heading and
position are free); the residual is the six body accelerations of the vehicle at rest
in calm air, with the inflow lags at their quasi-steady values, the actuators at the
inputs and a slung load hanging still at its static stretch. With more unknowns
than equations each Newton step is the least-norm one in the weighted unknowns
(collective weight 1, cyclic 0.1, attitude 1e-4): starting from the
linear model's trim (the least-norm thrusts, each rotor's collective for its thrust,
the torque-trim cyclic) it keeps that trim where the nonlinear model agrees with it,
and otherwise moves to the nearest nonlinear one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear.equations import evaluate
from hoverlta.core.nonlinear.rigid_body import quaternion_from_euler, rotation_matrix
from hoverlta.core.nonlinear.vehicle import NonlinearVehicle

__all__ = ["HoverTrim", "hover_trim", "rest_state"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class HoverTrim:
    """Hover trim of B vehicles.

    Attributes
    ----------
    state : numpy.ndarray, shape (B, n_x)
    inputs : numpy.ndarray, shape (B, 3 n)
        [rad].
    attitude : numpy.ndarray, shape (B, 2)
        ``(phi, theta)`` [rad].
    residual : numpy.ndarray, shape (B,)
        Largest remaining acceleration ``|nu'|`` [m/s^2, rad/s^2].
    iterations : int
    converged : numpy.ndarray of bool, shape (B,)
    thrust : numpy.ndarray, shape (B, n)
        Rotor thrusts [N].
    yaw_residual : numpy.ndarray, shape (B,)
        Yaw acceleration at the trim [rad/s^2] (0 to rounding when the yaw is balanced).
    """

    state: FloatArray
    inputs: FloatArray
    attitude: FloatArray
    residual: FloatArray
    iterations: int
    converged: NDArray[np.bool_]
    thrust: FloatArray
    yaw_residual: FloatArray


def rest_state(veh: NonlinearVehicle, attitude: FloatArray, inputs: FloatArray) -> FloatArray:
    """The state at rest with attitude ``(phi, theta)`` [rad] and ``inputs`` [rad].

    Position at the origin, heading 0, zero velocity; inflow lags at their
    quasi-steady values, actuators at the inputs, a slung load at rest below the
    hook at its static stretch.
    """
    nb = veh.size
    x = np.zeros((nb, veh.n_states))
    x[:, 3:7] = quaternion_from_euler(attitude[:, 0], attitude[:, 1], 0.0)
    if veh.actuator_time_constant is not None:
        x[:, veh.actuator_slice] = np.clip(inputs, veh.input_lower, veh.input_upper)
    if veh.slung is not None:
        sl, ls = veh.slung, veh.load_slice
        hook = np.einsum("bij,bj->bi", rotation_matrix(x[:, 3:7]), sl.hook)
        hook[:, 2] += sl.length + sl.mass * veh.g / sl.stiffness
        x[:, ls.start : ls.start + 3] = hook
    if veh.inflow_time_constant is not None:
        loads = evaluate(veh, x, inputs).rotors
        x[:, veh.inflow_slice] = np.stack([loads.C_T, loads.C_Q], axis=-1).reshape(nb, -1)
    return x


def _residual(veh, z, balance_yaw):
    """Body accelerations at rest, without the yaw moment where it is not balanced."""
    m = veh.n_inputs
    x = rest_state(veh, z[:, m:], z[:, :m])
    force = evaluate(veh, x, z[:, :m]).force
    if not balance_yaw:
        force[:, 5] = 0.0
    return np.einsum("bij,bj->bi", veh.mass_inverse, force)


def hover_trim(
    veh: NonlinearVehicle,
    inputs: FloatArray,
    *,
    attitude: FloatArray | None = None,
    balance_yaw: bool = True,
    cyclic_weight: float = 0.1,
    attitude_weight: float = 1e-4,
    tolerance: float = 1e-12,
    max_iterations: int = 30,
    step: float = 1e-6,
) -> HoverTrim:
    """Trim B vehicles in hover.

    Parameters
    ----------
    veh : NonlinearVehicle
    inputs : numpy.ndarray, shape (B, 3 n)
        First guess [rad] (:func:`hoverlta.core.nonlinear.vehicle.nonlinear_vehicles`
        returns the linear model's trim).
    attitude : numpy.ndarray, shape (B, 2), optional
        First guess ``(phi, theta)`` [rad] (default level).
    balance_yaw : bool
        Require zero yaw acceleration. False: as the linear model's trim, which
        leaves an unbalanced rotor torque where the cyclic cannot cancel it (rotors
        at zero thrust); the yaw acceleration left is ``HoverTrim.yaw_residual``.
    cyclic_weight, attitude_weight : float
        Weights of the cyclic and of the attitude against the collective in the
        least-norm steps [-]: the attitude, whose buoyancy moment is large, is
        used only for what the rotors cannot balance.
    tolerance : float
        Largest acceleration accepted [m/s^2, rad/s^2].
    max_iterations : int
    step : float
        Central-difference step of the Jacobian [rad].

    Returns
    -------
    HoverTrim
    """
    nb, m = veh.size, veh.n_inputs
    z = np.zeros((nb, m + 2))
    z[:, :m] = inputs
    if attitude is not None:
        z[:, m:] = attitude
    weight = np.full(m + 2, cyclic_weight)
    weight[0:m:3] = 1.0
    weight[m:] = attitude_weight
    r = _residual(veh, z, balance_yaw)
    done = np.max(np.abs(r), axis=1) <= tolerance
    it = 0
    while not np.all(done) and it < max_iterations:
        it += 1
        jac = np.empty((nb, 6, m + 2))
        for j in range(m + 2):
            dz = np.zeros(m + 2)
            dz[j] = step
            up, down = _residual(veh, z + dz, balance_yaw), _residual(veh, z - dz, balance_yaw)
            jac[:, :, j] = (up - down) / (2.0 * step)
        scaled = jac * weight
        delta = -np.einsum("bij,bj->bi", np.linalg.pinv(scaled, rcond=1e-12), r) * weight
        z = np.where(done[:, None], z, z + delta)
        r = _residual(veh, z, balance_yaw)
        done = np.max(np.abs(r), axis=1) <= tolerance
    x = rest_state(veh, z[:, m:], z[:, :m])
    ev = evaluate(veh, x, z[:, :m])
    loads = ev.rotors
    return HoverTrim(
        state=x, inputs=z[:, :m].copy(), attitude=z[:, m:].copy(),
        residual=np.max(np.abs(r), axis=1), iterations=it, converged=done,
        thrust=loads.thrust, yaw_residual=ev.derivative[:, 12].copy(),
    )  # fmt: skip
