"""Turn a validated vehicle file into a :class:`Vehicle`, with cross-field checks."""

from __future__ import annotations

import itertools
import math

from hoverlta.core.atmosphere import isa_density
from hoverlta.core.constants import G0
from hoverlta.model.errors import FieldProblem, VehicleError
from hoverlta.model.schema import VehicleFile
from hoverlta.model.vehicle import (
    AddedMassOverrides,
    Fins,
    Hull,
    Mixing,
    Rotor,
    Tail,
    Vehicle,
)

_AXES = {"roll": 0, "pitch": 1, "yaw": 2}


def _hull(f: VehicleFile) -> Hull:
    h = f.hull
    profile = None if h.profile is None else tuple((float(x), float(r)) for x, r in h.profile)
    return Hull(length=h.length, max_diameter=h.max_diameter, volume=h.volume, shape=h.shape,
                profile=profile)  # fmt: skip


def _tail(f: VehicleFile) -> Tail:
    t = f.tail
    inertia = None
    if t.added_inertia is not None:
        values: list[float | None] = [None, None, None]
        for axis in t.added_inertia_axes:
            values[_AXES[axis]] = t.added_inertia
        inertia = tuple(values)
    fins = None
    if t.fins is not None:
        fins = Fins(**t.fins.model_dump())
    return Tail(arm=t.arm, added_mass=t.added_mass, added_inertia=inertia, fins=fins)


def _rotors(f: VehicleFile) -> tuple[Rotor, ...]:
    out = []
    for r in f.rotors:
        data = r.model_dump()
        data["spin"] = 1 if r.spin == "ccw" else -1
        if r.twist_table is not None:
            data["twist_table"] = tuple((float(x), float(a)) for x, a in r.twist_table)
        out.append(Rotor(**data))
    return tuple(out)


def _cross_checks(f: VehicleFile, source: str | None) -> None:
    problems: list[FieldProblem] = []
    names = [r.name for r in f.rotors]
    for i, name in enumerate(names):
        if name in names[:i]:
            problems.append(FieldProblem(f"rotors[{i}].name", f"duplicate rotor name {name!r}"))
    for (_i, a), (j, b) in itertools.combinations(enumerate(f.rotors), 2):
        gap = math.hypot(a.x - b.x, a.y - b.y)
        if gap < (a.diameter + b.diameter) / 2 and abs(a.z - b.z) < (a.diameter + b.diameter) / 2:
            problems.append(
                FieldProblem(
                    f"rotors[{j}]",
                    f"rotor {b.name!r} overlaps rotor {a.name!r}: hubs {gap:.3g} m apart, "
                    f"disks need {(a.diameter + b.diameter) / 2:.3g} m",
                )
            )
    mixing_names = [m.name for m in f.mixings]
    for i, name in enumerate(mixing_names):
        if name in mixing_names[:i]:
            problems.append(FieldProblem(f"mixings[{i}].name", f"duplicate mixing name {name!r}"))
    for i, m in enumerate(f.mixings):
        for control in ("collective", "longitudinal_cyclic", "lateral_cyclic"):
            for rotor in getattr(m, control):
                if rotor not in names:
                    problems.append(
                        FieldProblem(
                            f"mixings[{i}].{control}.{rotor}",
                            f"no rotor named {rotor!r} (rotors: {', '.join(names)})",
                        )
                    )
    am = f.added_mass
    if f.hull.shape == "custom" and None in (am.M_Ax, am.M_Ay, am.M_Az, am.I_A):
        problems.append(
            FieldProblem("added_mass", "hull shape 'custom' needs M_Ax, M_Ay, M_Az and I_A")
        )
    problems += _physical_bounds(f)
    if problems:
        raise VehicleError(problems, source)


MIN_FILL = 0.1
"""Smallest hull volume accepted, as a fraction of the cylinder around the hull [-]."""

MAX_TIP_SPEED = 400.0
"""Highest rotor tip speed ``Omega R`` accepted [m/s] (Mach 1.2 at sea level)."""


def _m(x: float) -> str:
    return f"{x:.4g} m"


def _physical_bounds(f: VehicleFile) -> list[FieldProblem]:
    """Values that can only be wrong, judged against the rest of the file (SI).

    Every position lies within reach of the hull, the CB and a finned tail on
    it, rotors no larger than the hull and with subsonic-ish tips, the hull's
    volume inside its bounding cylinder, the buoyancy within Archimedes' limit
    and radii of gyration within the hull's length (docs/vehicle-file.md, section 4).
    """
    out: list[FieldProblem] = []
    h = f.hull
    length, half = h.length, 0.5 * h.length
    cylinder = 0.25 * math.pi * h.max_diameter**2 * h.length
    if h.volume > cylinder * (1 + 1e-9):
        out.append(FieldProblem("hull.volume", f"{h.volume:.4g} m^3 exceeds the cylinder around "
                                f"the hull (pi/4 D_m^2 L = {cylinder:.4g} m^3); no hull holds "
                                "more"))  # fmt: skip
    elif h.volume < MIN_FILL * cylinder:
        out.append(FieldProblem("hull.volume", f"{h.volume:.4g} m^3 is less than a tenth of the "
                                f"cylinder around the hull ({cylinder:.4g} m^3; a spheroid fills "
                                "2/3 of it)"))  # fmt: skip
    a = f.atmosphere
    rho = a.density if a.density is not None else float(isa_density(a.altitude))
    b = f.buoyancy
    if b.gas_volume is not None and b.gas_volume > h.volume * (1 + 1e-9):
        out.append(FieldProblem("buoyancy.gas_volume", f"{b.gas_volume:.4g} m^3 exceeds the "
                                f"volume of the hull holding it, {h.volume:.4g} m^3"))  # fmt: skip
    if b.lift_per_volume is not None and b.lift_per_volume > rho * G0 * (1 + 1e-9):
        out.append(FieldProblem("buoyancy.lift_per_volume", f"{b.lift_per_volume:.4g} N/m^3 "
                                f"exceeds the weight of the air per volume, rho g = "
                                f"{rho * G0:.4g} N/m^3 (what a vacuum would lift)"))  # fmt: skip
    force = b.buoyant_force if b.buoyant_force is not None else None
    if force is not None and force > rho * G0 * h.volume * (1 + 1e-9):
        out.append(FieldProblem("buoyancy.buoyant_force", f"{force:.4g} N exceeds the weight "
                                f"of the air the hull displaces, rho g V = "
                                f"{rho * G0 * h.volume:.4g} N (Archimedes)"))  # fmt: skip
    if abs(b.Z_B) > length:
        out.append(FieldProblem("buoyancy.Z_B", f"{_m(b.Z_B)}: the CB must lie within one hull "
                                f"length ({_m(length)}) of the CG"))  # fmt: skip
    if abs(b.X_B) > half:
        out.append(FieldProblem("buoyancy.X_B", f"{_m(b.X_B)}: the CG must lie within the "
                                f"hull's half length ({_m(half)}) of the CB, the hull's "
                                "middle"))  # fmt: skip
    t = f.tail
    if t.fins is not None and abs(t.arm) > half:
        out.append(FieldProblem("tail.arm", f"{_m(t.arm)} with [tail.fins]: the arm is measured "
                                f"from the CB (the hull's middle) and the fins sit on the hull at "
                                f"that station, so it must be at most the half length "
                                f"{_m(half)}"))  # fmt: skip
    elif abs(t.arm) > length:
        out.append(FieldProblem("tail.arm", f"{_m(t.arm)}: the tail's added-mass centre must "
                                f"lie within a hull length ({_m(length)}) of the CB"))  # fmt: skip
    if t.fins is not None:
        for name in ("root_chord", "tip_chord", "span"):
            if getattr(t.fins, name) > length:
                out.append(FieldProblem(f"tail.fins.{name}", f"{_m(getattr(t.fins, name))} "
                                        f"exceeds the hull's length ({_m(length)})"))  # fmt: skip
    mass = (f.mass.empty_mass if f.mass.empty_mass is not None else f.mass.empty_weight / G0)
    mass += f.mass.payload
    for name in ("I_xx", "I_yy", "I_zz"):
        radius = math.sqrt(getattr(f.mass, name) / mass)
        if radius > length:
            out.append(FieldProblem(f"mass.{name}", f"radius of gyration sqrt(I/M) = "
                                    f"{_m(radius)} exceeds the hull's length "
                                    f"({_m(length)})"))  # fmt: skip
    for i, r in enumerate(f.rotors):
        for axis in ("x", "y", "z"):
            if abs(getattr(r, axis)) > length:
                out.append(FieldProblem(f"rotors[{i}].{axis}", f"{_m(getattr(r, axis))}: a hub "
                                        f"must lie within one hull length ({_m(length)}) of the "
                                        "CG"))  # fmt: skip
        if r.diameter > length:
            out.append(FieldProblem(f"rotors[{i}].diameter", f"{_m(r.diameter)} exceeds the "
                                    f"hull's length ({_m(length)})"))  # fmt: skip
        tip = r.rotor_speed * r.diameter / 2
        if tip > MAX_TIP_SPEED:
            out.append(FieldProblem(f"rotors[{i}].rotor_speed", f"tip speed Omega R = "
                                    f"{tip:.4g} m/s exceeds {MAX_TIP_SPEED:g} m/s (Mach 1.2; "
                                    "hover rotors run below 250 m/s)"))  # fmt: skip
    return out


def build_vehicle(f: VehicleFile, source: str | None = None) -> Vehicle:
    """Build the SI :class:`Vehicle` from a validated file.

    Parameters
    ----------
    f : VehicleFile
        Validated file contents.
    source : str, optional
        File name or bundled name, for messages.

    Raises
    ------
    VehicleError
        Cross-field problems (duplicate or overlapping rotors, mixings naming
        unknown rotors, a custom hull without added masses).
    """
    _cross_checks(f, source)
    m = f.mass
    empty_mass = m.empty_mass if m.empty_mass is not None else m.empty_weight / G0
    b = f.buoyancy
    buoyancy = b.buoyant_force if b.buoyant_force is not None else b.gas_volume * b.lift_per_volume
    a = f.atmosphere
    rho = a.density if a.density is not None else float(isa_density(a.altitude))
    mixings = tuple(
        Mixing(
            name=x.name,
            description=x.description,
            collective=dict(x.collective),
            longitudinal_cyclic=dict(x.longitudinal_cyclic),
            lateral_cyclic=dict(x.lateral_cyclic),
        )
        for x in f.mixings
    )
    return Vehicle(
        name=f.vehicle.name,
        description=f.vehicle.description,
        notes=tuple(f.vehicle.notes),
        hull=_hull(f),
        empty_mass=empty_mass,
        payload_mass=m.payload,
        buoyancy=buoyancy,
        Z_B=b.Z_B,
        X_B=b.X_B,
        I_xx=m.I_xx,
        I_yy=m.I_yy,
        I_zz=m.I_zz,
        I_xz=m.I_xz,
        rho=rho,
        tail=_tail(f),
        added_mass=AddedMassOverrides(**f.added_mass.model_dump()),
        rotors=_rotors(f),
        mixings=mixings,
        rotor_model=f.vehicle.rotor_model,
        dc_convention=f.vehicle.dc_convention,
        display_units=f.vehicle.units,
        g=G0,
    )
