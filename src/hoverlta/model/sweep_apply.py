"""The variant rules: sweep parameter values set on a base :class:`Vehicle`, once for all uses.

One reason: what each sweep parameter sets in a vehicle. :func:`apply_parameters`
is the only place the rules are written; it takes one value per parameter
(floats: one variant, the vehicle ``hoverlta sweep --variant I`` analyses and
writes with ``--vehicle-file``) or arrays over a batch (a sweep chunk: the
returned vehicle's numeric fields that the parameters set are arrays, the
others stay the base's floats). Everything the vehicle file derives from these
inputs is then computed from them, per variant, by the code that does it for a
vehicle read from its file: the added masses from the hull's and fins'
geometry and the density (:func:`hoverlta.analysis.added_mass.added_masses`,
called by :func:`hoverlta.analysis.batch.vehicle_arrays`), the CB and tail
positions, the total mass; and the file's bounds are checked on it
(:func:`hoverlta.model.bounds.vehicle_bounds`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from hoverlta.model.sweep_parameters import PARAMETERS
from hoverlta.model.vehicle import AddedMassOverrides, Rotor, Tail, Vehicle

__all__ = ["apply_parameters"]

Value = float | np.ndarray
"""A parameter's value: a float (one variant) or an array ``(n,)`` over a batch [SI]."""

_SAME_NAME = {"payload": "payload_mass", "empty_mass": "empty_mass", "buoyant_force": "buoyancy",
              "Z_B": "Z_B", "X_B": "X_B", "I_xx": "I_xx", "I_yy": "I_yy", "I_zz": "I_zz",
              "I_xz": "I_xz", "density": "rho"}  # fmt: skip
"""Parameters that set one field of :class:`Vehicle` (parameter -> field)."""


def apply_parameters(vehicle: Vehicle, values: dict[str, Value]) -> Vehicle:
    """The vehicle of one variant, or of a batch of variants: ``vehicle`` with the values set.

    Rotor fields are set first (in the order of ``values``, the sweep file's),
    then the rotors are placed, ``x = x * x_scale + x_shift`` and ``y = y * y_scale``; the hull
    scale is applied last: hull and fin lengths and the tail arm times ``s``,
    the hull volume times ``s^3``, *given* added masses times ``s^3`` and added
    inertias times ``s^5`` (computed ones are computed from the scaled
    geometry); mass, inertia and buoyancy are the sweep's to set.

    Parameters
    ----------
    vehicle : Vehicle
        The variant's base vehicle.
    values : dict of str to float or numpy.ndarray
        Parameter name -> value in SI units (``vehicle`` is not included):
        floats for one variant, arrays of shape ``(n,)`` for a batch.

    Returns
    -------
    Vehicle
        With floats, a vehicle like any other; with arrays, the batch (the
        fields the parameters set are arrays, :mod:`hoverlta.model.vehicle`).
    """
    v = vehicle
    rotors = list(v.rotors)
    changes: dict = {}
    tail = v.tail
    added = v.added_mass
    for name, value in values.items():
        if name in _SAME_NAME:
            changes[_SAME_NAME[name]] = value
        elif name == "tail_arm":
            tail = replace(tail, arm=value)
        elif name == "tail_added_mass":
            tail = replace(tail, added_mass=value)
        elif name in ("M_Ax", "M_Ay", "M_Az", "I_A"):
            added = replace(added, **{name: value})
        elif name.startswith("rotor.") and name.count(".") == 1 and name not in PARAMETERS:
            rotors = [replace(r, **{name.split(".")[1]: value}) for r in rotors]
        elif name.startswith("rotor.") and name.count(".") == 2:
            _, rotor, field = name.split(".")
            j = v.rotor_names.index(rotor)
            rotors[j] = replace(rotors[j], **{field: value})
    if {"rotor.x_scale", "rotor.x_shift", "rotor.y_scale"} & values.keys():
        rotors = [_place(r, values) for r in rotors]
    if "hull_scale" in values:
        changes["hull"], tail, added = _scaled(v, tail, added, values["hull_scale"])
    return replace(v, rotors=tuple(rotors), tail=tail, added_mass=added, **changes)


def _place(r: Rotor, values: dict[str, Value]) -> Rotor:
    """A rotor moved by the placement parameters (``x * x_scale + x_shift``, ``y * y_scale``)."""
    x = r.x
    if "rotor.x_scale" in values:
        x = x * values["rotor.x_scale"]
    if "rotor.x_shift" in values:
        x = x + values["rotor.x_shift"]
    y = r.y * values["rotor.y_scale"] if "rotor.y_scale" in values else r.y
    return replace(r, x=x, y=y)


def _scaled(v: Vehicle, tail: Tail, added: AddedMassOverrides, s: Value):
    """Hull, tail and given added masses of a hull scaled by ``s`` (geometrically similar)."""
    h = v.hull
    hull = replace(h, length=h.length * s, max_diameter=h.max_diameter * s, volume=h.volume * s**3)

    def mass(m):
        return None if m is None else m * s**3

    def inertia(i):
        return None if i is None else i * s**5

    added = AddedMassOverrides(mass(added.M_Ax), mass(added.M_Ay), mass(added.M_Az),
                               inertia(added.I_A))  # fmt: skip
    fins = tail.fins
    if fins is not None:
        fins = replace(fins, root_chord=fins.root_chord * s, tip_chord=fins.tip_chord * s,
                       span=fins.span * s)  # fmt: skip
    tail = Tail(
        arm=tail.arm * s,
        added_mass=mass(tail.added_mass),
        added_inertia=None if tail.added_inertia is None else tuple(map(inertia,
                                                                         tail.added_inertia)),
        fins=fins,
    )
    return hull, tail, added
