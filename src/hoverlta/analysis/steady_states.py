"""Steady vertical and lateral velocities with hull cross-flow drag (Fig. 4).

Two force balances of the hovering vehicle (:mod:`hoverlta.core.steady`,
derivations in ``docs/responses.md``):

- vertical: a collective change on all rotors gives the steady climb where
  the thrust change, including its damping with shaft velocity, is balanced
  by hull drag ``0.5 rho C_D S |w| w``. Without drag the climb per unit
  collective is ``sum T_theta0 / sum T_w`` (the paper: "about 14 ft/s" per
  degree; Eq. 10's 3/4 ratio makes it nearly independent of the rotor);
- lateral: lateral cyclic on all rotors tilts the trim thrust into a side
  force ``sum T_i delta_A1`` that holds the vehicle against a steady lateral
  gust ``V`` with ``0.5 rho C_D S V^2``.

The paper gives no drag data; its statement that 10 deg of lateral cyclic
balances a 6.5-knot gust at full payload *calibrates* the hull's cross-flow
drag area ``C_D S`` (:mod:`hoverlta.analysis.drag_calibration`). The
calibration's inputs
are parameters (the paper's values are documented defaults of the public
functions only), and every result says where its drag area came from in a
``calibration_note``. The same area serves the vertical motion: a prolate
spheroid's planform area seen from above and from the side are equal
(``pi/4 L D``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.analysis.drag_calibration import (
    DragCalibration,
    calibrate_drag_area,
    given_drag,
    total_rotor_thrust,
)
from hoverlta.analysis.hover import HoverAnalysis, analyze
from hoverlta.analysis.rows import finite_or_none
from hoverlta.core.constants import KNOT
from hoverlta.core.steady import (
    balanced_gust_speed,
    cyclic_side_force,
    steady_vertical_velocity,
)
from hoverlta.model.loader import load_vehicle
from hoverlta.model.vehicle import Vehicle

__all__ = [
    "GustBalance",
    "SteadyStateCurves",
    "VerticalSteadyCurve",
    "balanced_gust",
    "climb_rate_per_radian",
    "figure4_steady_states",
    "vertical_steady_curve",
]


def _vec(x: ArrayLike) -> list[float]:
    return [finite_or_none(v) for v in np.asarray(x, dtype=float).reshape(-1)]


def climb_rate_per_radian(analysis: HoverAnalysis) -> float:
    """Steady climb per unit collective on all rotors without drag [m/s per rad].

    ``sum T_theta0 / sum T_w`` (upward positive): the paper's "about 14
    ft/s" per degree (Fig. 6 text).
    """
    s = analysis.rotors
    return float(np.sum(s.T_theta0) / np.sum(s.T_w))


@dataclass(frozen=True)
class VerticalSteadyCurve:
    """Steady climb rate vs collective on all rotors, with and without hull drag (Fig. 4).

    Attributes
    ----------
    vehicle : str
    collective : numpy.ndarray, shape (k,)
        Collective change on all rotors [rad].
    climb_without_drag, climb_with_drag : numpy.ndarray, shape (k,)
        Steady climb rate, positive up (= -w) [m/s].
    climb_per_radian : float
        Without drag [m/s per rad].
    heave_time_constant : float
        Of the paper's heave mode [s] (drag does not change it at w = 0).
    drag : DragCalibration
    """

    vehicle: str
    collective: NDArray[np.float64]
    climb_without_drag: NDArray[np.float64]
    climb_with_drag: NDArray[np.float64]
    climb_per_radian: float
    heave_time_constant: float
    drag: DragCalibration

    def to_dict(self) -> dict:
        """JSON-ready dictionary (SI, rad; NaN as None)."""
        return {
            "vehicle": self.vehicle,
            "collective": _vec(self.collective),
            "climb_without_drag": _vec(self.climb_without_drag),
            "climb_with_drag": _vec(self.climb_with_drag),
            "climb_per_radian": self.climb_per_radian,
            "heave_time_constant": finite_or_none(self.heave_time_constant),
            "drag": self.drag.to_dict(),
        }


def vertical_steady_curve(
    analysis: HoverAnalysis, collective: ArrayLike, drag: DragCalibration
) -> VerticalSteadyCurve:
    """Steady climb vs collective with and without hull drag (Fig. 4, quadrotor in the paper).

    Parameters
    ----------
    analysis : HoverAnalysis
    collective : array_like
        Collective changes on all rotors [rad].
    drag : DragCalibration
        From :func:`calibrate_drag_area` or :func:`given_drag`.
    """
    col = np.asarray(collective, dtype=float).reshape(-1)
    s = analysis.rotors
    t_theta = float(np.sum(s.T_theta0))
    t_w = float(np.sum(s.T_w))
    rho = analysis.vehicle.rho
    w0 = steady_vertical_velocity(t_theta, t_w, col, rho, 0.0, 0.0)
    w1 = steady_vertical_velocity(t_theta, t_w, col, rho, drag.drag_coefficient,
                                  drag.reference_area)  # fmt: skip
    heave = [m.mode for m in analysis.modes if m.axis == "longitudinal" and m.mode.name == "heave"]
    tau = float(heave[0].time_constant) if heave else float("nan")
    return VerticalSteadyCurve(
        vehicle=analysis.vehicle.name,
        collective=col,
        climb_without_drag=0.0 - w0,
        climb_with_drag=0.0 - w1,
        climb_per_radian=t_theta / t_w,
        heave_time_constant=tau,
        drag=drag,
    )


@dataclass(frozen=True)
class GustBalance:
    """Steady lateral gust balanced by lateral cyclic on all rotors (Fig. 4).

    Attributes
    ----------
    vehicle : str
    lateral_cyclic : numpy.ndarray, shape (k,)
        [rad].
    payloads : numpy.ndarray, shape (m,)
        [kg].
    beta : numpy.ndarray, shape (m,)
        Buoyancy ratio at each payload [-].
    gust_vs_cyclic : numpy.ndarray, shape (m, k)
        Balanced gust speed [m/s] per payload and cyclic.
    payload_sweep : numpy.ndarray, shape (j,)
        [kg].
    beta_sweep : numpy.ndarray, shape (j,)
    sweep_cyclic : float
        Lateral cyclic of the payload sweep [rad].
    gust_vs_payload : numpy.ndarray, shape (j,)
        [m/s].
    drag : DragCalibration
    """

    vehicle: str
    lateral_cyclic: NDArray[np.float64]
    payloads: NDArray[np.float64]
    beta: NDArray[np.float64]
    gust_vs_cyclic: NDArray[np.float64]
    payload_sweep: NDArray[np.float64]
    beta_sweep: NDArray[np.float64]
    sweep_cyclic: float
    gust_vs_payload: NDArray[np.float64]
    drag: DragCalibration

    def to_dict(self) -> dict:
        """JSON-ready dictionary (SI, rad; NaN as None)."""
        return {
            "vehicle": self.vehicle,
            "lateral_cyclic": _vec(self.lateral_cyclic),
            "payloads": _vec(self.payloads),
            "beta": _vec(self.beta),
            "gust_vs_cyclic": [_vec(r) for r in self.gust_vs_cyclic],
            "payload_sweep": _vec(self.payload_sweep),
            "beta_sweep": _vec(self.beta_sweep),
            "sweep_cyclic": self.sweep_cyclic,
            "gust_vs_payload": _vec(self.gust_vs_payload),
            "drag": self.drag.to_dict(),
        }


def balanced_gust(
    vehicle: Vehicle,
    lateral_cyclic: ArrayLike,
    drag: DragCalibration,
    payload_mass: ArrayLike | None = None,
    side_force_form: str = "small_angle",
) -> NDArray[np.float64]:
    """Steady lateral gust [m/s] that lateral cyclic on all rotors holds (Fig. 4).

    Broadcasts ``payload_mass`` [kg] (default the vehicle's) against
    ``lateral_cyclic`` [rad]; zero where the rotors carry no thrust.
    """
    thrust = np.clip(total_rotor_thrust(vehicle, payload_mass), 0.0, None)
    y = cyclic_side_force(thrust, np.asarray(lateral_cyclic, dtype=float), side_force_form)
    return balanced_gust_speed(y, vehicle.rho, drag.drag_coefficient, drag.reference_area)


@dataclass(frozen=True)
class SteadyStateCurves:
    """The data of the paper's Fig. 4.

    Attributes
    ----------
    vertical : VerticalSteadyCurve
    gust : GustBalance
    calibration_note : str
        Where the drag area comes from.
    """

    vertical: VerticalSteadyCurve
    gust: GustBalance
    calibration_note: str

    def to_dict(self) -> dict:
        """JSON-ready dictionary of both curves (SI, rad; NaN as None)."""
        return {
            "units": "SI: rad, m/s, kg, m^2",
            "vertical": self.vertical.to_dict(),
            "gust": self.gust.to_dict(),
            "calibration_note": self.calibration_note,
        }


def figure4_steady_states(
    vehicle: str | Vehicle | HoverAnalysis = "quadrotor",
    collective: ArrayLike | None = None,
    lateral_cyclic: ArrayLike | None = None,
    payloads: Sequence[float] | None = None,
    payload_sweep: ArrayLike | None = None,
    sweep_cyclic: float = np.radians(10.0),
    drag_coefficient: float | None = None,
    reference_area: float | None = None,
    calibration_gust_speed: float = 6.5 * KNOT,
    calibration_cyclic: float = np.radians(10.0),
    side_force_form: str = "small_angle",
    calibration_vehicle: Vehicle | None = None,
) -> SteadyStateCurves:
    """Fig. 4: steady climb vs collective (with and without drag) and the balanced gust.

    Parameters
    ----------
    vehicle : str, Vehicle or HoverAnalysis
        Default the bundled quadrotor at full payload (the paper's Fig. 4
        vertical curves are for the quadrotor; the gust balance depends only
        on the total thrust and the hull).
    collective : array_like, optional
        Collective changes on all rotors [rad]; default 0 to 5 deg.
    lateral_cyclic : array_like, optional
        [rad]; default 0 to 15 deg.
    payloads : sequence of float, optional
        Payloads for the gust-vs-cyclic curves [kg]; default the vehicle's
        payload times 1, 0.75, 0.5 and 0.25.
    payload_sweep : array_like, optional
        Payloads for the gust-vs-payload curve [kg]; default 0 to the
        vehicle's payload.
    sweep_cyclic : float
        Lateral cyclic of the payload sweep [rad]; default 10 deg.
    drag_coefficient : float, optional
        Hull cross-flow C_D on ``reference_area`` [-]; default calibrated.
    reference_area : float, optional
        [m^2]; default the hull planform area ``pi/4 L D``.
    calibration_gust_speed, calibration_cyclic : float
        The calibrating claim [m/s], [rad]; defaults: the paper's 6.5 knots
        and 10 deg at full payload (used only when ``drag_coefficient`` is
        None; otherwise reported for comparison).
    side_force_form : {"small_angle", "sin", "tan"}
    calibration_vehicle : Vehicle, optional
        The vehicle at the payload the calibrating claim refers to (the
        paper: full payload); default ``vehicle`` itself. Its payload is also
        the "full" payload of the default payload lists.

    Returns
    -------
    SteadyStateCurves
    """
    if isinstance(vehicle, HoverAnalysis):
        analysis = vehicle
    else:
        v = load_vehicle(vehicle) if isinstance(vehicle, str) else vehicle
        analysis = analyze(v)
    v = analysis.vehicle
    cv = v if calibration_vehicle is None else calibration_vehicle
    calibrated = calibrate_drag_area(
        cv, calibration_gust_speed, calibration_cyclic, side_force_form, reference_area
    )
    if drag_coefficient is None:
        drag = calibrated
        note = calibrated.calibration_note
    else:
        drag = given_drag(v, drag_coefficient, reference_area)
        note = (
            f"{drag.calibration_note}; the paper's gust claim would give C_D = "
            f"{calibrated.drag_coefficient:.3f} ({calibrated.calibration_note})"
        )
    col = np.radians(np.linspace(0.0, 5.0, 51)) if collective is None else collective
    lat = np.radians(np.linspace(0.0, 15.0, 151)) if lateral_cyclic is None else lateral_cyclic
    lat = np.asarray(lat, dtype=float).reshape(-1)
    full = cv.payload_mass
    pay = np.array([full, 0.75 * full, 0.5 * full, 0.25 * full] if payloads is None else payloads,
                   dtype=float)  # fmt: skip
    sweep = np.linspace(0.0, full, 201) if payload_sweep is None else payload_sweep
    sweep = np.asarray(sweep, dtype=float).reshape(-1)
    if np.any(pay < 0.0) or np.any(sweep < 0.0):
        raise ValueError("payloads must be non-negative")

    def beta(m: NDArray) -> NDArray:
        return v.buoyancy / ((v.empty_mass + m) * v.g)

    gust = GustBalance(
        vehicle=v.name,
        lateral_cyclic=lat,
        payloads=pay,
        beta=beta(pay),
        gust_vs_cyclic=balanced_gust(v, lat[None, :], drag, pay[:, None], side_force_form),
        payload_sweep=sweep,
        beta_sweep=beta(sweep),
        sweep_cyclic=float(sweep_cyclic),
        gust_vs_payload=balanced_gust(v, sweep_cyclic, drag, sweep, side_force_form),
        drag=drag,
    )
    vertical = vertical_steady_curve(analysis, col, drag)
    return SteadyStateCurves(vertical=vertical, gust=gust, calibration_note=note)
