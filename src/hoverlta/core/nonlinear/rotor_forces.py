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
flagged (:data:`hoverlta.core.nonlinear.kernel.INFLOW_MARGIN`). A failed rotor gives no
thrust and no torque. The loads are computed by the compiled state derivative
(:func:`hoverlta.core.nonlinear.kernel.derivative`); this module holds the rotors'
constants and the loads' record.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear.rotor_table import RotorTable
from hoverlta.core.rotor.models import rotor_coefficients

__all__ = ["CYCLIC_FORCES", "RotorLoads", "Rotors"]

CYCLIC_FORCES = ("tilt", "trim_thrust")
"""How cyclic makes an in-plane force (module docstring)."""

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Rotors:
    """The rotors of a batch of vehicles, arrays ``(B, n)`` unless noted (SI, radians).

    The kernel reads them packed (:attr:`.vehicle.NonlinearVehicle.packed`).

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
    """Rotor loads of a batch at one instant; per-rotor arrays ``(B, n)``.

    Attributes
    ----------
    thrust, torque, power : numpy.ndarray, shape (B, n)
        ``T`` [N] (up along the shaft), aerodynamic torque ``Q`` [N m], shaft power
        ``Q Omega_r / eta`` [W].
    force, moment : numpy.ndarray, shape (B, 3)
        Their resultant in body axes [N] and moment about the body origin [N m].
    C_T, C_Q : numpy.ndarray, shape (B, n)
        Quasi-steady coefficients (the targets of the inflow lag) [-].
    thrust_limited, inflow_clipped : numpy.ndarray of bool, shape (B, n)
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
