"""The rotor trim points marked on the paper's Fig. 3.

:func:`trim_points` trims a vehicle with annular momentum and gives each
rotor's C_T, collective and normalised derivatives as a :class:`TrimPoint`
(rotors with equal C_T and blade share one); the bundled configurations'
points are computed once per process. SI and radians; ``docs/rotor.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from hoverlta.analysis.hover import analyze
from hoverlta.model.catalogue import bundled_names
from hoverlta.model.loader import load_vehicle
from hoverlta.model.vehicle import Vehicle

__all__ = ["TrimPoint", "trim_points"]


@dataclass(frozen=True)
class TrimPoint:
    """A rotor trim point marked on Fig. 3 (rotors of one vehicle with equal C_T share one).

    Attributes
    ----------
    configuration : str
        Vehicle name.
    rotors : tuple of str
        Names of the rotors trimmed at this C_T.
    C_T : float
        Trim thrust coefficient at the vehicle's payload [-].
    theta0 : float
        Trim collective [rad].
    twist_law : str
        The rotor's twist law.
    twist : float
        The rotor's twist [rad] (hyperbolic: wash-out positive).
    solidity, lift_slope : float
        The rotor's sigma [-] and a [1/rad] (the normalisation of this point).
    C_T_theta0 : float
        dC_T/dtheta0 with annular momentum [1/rad].
    C_T_wbar : float
        dC_T/dwbar, wbar = w_s / (Omega R), w_s positive down [-].
    payload_mass : float
        The vehicle's payload [kg].
    """

    configuration: str
    rotors: tuple[str, ...]
    C_T: float
    theta0: float
    twist_law: str
    twist: float
    solidity: float
    lift_slope: float
    C_T_theta0: float
    C_T_wbar: float
    payload_mass: float

    @property
    def normalised_theta0(self) -> float:
        """(2 / (a sigma)) dC_T/dtheta0, the ordinate of Fig. 3 [1/rad]."""
        return 2.0 * self.C_T_theta0 / (self.solidity * self.lift_slope)

    @property
    def normalised_wbar(self) -> float:
        """(2 / (a sigma)) dC_T/dwbar [-]."""
        return 2.0 * self.C_T_wbar / (self.solidity * self.lift_slope)

    def to_dict(self) -> dict:
        """JSON-ready dictionary of the fields and the normalised derivatives (SI, rad)."""
        return {
            "configuration": self.configuration,
            "rotors": list(self.rotors),
            "payload_mass": self.payload_mass,
            "C_T": self.C_T,
            "theta0": self.theta0,
            "twist_law": self.twist_law,
            "twist": self.twist,
            "solidity": self.solidity,
            "lift_slope": self.lift_slope,
            "C_T_theta0": self.C_T_theta0,
            "C_T_wbar": self.C_T_wbar,
            "normalised_theta0": self.normalised_theta0,
            "normalised_wbar": self.normalised_wbar,
        }


def trim_points(vehicle: Vehicle) -> tuple[TrimPoint, ...]:
    """The rotors' trim points of a vehicle at its payload, with annular momentum.

    The vehicle is trimmed by :func:`hoverlta.analysis.hover.analyze` with
    ``rotor_model="annular"`` (whatever its file says, so that the points sit on
    the annular curves), and the coefficients are the dimensional derivatives
    divided by rho pi R^2 (Omega R)^2 (theta0) and rho pi R^2 Omega R (w_s):
    the same numbers as ``hoverlta analyze``. Rotors with equal C_T and blade
    share a point.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    tuple of TrimPoint
        In the order of the vehicle's rotors.
    """
    a = analyze(vehicle, rotor_model="annular")
    points: list[TrimPoint] = []
    for rotor, d in zip(vehicle.rotors, a.rotor_derivatives(), strict=True):
        area = np.pi * rotor.radius**2
        tip = rotor.rotor_speed * rotor.radius
        p = TrimPoint(
            configuration=vehicle.name,
            rotors=(rotor.name,),
            C_T=d["C_T"],
            theta0=d["theta0"],
            twist_law=rotor.twist_law,
            twist=float(rotor.twist),
            solidity=float(rotor.solidity),
            lift_slope=float(rotor.lift_slope),
            C_T_theta0=d["T_theta0"] / (vehicle.rho * area * tip**2),
            C_T_wbar=d["T_w"] / (vehicle.rho * area * tip),
            payload_mass=float(vehicle.payload_mass),
        )
        for i, q in enumerate(points):
            same = (q.twist_law, q.twist, q.solidity, q.lift_slope) == (
                p.twist_law,
                p.twist,
                p.solidity,
                p.lift_slope,
            )
            if same and abs(q.C_T - p.C_T) <= 1e-9 * max(abs(q.C_T), 1e-12):
                points[i] = TrimPoint(**{**q.__dict__, "rotors": q.rotors + p.rotors})
                break
        else:
            points.append(p)
    return tuple(points)


@lru_cache(maxsize=1)
def _bundled_trim_points() -> tuple[TrimPoint, ...]:
    """The bundled vehicles' trim points (immutable inputs, so computed once per process)."""
    return tuple(p for name in bundled_names() for p in trim_points(load_vehicle(name)))


def _same_point(p: TrimPoint, q: TrimPoint) -> bool:
    """The same rotors of the same configuration at the same C_T (to 1e-12)."""
    return (
        p.configuration == q.configuration
        and p.rotors == q.rotors
        and abs(p.C_T - q.C_T) <= 1e-12
        and p.payload_mass == q.payload_mass
    )
