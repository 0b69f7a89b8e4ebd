"""The per-rotor hover-state table of ``hoverlta rotor``.

:func:`rotor_report` collects, for one analysed vehicle, each rotor's trim and
derivatives (the same numbers as ``hoverlta analyze``) with its speed, figure
of merit and transmission efficiency, as a :class:`RotorReport` (SI, radians).
"""

from __future__ import annotations

from dataclasses import dataclass

from hoverlta.analysis.hover import HoverAnalysis

__all__ = ["RotorReport", "rotor_report"]


@dataclass(frozen=True)
class RotorReport:
    """Per-rotor hover state of one vehicle, for ``hoverlta rotor`` (SI, radians).

    Attributes
    ----------
    vehicle : str
    rotor_model : str
        ``"annular"`` or ``"uniform"`` (Eq. 10).
    payload_mass : float
        [kg].
    g : float
        Gravity [m/s^2] (payload weight = payload_mass * g).
    rotors : tuple of dict
        Per rotor: the keys of
        :meth:`hoverlta.analysis.hover.HoverAnalysis.rotor_derivatives` (thrust
        [N], C_T, theta0 [rad], induced_velocity [m/s], C_Q, torque [N m],
        induced_power and shaft_power [W], T_theta0 [N/rad], T_w [N s/m],
        T_Omega [N s/rad], Q_theta0 [N m/rad], Q_w [N s], Q_Omega [N m s/rad])
        (with torque_power = torque * Omega [W] and torque_figure_of_merit [-])
        and rotor_speed [rad/s], figure_of_merit, transmission_efficiency [-].
    """

    vehicle: str
    rotor_model: str
    payload_mass: float
    g: float
    rotors: tuple[dict, ...]

    def to_dict(self) -> dict:
        """JSON-ready dictionary (SI, rad) with the payload weight [N]."""
        return {
            "vehicle": self.vehicle,
            "units": "SI; angles in radians",
            "rotor_model": self.rotor_model,
            "payload_mass": self.payload_mass,
            "payload_weight": self.payload_mass * self.g,
            "rotors": [dict(r) for r in self.rotors],
        }


def rotor_report(analysis: HoverAnalysis) -> RotorReport:
    """The per-rotor hover state of an analysed vehicle (same numbers as ``hoverlta analyze``).

    Parameters
    ----------
    analysis : HoverAnalysis
        From :func:`hoverlta.analysis.hover.analyze`.

    Returns
    -------
    RotorReport
    """
    v = analysis.vehicle
    rows = []
    for r, d in zip(v.rotors, analysis.rotor_derivatives(), strict=True):
        rows.append(
            {
                **d,
                "rotor_speed": float(r.rotor_speed),
                "figure_of_merit": float(r.figure_of_merit),
                "transmission_efficiency": float(r.transmission_efficiency),
            }
        )
    return RotorReport(
        vehicle=v.name,
        rotor_model=analysis.rotor_model,
        payload_mass=float(v.payload_mass),
        g=float(v.g),
        rotors=tuple(rows),
    )
