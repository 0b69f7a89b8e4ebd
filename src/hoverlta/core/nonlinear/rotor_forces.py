"""Rotor thrust, torque and power at any shaft inflow, from the linear model's rotor model.

Each rotor's thrust and torque come from
:func:`hoverlta.core.rotor.models.rotor_coefficients`, the function whose analytic
derivatives are the linear model's ``T_theta0``, ``T_w``, ``Q_theta0``, ``Q_w``
(annular momentum with twist, zero and negative thrust; or uniform inflow):

    T = rho A (Omega_r R)^2 C_T(theta0, wbar),    Q = rho A (Omega_r R)^2 R C_Q(theta0, wbar),

with ``wbar = w_s / (Omega_r R)``, ``w_s`` the hub's velocity relative to the air
along the shaft (body z, positive down) and ``Omega_r = Omega - spin r`` the rotor
speed relative to the air (the rotor speed is governed relative to the body). So
``dT/dOmega = 2 T / Omega - T_w w_s / Omega`` is the linear model's ``T_Omega`` too.

Cyclic tilts the thrust: longitudinal ``B1`` forward, lateral ``A1`` to the right.
``cyclic_force = "tilt"`` turns the thrust vector, ``T (sin B1, cos B1 sin A1,
-cos B1 cos A1)``; ``"trim_thrust"`` is the linear model's form (Table 2 footnote
a): in-plane forces ``T_trim (B1, A1)`` of the trim thrust and ``T`` along the shaft.
The thrust acts at the hub; the torque reaction ``spin Q`` acts about body z.

Limits: ``|T|`` at most the hover thrust the installed power gives (the limit of
Table 1, :func:`hoverlta.core.rotor.power.hover_thrust_limit`), the torque scaled
with it as induced power (``(T_lim / |T|)^(3/2)``); the shaft inflow ratio is kept
within 0.9 of ``sigma a / 8``, where annular momentum has a unique solution (beyond
it, in fast climb or descent near the vortex ring, the model does not hold) and
flagged. A failed rotor gives no thrust and no torque.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear.rotor_table import RotorTable
from hoverlta.core.rotor.models import rotor_coefficients
from hoverlta.core.rotor.state import flapping_per_advance_ratio

__all__ = ["CYCLIC_FORCES", "RotorLoads", "Rotors", "rotor_loads"]

CYCLIC_FORCES = ("tilt", "trim_thrust")
"""How cyclic makes an in-plane force (module docstring)."""

INFLOW_MARGIN = 0.9
"""Largest |wbar| used, as a fraction of ``sigma a / 8`` [-]."""

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Rotors:
    """The rotors of a batch of vehicles, arrays ``(B, n)`` unless noted (SI, radians).

    The same fields rotor-major (``(n, B)``, ``position`` ``(3, n, B)``, the table's
    blades in that order) are what :func:`rotor_loads` reads
    (:attr:`hoverlta.core.nonlinear.vehicle.NonlinearVehicle.rotor_major`).

    Attributes
    ----------
    position : numpy.ndarray, shape (B, n, 3)
        Hubs from the body origin, body axes [m].
    spin : numpy.ndarray
        +1 counter-clockwise seen from above [-].
    radius, area : numpy.ndarray
        ``R`` [m], ``pi R^2`` [m^2].
    rotor_speed : numpy.ndarray
        ``Omega`` relative to the body [rad/s].
    solidity, lift_slope, twist, profile_drag_coefficient : numpy.ndarray
        Blade: ``sigma`` [-], ``a`` [1/rad], ``theta_h`` or ``theta_tw`` [rad], ``Cd0`` [-].
    transmission_efficiency : numpy.ndarray
        ``eta`` [-]: shaft power ``Q Omega_r / eta``.
    thrust_limit : numpy.ndarray
        Largest ``|T|`` [N] (``inf``: none).
    trim_thrust : numpy.ndarray
        Thrust in hover trim [N] (the ``"trim_thrust"`` cyclic force).
    active : numpy.ndarray of bool
        Real rotors (padding is not).
    model : str
        ``"annular"`` or ``"uniform"``.
    twist_law : str
    twist_table_x : numpy.ndarray or None, shape (m,)
    twist_table : numpy.ndarray or None, shape (B, n, m)
    nodes : int
        Quadrature nodes per smooth piece of the annular model.
    cyclic_force : str
        One of :data:`CYCLIC_FORCES`.
    table : RotorTable or None
        The rotor model tabulated (:mod:`.rotor_table`); None: evaluated directly.
    flapping : bool
        Tilt the thrust back from the hub's in-plane velocity by the hover flapping
        ``a1 = (d a1 / d mu) mu`` (the coupled model's optional in-plane terms).
    """

    position: FloatArray
    spin: FloatArray
    radius: FloatArray
    area: FloatArray
    rotor_speed: FloatArray
    solidity: FloatArray
    lift_slope: FloatArray
    twist: FloatArray
    profile_drag_coefficient: FloatArray
    transmission_efficiency: FloatArray
    thrust_limit: FloatArray
    trim_thrust: FloatArray
    active: NDArray[np.bool_]
    model: str = "annular"
    twist_law: str = "hyperbolic"
    twist_table_x: FloatArray | None = None
    twist_table: FloatArray | None = None
    nodes: int = 32
    cyclic_force: str = "tilt"
    table: RotorTable | None = None
    flapping: bool = False

    @property
    def count(self) -> int:
        """Rotors per vehicle n [-]."""
        return int(self.spin.shape[1])

    def coefficients(self, theta0: FloatArray, wbar: FloatArray):
        """:class:`~hoverlta.core.rotor.inflow.RotorCoefficients` at ``theta0``, ``wbar``
        [rad], [-] (the shape of the per-rotor fields), flattened."""
        blade = dict(
            solidity=self.solidity.ravel(), lift_slope=self.lift_slope.ravel(),
            twist_law=self.twist_law,
            twist=None if self.twist_law == "tabulated" else self.twist.ravel(),
            twist_table_x=self.twist_table_x,
            twist_table=None if self.twist_table is None
            else self.twist_table.reshape(-1, self.twist_table.shape[-1]),
            wbar=wbar.ravel(), profile_drag_coefficient=self.profile_drag_coefficient.ravel(),
        )  # fmt: skip
        if self.model == "annular":
            blade["nodes"] = self.nodes
        return rotor_coefficients(theta0.ravel(), model=self.model, **blade)


@dataclass(frozen=True)
class RotorLoads:
    """Rotor loads of a batch at one instant; per-rotor arrays rotor-major ``(n, B)``.

    Attributes
    ----------
    thrust, torque, power : numpy.ndarray, shape (n, B)
        ``T`` [N] (up along the shaft), aerodynamic torque ``Q`` [N m], shaft power
        ``Q Omega_r / eta`` [W].
    force, moment : numpy.ndarray, shape (3, B)
        Their resultant in body axes [N] and moment about the body origin [N m].
    C_T, C_Q : numpy.ndarray, shape (n, B)
        Quasi-steady coefficients (the targets of the inflow lag) [-].
    thrust_limited, inflow_clipped : numpy.ndarray of bool, shape (n, B)
        Where the thrust limit or the inflow-ratio margin acted.
    """

    thrust: FloatArray
    torque: FloatArray
    power: FloatArray
    force: FloatArray
    moment: FloatArray
    C_T: FloatArray
    C_Q: FloatArray
    thrust_limited: NDArray[np.bool_]
    inflow_clipped: NDArray[np.bool_]


def rotor_loads(
    rotors: Rotors,
    rho: FloatArray,
    theta0: FloatArray,
    b1: FloatArray,
    a1: FloatArray,
    shaft_velocity: FloatArray,
    yaw_rate: FloatArray,
    working: NDArray[np.bool_] | None = None,
    lagged: tuple[FloatArray, FloatArray] | None = None,
    limits: bool = True,
    in_plane_velocity: tuple[FloatArray, FloatArray] | None = None,
) -> RotorLoads:
    """Thrust, torque, power and their resultant for a batch of vehicles.

    Parameters
    ----------
    rotors : Rotors
        Rotor-major: per-rotor arrays ``(n, B)``, ``position`` ``(3, n, B)``
        (:attr:`hoverlta.core.nonlinear.vehicle.NonlinearVehicle.rotor_major`).
    rho : numpy.ndarray, shape (B,)
        Air density [kg/m^3].
    theta0, b1, a1 : numpy.ndarray, shape (n, B)
        Collective, longitudinal and lateral cyclic as applied [rad].
    shaft_velocity : numpy.ndarray, shape (n, B)
        Hub velocity relative to the air along the shaft (body z, down) [m/s].
    yaw_rate : numpy.ndarray, shape (B,)
        Body rate ``r`` [rad/s].
    working : numpy.ndarray of bool, shape (n, B), optional
        False for failed rotors (default: all work).
    lagged : tuple of numpy.ndarray, optional
        Lagged ``(C_T, C_Q)`` (the inflow-dynamics states) used instead of the
        quasi-steady coefficients.
    limits : bool
        Apply the thrust limit.
    in_plane_velocity : tuple of numpy.ndarray, shape (n, B), optional
        The hubs' velocities relative to the air along body x and y [m/s], for the
        flapping of ``rotors.flapping``.

    Returns
    -------
    RotorLoads
    """
    r = rotors
    shape = theta0.shape
    omega_r = np.maximum(r.rotor_speed - r.spin * yaw_rate, 1e-3 * r.rotor_speed)
    tip = omega_r * r.radius
    k = r.solidity * r.lift_slope / 8.0
    bound = INFLOW_MARGIN * k
    wbar = shaft_velocity / tip
    clipped = np.abs(wbar) > bound
    wbar = np.clip(wbar, -bound, bound)
    if r.table is not None:
        C_T, C_Q = r.table.coefficients(theta0.ravel(), (wbar / k).ravel())
    else:
        c = r.coefficients(theta0, wbar)
        C_T, C_Q = c.C_T, c.C_Q
    C_T, C_Q = C_T.reshape(shape), C_Q.reshape(shape)
    ct, cq = (C_T, C_Q) if lagged is None else lagged
    scale = rho * r.area * tip * tip
    on = r.active if working is None else (r.active & working)
    thrust = scale * ct
    torque = scale * r.radius * cq
    if not np.all(on):
        thrust = np.where(on, thrust, 0.0)
        torque = np.where(on, torque, 0.0)
    limited = np.zeros(shape, dtype=bool)
    if limits:
        mag = np.abs(thrust)
        limited = mag > r.thrust_limit
        if np.any(limited):
            f = np.where(limited, r.thrust_limit / np.where(limited, mag, 1.0), 1.0)
            thrust = thrust * f
            torque = torque * f * np.sqrt(f)
    if r.flapping and in_plane_velocity is not None:
        # the disc tilts away from the hub's in-plane velocity: a1 = (d a1/d mu) mu, with
        # d a1/d mu = 2 (4/3 theta_75 - lambda) at the collective and the momentum inflow
        inflow = np.sign(thrust) * np.sqrt(np.abs(thrust) / (2.0 * rho * r.area)) / tip
        a1_mu = flapping_per_advance_ratio(
            theta0, inflow, r.twist_law, None if r.twist_law == "tabulated" else r.twist,
            r.twist_table_x, r.twist_table,
        )  # fmt: skip
        b1 = b1 - a1_mu * in_plane_velocity[0] / tip
        a1 = a1 - a1_mu * in_plane_velocity[1] / tip
    if r.cyclic_force == "tilt":
        cb = np.cos(b1)
        fx, fy, fz = thrust * np.sin(b1), thrust * (cb * np.sin(a1)), -thrust * (cb * np.cos(a1))
    else:
        t_in = np.where(on, r.trim_thrust, 0.0)
        fx, fy, fz = t_in * b1, t_in * a1, -thrust
    x, y, z = r.position
    force = np.stack([fx.sum(axis=0), fy.sum(axis=0), fz.sum(axis=0)])
    moment = np.stack([
        (y * fz - z * fy).sum(axis=0),
        (z * fx - x * fz).sum(axis=0),
        (x * fy - y * fx + r.spin * torque).sum(axis=0),
    ])  # fmt: skip
    return RotorLoads(
        thrust=thrust, torque=torque, power=torque * omega_r / r.transmission_efficiency,
        force=force, moment=moment, C_T=C_T, C_Q=C_Q, thrust_limited=limited,
        inflow_clipped=clipped & on,
    )  # fmt: skip
