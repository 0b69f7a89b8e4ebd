"""Dimensional hover state of one rotor (or a batch): trim collective, torque, power, derivatives.

The one entry point used by the rest of hoverlta. Given the thrust each rotor must
produce, it trims the collective with the chosen inflow model and returns thrust,
torque and power with the six derivatives of paper Eqs. 8-9 (dT/dtheta0, dT/dw_s,
dT/dOmega, dQ/dtheta0, dQ/dw_s, dQ/dOmega). Derivations: ``docs/rotor.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float, check_positive
from .models import trimmed_coefficients
from .power import check_efficiency
from .trim import TrimError, collective_for_thrust_coefficient

__all__ = ["RotorHoverState", "rotor_hover_state"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class RotorHoverState:
    """Trimmed hover state of a batch of rotors; every field has the batch shape.

    Attributes
    ----------
    thrust : ndarray
        Rotor thrust T along -z (up) [N].
    C_T : ndarray
        Thrust coefficient T / (rho pi R^2 (Omega R)^2) [-].
    theta0 : ndarray
        Trim collective pitch [rad].
    induced_velocity : ndarray
        Ideal (momentum-theory, uniform) hover induced velocity through the disc,
        sign(T) sqrt(|T| / (2 rho A)), positive down [m/s].
    C_Q : ndarray
        Torque coefficient Q / (rho pi R^2 (Omega R)^2 R), induced + profile [-].
    torque : ndarray
        Aerodynamic rotor torque Q from blade-element theory [N m].
    induced_power : ndarray
        Ideal induced power T v_i, >= 0 [W].
    shaft_power : ndarray
        Installed power drawn, T v_i / (figure of merit * transmission efficiency) [W].
    T_theta0 : ndarray
        dT/dtheta0 at constant w_s and Omega [N/rad].
    T_w : ndarray
        dT/dw_s, w_s the hub velocity along the shaft, positive down (descent
        increases thrust) [N s/m].
    T_Omega : ndarray
        dT/dOmega at constant collective, 2 T / Omega - T_w w_s / Omega [N s/rad].
    Q_theta0 : ndarray
        dQ/dtheta0 [N m/rad].
    Q_w : ndarray
        dQ/dw_s [N s].
    Q_Omega : ndarray
        dQ/dOmega at constant collective, 2 Q / Omega - Q_w w_s / Omega [N m s/rad].
    """

    thrust: FloatArray
    C_T: FloatArray
    theta0: FloatArray
    induced_velocity: FloatArray
    C_Q: FloatArray
    torque: FloatArray
    induced_power: FloatArray
    shaft_power: FloatArray
    T_theta0: FloatArray
    T_w: FloatArray
    T_Omega: FloatArray
    Q_theta0: FloatArray
    Q_w: FloatArray
    Q_Omega: FloatArray


def rotor_hover_state(
    thrust: ArrayLike,
    *,
    model: str,
    rho: ArrayLike,
    radius: ArrayLike,
    rotor_speed: ArrayLike,
    solidity: ArrayLike,
    lift_slope: ArrayLike,
    twist_law: str,
    twist: ArrayLike | None,
    twist_table_x: ArrayLike | None = None,
    twist_table: ArrayLike | None = None,
    profile_drag_coefficient: ArrayLike = 0.01,
    figure_of_merit: ArrayLike = 1.0,
    transmission_efficiency: ArrayLike = 1.0,
    shaft_velocity: ArrayLike = 0.0,
    root_cutout: ArrayLike = 0.0,
    collective_limits: tuple[float, float] = (-0.5, 0.5),
) -> RotorHoverState:
    """Trim a batch of rotors to the given thrusts and return their hover state.

    Parameters
    ----------
    thrust : float or array_like
        Required thrust [N], any shape and sign (zero and negative are valid).
    model : str
        ``"annular"`` (annular momentum, the paper's Eq. 11 model, valid at zero
        thrust) or ``"uniform"`` (Eq. 10: zero T_theta0 and T_w at zero thrust).
    rho : float or array_like
        Air density [kg/m^3].
    radius : float or array_like
        Rotor radius R [m].
    rotor_speed : float or array_like
        Rotor angular velocity Omega [rad/s].
    solidity : float or array_like
        Solidity sigma [-].
    lift_slope : float or array_like
        Blade lift-curve slope a [1/rad].
    twist_law : str
        ``"linear"``, ``"hyperbolic"`` or ``"tabulated"``.
    twist : float or array_like or None
        theta_tw (linear) or theta_h (hyperbolic, wash-out positive) [rad]; 0 or
        None for tabulated.
    twist_table_x : array_like, shape (m,), optional
        Tabulated twist stations x = r/R [-].
    twist_table : array_like, shape (..., m), optional
        Tabulated twist [rad].
    profile_drag_coefficient : float or array_like
        Blade profile drag coefficient Cd0 [-] (enters the torque only).
    figure_of_merit : float or array_like
        Hover figure of merit FM, 0 < FM <= 1 [-] (enters shaft_power only).
    transmission_efficiency : float or array_like
        Transmission efficiency eta, 0 < eta <= 1 [-] (enters shaft_power only).
    shaft_velocity : float or array_like
        Trim hub velocity along the shaft w_s, positive down [m/s] (default 0: hover).
    root_cutout : float or array_like
        x0 = r0 / R [-].
    collective_limits : tuple of float
        Collective range searched by the trim [rad].

    Returns
    -------
    RotorHoverState
        Arrays of the broadcast batch shape.

    Raises
    ------
    ValueError
        Invalid parameters, or (``TrimError``) a thrust that no collective within
        the limits can produce.
    """
    thrust = as_float(thrust)
    rho = check_positive("rho", rho, " kg/m^3")
    radius = check_positive("radius", radius, " m")
    omega = check_positive("rotor_speed", rotor_speed, " rad/s")
    fm_eta = check_efficiency("figure_of_merit", figure_of_merit) * check_efficiency(
        "transmission_efficiency", transmission_efficiency
    )
    w_s = as_float(shaft_velocity)
    area = np.pi * radius**2
    tip_speed = omega * radius
    force_scale = rho * area * tip_speed**2
    C_T = thrust / force_scale
    blade = dict(
        solidity=solidity,
        lift_slope=lift_slope,
        twist_law=twist_law,
        twist=twist,
        twist_table_x=twist_table_x,
        twist_table=twist_table,
        wbar=w_s / tip_speed,
        root_cutout=root_cutout,
    )
    try:
        theta0 = collective_for_thrust_coefficient(
            C_T, model=model, collective_limits=collective_limits, **blade
        )
    except TrimError as err:
        skip = ("twist_law", "twist_table_x", "twist_table")
        shapes = [np.shape(v) for k, v in blade.items() if k not in skip and v is not None]
        if twist_table is not None:
            shapes.append(np.shape(twist_table)[:-1])
        T = np.broadcast_to(thrust, np.broadcast_shapes(C_T.shape, *shapes))
        raise TrimError(
            f"rotor trim failed for thrust T = {float(T[err.index]):.6g} N: {err}", err.index
        ) from None
    c = trimmed_coefficients(
        C_T, theta0, model=model, profile_drag_coefficient=profile_drag_coefficient, **blade
    )
    torque = force_scale * radius * c.C_Q
    T_w = rho * area * tip_speed * c.C_T_wbar
    Q_w = rho * area * tip_speed * radius * c.C_Q_wbar
    v_i = np.sign(thrust) * np.sqrt(np.abs(thrust) / (2.0 * rho * area))
    p_i = thrust * v_i
    fields = dict(
        thrust=thrust,
        C_T=C_T,
        theta0=theta0,
        induced_velocity=v_i,
        C_Q=c.C_Q,
        torque=torque,
        induced_power=p_i,
        shaft_power=p_i / fm_eta,
        T_theta0=force_scale * c.C_T_theta0,
        T_w=T_w,
        T_Omega=(2.0 * thrust - T_w * w_s) / omega,
        Q_theta0=force_scale * radius * c.C_Q_theta0,
        Q_w=Q_w,
        Q_Omega=(2.0 * torque - Q_w * w_s) / omega,
    )
    arrays = np.broadcast_arrays(*fields.values())
    return RotorHoverState(**{k: np.array(v) for k, v in zip(fields, arrays, strict=True)})
