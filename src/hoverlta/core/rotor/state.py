"""Dimensional hover state of rotors: trim collective, torque, power, derivatives.

:func:`hover_state` is the one dimensional assembly: from the rotor disks
(:class:`RotorDisks`: density, radius, rotor speed), the trim thrusts and the
non-dimensional hover coefficients (:mod:`.coefficients`, :mod:`.hover`) it
gives thrust, torque and power with the six derivatives of paper Eqs. 8-9
(dT/dtheta0, dT/dw_s, dT/dOmega, dQ/dtheta0, dQ/dw_s, dQ/dOmega).
:func:`rotor_hover_state` is the general entry for a batch of rotors at given
thrusts (any shaft velocity and root cut-out): it trims the collective with the
root finder and assembles the state the same way. Derivations: ``docs/rotor.md``.

Power, two estimates (``docs/rotor.md`` section 6.3): ``shaft_power`` is the power
drawn from the installed power, momentum theory with the file's figure of merit
and transmission efficiency, ``T v_i / (FM eta)``; it is the one that sets the
thrust limits (Table 1) and the installed-power check, as in the paper.
``torque_power`` is the blade-element rotor's own, torque times rotor speed
``Q Omega`` (induced plus profile drag), the torque that trims the yaw and gives
the Q derivatives; ``torque_figure_of_merit``, ``T v_i / (Q Omega)``, is the figure
of merit it implies.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float, check_positive
from .models import trimmed_coefficients
from .power import check_efficiency
from .trim import TrimError, collective_for_thrust_coefficient

__all__ = [
    "RotorDisks",
    "RotorHoverState",
    "flapping_per_advance_ratio",
    "hover_state",
    "rotor_disks",
    "rotor_hover_state",
]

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
        Installed power drawn, T v_i / (figure of merit * transmission efficiency) [W]:
        what the thrust limits and the power check use.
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
    rotor_speed: FloatArray

    @property
    def torque_power(self) -> FloatArray:
        """Rotor power of the blade-element model, torque times rotor speed ``Q Omega``
        (induced plus profile drag, no transmission loss) [W]."""
        return self.torque * self.rotor_speed

    @property
    def torque_figure_of_merit(self) -> FloatArray:
        """Figure of merit the blade-element torque implies, ``T v_i / (Q Omega)`` [-]
        (0 at zero thrust; the file's figure of merit sets the power limits)."""
        p = self.torque_power
        return np.divide(self.induced_power, p, out=np.zeros_like(p), where=p != 0)


@dataclass(frozen=True)
class RotorDisks:
    """The rotor disks; arrays of a common (broadcast) shape.

    Attributes
    ----------
    rho : numpy.ndarray
        Air density [kg/m^3].
    radius, area : numpy.ndarray
        Radius [m] and disk area ``pi R^2`` [m^2].
    rotor_speed, tip_speed : numpy.ndarray
        ``Omega`` [rad/s] and ``Omega R`` [m/s].
    force : numpy.ndarray
        ``rho A (Omega R)^2`` [N], the thrust per unit ``C_T``.
    """

    rho: FloatArray
    radius: FloatArray
    area: FloatArray
    rotor_speed: FloatArray
    tip_speed: FloatArray
    force: FloatArray


def rotor_disks(rho: ArrayLike, radius: ArrayLike, rotor_speed: ArrayLike) -> RotorDisks:
    """The disks of rotors of radius ``R`` [m] at ``Omega`` [rad/s] in air of ``rho`` [kg/m^3]."""
    rho, radius, omega = as_float(rho), as_float(radius), as_float(rotor_speed)
    area = np.pi * radius * radius
    tip = omega * radius
    return RotorDisks(rho, radius, area, omega, tip, rho * area * tip * tip)


def hover_state(
    disks: RotorDisks,
    thrust: ArrayLike,
    C_T: ArrayLike,
    coefficients: dict[str, FloatArray],
    *,
    solidity: ArrayLike,
    profile_drag_coefficient: ArrayLike,
    figure_of_merit: ArrayLike,
    transmission_efficiency: ArrayLike,
    active: ArrayLike | None = None,
    shaft_velocity: ArrayLike | None = None,
    root_cutout: ArrayLike | None = None,
) -> RotorHoverState:
    """The dimensional hover state from the non-dimensional coefficients.

    Parameters
    ----------
    disks : RotorDisks
    thrust : array_like
        Trim thrusts [N].
    C_T : array_like
        Their thrust coefficients ``T / disks.force`` [-].
    coefficients : dict of str to numpy.ndarray
        :data:`.coefficients.QUANTITIES` (0 for rotors not trimmed) [rad, 1/rad, -].
    solidity, profile_drag_coefficient : array_like
        ``sigma``, ``Cd0`` [-]: the profile torque ``sigma Cd0 (1 - x0^4) / 8``.
    figure_of_merit, transmission_efficiency : array_like
        ``FM``, ``eta`` [-], for ``shaft_power``.
    active : array_like of bool, optional
        Rotors that exist (the others get no torque).
    shaft_velocity : array_like, optional
        Trim hub velocity along the shaft ``w_s`` [m/s] (None: hover).
    root_cutout : array_like, optional
        ``x0`` [-] (None: 0).

    Returns
    -------
    RotorHoverState
    """
    d, c = disks, coefficients
    thrust = as_float(thrust)
    R, rho, area, tip, force, omega = d.radius, d.rho, d.area, d.tip_speed, d.force, d.rotor_speed
    profile = as_float(solidity) * as_float(profile_drag_coefficient) / 8.0
    if root_cutout is not None:
        profile = profile * (1.0 - as_float(root_cutout) ** 4)
    C_Q = c["C_Qi"] + profile
    torque = force * R * C_Q
    if active is not None and not np.asarray(active).all():  # no profile torque on padded rotors
        torque = torque * as_float(active)
    rat = rho * area * tip
    T_w = rat * c["C_T_wbar"]
    Q_w = rat * R * c["C_Q_wbar"]
    v_i = np.sign(thrust) * np.sqrt(np.abs(thrust) / (2.0 * rho * area))
    p_i = thrust * v_i
    if shaft_velocity is None:
        T_Omega, Q_Omega = 2.0 * thrust / omega, 2.0 * torque / omega
    else:
        w_s = as_float(shaft_velocity)
        T_Omega, Q_Omega = (2.0 * thrust - T_w * w_s) / omega, (2.0 * torque - Q_w * w_s) / omega
    return RotorHoverState(
        thrust=thrust,
        C_T=as_float(C_T),
        theta0=c["theta0"],
        induced_velocity=v_i,
        C_Q=C_Q,
        torque=torque,
        induced_power=p_i,
        shaft_power=p_i / (as_float(figure_of_merit) * as_float(transmission_efficiency)),
        T_theta0=force * c["C_T_theta0"],
        T_w=T_w,
        T_Omega=T_Omega,
        Q_theta0=force * R * c["C_Q_theta0"],
        Q_w=Q_w,
        Q_Omega=Q_Omega,
        rotor_speed=omega,
    )


def flapping_per_advance_ratio(
    theta0: ArrayLike,
    inflow_ratio: ArrayLike,
    twist_law: str,
    twist: ArrayLike | None,
    twist_table_x: ArrayLike | None = None,
    twist_table: ArrayLike | None = None,
) -> FloatArray:
    """Hover flapping per advance ratio, ``d a1 / d mu = 2 (4/3 theta_75 - lambda)`` [rad].

    Parameters
    ----------
    theta0 : array_like
        Trim collective [rad].
    inflow_ratio : array_like
        ``lambda = v_i / (Omega R)`` [-].
    twist_law : str
    twist : array_like or None
        ``theta_h`` or ``theta_tw`` [rad] (None: tabulated).
    twist_table_x, twist_table : array_like, optional
        A tabulated twist: stations ``(m,)`` [-], twist ``(..., m)`` [rad].
    """
    x75 = 0.75
    theta0 = as_float(theta0)
    if twist_law == "hyperbolic":
        theta75 = theta0 + as_float(twist) / x75
    elif twist_law == "linear":
        theta75 = theta0 + as_float(twist) * x75
    else:
        xs = as_float(twist_table_x)
        k = int(np.clip(np.searchsorted(xs, x75) - 1, 0, xs.size - 2))
        frac = (x75 - xs[k]) / (xs[k + 1] - xs[k])
        table = as_float(twist_table)
        theta75 = theta0 + table[..., k] + frac * (table[..., k + 1] - table[..., k])
    return 2.0 * (4.0 / 3.0 * theta75 - as_float(inflow_ratio))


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
    fm = check_efficiency("figure_of_merit", figure_of_merit)
    eta = check_efficiency("transmission_efficiency", transmission_efficiency)
    w_s = as_float(shaft_velocity)
    disks = rotor_disks(rho, radius, omega)
    C_T = thrust / disks.force
    blade = dict(
        solidity=solidity,
        lift_slope=lift_slope,
        twist_law=twist_law,
        twist=twist,
        twist_table_x=twist_table_x,
        twist_table=twist_table,
        wbar=w_s / disks.tip_speed,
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
    c = trimmed_coefficients(C_T, theta0, model=model, profile_drag_coefficient=0.0, **blade)
    coef = {"theta0": theta0, "C_T_theta0": c.C_T_theta0, "C_T_wbar": c.C_T_wbar,
            "C_Qi": c.C_Q, "C_Q_theta0": c.C_Q_theta0, "C_Q_wbar": c.C_Q_wbar}  # fmt: skip
    state = hover_state(
        disks, thrust, C_T, coef, solidity=solidity,
        profile_drag_coefficient=profile_drag_coefficient, figure_of_merit=fm,
        transmission_efficiency=eta, shaft_velocity=w_s, root_cutout=root_cutout,
    )  # fmt: skip
    arrays = np.broadcast_arrays(*(getattr(state, f.name) for f in fields(state)))
    return RotorHoverState(
        **{f.name: np.array(v) for f, v in zip(fields(state), arrays, strict=True)}
    )
