"""The hull's cross-flow drag area for Fig. 4: calibrated from a gust claim, or given.

The paper gives no drag data; its statement that 10 deg of lateral cyclic
balances a 6.5-knot gust at full payload *calibrates* the hull's cross-flow
drag area ``C_D S = 2 Y / (rho V^2)`` (:func:`calibrate_drag_area`), with the
side force ``Y`` of lateral cyclic on the trim rotor thrust
(:func:`total_rotor_thrust`); :func:`given_drag` takes a ``C_D`` instead.
Either way the result is a :class:`DragCalibration` that says where its area
came from. SI: m^2, m/s, N, rad. Derivations in ``docs/responses.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.core.constants import KNOT
from hoverlta.core.steady import cyclic_side_force, drag_area_from_gust, spheroid_planform_area
from hoverlta.model.vehicle import Vehicle

__all__ = ["DragCalibration", "calibrate_drag_area", "given_drag", "total_rotor_thrust"]


def total_rotor_thrust(vehicle: Vehicle, payload_mass: ArrayLike | None = None) -> NDArray:
    """Total trim rotor thrust ``M g - F_B`` [N] at the vehicle's or given payloads [kg].

    In trim the rotors carry the weight the buoyancy does not (paper: Z_A =
    F_B - M g); with the payload at the CG this is the sum of the trim thrusts
    at any payload.
    """
    m = vehicle.payload_mass if payload_mass is None else np.asarray(payload_mass, dtype=float)
    return (vehicle.empty_mass + m) * vehicle.g - vehicle.buoyancy


@dataclass(frozen=True)
class DragCalibration:
    """Hull cross-flow drag area and where it came from.

    Attributes
    ----------
    drag_area : float
        ``C_D S`` [m^2].
    drag_coefficient : float
        ``C_D`` on ``reference_area`` [-].
    reference_area : float
        Hull planform area ``pi/4 L D`` [m^2] (or the caller's).
    source : str
        ``"calibrated"`` (from a gust claim) or ``"given"``.
    gust_speed : float or None
        Gust of the claim [m/s].
    lateral_cyclic : float or None
        Lateral cyclic of the claim [rad].
    side_force : float or None
        Side force of the claim [N].
    calibration_note : str
    """

    drag_area: float
    drag_coefficient: float
    reference_area: float
    source: str
    gust_speed: float | None
    lateral_cyclic: float | None
    side_force: float | None
    calibration_note: str

    def to_dict(self) -> dict:
        """JSON-ready dictionary of the attributes (SI)."""
        return {
            "drag_area": self.drag_area,
            "drag_coefficient": self.drag_coefficient,
            "reference_area": self.reference_area,
            "source": self.source,
            "gust_speed": self.gust_speed,
            "lateral_cyclic": self.lateral_cyclic,
            "side_force": self.side_force,
            "calibration_note": self.calibration_note,
        }


def _planform(vehicle: Vehicle) -> float:
    return float(spheroid_planform_area(vehicle.hull.length, vehicle.hull.max_diameter))


def calibrate_drag_area(
    vehicle: Vehicle | HoverAnalysis,
    gust_speed: float = 6.5 * KNOT,
    lateral_cyclic: float = np.radians(10.0),
    side_force_form: str = "small_angle",
    reference_area: float | None = None,
) -> DragCalibration:
    """Cross-flow drag area ``C_D S`` from "lateral cyclic X balances a gust V".

    ``C_D S = 2 Y / (rho V^2)`` with ``Y = (M g - F_B) delta_A1`` the side
    force of lateral cyclic on all rotors at the vehicle's payload.

    Parameters
    ----------
    vehicle : Vehicle or HoverAnalysis
        At the payload the claim refers to (the paper: full payload, the
        bundled files' 10,000 lb).
    gust_speed : float
        Balanced steady lateral gust [m/s]. Default: the paper's 6.5 knots
        (text before Fig. 5: "10 deg of lateral cyclic approximately balances
        a 6.5-knot steady lateral gust", Fig. 4).
    lateral_cyclic : float
        Lateral cyclic on all rotors [rad]; default the paper's 10 deg.
    side_force_form : {"small_angle", "sin", "tan"}
        See :func:`hoverlta.core.steady.cyclic_side_force` (default: the
        linear model's).
    reference_area : float, optional
        Area for ``C_D`` [m^2]; default the hull's planform area.

    Returns
    -------
    DragCalibration
    """
    v = vehicle.vehicle if isinstance(vehicle, HoverAnalysis) else vehicle
    thrust = float(total_rotor_thrust(v))
    if thrust <= 0.0:
        raise ValueError(
            f"{v.name}: no rotor thrust at this payload (buoyancy carries it all): "
            "lateral cyclic gives no side force to calibrate the drag with"
        )
    y = float(cyclic_side_force(thrust, lateral_cyclic, side_force_form))
    area = float(drag_area_from_gust(y, gust_speed, v.rho))
    s = _planform(v) if reference_area is None else float(reference_area)
    if not s > 0.0:
        raise ValueError("reference_area must be positive")
    note = (
        f"C_D S = {area:.4g} m^2 (C_D = {area / s:.3f} on {s:.4g} m^2) calibrated from the claim "
        f"that {np.degrees(lateral_cyclic):.3g} deg of lateral cyclic on all rotors balances a "
        f"{gust_speed / KNOT:.3g}-knot steady lateral gust at {v.name}'s payload "
        f"(side force {y:.4g} N, {side_force_form} form); not independent drag data"
    )
    return DragCalibration(
        drag_area=area,
        drag_coefficient=area / s,
        reference_area=s,
        source="calibrated",
        gust_speed=float(gust_speed),
        lateral_cyclic=float(lateral_cyclic),
        side_force=y,
        calibration_note=note,
    )


def given_drag(
    vehicle: Vehicle, drag_coefficient: float, reference_area: float | None = None
) -> DragCalibration:
    """A :class:`DragCalibration` for a given ``C_D`` (on the planform area by default)."""
    if not (np.isfinite(drag_coefficient) and drag_coefficient >= 0.0):
        raise ValueError("drag coefficient must be finite and non-negative")
    s = _planform(vehicle) if reference_area is None else float(reference_area)
    if not s > 0.0:
        raise ValueError("reference_area must be positive")
    return DragCalibration(
        drag_area=float(drag_coefficient) * s,
        drag_coefficient=float(drag_coefficient),
        reference_area=s,
        source="given",
        gust_speed=None,
        lateral_cyclic=None,
        side_force=None,
        calibration_note=f"C_D = {drag_coefficient:g} given, on {s:.4g} m^2 (hull planform)",
    )
