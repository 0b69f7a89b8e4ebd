"""The physical bounds of a vehicle: one set of checks for vehicle files and sweep variants.

One reason: say where a :class:`~hoverlta.model.vehicle.Vehicle` breaks the
bounds a vehicle file must keep (docs/vehicle-file.md, "Physical bounds"). The
vehicle may be one vehicle (floats) or a batch of variants of one layout, whose
numeric fields are arrays with a leading batch dimension
(:func:`hoverlta.model.parameters.apply_parameters` with arrays): every check
is written once, with numpy, for both.

:func:`vehicle_bounds` gives the checks a vehicle or some variants of a batch
fail, as :class:`BoundCheck` records: the field path, the rule in words (a
sweep's reason for an invalid variant) and the message with the vehicle's
numbers (what reading the vehicle file says). Two kinds:

* the bounds of one field (sign, physical range), read from the field types of
  :mod:`hoverlta.model.schema` (their :class:`~hoverlta.model.fields.Limits`):
  a sweep variant needs them, a file has them checked as it is read;
* the bounds that relate fields (a hub within one hull length of the CG, the
  tail arm with fins within the half length, Archimedes, ...), which
  :func:`hoverlta.model.build.build_vehicle` checks on every file.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import cache

import numpy as np
from pydantic import BaseModel

from hoverlta.core.constants import G0
from hoverlta.model.fields import Limits, limits_of
from hoverlta.model.schema import (
    AddedMassSection,
    AtmosphereSection,
    BuoyancySection,
    FinsSection,
    HullSection,
    MassSection,
    RotorSection,
    TailSection,
)
from hoverlta.model.vehicle import Vehicle

__all__ = ["MAX_TIP_SPEED", "MIN_FILL", "ROTOR_NUMBERS", "BoundCheck", "vehicle_bounds"]

MIN_FILL = 0.1
"""Smallest hull volume accepted, as a fraction of the cylinder around the hull [-]."""

MAX_TIP_SPEED = 400.0
"""Highest rotor tip speed ``Omega R`` accepted [m/s] (Mach 1.2 at sea level)."""

ROTOR_NUMBERS = ("x", "y", "z", "diameter", "solidity", "lift_slope", "rotor_speed", "twist",
                 "figure_of_merit", "transmission_efficiency", "installed_power",
                 "profile_drag_coefficient")  # fmt: skip
"""The numeric fields of a rotor, as in :class:`~hoverlta.model.vehicle.Rotor` and the file."""


@dataclass(frozen=True)
class BoundCheck:
    """A bound that a vehicle (or some variants of a batch) breaks.

    Attributes
    ----------
    path : str
        Field path in the vehicle file, e.g. ``tail.arm`` or ``rotors[2].z``.
    rule : str
        The bound in words, without the vehicle's numbers (a sweep's reason).
    failed : numpy.ndarray of bool
        Shape ``()`` for one vehicle, ``(n,)`` (or broadcastable to it) for a batch.
    text : Callable[[int], str]
        The message with the numbers of variant ``i`` (0 for one vehicle): what
        reading the vehicle file says, the rule with the values put in.
    """

    path: str
    rule: str
    failed: np.ndarray
    text: Callable[[int], str]

    def message(self, index: int = 0) -> str:
        """The vehicle file's message for variant ``index`` of a batch (0 for one vehicle)."""
        return self.text(index)


def _at(x, i: int) -> float:
    """Variant ``i`` of a field that is a float or an array over the batch."""
    a = np.asarray(x, dtype=float).reshape(-1)
    return float(a[0] if a.size == 1 else a[i])


def _m(x: float) -> str:
    return f"{x:.4g} m"


class _Checks:
    """Collects the failing checks (a check nobody fails costs one ``np.any``)."""

    def __init__(self):
        self.items: list[BoundCheck] = []

    def add(self, path: str, template: str, failed, value=None, limit=None) -> np.ndarray:
        """Record the check if any variant fails it; returns ``failed`` as an array.

        ``template`` is the message with ``{v}`` where the value goes and ``{l}``
        where the limit goes; ``value(i)`` and ``limit(i)`` give their texts for
        variant ``i`` (with their separators). The rule is the template with
        both left out, so that the message is the rule with the numbers put in.
        """
        failed = np.asarray(failed, dtype=bool)
        if np.any(failed):
            rule = template.replace("{v}", "").replace("{l}", "")

            def text(i: int, t=template, v=value, lim=limit) -> str:
                return t.replace("{v}", v(i) if v else "").replace("{l}", lim(i) if lim else "")

            self.items.append(BoundCheck(path, rule, failed, text))
        return failed

    def add_field(self, path: str, limits: Limits, x) -> None:
        """The sign and range of one field (:class:`Limits`): its rule, its message."""
        for rule, bad in limits.outside(x):
            self.items.append(BoundCheck(path, rule, bad,
                                         lambda i, x=x: limits.problem(_at(x, i))))  # fmt: skip


# --------------------------------------------------------------------------- one field


@cache
def _limits(model: type[BaseModel], name: str) -> Limits | None:
    """The :class:`Limits` of a schema field (None: the field has no sign or bounds)."""
    info = model.model_fields[name]
    for m in info.metadata:
        if isinstance(m, Limits):
            return m
    return limits_of(info.annotation)


def _field_values(v: Vehicle) -> Iterator[tuple[str, type[BaseModel], str, object]]:
    """(path, schema section, field, value) of every numeric field a vehicle file gives."""
    yield "atmosphere.density", AtmosphereSection, "density", v.rho
    for k in ("length", "max_diameter", "volume"):
        yield f"hull.{k}", HullSection, k, getattr(v.hull, k)
    yield "mass.empty_mass", MassSection, "empty_mass", v.empty_mass
    yield "mass.payload", MassSection, "payload", v.payload_mass
    for k in ("I_xx", "I_yy", "I_zz", "I_xz"):
        yield f"mass.{k}", MassSection, k, getattr(v, k)
    yield "buoyancy.buoyant_force", BuoyancySection, "buoyant_force", v.buoyancy
    for k in ("M_Ax", "M_Ay", "M_Az", "I_A"):
        if getattr(v.added_mass, k) is not None:
            yield f"added_mass.{k}", AddedMassSection, k, getattr(v.added_mass, k)
    t = v.tail
    if t.added_mass is not None:
        yield "tail.added_mass", TailSection, "added_mass", t.added_mass
    for x in t.added_inertia or ():
        if x is not None:
            yield "tail.added_inertia", TailSection, "added_inertia", x
    if t.fins is not None:
        for k in ("root_chord", "tip_chord", "span", "factor_3d"):
            yield f"tail.fins.{k}", FinsSection, k, getattr(t.fins, k)


def _rotor_array(v: Vehicle, name: str) -> np.ndarray:
    """A rotor field of every rotor, ``(..., n_rotors)``."""
    return np.stack(np.broadcast_arrays(*(np.asarray(getattr(r, name), dtype=float)
                                          for r in v.rotors)), axis=-1)  # fmt: skip


def _field_checks(v: Vehicle, rotors: dict[str, np.ndarray], checks: _Checks) -> None:
    for path, model, name, value in _field_values(v):
        limits = _limits(model, name)
        if limits is not None:
            checks.add_field(path, limits, value)
    for name in ROTOR_NUMBERS:  # every rotor at once, then the rotors that break a rule
        limits = _limits(RotorSection, name)
        if limits is None:
            continue
        x = rotors[name]
        for rule, bad in limits.outside(x):
            for j in np.flatnonzero(np.any(bad.reshape(-1, bad.shape[-1]), axis=0)):
                checks.items.append(BoundCheck(
                    f"rotors[{j}].{name}", rule, bad[..., j],
                    lambda i, x=x[..., j], lim=limits: lim.problem(_at(x, i))))  # fmt: skip


# --------------------------------------------------------------------------- fields together


def vehicle_bounds(v: Vehicle, fields: bool = True, archimedes: bool = True) -> list[BoundCheck]:
    """The bounds that ``v`` (or some of its variants) breaks, in the order of the file.

    Parameters
    ----------
    v : Vehicle
        One vehicle, or a batch of variants: numeric fields floats or arrays of
        shape ``(n,)`` (SI units).
    fields : bool
        Also the bounds of single fields (sign and range of the file's field
        types); a vehicle file has them checked as it is read.
    archimedes : bool
        Check the buoyant force against the weight of the displaced air (a file
        that gives the buoyancy by gas volume and lift per volume has its own
        bounds on those instead).

    Returns
    -------
    list of BoundCheck
        Empty if every variant is within the bounds.
    """
    checks = _Checks()
    rotors = {k: _rotor_array(v, k) for k in ROTOR_NUMBERS}
    if fields:
        _field_checks(v, rotors, checks)
    h = v.hull
    length, half = h.length, 0.5 * np.asarray(h.length)
    cylinder = 0.25 * np.pi * np.asarray(h.max_diameter) ** 2 * length
    over = checks.add("hull.volume", "{v}exceeds the cylinder around the hull{l}; no hull "
                      "holds more", h.volume > cylinder * (1 + 1e-9),
                      lambda i: f"{_at(h.volume, i):.4g} m^3 ",
                      lambda i: f" (pi/4 D_m^2 L = {_at(cylinder, i):.4g} m^3)")  # fmt: skip
    checks.add("hull.volume", "{v}is less than a tenth of the cylinder around the hull ({l}a "
               "spheroid fills 2/3 of it)", ~over & (h.volume < MIN_FILL * cylinder),
               lambda i: f"{_at(h.volume, i):.4g} m^3 ",
               lambda i: f"{_at(cylinder, i):.4g} m^3; ")  # fmt: skip
    if archimedes:
        displaced = v.rho * G0 * np.asarray(h.volume)
        checks.add("buoyancy.buoyant_force", "{v}exceeds the weight of the air the hull "
                   "displaces, rho g V{l} (Archimedes)", v.buoyancy > displaced * (1 + 1e-9),
                   lambda i: f"{_at(v.buoyancy, i):.4g} N ",
                   lambda i: f" = {_at(displaced, i):.4g} N")  # fmt: skip

    def within(path, template, x, limit):
        checks.add(path, template, np.abs(x) > limit, lambda i: f"{_m(_at(x, i))}: ",
                   lambda i: f" ({_m(_at(limit, i))})")

    within("buoyancy.Z_B", "{v}the CB must lie within one hull length{l} of the CG", v.Z_B,
           length)
    within("buoyancy.X_B", "{v}the CG must lie within the hull's half length{l} of the CB, "
           "the hull's middle", v.X_B, half)  # fmt: skip
    t = v.tail
    if t.fins is not None:
        checks.add("tail.arm", "{v}with [tail.fins]: the arm is measured from the CB (the "
                   "hull's middle) and the fins sit on the hull at that station, so it must be "
                   "at most the half length{l}", np.abs(t.arm) > half,
                   lambda i: f"{_m(_at(t.arm, i))} ", lambda i: f" {_m(_at(half, i))}")  # fmt: skip
        for name in ("root_chord", "tip_chord", "span"):
            x = getattr(t.fins, name)
            checks.add(f"tail.fins.{name}", "{v}exceeds the hull's length{l}", x > length,
                       lambda i, x=x: f"{_m(_at(x, i))} ", lambda i: f" ({_m(_at(length, i))})")
    else:
        within("tail.arm", "{v}the tail's added-mass centre must lie within a hull length{l} "
               "of the CB", t.arm, length)  # fmt: skip
    mass = v.mass
    for name in ("I_xx", "I_yy", "I_zz"):
        radius = np.sqrt(np.asarray(getattr(v, name)) / mass)
        checks.add(f"mass.{name}", "radius of gyration sqrt(I/M){v} exceeds the hull's "
                   "length{l}", radius > length, lambda i, r=radius: f" = {_m(_at(r, i))}",
                   lambda i: f" ({_m(_at(length, i))})")  # fmt: skip
    _rotor_bounds(rotors, length, checks)
    return checks.items


def _rotor_bounds(rotors: dict[str, np.ndarray], length, checks: _Checks) -> None:
    """Hubs within one hull length of the CG, no rotor larger than the hull, tip speeds."""
    length = np.asarray(length, dtype=float)[..., None]
    tip = rotors["rotor_speed"] * rotors["diameter"] / 2
    tests = {axis: np.abs(rotors[axis]) > length for axis in ("x", "y", "z")}
    tests["diameter"] = rotors["diameter"] > length
    tests["rotor_speed"] = tip > MAX_TIP_SPEED
    failing = {k: np.any(bad, axis=tuple(range(bad.ndim - 1))) for k, bad in tests.items()}
    for j in range(tip.shape[-1]):
        def col(x, j=j):
            return x[..., j]

        for axis in ("x", "y", "z"):
            if failing[axis][j]:
                x = col(rotors[axis])
                checks.add(f"rotors[{j}].{axis}", "{v}a hub must lie within one hull "
                           "length{l} of the CG", col(tests[axis]),
                           lambda i, x=x: f"{_m(_at(x, i))}: ",
                           lambda i: f" ({_m(_at(length, i))})")  # fmt: skip
        if failing["diameter"][j]:
            d = col(rotors["diameter"])
            checks.add(f"rotors[{j}].diameter", "{v}exceeds the hull's length{l}",
                       col(tests["diameter"]), lambda i, d=d: f"{_m(_at(d, i))} ",
                       lambda i: f" ({_m(_at(length, i))})")
        if failing["rotor_speed"][j]:
            w = col(tip)
            checks.add(f"rotors[{j}].rotor_speed", f"tip speed Omega R{{v}} exceeds "
                       f"{MAX_TIP_SPEED:g} m/s (Mach 1.2; hover rotors run below 250 m/s)",
                       col(tests["rotor_speed"]), lambda i, w=w: f" = {_at(w, i):.4g} m/s")
