"""The explorer's controls: what a page's query string sets, and the vehicle it makes.

One reason: turn the page's state -- a query string of control names and values
with their units (``payload=5000 lbf``, ``rotor.tail.z=12 ft``) -- into the edited
vehicle, validated as a vehicle file is. The edits are the sweep parameters of
:mod:`hoverlta.model.parameters`, applied by the sweep's variant rules
(:func:`hoverlta.model.parameters.apply_parameters`); the rotor model and the
DC convention are the vehicle's options, as ``--rotor-model`` and ``--dc`` set
them. The edited vehicle is written as a vehicle file
(:func:`hoverlta.model.writer.vehicle_to_toml`) and read back by the vehicle
file reader (:func:`hoverlta.model.loader.read_vehicle_text`), so that the page
refuses exactly what ``hoverlta analyze edited.toml`` refuses, with the field
path, and the download is the vehicle the page shows.

Order of the edits: the all-rotor values (``rotor.z``, ``rotor.diameter``,
``rotor.twist``) first, then each rotor's own, then the group placement
``x = x * x_scale + x_shift``, ``y = y * y_scale`` (on the rotors' positions after
their own edits).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field

from hoverlta.core.constants import G0
from hoverlta.model.errors import FieldProblem, InputError, VehicleError
from hoverlta.model.feasibility import check_trimmable
from hoverlta.model.loader import read_vehicle_text
from hoverlta.model.parameters import apply_parameters, parameter_info
from hoverlta.model.units import UnitError, mass_or_weight_to_kg, read_quantity, to_si
from hoverlta.model.vehicle import ROTOR_MODELS, Vehicle
from hoverlta.model.writer import vehicle_to_toml

__all__ = [
    "CHOICES",
    "Control",
    "ExploreState",
    "ResponseSettings",
    "controls_of_path",
    "edited_vehicle",
    "parse_state",
    "vehicle_controls",
]

DC_CONVENTIONS = ("consistent", "paper")
RESPONSE_MODELS = ("paper", "coupled")
UNIT_SYSTEMS = ("si", "us")

#: choice controls -> their allowed values
CHOICES: dict[str, tuple[str, ...]] = {
    "rotor_model": ROTOR_MODELS,
    "dc": DC_CONVENTIONS,
    "model": RESPONSE_MODELS,
    "units": UNIT_SYSTEMS,
}

#: the query keys that are not vehicle edits
SETTINGS = ("vehicle", "units", "mixing", "amplitude", "duration", "model")

ROTOR_EDIT_FIELDS = ("x", "y", "z", "diameter", "twist")
"""The rotor fields the page edits per rotor (``rotor.<name>.<field>``)."""

GROUP_SET = ("rotor.z", "rotor.diameter", "rotor.twist")
"""All-rotor values: every rotor gets the value."""

GROUP_PLACE = ("rotor.x_shift", "rotor.x_scale", "rotor.y_scale")
"""The group placement of the rotors (after their own edits)."""

_SCALARS = {"payload": "mass.payload", "Z_B": "buoyancy.Z_B", "X_B": "buoyancy.X_B",
            "tail_arm": "tail.arm"}  # fmt: skip
"""Vehicle-level controls (sweep parameter names) -> their vehicle-file field."""

_ROTOR_PATH = re.compile(r"^rotors\[(\d+)\]\.(\w+)$")
_ROTOR_NAME_PATH = re.compile(r"^rotors\[(\d+)\]$")

_MAX_KEYS = 400
"""Most query keys read (a vehicle of 60 rotors with every field edited) [-]."""


@dataclass(frozen=True)
class Control:
    """One control of the page.

    Attributes
    ----------
    key : str
        Query-string name: a sweep parameter (``payload``, ``rotor.x_shift``,
        ``rotor.<rotor>.z``) or an option (``rotor_model``, ``dc``).
    label : str
        Shown beside the field.
    kind : str
        ``"mass_or_weight"``, ``"number"`` (dimensionless), ``"choice"`` or a unit
        kind of :data:`hoverlta.model.units.KINDS` (``"length"``, ``"angle"``, ...).
    group : str
        ``"mass"``, ``"rotors"`` (all rotors), ``"rotor"`` (one rotor), ``"model"``
        or ``"response"``.
    description : str
        What it sets (a tooltip).
    rotor : str or None
        The rotor of a per-rotor control.
    field : str or None
        The rotor field of a rotor control (``x``, ``diameter``, ...).
    choices : tuple of str
        Allowed values of a choice control.
    """

    key: str
    label: str
    kind: str
    group: str
    description: str = ""
    rotor: str | None = None
    field: str | None = None
    choices: tuple[str, ...] = ()


_LABELS = {"x": "x (fwd of CG)", "y": "y (right of CG)", "z": "z (below CG)",
           "diameter": "diameter", "twist": "twist"}  # fmt: skip


def vehicle_controls(v: Vehicle) -> list[Control]:
    """Every control of the page for vehicle ``v``, in page order.

    Parameters
    ----------
    v : Vehicle
        The base vehicle (its rotor names make the per-rotor controls).

    Returns
    -------
    list of Control
    """
    out = [
        Control("payload", "payload", "mass_or_weight", "mass", "payload at the CG"),
        Control("Z_B", "CB height Z_B", "length", "mass", "CB above the CG"),
        Control("X_B", "CB offset X_B", "length", "mass", "CB aft of the CG"),
        Control("tail_arm", "tail arm l_T", "length", "mass",
                "tail added-mass centre aft of the CB"),
        Control("rotor.x_shift", "x shift (all)", "length", "rotors",
                "added to every rotor's x (after each rotor's own x)"),
        Control("rotor.x_scale", "x scale (all)", "number", "rotors",
                "factor on every rotor's x (before the shift)"),
        Control("rotor.y_scale", "y scale (all)", "number", "rotors",
                "factor on every rotor's y (lateral spacing)"),
        Control("rotor.z", "height z (all)", "length", "rotors",
                "every rotor's hub z below the CG"),
        Control("rotor.diameter", "diameter (all)", "length", "rotors",
                "every rotor's diameter"),
        Control("rotor.twist", "twist (all)", "angle", "rotors", "every rotor's blade twist"),
    ]  # fmt: skip
    for r in v.rotors:
        for f in ROTOR_EDIT_FIELDS:
            info = parameter_info(f"rotor.{r.name}.{f}")
            out.append(Control(f"rotor.{r.name}.{f}", _LABELS[f], info.kind, "rotor",
                               info.description, rotor=r.name, field=f))  # fmt: skip
    out += [
        Control("rotor_model", "rotor model", "choice", "model",
                "annular (valid at every thrust) or uniform inflow (Eq. 10)",
                choices=ROTOR_MODELS),
        Control("dc", "DC convention", "choice", "model",
                "consistent (loaded vehicle) or paper (empty vehicle)", choices=DC_CONVENTIONS),
    ]  # fmt: skip
    return out


@dataclass(frozen=True)
class ResponseSettings:
    """The step response the page shows.

    Attributes
    ----------
    mixing : str or None
        A mixing or per-rotor input name; None: the first the vehicle can form.
    amplitude : float
        Step size [rad].
    duration : float
        Length [s].
    model : str
        ``"paper"`` or ``"coupled"``.
    """

    mixing: str | None = None
    amplitude: float = 0.017453292519943295
    duration: float = 300.0
    model: str = "paper"


@dataclass(frozen=True)
class ExploreState:
    """The page's state read from its query string.

    Attributes
    ----------
    vehicle : str
        A bundled name or a key of :class:`hoverlta.explore.store.VehicleStore`.
    edits : dict of str to float
        Control key -> SI value (sweep parameters) [SI].
    options : dict of str to str
        ``rotor_model``, ``dc`` when given.
    texts : dict of str to str
        Control key -> the value as written (for the page's fields).
    units : str or None
        Display units, None: the vehicle's.
    response : ResponseSettings
    """

    vehicle: str
    edits: dict[str, float] = field(default_factory=dict)
    options: dict[str, str] = field(default_factory=dict)
    texts: dict[str, str] = field(default_factory=dict)
    units: str | None = None
    response: ResponseSettings = ResponseSettings()


def _si(text: str, kind: str) -> float:
    """A control's value in SI (raises UnitError with the reason)."""
    if kind == "mass_or_weight":
        return mass_or_weight_to_kg(text, G0)
    if kind == "number":
        q = read_quantity(text)
        if q.has_unit:
            raise UnitError(f"{text!r}: a plain number without a unit, e.g. \"1.2\"")
        return q.si()
    return to_si(text, kind)


def parse_state(query: Mapping[str, str], base: Vehicle, vehicle: str) -> ExploreState:
    """Read the page's state from its query string, refusing unknown names and bad values.

    Parameters
    ----------
    query : mapping of str to str
        Query parameters (the last value of a repeated name); empty values are
        ignored (the control at its default).
    base : Vehicle
        The vehicle the edits apply to.
    vehicle : str
        Its name or store key, as in the query.

    Returns
    -------
    ExploreState

    Raises
    ------
    InputError
        Every unknown name and unreadable value, each with the control's key as
        its path.
    """
    controls = {c.key: c for c in vehicle_controls(base)}
    probs: list[FieldProblem] = []
    edits: dict[str, float] = {}
    options: dict[str, str] = {}
    texts: dict[str, str] = {}
    response: dict[str, object] = {}
    units = None
    if len(query) > _MAX_KEYS:
        raise InputError([FieldProblem("", f"{len(query)} query parameters; at most "
                                           f"{_MAX_KEYS}")], vehicle)  # fmt: skip
    for key, value in query.items():
        value = value.strip()
        if key == "vehicle" or not value:
            continue
        if key in CHOICES and value not in CHOICES[key]:
            probs.append(FieldProblem(key, f"must be one of {', '.join(CHOICES[key])}, got "
                                           f"{value[:40]!r}"))  # fmt: skip
            continue
        try:
            if key == "units":
                units = value
            elif key == "model":
                response["model"] = value
            elif key == "mixing":
                response["mixing"] = value[:100]
            elif key == "amplitude":
                response["amplitude"] = to_si(value, "angle")
            elif key == "duration":
                response["duration"] = _duration(value)
            elif key in ("rotor_model", "dc"):
                options[key] = value
                texts[key] = value
            elif key in controls:
                c = controls[key]
                edits[key] = _si(value, c.kind)
                texts[key] = value
            else:
                probs.append(FieldProblem(key[:60], _unknown(key, base)))
        except UnitError as exc:
            probs.append(FieldProblem(key, str(exc)))
        except ValueError as exc:
            probs.append(FieldProblem(key, str(exc)))
    if probs:
        raise InputError(probs, vehicle)
    return ExploreState(vehicle, edits, options, texts, units, ResponseSettings(**response))


def _duration(text: str) -> float:
    q = read_quantity(text)
    if not q.has_unit:
        raise UnitError('missing unit: e.g. "300 s"')
    t = q.to("s")
    if not 1.0 <= t <= 100_000.0:
        raise ValueError(f"must be between 1 s and 100000 s, got {t:g} s")
    return t


def _unknown(key: str, base: Vehicle) -> str:
    parts = key.split(".")
    if len(parts) == 3 and parts[0] == "rotor":
        if parts[1] not in base.rotor_names:
            return (f"no rotor named {parts[1][:40]!r} (rotors: "
                    f"{', '.join(base.rotor_names)})")  # fmt: skip
        return (f"the page does not edit rotor field {parts[2][:40]!r} (it edits "
                f"{', '.join(ROTOR_EDIT_FIELDS)})")  # fmt: skip
    return "unknown control (see docs/explorer.md for the names)"


def edited_vehicle(base: Vehicle, state: ExploreState, source: str) -> tuple[Vehicle, str]:
    """The base vehicle with the state's edits, validated as a vehicle file, and that file.

    Parameters
    ----------
    base : Vehicle
    state : ExploreState
    source : str
        The vehicle's name or file name, for messages.

    Returns
    -------
    tuple of (Vehicle, str)
        The vehicle read back from its file, and the file's text (TOML, SI).

    Raises
    ------
    VehicleError
        What reading the edited vehicle file says, with the file's field paths
        (``rotors[2].diameter``, ``tail.arm``); a vehicle the rotors cannot trim.
    """
    e = state.edits
    probs = [
        FieldProblem(k, f"rotor {r.name!r} has a tabulated twist law: its twist is its "
                        "twist_table (edit the file)")
        for r in base.rotors if r.twist_law == "tabulated"
        for k in ("rotor.twist", f"rotor.{r.name}.twist") if k in e
    ]  # fmt: skip
    if probs:
        raise VehicleError(probs, source)
    values: dict[str, float] = {k: e[k] for k in GROUP_SET if k in e}
    values.update({k: x for k, x in e.items() if k.count(".") == 2})
    values.update({k: e[k] for k in _SCALARS if k in e})
    values.update({k: e[k] for k in GROUP_PLACE if k in e})
    v = apply_parameters(base, values)
    if "rotor_model" in state.options:
        v = v.with_options(rotor_model=state.options["rotor_model"])
    if "dc" in state.options:
        v = v.with_options(dc_convention=state.options["dc"])
    try:
        text = vehicle_to_toml(v)
    except ValueError as exc:  # a non-finite value (the readers refuse them first)
        raise VehicleError([FieldProblem("", str(exc))], source) from None
    edited = read_vehicle_text(text, source)
    check_trimmable(edited)
    return edited, text


def controls_of_path(path: str, state: ExploreState, base: Vehicle) -> list[str]:
    """The page's controls a problem at a vehicle-file field path is shown beside.

    Parameters
    ----------
    path : str
        A field path of a vehicle file (``rotors[1].diameter``), or a control key.
    state : ExploreState or None
        The edits made (a group control is named only when it was edited).
    base : Vehicle

    Returns
    -------
    list of str
        Control keys (may be empty: the problem is about the whole vehicle).
    """
    edits = {} if state is None else state.edits
    keys = {c.key for c in vehicle_controls(base)}
    if path in keys or path in CHOICES or path in SETTINGS:
        return [path]
    for key, file_path in _SCALARS.items():
        if path == file_path:
            return [key]
    if path in ("buoyancy", "rotors", "--payload"):  # the trim: what was edited of the load
        edited = [k for k in edits if k in _SCALARS or k in GROUP_PLACE
                  or k.endswith((".x", ".diameter"))]  # fmt: skip
        return edited or ["payload"]
    m = _ROTOR_NAME_PATH.match(path)
    if m is not None:  # one rotor as a whole (e.g. disks that overlap): its edited fields
        i = int(m.group(1))
        name = base.rotors[i].name if i < len(base.rotors) else None
        return [k for k in edits if k.startswith(f"rotor.{name}.")]
    m = _ROTOR_PATH.match(path)
    if m is None:
        return []
    i, f = int(m.group(1)), m.group(2)
    if i >= len(base.rotors):
        return []
    if f == "rotor_speed":  # the tip speed: the page changes it with the diameter
        f = "diameter"
    if f not in ROTOR_EDIT_FIELDS:
        return []
    out = [f"rotor.{base.rotors[i].name}.{f}"]
    group = {"x": ("rotor.x_shift", "rotor.x_scale"), "y": ("rotor.y_scale",),
             "z": ("rotor.z",), "diameter": ("rotor.diameter",), "twist": ("rotor.twist",)}[f]
    out += [g for g in group if g in edits]
    return out
