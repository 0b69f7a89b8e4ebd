"""Display units for tables: SI or US customary, per kind of quantity.

JSON output is always SI with angles in radians; tables convert to the user's
choice (``--units si|us``) with :func:`hoverlta.model.units.from_si` (hoverlta's
unit table, made from pint; pint itself is not imported). Angles and angular
accelerations are shown in degrees in both systems, as engineers read them.
"""

from __future__ import annotations

from hoverlta.model.units import from_si

#: kind -> SI unit of the stored value
SI_UNIT = {
    "length": "m",
    "area": "m^2",
    "volume": "m^3",
    "mass": "kg",
    "force": "N",
    "moment": "N*m",
    "inertia": "kg*m^2",
    "density": "kg/m^3",
    "angle": "rad",
    "angular_velocity": "rad/s",
    "frequency": "rad/s",
    "time": "s",
    "speed": "m/s",
    "acceleration": "m/s^2",
    "angular_acceleration": "rad/s^2",
    "power": "W",
    "stiffness_angular": "N*m/rad",
    "force_per_angle": "N/rad",
    "moment_per_angle": "N*m/rad",
    "force_per_speed": "N*s/m",
    "moment_per_speed": "N*s",
    "force_per_rate": "N*s/rad",
    "moment_per_rate": "N*m*s/rad",
    "accel_per_angle": "m/s^2/rad",
    "angaccel_per_angle": "1/s^2",
    "speed_per_angle": "m/s/rad",
    "per_time": "1/s",
    "speed_per_time": "m/s",
    "mass_length": "kg*m",
    "dimensionless": "",
    "count": "",
}

DISPLAY = {
    "si": {
        "angle": "deg",
        "angular_acceleration": "deg/s^2",
        "accel_per_angle": "m/s^2/deg",
        "angaccel_per_angle": "deg/s^2/deg",
        "speed_per_angle": "m/s/deg",
        "force_per_angle": "N/deg",
        "moment_per_angle": "N*m/deg",
        "power": "kW",
    },
    "us": {
        "length": "ft",
        "area": "ft^2",
        "volume": "ft^3",
        "mass": "slug",
        "force": "lbf",
        "moment": "lbf*ft",
        "mass_length": "slug*ft",
        "inertia": "slug*ft^2",
        "density": "slug/ft^3",
        "angle": "deg",
        "speed": "ft/s",
        "acceleration": "ft/s^2",
        "angular_acceleration": "deg/s^2",
        "power": "hp",
        "stiffness_angular": "lbf*ft/rad",
        "force_per_angle": "lbf/deg",
        "moment_per_angle": "lbf*ft/deg",
        "force_per_speed": "lbf*s/ft",
        "moment_per_speed": "lbf*s",
        "force_per_rate": "lbf*s/rad",
        "moment_per_rate": "lbf*ft*s/rad",
        "accel_per_angle": "ft/s^2/deg",
        "angaccel_per_angle": "deg/s^2/deg",
        "speed_per_angle": "ft/s/deg",
        "speed_per_time": "ft/s",
    },
}

UNIT_SYSTEMS = tuple(DISPLAY)


def display_unit(kind: str, system: str) -> str:
    """The unit a quantity of ``kind`` is shown in (``""`` if dimensionless)."""
    return DISPLAY[system].get(kind, SI_UNIT[kind])


def to_display(value: float, kind: str, system: str) -> tuple[float, str]:
    """Convert an SI value to the display unit of ``system``.

    Parameters
    ----------
    value : float
        Value in the SI unit of ``kind`` (see :data:`SI_UNIT`).
    kind : str
        Kind of quantity.
    system : {"si", "us"}
        Unit system.

    Returns
    -------
    tuple of (float, str)
        The converted value and its unit.
    """
    unit = display_unit(kind, system)
    if not unit or unit == SI_UNIT[kind]:
        return float(value), unit
    return from_si(float(value), unit), unit


def derivative_display(name: str, value: float, system: str) -> tuple[float, str]:
    """A normalised stability derivative (``Z_w``, ``M_q``, ``X_theta``) in display units.

    The derivatives of the paper's Eqs. 8-9 are accelerations per state: force
    rows (X, Y, Z) per attitude angle are accelerations per radian, per rate
    speeds per radian, per velocity 1/s; moment rows (L, M, N) per velocity are
    rad/(s length), per rate 1/s, per angle 1/s^2.

    Parameters
    ----------
    name : str
        ``"<row>_<state>"`` with row in X, Y, Z, L, M, N and state in u, v, w,
        p, q, r, theta, phi.
    value : float
        SI value [m/s^2/rad, m/s/rad, 1/s, rad/(s m), 1/s^2].
    system : {"si", "us"}

    Returns
    -------
    tuple of (float, str)
        Value and unit in ``system``.
    """
    row, state = name[0], name.split("_", 1)[1]
    if state in ("theta", "phi") and row in "XYZ":
        val, unit = to_display(value, "acceleration", system)
        return val, unit + "/rad"
    if state in ("theta", "phi"):
        return value, "1/s^2"
    if row in "XYZ" and state in ("p", "q", "r"):
        val, unit = to_display(value, "speed", system)
        return val, unit + "/rad"
    if row in "LMN" and state in ("u", "v", "w"):
        per_length = 1.0 / to_display(1.0, "length", system)[0]  # [1/m] -> [1/ft]
        return value * per_length, f"rad/(s {display_unit('length', system)})"
    return value, "1/s"
