"""The sweep parameter registry: every name a sweep file may vary, with its unit and range.

One reason: say what a sweep parameter *is* (unit kind, allowed sign, SI unit,
description). :data:`PARAMETERS` holds the vehicle-level parameters,
:data:`ROTOR_FIELDS` the rotor fields (``rotor.<field>`` for every rotor,
``rotor.<rotor name>.<field>`` for one) and :func:`parameter_info` resolves a
name. Parsing the file is in :mod:`hoverlta.model.sweep_parse`, applying the
values to a vehicle in :mod:`hoverlta.model.sweep_apply`.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["PARAMETERS", "ROTOR_FIELDS", "ParameterInfo", "parameter_info"]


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
