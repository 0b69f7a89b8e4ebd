"""Load vehicles from files or by bundled name, refusing bad input clearly."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

from pydantic import ValidationError

from hoverlta.core.constants import G0
from hoverlta.model.build import build_vehicle
from hoverlta.model.catalogue import BUNDLED, bundled_text, not_bundled
from hoverlta.model.errors import FieldProblem, VehicleError, problem
from hoverlta.model.schema import RotorDefaults, VehicleFile
from hoverlta.model.units import UnitError, mass_or_weight_to_kg
from hoverlta.model.vehicle import Vehicle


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


MAX_NESTING = 16
"""Deepest nesting of inline arrays and tables a file may have [-] (a vehicle file
needs 2: ``profile`` and ``twist_table`` pairs); deeper input is refused before
the TOML parser recurses into it."""

MAX_DIGITS = 400
"""Longest run of digits a number in a vehicle file may have [-] (a float holds 17
significant digits and at most 309 before the point)."""

_HEADER = re.compile(r"\s*(\[\[?)\s*([^\]]*?)\s*\]\]?")
_KEY = re.compile(r"\s*([^=\s]+)\s*=")


def _scan_problem(text: str, limit: int = MAX_NESTING) -> FieldProblem | None:
    """The field whose inline arrays or tables nest deeper than ``limit``, or whose
    number has more than :data:`MAX_DIGITS` digits; None if there is none.

    A small scanner of TOML brackets and numbers outside strings and comments, so
    that no input makes the (recursive) TOML parser exhaust the stack or Python's
    integer conversion refuse a number; the field path is built from the table
    headers (``[[rotors]]`` counted) and the key.
    """
    section, counts, key = "", {}, ""
    depth, i, n, line = 0, 0, len(text), 1

    def where() -> str:
        return f"{section}.{key}" if section and key else section or key

    while i < n:
        c = text[i]
        if depth == 0 and (i == 0 or text[i - 1] == "\n"):
            end = text.find("\n", i)
            head = text[i : n if end < 0 else end]
            m = _HEADER.match(head)
            if m and not _KEY.match(head):
                name = m.group(2).strip()
                if m.group(1) == "[[":
                    counts[name] = counts.get(name, -1) + 1
                    section = f"{name}[{counts[name]}]"
                else:
                    section = name
                i = n if end < 0 else end
                continue
            k = _KEY.match(head)
            if k:
                key = k.group(1)
        if c == "\n":
            line += 1
        elif c == "#":
            end = text.find("\n", i)
            i = n if end < 0 else end
            continue
        elif c in "\"'":
            quote = text[i : i + 3] if text[i : i + 3] in ('"""', "'''") else c
            j = i + len(quote)
            while j < n and not text.startswith(quote, j):
                if quote[0] == '"' and text[j] == "\\":
                    j += 1
                line += text[j] == "\n" if j < n else 0
                j += 1
            i = j + len(quote)
            continue
        elif c in "[{":
            depth += 1
            if depth > limit:
                return FieldProblem(where(), f"values nested more than {limit} deep (line "
                                    f"{line}); a vehicle file needs at most 2")  # fmt: skip
        elif c in "]}":
            depth = max(depth - 1, 0)
        elif c.isdigit():
            j = i
            while j < n and (text[j].isdigit() or text[j] == "_"):
                j += 1
            if j - i > MAX_DIGITS:
                return FieldProblem(where(), f"a number of {j - i} digits (line {line}); no "
                                    "value needs more than 17")  # fmt: skip
            i = j
            continue
        i += 1
    return None


def read_vehicle_text(text: str, source: str | None = None) -> Vehicle:
    """Parse and validate vehicle TOML text."""
    if not text.strip():
        raise problem("", "the vehicle file is empty", source)
    deep = _scan_problem(text)
    if deep is not None:
        raise VehicleError([deep], source)
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise problem("", f"TOML syntax error: {exc}", source) from None
    except RecursionError:  # the scanner above should have refused it first
        raise problem("", f"values nested too deeply (at most {MAX_NESTING})", source) from None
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
            raise problem("", f"no such file, and not a bundled vehicle{not_bundled(key)}", key)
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
