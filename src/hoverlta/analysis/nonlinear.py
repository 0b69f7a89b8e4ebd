"""The nonlinear model of a vehicle file: built, trimmed in hover, ready to simulate.

:func:`build_nonlinear` runs the hover analysis (:func:`hoverlta.analysis.hover.analyze`,
the one path of the linear models), builds
:class:`hoverlta.core.nonlinear.vehicle.NonlinearVehicle` from it (a batch of one)
and trims it (:func:`hoverlta.core.nonlinear.trim.hover_trim`). The hull's cross-flow
drag area is the Fig. 4 calibration (:func:`hoverlta.analysis.drag_calibration.
calibrate_drag_area`: 10 deg of lateral cyclic balances a 6.5-knot gust at the
calibration vehicle's payload) unless a ``C_D`` is given; the axial drag coefficient
defaults to :data:`hoverlta.core.constants.AXIAL_DRAG_COEFFICIENT` on ``V^(2/3)``
(``docs/nonlinear.md``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.drag_calibration import (
    DragCalibration,
    calibrate_drag_area,
    given_drag,
    total_rotor_thrust,
)
from hoverlta.analysis.hover import HoverAnalysis, analyze
from hoverlta.core.constants import AXIAL_DRAG_COEFFICIENT
from hoverlta.core.nonlinear.linearize import NonlinearLinearization, linearize
from hoverlta.core.nonlinear.trim import HoverTrim, hover_trim
from hoverlta.core.nonlinear.vehicle import CYCLIC_LIMIT, NonlinearVehicle, nonlinear_vehicles
from hoverlta.core.rotor.coefficients import COLLECTIVE_LIMITS
from hoverlta.model.vehicle import Vehicle

__all__ = [
    "LINEAR_MODEL_OPTIONS",
    "LinearizationResult",
    "NonlinearSetup",
    "build_nonlinear",
    "linearize_vehicle",
]


LINEAR_MODEL_OPTIONS = dict(
    drag=False, payload_offset=(0.0, 0.0, 0.0), inflow_dynamics=False,
    actuator_time_constant=None, slung_load=None, thrust_limits=False,
    cyclic_force="trim_thrust", collective_limits=(-np.inf, np.inf), cyclic_limit=np.inf,
    balance_yaw=False, tabulate_rotors=False, flapping=False,
)  # fmt: skip
"""The options that make the nonlinear model's linearization the linear model's: what
the linear model does not have switched off (drag has zero slope in hover anyway, the
limits do not act at trim), cyclic forces on the trim thrust (Table 2 footnote a), and
the linear model's trim, which leaves an unbalanced rotor torque where the cyclic
cannot cancel it (the trirotor at zero payload); the rotor model evaluated directly."""


@dataclass(frozen=True)
class NonlinearSetup:
    """A vehicle's nonlinear model, trimmed in hover.

    Attributes
    ----------
    vehicle : NonlinearVehicle
        A batch of one.
    trim : HoverTrim
        ``trim.state`` ``(1, n_x)``, ``trim.inputs`` ``(1, 3 n)``.
    analysis : HoverAnalysis
        The linear hover analysis it was built from.
    drag : DragCalibration or None
        The hull's cross-flow drag (None: drag off).
    options : dict
        The options it was built with.
    """

    vehicle: NonlinearVehicle
    trim: HoverTrim
    analysis: HoverAnalysis
    drag: DragCalibration | None
    options: dict

    @property
    def x0(self) -> NDArray[np.float64]:
        """Trim state ``(1, n_x)``."""
        return self.trim.state

    @property
    def u0(self) -> NDArray[np.float64]:
        """Trim inputs ``(1, 3 n)`` [rad]."""
        return self.trim.inputs

    @property
    def state_names(self) -> tuple[str, ...]:
        """Names of the states."""
        return self.vehicle.state_names

    @property
    def input_names(self) -> tuple[str, ...]:
        """``"<rotor>_collective"`` ... as ``hoverlta analyze`` names them."""
        return self.vehicle.input_names

    def linearize(self) -> NonlinearLinearization:
        """The model linearized numerically about the trim."""
        return linearize(self.vehicle, self.trim.state, self.trim.inputs)


def _drag(vehicle: Vehicle, calibration_vehicle: Vehicle | None,
          drag_coefficient: float | None) -> DragCalibration | None:  # fmt: skip
    if drag_coefficient is not None:
        return given_drag(vehicle, drag_coefficient)
    cv = vehicle if calibration_vehicle is None else calibration_vehicle
    if float(total_rotor_thrust(cv)) <= 0.0:
        raise ValueError(
            f"{cv.name}: no rotor thrust at this payload, so the Fig. 4 calibration of the "
            "hull drag has no side force; give a drag coefficient or a calibration vehicle"
        )
    return calibrate_drag_area(cv)


def build_nonlinear(
    vehicle: Vehicle,
    *,
    drag: bool = True,
    drag_coefficient: float | None = None,
    calibration_vehicle: Vehicle | None = None,
    axial_drag_coefficient: float = AXIAL_DRAG_COEFFICIENT,
    payload_offset: tuple[float, float, float] = (0.0, 0.0, 0.0),
    slung_load: dict | None = None,
    inflow_dynamics: bool = False,
    actuator_time_constant: float | None = None,
    actuator_rate_limit: float = np.inf,
    collective_limits: tuple[float, float] = COLLECTIVE_LIMITS,
    cyclic_limit: float = CYCLIC_LIMIT,
    thrust_limits: bool = True,
    cyclic_force: str = "tilt",
    rotor_nodes: int = 32,
    rotor_model: str | None = None,
    balance_yaw: bool = True,
    tabulate_rotors: bool = True,
    flapping: bool = False,
) -> NonlinearSetup:
    """Build and trim the nonlinear model of one vehicle.

    Parameters
    ----------
    vehicle : Vehicle
        At the payload to fly.
    drag : bool
        Hull drag on.
    drag_coefficient : float, optional
        Cross-flow ``C_D`` on the planform [-] (default: the Fig. 4 calibration).
    calibration_vehicle : Vehicle, optional
        The vehicle at the payload of the calibration claim (default: ``vehicle``;
        the bundled files' own payload is the paper's full payload).
    axial_drag_coefficient : float
        On ``V^(2/3)`` [-].
    payload_offset : tuple of float
        Payload position from the CG of the file, body axes [m].
    slung_load : dict, optional
        See :func:`hoverlta.core.nonlinear.vehicle.nonlinear_vehicles` (the payload
        hangs on the cable unless ``mass`` is given).
    inflow_dynamics : bool
    actuator_time_constant : float, optional
        [s]; None: no actuator dynamics.
    actuator_rate_limit : float
        [rad/s].
    collective_limits : tuple of float
        [rad].
    cyclic_limit : float
        [rad].
    thrust_limits : bool
    cyclic_force : {"tilt", "trim_thrust"}
    rotor_nodes : int
        Quadrature nodes per piece of the annular rotor [-].
    rotor_model : {"annular", "uniform"}, optional
        Override of the file's rotor model.
    balance_yaw : bool
        Trim the yaw moment too (:func:`hoverlta.core.nonlinear.trim.hover_trim`).
    tabulate_rotors : bool
        Evaluate the rotor model through its table (fast; needs finite collective
        limits) rather than directly.
    flapping : bool
        The rotors' in-plane forces from hover flapping (speed stability, dihedral).

    Returns
    -------
    NonlinearSetup

    Raises
    ------
    ValueError
        The vehicle cannot be trimmed, or the options are not physical.
    """
    options = dict(
        drag=drag, drag_coefficient=drag_coefficient, axial_drag_coefficient=axial_drag_coefficient,
        payload_offset=tuple(float(c) for c in payload_offset), slung_load=slung_load,
        inflow_dynamics=inflow_dynamics, actuator_time_constant=actuator_time_constant,
        actuator_rate_limit=actuator_rate_limit, collective_limits=tuple(collective_limits),
        cyclic_limit=cyclic_limit, thrust_limits=thrust_limits, cyclic_force=cyclic_force,
        rotor_nodes=rotor_nodes, balance_yaw=balance_yaw, tabulate_rotors=tabulate_rotors,
        flapping=flapping,
    )  # fmt: skip
    analysis = analyze(vehicle, rotor_model)
    v = analysis.vehicle
    calibration = _drag(v, calibration_vehicle, drag_coefficient) if drag else None
    hull = v.hull
    nl, guess = nonlinear_vehicles(
        analysis.batch, rotor_names=tuple(v.rotor_names), hull_length=hull.length,
        cross_flow_drag_area=0.0 if calibration is None else calibration.drag_area,
        axial_drag_area=axial_drag_coefficient * hull.volume ** (2.0 / 3.0) if drag else 0.0,
        payload_mass=v.payload_mass, payload_offset=payload_offset, slung_load=slung_load,
        inflow_dynamics=inflow_dynamics, actuator_time_constant=actuator_time_constant,
        actuator_rate_limit=actuator_rate_limit, collective_limits=collective_limits,
        cyclic_limit=cyclic_limit, thrust_limits=thrust_limits, cyclic_force=cyclic_force,
        rotor_nodes=rotor_nodes, tabulate_rotors=tabulate_rotors, flapping=flapping,
    )  # fmt: skip
    trim = hover_trim(nl, guess, balance_yaw=balance_yaw)
    if not bool(trim.converged[0]):
        raise ValueError(
            f"{v.name}: the nonlinear model does not trim in hover (largest acceleration left "
            f"{float(trim.residual[0]):.3g} after {trim.iterations} Newton steps)"
        )
    return NonlinearSetup(vehicle=nl, trim=trim, analysis=analysis, drag=calibration,
                          options=options)  # fmt: skip


@dataclass(frozen=True)
class LinearizationResult:
    """The nonlinear model of a vehicle linearized about its hover trim.

    Attributes
    ----------
    setup : NonlinearSetup
    linear : NonlinearLinearization
        ``A``, ``B`` (batch of one) and the state and input names.
    """

    setup: NonlinearSetup
    linear: NonlinearLinearization

    @property
    def A(self) -> NDArray[np.float64]:
        """State matrix ``(n_e, n_e)`` [SI, rad]."""
        return self.linear.A[0]

    @property
    def B(self) -> NDArray[np.float64]:
        """Input matrix ``(n_e, 3 n)`` [SI, rad]."""
        return self.linear.B[0]

    @property
    def eigenvalues(self) -> NDArray[np.complex128]:
        """Eigenvalues of ``A``, sorted by real then imaginary part [1/s]."""
        e = np.linalg.eigvals(self.A)
        return e[np.lexsort((e.imag, e.real))]

    def trim_dict(self) -> dict:
        """The trim: states and inputs by name, attitude, rotor thrusts, residual."""
        s, t = self.setup, self.setup.trim
        return {
            "state": dict(zip(s.state_names, t.state[0].tolist(), strict=True)),
            "inputs": dict(zip(s.input_names, t.inputs[0].tolist(), strict=True)),
            "phi": float(t.attitude[0, 0]),
            "theta": float(t.attitude[0, 1]),
            "thrust": dict(zip(s.vehicle.rotor_names, t.thrust[0].tolist(), strict=True)),
            "residual": float(t.residual[0]),
            "yaw_residual": float(t.yaw_residual[0]),
            "newton_iterations": int(t.iterations),
        }

    def to_dict(self) -> dict:
        """JSON-ready: ``states``, ``inputs``, ``A``, ``B``, ``trim``, ``eigenvalues``, options."""
        s = self.setup
        opts = {k: (list(v) if isinstance(v, tuple) else v) for k, v in s.options.items()}
        return {
            "vehicle": s.analysis.vehicle.name,
            "payload_mass": float(s.analysis.vehicle.payload_mass),
            "states": list(self.linear.state_names),
            "inputs": list(self.linear.input_names),
            "A": self.A.tolist(),
            "B": self.B.tolist(),
            "trim": self.trim_dict(),
            "eigenvalues": [
                {"real": float(e.real), "imag": float(e.imag)} for e in self.eigenvalues
            ],  # fmt: skip
            "options": opts,
        }


def linearize_vehicle(vehicle: Vehicle, *, as_linear_model: bool = False,
                      **options) -> LinearizationResult:  # fmt: skip
    """Trim a vehicle's nonlinear model in hover and linearize it numerically.

    Parameters
    ----------
    vehicle : Vehicle
    as_linear_model : bool
        With :data:`LINEAR_MODEL_OPTIONS` (what the linear model does not have
        switched off): ``A`` then has the eigenvalues of the coupled model of
        ``hoverlta analyze`` plus the zeros of position and heading.
    **options
        Of :func:`build_nonlinear`; defaults here: no hull drag (its slope is zero
        in hover) and the rotor model evaluated directly.

    Returns
    -------
    LinearizationResult
    """
    opts = dict(drag=False, tabulate_rotors=False)
    if as_linear_model:
        opts.update(LINEAR_MODEL_OPTIONS)
    opts.update(options)
    setup = build_nonlinear(vehicle, **opts)
    return LinearizationResult(setup=setup, linear=setup.linearize())
