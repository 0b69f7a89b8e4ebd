"""Load vehicles from files or by bundled name, refusing bad input clearly."""

from __future__ import annotations

import tomllib
from importlib import resources
from pathlib import Path

from pydantic import ValidationError

from hoverlta.core.constants import G0
from hoverlta.model.build import build_vehicle
from hoverlta.model.errors import FieldProblem, VehicleError, problem
from hoverlta.model.schema import RotorDefaults, VehicleFile
from hoverlta.model.units import UnitError, mass_or_weight_to_kg
from hoverlta.model.vehicle import Vehicle

BUNDLED = ("birotor", "trirotor", "quadrotor")


def bundled_names() -> tuple[str, ...]:
    """Names of the vehicles that ship with hoverlta."""
    return BUNDLED


def bundled_text(name: str) -> str:
    """The TOML text of a bundled vehicle."""
    if name not in BUNDLED:
        raise problem("", f"no bundled vehicle {name!r} (bundled: {', '.join(BUNDLED)})")
    return resources.files("hoverlta.model").joinpath(f"bundled/{name}.toml").read_text("utf-8")


def _path(loc: tuple) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def problems_from_validation(exc: ValidationError, prefix: tuple = ()) -> list[FieldProblem]:
    """Field problems from a pydantic ValidationError, with readable reasons."""
    out = []
    for err in exc.errors():
        loc = prefix + tuple(p for p in err["loc"] if not str(p).startswith("function-"))
        kind = err["type"]
        if kind == "missing":
            reason = "missing field"
        elif kind == "extra_forbidden":
            reason = "unknown field (check the spelling; see docs/vehicle-file.md)"
        elif kind == "literal_error":
            reason = err["msg"].replace("Input should be", "must be")
        else:
            reason = err["msg"].removeprefix("Value error, ")
        out.append(FieldProblem(_path(loc), reason))
    return out


def _merge_defaults(raw: dict) -> dict:
    defaults = raw.get("rotor_defaults")
    rotors = raw.get("rotors")
    if not isinstance(defaults, dict) or not isinstance(rotors, list):
        return raw
    merged = dict(raw)
    merged["rotors"] = [{**defaults, **r} if isinstance(r, dict) else r for r in rotors]
    return merged


def parse_vehicle(raw: dict, source: str | None = None) -> Vehicle:
    """Validate a vehicle file's parsed TOML and build the :class:`Vehicle`.

    Raises
    ------
    VehicleError
        Every problem found, each with its field path.
    """
    if not raw:
        raise problem("", "the vehicle file is empty", source)
    if isinstance(raw.get("rotor_defaults"), dict):
        try:
            RotorDefaults.model_validate(raw["rotor_defaults"])
        except ValidationError as exc:
            raise VehicleError(problems_from_validation(exc, ("rotor_defaults",)), source) from None
    try:
        f = VehicleFile.model_validate(_merge_defaults(raw))
    except ValidationError as exc:
        raise VehicleError(problems_from_validation(exc), source) from None
    return build_vehicle(f, source)


def read_vehicle_text(text: str, source: str | None = None) -> Vehicle:
    """Parse and validate vehicle TOML text."""
    if not text.strip():
        raise problem("", "the vehicle file is empty", source)
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise problem("", f"TOML syntax error: {exc}", source) from None
    return parse_vehicle(raw, source)


def load_vehicle(name_or_path: str | Path, payload: str | None = None) -> Vehicle:
    """Load a bundled vehicle by name or a vehicle file by path.

    Parameters
    ----------
    name_or_path : str or pathlib.Path
        ``"birotor"``, ``"trirotor"``, ``"quadrotor"`` or a path to a TOML file.
    payload : str, optional
        Override of the file's payload, as a mass (``"2000 kg"``) or a weight
        (``"5000 lbf"``).

    Returns
    -------
    Vehicle

    Raises
    ------
    VehicleError
        Unreadable, empty or invalid file, or an invalid payload.
    """
    key = str(name_or_path)
    if key in BUNDLED and not Path(key).exists():
        vehicle = read_vehicle_text(bundled_text(key), key)
    else:
        path = Path(key)
        if not path.exists():
            raise problem(
                "", f"no such file, and not a bundled vehicle ({', '.join(BUNDLED)})", key
            )
        if path.is_dir():
            raise problem("", "is a directory, not a vehicle file", key)
        try:
            data = path.read_bytes()
        except OSError as exc:
            raise problem("", f"cannot read the file ({exc.strerror})", key) from None
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            raise problem("", "not a UTF-8 text file", key) from None
        vehicle = read_vehicle_text(text, key)
    if payload is not None:
        try:
            kg = mass_or_weight_to_kg(payload, G0)
        except UnitError as exc:
            raise problem("--payload", str(exc), key) from None
        if kg < 0:
            raise problem("--payload", "payload must not be negative", key)
        vehicle = vehicle.with_payload(kg)
    return vehicle
