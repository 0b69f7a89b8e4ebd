"""One sweep variant's vehicle: the parameter values set on a base :class:`Vehicle`.

One reason: the reference rules for applying sweep parameter values (SI
units) to a vehicle — the same rules as the sweep engine's array path in
:mod:`hoverlta.analysis.sweep` — used to build or check single variants.
"""

from __future__ import annotations

from dataclasses import replace

from hoverlta.model.sweep_parameters import PARAMETERS
from hoverlta.model.vehicle import AddedMassOverrides, Fins, Hull, Tail, Vehicle

__all__ = ["apply_parameters"]


def apply_parameters(vehicle: Vehicle, values: dict[str, float]) -> Vehicle:
    """The vehicle of one variant: ``vehicle`` with the parameter values applied.

    The same rules as the sweep engine's array path: rotor positions are set
    first, then ``x = x * x_scale + x_shift`` and ``y = y * y_scale``; the
    hull scale is applied last (to the tail arm too).

    Parameters
    ----------
    vehicle : Vehicle
        The variant's base vehicle.
    values : dict of str to float
        Parameter name -> value in SI units (``vehicle`` is not included).

    Returns
    -------
    Vehicle
    """
    v = vehicle
    rotors = list(v.rotors)
    names = v.rotor_names
    changes: dict = {}
    tail = v.tail
    added = v.added_mass
    for name, value in values.items():
        value = float(value)
        if name == "payload":
            changes["payload_mass"] = value
        elif name == "empty_mass":
            changes["empty_mass"] = value
        elif name == "buoyant_force":
            changes["buoyancy"] = value
        elif name in ("Z_B", "X_B", "I_xx", "I_yy", "I_zz", "I_xz"):
            changes[name] = value
        elif name == "density":
            changes["rho"] = value
        elif name == "tail_arm":
            tail = replace(tail, arm=value)
        elif name == "tail_added_mass":
            tail = replace(tail, added_mass=value)
        elif name in ("M_Ax", "M_Ay", "M_Az", "I_A"):
            added = replace(added, **{name: value})
        elif name.startswith("rotor.") and name.count(".") == 1 and name not in PARAMETERS:
            f = name.split(".")[1]
            rotors = [_set_rotor(r, f, value) for r in rotors]
        elif name.startswith("rotor.") and name.count(".") == 2:
            _, rname, f = name.split(".")
            j = names.index(rname)
            rotors[j] = _set_rotor(rotors[j], f, value)
    xs, xo = values.get("rotor.x_scale", 1.0), values.get("rotor.x_shift", 0.0)
    ys = values.get("rotor.y_scale", 1.0)
    if "rotor.x_scale" in values or "rotor.x_shift" in values or "rotor.y_scale" in values:
        rotors = [replace(r, x=r.x * xs + xo, y=r.y * ys) for r in rotors]
    if "hull_scale" in values:
        s = float(values["hull_scale"])
        hull = v.hull
        changes["hull"] = Hull(
            hull.length * s, hull.max_diameter * s, hull.volume * s**3, hull.shape
        )
        added = AddedMassOverrides(
            *(None if m is None else m * s**3 for m in (added.M_Ax, added.M_Ay, added.M_Az)),
            None if added.I_A is None else added.I_A * s**5,
        )
        fins = tail.fins
        if fins is not None:
            fins = Fins(
                fins.root_chord * s,
                fins.tip_chord * s,
                fins.span * s,
                fins.vertical,
                fins.horizontal,
                fins.factor_3d,
            )
        tail = Tail(
            arm=tail.arm * s,
            added_mass=None if tail.added_mass is None else tail.added_mass * s**3,
            added_inertia=None
            if tail.added_inertia is None
            else tuple(None if x is None else x * s**5 for x in tail.added_inertia),
            fins=fins,
        )
    return replace(v, rotors=tuple(rotors), tail=tail, added_mass=added, **changes)


def _set_rotor(r, f: str, value: float):
    return replace(r, **{f: value})
