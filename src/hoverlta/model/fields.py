"""Pydantic field types for vehicle and sweep files: quantities with units.

Each type converts a file value to a float in SI units (through
:func:`hoverlta.model.units.to_si`) and checks its sign, so that a validation
error names the field path and the reason.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, get_args

import numpy as np
from pydantic import BeforeValidator, ConfigDict

from hoverlta.model.units import mass_or_weight_to_kg, to_si

STRICT = ConfigDict(extra="forbid", frozen=True)

_FLOAT_MAX = 1.7976931348623157e308


def shown(value: object, limit: int = 60) -> str:
    """``repr(value)`` for a message, shortened to about ``limit`` characters."""
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 10**limit:
        return f"an integer of {len(str(abs(value)))} digits"
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _readable(value: object) -> None:
    """Refuse a TOML integer no float can hold (before any float conversion)."""
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) > _FLOAT_MAX:
        raise ValueError(f"number too large: {shown(value)} exceeds the largest float (1.8e308)")


def si_value(value: object, kind: str) -> float:
    """A file value of ``kind`` in SI (:func:`hoverlta.model.units.to_si`), never an overflow.

    Raises
    ------
    ValueError
        Whatever :func:`to_si` refuses, and integers or results that do not fit
        a float.
    """
    _readable(value)
    try:
        return to_si(value, kind)
    except (OverflowError, RecursionError, MemoryError):
        raise ValueError(f"cannot read {shown(value)} as a number with a unit: too large") from None


def si_mass_or_weight(value: object, g: float) -> float:
    """A mass or a weight in kg (:func:`hoverlta.model.units.mass_or_weight_to_kg`), safely."""
    _readable(value)
    try:
        return mass_or_weight_to_kg(value, g)
    except (OverflowError, RecursionError, MemoryError):
        raise ValueError(f"cannot read {shown(value)} as a mass or a weight: too large") from None


_SI_UNIT = {"length": "m", "volume": "m^3", "mass": "kg", "force": "N", "inertia": "kg*m^2",
            "density": "kg/m^3", "angle": "deg", "angular_velocity": "rad/s", "power": "W",
            "per_angle": "1/rad", "specific_lift": "N/m^3"}  # fmt: skip


def _shown_si(x: float, kind: str) -> str:
    """An SI value for a message, angles in degrees."""
    return f"{math.degrees(x) if kind == 'angle' else x:.4g} {_SI_UNIT.get(kind, '')}".strip()


@dataclass(frozen=True)
class Limits:
    """The sign and the physical bounds of a file field, checked on its SI value.

    One rule for both uses: :meth:`check` refuses one value as the vehicle file
    does (its message), :meth:`outside` flags the values of a batch (sweep
    variants, :mod:`hoverlta.model.bounds`) with each rule's text: the message
    without ``", got <value>"``. A field type made by :func:`quantity`
    or :func:`number` carries its ``Limits`` as ``Annotated`` metadata.

    Attributes
    ----------
    kind : str
        A unit kind of :data:`hoverlta.model.units.KINDS`, or ``"number"`` (dimensionless).
    sign : {None, "positive", "nonnegative"}
    lower, upper : float or None
        Physical bounds [SI unit of ``kind``]; beyond them a value can only be wrong.
    why : str
        The reason for the bounds, for the message.
    """

    kind: str
    sign: str | None = None
    lower: float | None = None
    upper: float | None = None
    why: str = ""

    def _rules(self) -> list[tuple[str, Callable, Callable]]:
        """(rule text, test of the values that break it, the value as the message shows
        it), in the order they are checked."""
        def plain(x):
            return f"{x:g}"

        def si(x):
            return f"{x:g} (SI)"

        def shown_si(x):
            return _shown_si(x, self.kind)

        out: list[tuple[str, Callable, Callable]] = []
        if self.sign == "positive":
            out.append(("must be greater than zero", lambda x: ~(x > 0), si))
        if self.sign == "nonnegative":
            out.append(("must not be negative", lambda x: ~(x >= 0), si))
        lo, hi, because = self.lower, self.upper, f" ({self.why})" if self.why else ""
        if self.kind == "number":
            if hi is not None:
                out.append((f"must not exceed {hi:g}{because}", lambda x: x > hi, plain))
            return out
        if lo is not None:
            out.append((f"must be at least {_shown_si(lo, self.kind)}{because}",
                        lambda x: x < lo, shown_si))  # fmt: skip
        if hi is not None:
            out.append((f"must be at most {_shown_si(hi, self.kind)}{because}",
                        lambda x: x > hi, shown_si))  # fmt: skip
        return out

    def problem(self, x: float) -> str | None:
        """Why the SI value ``x`` is refused (the vehicle file's message), or None."""
        for text, broken, value in self._rules():
            if broken(np.float64(x)):
                return f"{text}, got {value(x)}"
        return None

    def check(self, x: float) -> float:
        """``x`` if it is within the limits, else ValueError with :meth:`problem`."""
        why = self.problem(x)
        if why is not None:
            raise ValueError(why)
        return x

    def outside(self, x: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """The rules a batch of SI values breaks: ``(rule, where)`` per rule, in order.

        ``where`` is a bool array of the shape of ``x``, True where ``x`` breaks
        that rule and no earlier one; rules nobody breaks are left out.
        """
        x = np.asarray(x, dtype=float)
        out, seen = [], np.zeros(x.shape, dtype=bool)
        for text, broken, _ in self._rules():
            bad = np.asarray(broken(x)) & ~seen
            if np.any(bad):
                out.append((text, bad))
                seen |= bad
        return out


def limits_of(annotation: object) -> Limits | None:
    """The :class:`Limits` of a field type (``Annotated``, or ``Annotated | None``), or None."""
    for m in getattr(annotation, "__metadata__", ()):
        if isinstance(m, Limits):
            return m
    for arg in get_args(annotation):
        found = limits_of(arg) if arg is not type(None) else None
        if found is not None:
            return found
    return None


def quantity(
    kind: str,
    sign: str | None = None,
    lower: float | None = None,
    upper: float | None = None,
    why: str = "",
):
    """An annotated float field given with a unit of ``kind``.

    Parameters
    ----------
    kind : str
        A kind of :data:`hoverlta.model.units.KINDS`.
    sign : {None, "positive", "nonnegative"}
        Constraint checked on the SI value.
    lower, upper : float, optional
        Physical bounds on the SI value [SI unit of ``kind``]; beyond them a
        value can only be wrong.
    why : str
        The reason for the bounds, for the message.

    Returns
    -------
    typing.Annotated
        ``float`` with the converter and its :class:`Limits` as metadata.
    """
    limits = Limits(kind, sign, lower, upper, why)

    def convert(value: object) -> float:
        return limits.check(si_value(value, kind))

    return Annotated[float, BeforeValidator(convert), limits]


def number(sign: str | None = None, upper: float | None = None, why: str = ""):
    """An annotated plain number (dimensionless), finite, with a sign constraint and an
    optional upper bound (``why``: its reason, for the message); its :class:`Limits` as
    metadata."""
    limits = Limits("number", sign, None, upper, why)

    def convert(value: object) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ValueError(f"expected a plain number, got {shown(value)}")
        _readable(value)
        x = float(value)
        if not math.isfinite(x):
            raise ValueError(f"value must be finite, got {value!r}")
        return limits.check(x)

    return Annotated[float, BeforeValidator(convert), limits]


def count(minimum: int = 1, maximum: int | None = None, why: str = ""):
    """An annotated integer count (no floats, no booleans), at most ``maximum``."""

    def convert(value: object) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"expected a whole number, got {shown(value)}")
        if value < minimum:
            raise ValueError(f"must be at least {minimum}, got {value}")
        if maximum is not None and value > maximum:
            because = f" ({why})" if why else ""
            raise ValueError(f"must be at most {maximum}{because}, got {shown(value)}")
        return value

    return Annotated[int, BeforeValidator(convert)]


Length = quantity("length")
PositiveLength = quantity("length", "positive")
NonNegativeLength = quantity("length", "nonnegative")
PositiveVolume = quantity("volume", "positive")
PositiveMass = quantity("mass", "positive")
NonNegativeMass = quantity("mass", "nonnegative")
PositiveForce = quantity("force", "positive")
NonNegativeForce = quantity("force", "nonnegative")
PositiveInertia = quantity("inertia", "positive")
NonNegativeInertia = quantity("inertia", "nonnegative")
Inertia = quantity("inertia")
PositiveDensity = quantity("density", "positive")
Angle = quantity("angle")
PositiveAngularVelocity = quantity("angular_velocity", "positive")
PositivePower = quantity("power", "positive")
PositivePerAngle = quantity("per_angle", "positive")

# Physical bounds: beyond them a value can only be wrong (docs/vehicle-file.md section 4)
AirDensity = quantity("density", "positive", 1e-3, 100.0,
                      "air at 50 km altitude has 1e-3 kg/m^3, the surface of Venus 65")  # fmt: skip
HullLength = quantity("length", "positive", None, 5000.0,
                      "20 times the longest airship built, 245 m")  # fmt: skip
TwistAngle = quantity("angle", None, -math.pi / 2, math.pi / 2, "a blade twist within 90 deg")
LiftSlope = quantity("per_angle", "positive", None, 10.0,
                     "thin-aerofoil theory gives 2 pi = 6.28 per radian; a slope per degree "
                     "written per radian would be 57 times too large")  # fmt: skip
RotorPower = quantity("power", "positive", None, 1e9,
                      "1 GW per rotor; the largest helicopter, the Mi-26, has 17 MW")  # fmt: skip
PositiveSpecificLift = quantity("specific_lift", "positive")
Fraction = number("positive", upper=1.0)
PositiveNumber = number("positive")
NonNegativeNumber = number("nonnegative")
ProfileDrag = number("nonnegative", upper=0.5,
                     why="a mean blade profile drag coefficient is about 0.01")  # fmt: skip
Blades = count(1, 32, "no rotor has more")
FinCount = count(0, 8, "fins of one orientation around a hull")
