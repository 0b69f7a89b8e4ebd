"""Turn a validated vehicle file into a :class:`Vehicle`, with cross-field checks."""

from __future__ import annotations

import itertools
import math

from hoverlta.core.atmosphere import isa_density
from hoverlta.core.constants import G0
from hoverlta.model.bounds import vehicle_bounds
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


def _cross_checks(f: VehicleFile, v: Vehicle, source: str | None) -> None:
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
    no_profile = f.hull.shape == "custom" and f.hull.profile is None
    if no_profile and None in (am.M_Ax, am.M_Ay, am.M_Az, am.I_A):
        problems.append(
            FieldProblem("added_mass", "hull shape 'custom' without a 'profile' needs M_Ax, "
                         "M_Ay, M_Az and I_A (with hull.profile they are computed)")
        )  # fmt: skip
    problems += _gas_bounds(f, v)
    # the bounds that relate fields, as every sweep variant is checked (hoverlta.model.bounds)
    by_gas = f.buoyancy.buoyant_force is None
    problems += [FieldProblem(c.path, c.message()) for c in
                 vehicle_bounds(v, fields=False, archimedes=not by_gas)]  # fmt: skip
    if problems:
        raise VehicleError(problems, source)


def _gas_bounds(f: VehicleFile, v: Vehicle) -> list[FieldProblem]:
    """Bounds on the buoyancy given by gas volume and lift per volume (file fields only)."""
    out: list[FieldProblem] = []
    b, volume, rho = f.buoyancy, v.hull.volume, v.rho
    if b.gas_volume is not None and b.gas_volume > volume * (1 + 1e-9):
        out.append(FieldProblem("buoyancy.gas_volume", f"{b.gas_volume:.4g} m^3 exceeds the "
                                f"volume of the hull holding it, {volume:.4g} m^3"))  # fmt: skip
    if b.lift_per_volume is not None and b.lift_per_volume > rho * G0 * (1 + 1e-9):
        out.append(FieldProblem("buoyancy.lift_per_volume", f"{b.lift_per_volume:.4g} N/m^3 "
                                f"exceeds the weight of the air per volume, rho g = "
                                f"{rho * G0:.4g} N/m^3 (what a vacuum would lift)"))  # fmt: skip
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
        unknown rotors, a custom hull with neither profile nor added masses).
    """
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
    vehicle = Vehicle(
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
    _cross_checks(f, vehicle, source)
    return vehicle
