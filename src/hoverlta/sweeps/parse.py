"""Reading a sweep definition file: TOML to a validated :class:`SweepSpec`, or every problem.

One reason: read and validate a whole sweep file — TOML syntax, the schema
(:mod:`hoverlta.sweeps.schema`), each parameter
(:mod:`hoverlta.sweeps.values`), the base vehicles (bundled names or
paths relative to the sweep file) and the rules across them — and refuse an
invalid file like a vehicle file: a :class:`SweepError` naming every problem
with its field path (``parameters[1].stop``), exit code 2.
"""

from __future__ import annotations

import hashlib
import json
import math
import tomllib
from pathlib import Path

from pydantic import ValidationError

from hoverlta.model.catalogue import BUNDLED
from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.model.loader import load_vehicle, problems_from_validation
from hoverlta.model.vehicle import Vehicle
from hoverlta.sweeps.definition import Parameter, SweepSpec
from hoverlta.sweeps.schema import MAX_VARIANTS, SweepFile
from hoverlta.sweeps.values import Problems, section_parameter

__all__ = ["SweepError", "load_sweep", "parse_sweep", "read_sweep_text"]


class SweepError(InputError):
    """A sweep definition file is invalid."""


def _vehicle_ref(name: str, base_dir: Path | None) -> str:
    if name in BUNDLED and not Path(name).exists():
        return name
    path = Path(name)
    if not path.is_absolute() and base_dir is not None:
        path = base_dir / path
    return str(path)


def _load_base(name: str, where: str, base_dir, probs: Problems) -> Vehicle | None:
    """Load a base vehicle; its problems are recorded at ``where``, each with the vehicle
    file's own field path (``sweep.base: vehicle file 'v.toml': mass.I_yy: ...``)."""
    ref = _vehicle_ref(name, base_dir)
    shown = f"vehicle {name!r}" if ref == name else f"vehicle file {name!r}"
    if ref != name and ref != str(Path(name)):
        shown += f" ({ref})"
    try:
        return load_vehicle(ref)
    except InputError as exc:
        for p in exc.problems:
            probs.add(where, f"{shown}: {p}")
    except (ArithmeticError, RecursionError, ValueError) as exc:  # a reader gave no field
        probs.add(where, f"{shown}: cannot be read ({type(exc).__name__}: {exc})")
    return None


def parse_sweep(raw: dict, source: str | None = None, base_dir: Path | None = None) -> SweepSpec:
    """Validate a sweep file's parsed TOML and load its base vehicles.

    Parameters
    ----------
    raw : dict
        Parsed TOML.
    source : str, optional
        File name for messages.
    base_dir : pathlib.Path, optional
        Directory relative vehicle paths are resolved against.

    Returns
    -------
    SweepSpec
        Values in SI units; the base vehicles loaded (with the sweep's
        ``rotor_model`` and ``dc_convention`` if given).

    Raises
    ------
    SweepError
        Every problem found, each with its field path.
    """
    if not raw:
        raise SweepError([FieldProblem("", "the sweep file is empty")], source)
    try:
        f = SweepFile.model_validate(raw)
    except ValidationError as exc:
        problems = problems_from_validation(exc)
        problems = [
            FieldProblem(p.path, p.reason.replace("docs/vehicle-file.md", "docs/sweeps.md"))
            for p in problems
        ]
        raise SweepError(problems, source) from None
    probs = Problems()
    params: list[Parameter] = []
    names: set[str] = set()
    for i, p in enumerate(f.parameters):
        if p.name in names:
            probs.add(f"parameters[{i}].name", f"parameter {p.name!r} is given twice")
            continue
        names.add(p.name)
        par = section_parameter(p, i, probs, base_dir)
        if par is not None:
            params.append(par)
    vehicle_par = next((p for p in params if p.name == "vehicle"), None)
    bases: list[Vehicle] = []
    base_names: tuple[str, ...] = ()
    if vehicle_par is not None:
        if f.sweep.base is not None:
            probs.add("sweep.base", "give either sweep.base or a 'vehicle' parameter, not both")
        idx = next(i for i, p in enumerate(f.parameters) if p.name == "vehicle")
        for j, v in enumerate(vehicle_par.values):
            b = _load_base(v, f"parameters[{idx}].values[{j}]", base_dir, probs)
            if b is not None:
                bases.append(b)
        base_names = vehicle_par.values
    elif f.sweep.base is None:
        probs.add("sweep.base", "missing field (a bundled vehicle name or a vehicle file path)")
    else:
        b = _load_base(f.sweep.base, "sweep.base", base_dir, probs)
        if b is not None:
            bases.append(b)
        base_names = (f.sweep.base,)
    if probs.items:
        raise SweepError(probs.items, source)
    options = {}
    if f.sweep.rotor_model is not None:
        options["rotor_model"] = f.sweep.rotor_model
    if f.sweep.dc_convention is not None:
        options["dc_convention"] = f.sweep.dc_convention
    bases = [b.with_options(**options) for b in bases]
    _check_bases(bases, params, f, probs)
    has_random = any(p.mode == "random" for p in params)
    if has_random and f.sweep.samples is None:
        probs.add(
            "sweep.samples",
            "missing field: random parameters need the number of samples per grid point",
        )
    if not has_random and f.sweep.samples is not None:
        probs.add("sweep.samples", "only used with random parameters (distribution)")
    if probs.items:
        raise SweepError(probs.items, source)
    samples = f.sweep.samples or 1
    total = math.prod(p.size for p in params if p.mode != "random") * samples
    if total > MAX_VARIANTS:
        raise SweepError(
            [FieldProblem("parameters", f"{total:.3g} variants; at most 1e12")], source
        )
    digest = _digest(raw, bases)
    return SweepSpec(
        name=f.sweep.name,
        description=f.sweep.description,
        source=source,
        bases=tuple(bases),
        base_names=tuple(base_names),
        parameters=tuple(params),
        seed=f.sweep.seed,
        samples=samples,
        chunk_size=f.sweep.chunk_size,
        max_thrust=f.sweep.max_thrust,
        digest=digest,
        coupled=f.sweep.coupled,
    )


def _check_bases(bases, params, f: SweepFile, probs: Problems) -> None:
    laws = {r.twist_law for b in bases for r in b.rotors}
    if len(laws) > 1:
        probs.add("parameters", f"the base vehicles mix twist laws {sorted(laws)}; one per sweep")
    if len({b.rotor_model for b in bases}) > 1 or len({b.dc_convention for b in bases}) > 1:
        probs.add(
            "parameters",
            "the base vehicles differ in rotor model or DC convention; set "
            "sweep.rotor_model and sweep.dc_convention",
        )
    for i, p in enumerate(f.parameters):
        parts = p.name.split(".")
        if len(parts) == 3 and parts[0] == "rotor":
            for b in bases:
                if parts[1] not in b.rotor_names:
                    probs.add(
                        f"parameters[{i}].name",
                        f"vehicle {b.name!r} has no rotor "
                        f"{parts[1]!r} (rotors: {', '.join(b.rotor_names)})",
                    )
        if p.name.endswith(".twist") and "tabulated" in laws:
            probs.add(f"parameters[{i}].name", "twist cannot be swept with a tabulated twist law")


def _digest(raw: dict, bases) -> str:
    from hoverlta import __version__ as version

    h = hashlib.sha256()
    h.update(json.dumps(raw, sort_keys=True, default=str).encode())
    h.update(repr(bases).encode())
    h.update(str(version).encode())
    return h.hexdigest()[:16]


def read_sweep_text(
    text: str, source: str | None = None, base_dir: Path | None = None
) -> SweepSpec:
    """Parse and validate sweep TOML text (see :func:`parse_sweep`).

    Parameters
    ----------
    text : str
        The TOML text.
    source : str, optional
        File name for messages.
    base_dir : pathlib.Path, optional
        Directory relative vehicle paths are resolved against.

    Returns
    -------
    SweepSpec

    Raises
    ------
    SweepError
        Empty text, a TOML syntax error, or every problem :func:`parse_sweep` finds.
    """
    if not text.strip():
        raise SweepError([FieldProblem("", "the sweep file is empty")], source)
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SweepError([FieldProblem("", f"TOML syntax error: {exc}")], source) from None
    return parse_sweep(raw, source, base_dir)


def load_sweep(path: str | Path) -> SweepSpec:
    """Load and validate a sweep definition file.

    Parameters
    ----------
    path : str or pathlib.Path
        The TOML file. Relative vehicle paths in it are relative to its directory.

    Returns
    -------
    SweepSpec

    Raises
    ------
    SweepError
        Unreadable or invalid file (every problem with its field path).
    """
    p = Path(path)
    key = str(path)
    if not p.exists():
        raise SweepError([FieldProblem("", "no such file")], key)
    if p.is_dir():
        raise SweepError([FieldProblem("", "is a directory, not a sweep file")], key)
    try:
        text = p.read_bytes().decode("utf-8")
    except OSError as exc:
        raise SweepError(
            [FieldProblem("", f"cannot read the file ({exc.strerror})")], key
        ) from None
    except UnicodeDecodeError:
        raise SweepError([FieldProblem("", "not a UTF-8 text file")], key) from None
    return read_sweep_text(text, key, p.resolve().parent)
