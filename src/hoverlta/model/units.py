"""Units at the boundary: pint parses quantities and converts them to SI once.

Every dimensional value in a vehicle file is a string with its unit
(``"324 ft"``, ``"98.8 m"``, ``"0.89e6 ft^3"``, ``"6.5 deg"``). Each field has a
*kind* that fixes its dimension and the SI unit it is converted to; below the
boundary only floats in SI units and radians exist.
"""

from __future__ import annotations

import math
from functools import lru_cache

import pint

#: kind -> (SI unit the value is converted to, example for messages)
KINDS: dict[str, tuple[str, str]] = {
    "length": ("m", "324 ft"),
    "area": ("m^2", "500 m^2"),
    "volume": ("m^3", "0.89e6 ft^3"),
    "mass": ("kg", "2000 kg"),
    "force": ("N", "58700 lbf"),
    "inertia": ("kg*m^2", "9.446e6 slug*ft^2"),
    "density": ("kg/m^3", "1.225 kg/m^3"),
    "angle": ("rad", "6.5 deg"),
    "angular_velocity": ("rad/s", "48 rad/s"),
    "power": ("W", "1250 hp"),
    "speed": ("m/s", "10 knot"),
    "per_angle": ("1/rad", "5.73 1/rad"),
    "specific_lift": ("N/m^3", "0.066 lbf/ft^3"),
}

#: Kinds whose value may be written as a bare number in the SI unit.
BARE_NUMBER_ALLOWED = {"per_angle"}


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """The one pint registry of hoverlta."""
    return pint.UnitRegistry()


class UnitError(ValueError):
    """A value's unit is missing, unknown or of the wrong dimension."""


def _parse(value: object) -> pint.Quantity:
    ureg = registry()
    if isinstance(value, bool):
        raise UnitError("expected a quantity with a unit, got a boolean")
    if isinstance(value, int | float):
        return ureg.Quantity(float(value))
    if not isinstance(value, str):
        raise UnitError(f'expected a quantity string such as "324 ft", got {value!r}')
    text = value.strip()
    if not text:
        raise UnitError("empty value")
    try:
        return ureg.Quantity(text)
    except pint.errors.UndefinedUnitError as exc:
        raise UnitError(f"unknown unit in {value!r} ({exc})") from None
    except Exception as exc:  # pint raises several parser errors
        raise UnitError(f"cannot read {value!r} as a quantity ({type(exc).__name__})") from None


_ANGLE_UNITS = ("radian", "degree", "revolution", "turn", "arcminute", "arcsecond", "grade")


def _has_angle(q: pint.Quantity) -> bool:
    """Whether the unit names an angle (rad/s, deg/s, rpm), not just 1/time (Hz)."""
    names = [name for name, _ in q.unit_items()]
    return any(a in name for name in names for a in _ANGLE_UNITS)


def to_si(value: object, kind: str) -> float:
    """Convert a quantity from a file to a float in hoverlta's SI unit.

    Parameters
    ----------
    value : str or float
        ``"324 ft"``; a bare number only for the kinds in
        :data:`BARE_NUMBER_ALLOWED`.
    kind : str
        A key of :data:`KINDS`.

    Returns
    -------
    float
        The value in the SI unit of ``kind``.

    Raises
    ------
    UnitError
        Missing, unknown or wrong unit, or a value that is not finite.
    """
    target, example = KINDS[kind]
    q = _parse(value)
    if q.unitless and kind not in BARE_NUMBER_ALLOWED:
        raise UnitError(f'missing unit: write it with its unit, e.g. "{example}"')
    if kind == "angle" and not q.unitless and not q.check("[]"):
        raise UnitError(f'wrong dimension: {value!r} is not an angle (e.g. "{example}")')
    try:
        out = float(q.to(target).magnitude)
    except pint.errors.DimensionalityError:
        noun = kind.replace("_", " ")
        raise UnitError(
            f'wrong dimension: {value!r} is not {_article(kind)} {noun} (e.g. "{example}")'
        ) from None
    if kind == "angular_velocity" and not _has_angle(q):
        raise UnitError(
            f'ambiguous unit in {value!r}: write an angle per time ("48 rad/s", "460 rpm"); '
            "Hz or 1/s would be read as rad/s"
        )
    if not math.isfinite(out):
        raise UnitError(f"value must be finite, got {value!r}")
    return out


def _article(kind: str) -> str:
    return "an" if kind[0] in "aeiou" else "a"


def mass_or_weight_to_kg(value: object, g: float) -> float:
    """A payload given as a mass (``"2000 kg"``) or a weight (``"5000 lbf"``) [kg]."""
    q = _parse(value)
    if q.unitless:
        raise UnitError('missing unit: give a mass ("2000 kg") or a weight ("5000 lbf")')
    if q.check("[mass]"):
        return to_si(value, "mass")
    if q.check("[force]"):
        return to_si(value, "force") / g
    raise UnitError(f"wrong dimension: {value!r} is neither a mass nor a weight")


def from_si(value: float, unit: str) -> float:
    """Convert an SI value (in the SI unit of its dimension) to ``unit``."""
    ureg = registry()
    q = ureg.Quantity(value, ureg.Quantity(unit).to_base_units().units)
    return float(q.to(unit).magnitude)
