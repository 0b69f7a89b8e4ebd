"""The named vehicle parameters a sweep varies: what each is, and what it sets in a vehicle.

Two halves of one concept, a parameter name:

- What a parameter *is* (unit kind, allowed sign, SI unit, description):
  :data:`PARAMETERS` holds the vehicle-level parameters, :data:`ROTOR_FIELDS`
  the rotor fields (``rotor.<field>`` for every rotor, ``rotor.<rotor
  name>.<field>`` for one) and :func:`parameter_info` resolves a name.
- What it sets in a base :class:`~hoverlta.model.vehicle.Vehicle` (the variant
  rules, written once for all uses): :func:`apply_parameters` takes one value
  per parameter (floats: one variant, the vehicle ``hoverlta sweep --variant
  I`` analyses and writes with ``--vehicle-file``) or arrays over a batch (a
  sweep chunk: the returned vehicle's numeric fields that the parameters set
  are arrays, the others stay the base's floats). Everything the vehicle file
  derives from these inputs is then computed from them, per variant, by the
  code that does it for a vehicle read from its file: the added masses from
  the hull's and fins' geometry and the density
  (:func:`hoverlta.analysis.added_mass.added_masses`, called by
  :func:`hoverlta.analysis.batch.vehicle_arrays`), the CB and tail positions,
  the total mass; and the file's bounds are checked on it
  (:func:`hoverlta.model.bounds.vehicle_bounds`).

Reading a sweep file is in :mod:`hoverlta.sweeps.parse`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from hoverlta.model.vehicle import AddedMassOverrides, Rotor, Tail, Vehicle

__all__ = ["PARAMETERS", "ROTOR_FIELDS", "ParameterInfo", "apply_parameters", "parameter_info"]


@dataclass(frozen=True)
class ParameterInfo:
    """What a sweep parameter is.

    Attributes
    ----------
    kind : str
        A unit kind of :data:`hoverlta.model.units.KINDS`, ``"number"``
        (dimensionless), ``"mass_or_weight"`` or ``"vehicle"`` (names).
    sign : str or None
        ``"positive"``, ``"nonnegative"`` or ``"fraction"`` (0 < x <= 1): the
        allowed range; random draws outside it make an invalid variant.
    unit : str
        SI unit of the column [-].
    description : str
    """

    kind: str
    sign: str | None
    unit: str
    description: str


PARAMETERS: dict[str, ParameterInfo] = {
    "vehicle": ParameterInfo("vehicle", None, "", "base vehicle: bundled name or path (list only)"),
    "payload": ParameterInfo("mass_or_weight", "nonnegative", "kg", "payload at the CG"),
    "empty_mass": ParameterInfo("mass_or_weight", "positive", "kg", "mass without payload"),
    "buoyant_force": ParameterInfo("force", "nonnegative", "N", "buoyant force F_B"),
    "Z_B": ParameterInfo("length", None, "m", "CB above the CG"),
    "X_B": ParameterInfo("length", None, "m", "CB aft of the CG"),
    "tail_arm": ParameterInfo("length", None, "m", "tail added-mass centre aft of the CB (l_T)"),
    "I_xx": ParameterInfo("inertia", "positive", "kg m^2", "rigid-body roll inertia"),
    "I_yy": ParameterInfo("inertia", "positive", "kg m^2", "rigid-body pitch inertia"),
    "I_zz": ParameterInfo("inertia", "positive", "kg m^2", "rigid-body yaw inertia"),
    "I_xz": ParameterInfo("inertia", None, "kg m^2", "rigid-body product of inertia"),
    "density": ParameterInfo("density", "positive", "kg/m^3", "air density"),
    "hull_scale": ParameterInfo(
        "number",
        "positive",
        "-",
        "geometric scale of hull and tail: lengths x s, added masses x s^3, added inertias x s^5",
    ),
    "M_Ax": ParameterInfo("mass", "nonnegative", "kg", "hull added mass along x (given)"),
    "M_Ay": ParameterInfo("mass", "nonnegative", "kg", "hull added mass along y (given)"),
    "M_Az": ParameterInfo("mass", "nonnegative", "kg", "hull added mass along z (given)"),
    "I_A": ParameterInfo("inertia", "nonnegative", "kg m^2", "hull added inertia (given)"),
    "tail_added_mass": ParameterInfo("mass", "nonnegative", "kg", "tail added mass M_AT"),
    "rotor.x_shift": ParameterInfo("length", None, "m", "added to every rotor's x (fore-aft)"),
    "rotor.x_scale": ParameterInfo("number", "positive", "-", "factor on every rotor's x"),
    "rotor.y_scale": ParameterInfo("number", "positive", "-", "factor on every rotor's y"),
}
"""Vehicle-level sweep parameters. Rotor fields: see :data:`ROTOR_FIELDS`."""

ROTOR_FIELDS: dict[str, ParameterInfo] = {
    "x": ParameterInfo("length", None, "m", "hub x, forward of the CG"),
    "y": ParameterInfo("length", None, "m", "hub y, right of the CG"),
    "z": ParameterInfo("length", None, "m", "hub z, below the CG (rotor height)"),
    "diameter": ParameterInfo("length", "positive", "m", "rotor diameter"),
    "rotor_speed": ParameterInfo("angular_velocity", "positive", "rad/s", "rotor speed Omega"),
    "solidity": ParameterInfo("number", "fraction", "-", "solidity sigma"),
    "lift_slope": ParameterInfo("per_angle", "positive", "1/rad", "blade lift-curve slope a"),
    "twist": ParameterInfo("angle", None, "rad", "blade twist (the vehicle's twist law)"),
    "installed_power": ParameterInfo("power", "nonnegative", "W", "installed power per rotor"),
    "figure_of_merit": ParameterInfo("number", "fraction", "-", "hover figure of merit"),
    "transmission_efficiency": ParameterInfo("number", "fraction", "-", "transmission efficiency"),
    "profile_drag_coefficient": ParameterInfo("number", "nonnegative", "-", "blade Cd0"),
}
"""Rotor fields: ``rotor.<field>`` sets every rotor, ``rotor.<rotor name>.<field>`` one
(x and y only per rotor; use ``rotor.x_shift``, ``rotor.x_scale``, ``rotor.y_scale``
to move all rotors)."""


def parameter_info(name: str) -> ParameterInfo | None:
    """The :class:`ParameterInfo` of a parameter name, or None if unknown.

    Parameters
    ----------
    name : str
        A key of :data:`PARAMETERS`, ``rotor.<field>`` (not ``x`` or ``y``)
        or ``rotor.<rotor name>.<field>`` with a field of :data:`ROTOR_FIELDS`.

    Returns
    -------
    ParameterInfo or None
        None for an unknown name (the rotor name of ``rotor.<name>.<field>``
        is not checked here).
    """
    if name in PARAMETERS:
        return PARAMETERS[name]
    parts = name.split(".")
    if len(parts) == 2 and parts[0] == "rotor" and parts[1] in ROTOR_FIELDS:
        return None if parts[1] in ("x", "y") else ROTOR_FIELDS[parts[1]]
    if len(parts) == 3 and parts[0] == "rotor" and parts[2] in ROTOR_FIELDS:
        return ROTOR_FIELDS[parts[2]]
    return None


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
