"""The result columns of a design sweep: names, units, kinds of quantity and meaning.

Every figure is SI with angles and controls in radians. A value that is not
defined for a variant (an infeasible variant, a mode that is not oscillatory,
a mixing the layout cannot form) is *null*, never NaN.

Each column also has a *kind* of quantity: a kind of
:data:`hoverlta.model.display.SI_UNIT` (``"length"``, ``"angle"``,
``"accel_per_angle"``, ...) or one of :data:`EXTRA_KINDS`, which tells a
reader (``hoverlta sweep-plot``) how to show it in SI or US units.
:func:`column_kind` finds the kind of a column by its name, for results
written before the kinds were stored.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

from hoverlta.core.mixing import MIXINGS
from hoverlta.model.display import SI_UNIT
from hoverlta.model.parameters import ParameterInfo, parameter_info

EXTRA_KINDS: dict[str, str] = {
    "weight": "kg",
    "per_length_time": "rad/(s m)",
    "per_time_squared": "1/s^2",
    "per_angle": "1/rad",
    "text": "",
    "flag": "",
    "index": "",
}
"""Kinds of sweep columns beyond :data:`hoverlta.model.display.SI_UNIT`, with their SI
unit: ``weight`` is a mass given as a mass or a weight (payload; shown in lbf in US
units), ``per_length_time`` the derivative M_w, ``per_time_squared`` M_theta and the
other angle stiffnesses, ``per_angle`` the lift slope; ``text``, ``flag`` and
``index`` have no unit."""

UNIT_KIND: dict[str, str] = {
    "kg": "mass",
    "N": "force",
    "N m": "moment",
    "W": "power",
    "m": "length",
    "s": "time",
    "1/s": "per_time",
    "1/s^2": "per_time_squared",
    "rad": "angle",
    "rad/s": "frequency",
    "m/s/rad": "speed_per_angle",
    "m/s^2/rad": "accel_per_angle",
    "rad/s^2/rad": "angaccel_per_angle",
    "rad/(s m)": "per_length_time",
    "kg m^2": "inertia",
    "kg/m^3": "density",
    "1/rad": "per_angle",
    "-": "dimensionless",
}
"""The kind of a figure column from its SI unit (parameters: :func:`parameter_kind`)."""

_PARAMETER_KIND = {"mass_or_weight": "weight", "number": "dimensionless", "vehicle": "text"}


@dataclass(frozen=True)
class Column:
    """One result column.

    Attributes
    ----------
    name : str
        Column name.
    unit : str
        SI unit (``"-"`` for dimensionless, ``""`` for text and flags).
    description : str
        What it is.
    dtype : str
        ``"float64"``, ``"bool"``, ``"int64"`` or ``"string"``.
    kind : str
        Kind of quantity (module docstring); by default from ``unit`` and ``dtype``.
    """

    name: str
    unit: str
    description: str
    dtype: str = "float64"
    kind: str = field(default="")

    def __post_init__(self):
        if not self.kind:
            if self.dtype == "string":
                kind = "text"
            elif self.dtype == "bool":
                kind = "flag"
            elif self.dtype == "int64":
                kind = "index"
            else:
                kind = UNIT_KIND[self.unit]
            object.__setattr__(self, "kind", kind)


def kind_unit(kind: str) -> str:
    """The SI unit of a kind (as :data:`hoverlta.model.display.SI_UNIT` writes it)."""
    return EXTRA_KINDS[kind] if kind in EXTRA_KINDS else SI_UNIT[kind]


def parameter_kind(info: ParameterInfo) -> str:
    """The column kind of a sweep parameter."""
    return _PARAMETER_KIND.get(info.kind, info.kind)


ACCEL_UNIT = {
    "u_dot": "m/s^2/rad",
    "v_dot": "m/s^2/rad",
    "w_dot": "m/s^2/rad",
    "p_dot": "rad/s^2/rad",
    "q_dot": "rad/s^2/rad",
    "r_dot": "rad/s^2/rad",
}

SENSITIVITY_RESPONSES: dict[str, tuple[str, ...]] = {
    "longitudinal_cyclic": ("u_dot", "q_dot", "r_dot"),
    "collective": ("w_dot", "p_dot", "q_dot", "r_dot"),
    "geared_collective": ("w_dot", "p_dot", "q_dot", "r_dot"),
    "differential_longitudinal_collective": ("w_dot", "p_dot", "q_dot", "r_dot"),
    "lateral_cyclic": ("v_dot", "p_dot", "r_dot"),
    "differential_lateral_collective": ("w_dot", "p_dot", "q_dot", "r_dot"),
    "differential_cyclic": ("u_dot", "v_dot", "p_dot", "q_dot", "r_dot"),
}
"""Per Table 2 mixing, the accelerations it can produce in the paper's model (the
others are exactly zero there and are not stored)."""

assert tuple(SENSITIVITY_RESPONSES) == MIXINGS

DERIVATIVES: dict[str, tuple[str, str]] = {
    "X_theta": ("m/s^2/rad", "longitudinal: u_DC' per theta"),
    "Z_w": ("1/s", "longitudinal: w_DC' per w_DC"),
    "Z_q": ("m/s/rad", "longitudinal: w_DC' per q"),
    "M_w": ("rad/(s m)", "longitudinal: q' per w_DC"),
    "M_q": ("1/s", "longitudinal: q' per q"),
    "M_theta": ("1/s^2", "longitudinal: q' per theta (-omega_theta^2)"),
    "Y_phi": ("m/s^2/rad", "lateral: v_DC' per phi"),
    "L_p": ("1/s", "lateral: p' per p"),
    "L_r": ("1/s", "lateral: p' per r"),
    "L_phi": ("1/s^2", "lateral: p' per phi (-omega_phi^2)"),
    "N_p": ("1/s", "lateral: r' per p"),
    "N_r": ("1/s", "lateral: r' per r"),
    "N_phi": ("1/s^2", "lateral: r' per phi"),
}
"""Normalised stability derivatives of the paper's Eqs. 8-9 (entries of A)."""


def _oscillation(slot: str, axis: str) -> list[Column]:
    what = f"the {slot} mode (the oscillatory pair of the {axis} model, or its two real roots)"
    return [
        Column(f"{slot}_eigenvalue_real", "1/s", f"Re of {what}; null unless oscillatory"),
        Column(f"{slot}_eigenvalue_imag", "1/s", f"Im > 0 of {what}; null unless oscillatory"),
        Column(
            f"{slot}_natural_frequency",
            "rad/s",
            f"omega_n of the quadratic factor of {what}; null if its roots differ in sign",
        ),
        Column(
            f"{slot}_damping_ratio",
            "-",
            f"zeta of the quadratic factor of {what} (> 1: overdamped); null like omega_n",
        ),
        Column(f"{slot}_period", "s", f"2 pi / Im of {what}; null unless oscillatory"),
    ]


def _aperiodic(slot: str, axis: str) -> list[Column]:
    what = f"the {slot} mode (the real root of the {axis} model with most {slot} participation)"
    return [
        Column(f"{slot}_eigenvalue", "1/s", f"eigenvalue of {what}"),
        Column(
            f"{slot}_time_constant",
            "s",
            f"-1 / eigenvalue of {what} (negative: divergence); null at the origin",
        ),
    ]


def result_columns(n_rotors: int) -> list[Column]:
    """The figure columns of a sweep whose vehicles have up to ``n_rotors`` rotors."""
    cols = [
        Column("mass", "kg", "total mass with payload M"),
        Column("rotor_load", "N", "thrust the rotors carry, M g - F_B"),
        Column("beta", "-", "buoyancy ratio F_B / (M g)"),
        Column("X_DC", "m", "longitudinal dynamic center aft of the CG"),
        Column("Z_DC", "m", "longitudinal dynamic center above the CG"),
        Column("X_DC_lateral", "m", "lateral dynamic center aft of the CG (X*_DC)"),
        Column("Z_DC_lateral", "m", "lateral dynamic center above the CG (Z*_DC)"),
        Column("omega_theta", "rad/s", "undamped pitch frequency; null if statically unstable"),
        Column("omega_phi", "rad/s", "undamped roll frequency; null if statically unstable"),
        Column("Z_IC", "m", "longitudinal instant center above its DC (closed form)"),
        Column("Z_IC_lateral", "m", "lateral instant center above its DC (closed form)"),
    ]
    cols += [Column(k, u, d) for k, (u, d) in DERIVATIVES.items()]
    cols += _oscillation("pitch", "longitudinal") + _aperiodic("heave", "longitudinal")
    cols += _oscillation("roll", "lateral") + _aperiodic("yaw", "lateral")
    cols += [
        Column(
            "lon_max_real",
            "1/s",
            "largest real part of the longitudinal eigenvalues (surge integrator left out)",
        ),
        Column(
            "lat_max_real",
            "1/s",
            "largest real part of the lateral eigenvalues (sway integrator left out)",
        ),
        Column(
            "lon_modes",
            "",
            "names of the longitudinal modes as hoverlta analyze gives them",
            "string",
        ),
        Column(
            "lat_modes", "", "names of the lateral modes as hoverlta analyze gives them", "string"
        ),
    ]
    for mixing, responses in SENSITIVITY_RESPONSES.items():
        for r in responses:
            cols.append(
                Column(
                    f"{mixing}_{r}",
                    ACCEL_UNIT[r],
                    f"initial {r} per unit {mixing.replace('_', ' ')} (Table 2); "
                    "null if the layout cannot form the mixing",
                )
            )
    for i in range(1, n_rotors + 1):
        cols += [
            Column(f"rotor{i}_thrust", "N", f"trim thrust of rotor {i} (file order)"),
            Column(f"rotor{i}_collective", "rad", f"trim collective of rotor {i}"),
            Column(f"rotor{i}_C_T", "-", f"thrust coefficient of rotor {i}"),
            Column(f"rotor{i}_shaft_power", "W", f"installed power drawn by rotor {i}"),
        ]
    cols += [
        Column("shaft_power", "W", "total installed power drawn in hover"),
        Column("yaw_torque", "N m", "unbalanced rotor torque reaction sum spin Q (nose right +)"),
        Column("max_thrust_untrimmed", "N", "sum of the rotors' maximum thrusts (Table 1)"),
        Column(
            "max_thrust_trimmed",
            "N",
            "maximum total thrust with zero moment about the CG, shared power (Table 1)",
        ),
        Column(
            "max_thrust_trimmed_independent",
            "N",
            "maximum total thrust with zero moment about the CG, independent engines",
        ),
        Column("thrust_margin", "N", "max_thrust_trimmed - rotor_load (heave control margin)"),
    ]
    return cols


IDENTITY = [
    Column("variant", "", "variant index in the sweep (0-based)", "int64"),
]
STATUS = [
    Column("feasible", "", "the variant can be trimmed in hover and is physically valid", "bool"),
    Column("reason", "", "why the variant is infeasible (null if feasible)", "string"),
]


@lru_cache(maxsize=1)
def _figure_kinds() -> dict[str, str]:
    return {c.name: c.kind for c in IDENTITY + STATUS + result_columns(1)}


_ROTOR_COLUMN = re.compile(r"^rotor\d+_")


def column_kind(name: str) -> str | None:
    """The kind of a result column from its name alone (None if it is not a sweep column).

    For results without stored kinds (written by an older hoverlta, or a CSV
    without its ``.units.json``): parameters by :func:`parameter_kind`
    (``rotor.<name>.x`` included), figures and ``rotor<i>_*`` by their column.
    """
    if name == "vehicle":
        return "text"
    info = parameter_info(name)
    if info is not None:
        return parameter_kind(info)
    return _figure_kinds().get(_ROTOR_COLUMN.sub("rotor1_", name))


USER_MIXING_PREFIX = "mixing."


def user_mixing_column(mixing: str, acceleration: str) -> str:
    """Column of a vehicle-file mixing's response: ``"mixing.<name>.<acceleration>"``."""
    return f"{USER_MIXING_PREFIX}{mixing}.{acceleration}"


def user_mixing_columns(names: list[str]) -> list[Column]:
    """Columns of the vehicle files' own mixings: every initial acceleration per unit.

    Parameters
    ----------
    names : list of str
        Mixing names (the union over a sweep's base vehicles, in first-seen order).

    Returns
    -------
    list of Column
        ``mixing.<name>.u_dot`` .. ``r_dot``; null for variants whose base
        vehicle has no mixing of that name.
    """
    return [
        Column(user_mixing_column(name, r), ACCEL_UNIT[r],
               f"initial {r} per unit of the vehicle file's mixing {name!r}; null where the "
               "base vehicle has no such mixing")
        for name in names
        for r in ("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot")
    ]  # fmt: skip
