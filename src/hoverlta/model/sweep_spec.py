"""The sweep definition file (TOML): a base vehicle and the parameters to vary.

A sweep file names a base vehicle (bundled or a path, relative to the sweep
file) and the parameters to vary, each as a grid, a list or a random
distribution (uncertainty studies, reproducible with a seed)::

    [sweep]
    name = "payload-and-rotor-height"
    base = "quadrotor"
    seed = 1
    samples = 100            # random draws per grid point (random parameters only)

    [[parameters]]
    name = "payload"
    start = "0 lbf"
    stop = "20000 lbf"
    num = 101

    [[parameters]]
    name = "rotor.z"         # every rotor's hub height below the CG
    values = ["6 ft", "8.5 ft", "11 ft"]

    [[parameters]]
    name = "rotor.twist"
    distribution = "normal"
    mean = "6.5 deg"
    std = "0.5 deg"

Grid and list parameters combine as a full factorial (the first one varies
slowest); every grid point is repeated ``samples`` times with independent
random draws. Invalid files are refused like vehicle files: every problem with
its field path (``parameters[1].stop``), exit code 2. The format is documented
in ``docs/sweeps.md``; :data:`PARAMETERS` lists the parameters.
"""

from __future__ import annotations

import hashlib
import json
import math
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from hoverlta.core.constants import G0
from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.model.loader import BUNDLED, load_vehicle, problems_from_validation
from hoverlta.model.units import UnitError, mass_or_weight_to_kg, to_si
from hoverlta.model.vehicle import AddedMassOverrides, Fins, Hull, Tail, Vehicle

__all__ = [
    "PARAMETERS",
    "ROTOR_FIELDS",
    "Parameter",
    "ParameterInfo",
    "SweepError",
    "SweepSpec",
    "apply_parameters",
    "load_sweep",
    "parameter_info",
    "read_sweep_text",
]

MAX_VARIANTS = 10**12
DEFAULT_CHUNK = 32768


class SweepError(InputError):
    """A sweep definition file is invalid."""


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
    """The :class:`ParameterInfo` of a parameter name, or None if unknown."""
    if name in PARAMETERS:
        return PARAMETERS[name]
    parts = name.split(".")
    if len(parts) == 2 and parts[0] == "rotor" and parts[1] in ROTOR_FIELDS:
        return None if parts[1] in ("x", "y") else ROTOR_FIELDS[parts[1]]
    if len(parts) == 3 and parts[0] == "rotor" and parts[2] in ROTOR_FIELDS:
        return ROTOR_FIELDS[parts[2]]
    return None


# --------------------------------------------------------------------------- schema

STRICT = ConfigDict(extra="forbid", frozen=True)
Raw = str | int | float


class SweepSection(BaseModel):
    model_config = STRICT
    name: str = Field(min_length=1)
    description: str = ""
    base: str | None = None
    seed: int = Field(default=0, ge=0)
    samples: int | None = Field(default=None, ge=1)
    chunk_size: int = Field(default=DEFAULT_CHUNK, ge=1, le=10_000_000)
    rotor_model: Literal["annular", "uniform"] | None = None
    dc_convention: Literal["consistent", "paper"] | None = None
    max_thrust: bool = True


class ParameterSection(BaseModel):
    model_config = STRICT
    name: str = Field(min_length=1)
    # grid
    start: Raw | None = None
    stop: Raw | None = None
    num: int | None = Field(default=None, ge=1)
    step: Raw | None = None
    spacing: Literal["linear", "log"] = "linear"
    # list
    values: list[Raw] | None = Field(default=None, min_length=1)
    # random
    distribution: Literal["uniform", "normal", "lognormal"] | None = None
    low: Raw | None = None
    high: Raw | None = None
    mean: Raw | None = None
    std: Raw | None = None
    median: Raw | None = None
    sigma: float | None = Field(default=None, gt=0)


class SweepFile(BaseModel):
    model_config = STRICT
    sweep: SweepSection
    parameters: list[ParameterSection] = Field(min_length=1)


# --------------------------------------------------------------------------- validated


@dataclass(frozen=True)
class Parameter:
    """One validated sweep parameter (values in SI units).

    Attributes
    ----------
    name : str
    info : ParameterInfo
    mode : str
        ``"grid"`` (values from start/stop), ``"list"`` or ``"random"``.
    values : tuple
        Grid or list values [SI] (vehicle names for ``vehicle``).
    distribution : str or None
        ``"uniform"`` (``low``, ``high``), ``"normal"`` (``mean``, ``std``,
        optional truncation ``low``/``high``) or ``"lognormal"`` (``median``,
        ``sigma`` of the log).
    args : dict
        Distribution arguments [SI].
    """

    name: str
    info: ParameterInfo
    mode: str
    values: tuple = ()
    distribution: str | None = None
    args: dict = field(default_factory=dict)

    @property
    def size(self) -> int:
        """Number of values of a grid or list parameter (1 for random)."""
        return len(self.values) if self.mode != "random" else 1


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep definition.

    Attributes
    ----------
    name, description : str
    source : str or None
        The sweep file (for messages).
    bases : tuple of Vehicle
        Base vehicles: one, or the values of the ``vehicle`` parameter.
    base_names : tuple of str
        How each base was named in the file.
    parameters : tuple of Parameter
    seed : int
    samples : int
        Random draws per grid point (1 without random parameters).
    chunk_size : int
        Variants per chunk [-].
    max_thrust : bool
        Compute the trimmed maximum thrusts.
    digest : str
        Hash of everything the results depend on (resume check).
    """

    name: str
    description: str
    source: str | None
    bases: tuple[Vehicle, ...]
    base_names: tuple[str, ...]
    parameters: tuple[Parameter, ...]
    seed: int
    samples: int
    chunk_size: int
    max_thrust: bool
    digest: str

    @property
    def grid_parameters(self) -> tuple[Parameter, ...]:
        return tuple(p for p in self.parameters if p.mode != "random")

    @property
    def random_parameters(self) -> tuple[Parameter, ...]:
        return tuple(p for p in self.parameters if p.mode == "random")

    @property
    def grid_shape(self) -> tuple[int, ...]:
        return tuple(p.size for p in self.grid_parameters)

    @property
    def size(self) -> int:
        """Total number of variants."""
        return math.prod(self.grid_shape) * self.samples

    @property
    def n_chunks(self) -> int:
        return -(-self.size // self.chunk_size)

    def chunk(self, index: int) -> tuple[int, int]:
        """Variant range ``[start, stop)`` of chunk ``index``."""
        start = index * self.chunk_size
        return start, min(start + self.chunk_size, self.size)

    def describe(self) -> dict:
        """A JSON-able summary (stored in the results' metadata)."""
        return {
            "name": self.name,
            "description": self.description,
            "base": list(self.base_names),
            "variants": self.size,
            "seed": self.seed,
            "samples": self.samples,
            "parameters": [
                {
                    "name": p.name,
                    "mode": p.mode,
                    "unit": p.info.unit,
                    **(
                        {"values": list(p.values)}
                        if p.mode != "random"
                        else {"distribution": p.distribution, **p.args}
                    ),
                }
                for p in self.parameters
            ],
        }


def _convert(value: object, info: ParameterInfo) -> float:
    """A file value in SI units (raises ValueError with a readable reason)."""
    if info.kind == "number":
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ValueError(f"expected a plain number, got {value!r}")
        x = float(value)
        if not math.isfinite(x):
            raise ValueError(f"value must be finite, got {value!r}")
        return x
    if info.kind == "mass_or_weight":
        return mass_or_weight_to_kg(value, G0)
    return to_si(value, info.kind)


def _check_sign(x: float, sign: str | None) -> None:
    if sign == "positive" and not x > 0:
        raise ValueError(f"must be greater than zero, got {x:g} (SI)")
    if sign == "nonnegative" and not x >= 0:
        raise ValueError(f"must not be negative, got {x:g} (SI)")
    if sign == "fraction" and not 0 < x <= 1:
        raise ValueError(f"must satisfy 0 < value <= 1, got {x:g}")


class _Problems:
    def __init__(self):
        self.items: list[FieldProblem] = []

    def add(self, path: str, reason: str) -> None:
        self.items.append(FieldProblem(path, reason))

    def value(self, path: str, raw: object, info: ParameterInfo, signed: bool = True):
        try:
            x = _convert(raw, info)
            if signed:
                _check_sign(x, info.sign)
            return x
        except (UnitError, ValueError) as exc:
            self.add(path, str(exc))
            return None


def _grid(p: ParameterSection, info: ParameterInfo, path: str, probs: _Problems) -> tuple:
    start = probs.value(f"{path}.start", p.start, info)
    stop = probs.value(f"{path}.stop", p.stop, info)
    if start is None or stop is None:
        return ()
    if (p.num is None) == (p.step is None):
        probs.add(path, "a grid needs exactly one of 'num' or 'step'")
        return ()
    if p.spacing == "log":
        if p.num is None:
            probs.add(f"{path}.spacing", "a logarithmic grid needs 'num', not 'step'")
            return ()
        if not (start > 0 and stop > 0):
            probs.add(f"{path}.spacing", "a logarithmic grid needs start and stop > 0")
            return ()
        if p.num == 1:
            return (start,)
        ratio = stop / start
        return tuple(start * ratio ** (i / (p.num - 1)) for i in range(p.num))
    if p.num is not None:
        if p.num == 1:
            return (start,)
        return tuple(start + (stop - start) * i / (p.num - 1) for i in range(p.num))
    step = probs.value(f"{path}.step", p.step, replace(info, sign=None))
    if step is None:
        return ()
    if not step > 0:
        probs.add(f"{path}.step", f"must be greater than zero, got {step:g} (SI)")
        return ()
    if stop < start:
        probs.add(f"{path}.stop", "must not be below start when a step is given")
        return ()
    count = math.floor((stop - start) / step * (1 + 1e-12)) + 1
    if count > 10**8:
        probs.add(f"{path}.step", f"gives {count} values (at most 1e8 per parameter)")
        return ()
    return tuple(start + i * step for i in range(count))


_KIND_FIELDS = {
    "grid": {"start", "stop", "num", "step", "spacing"},
    "list": {"values"},
    "random": {"distribution", "low", "high", "mean", "std", "median", "sigma"},
}
_DIST_FIELDS = {
    "uniform": ({"low", "high"}, set()),
    "normal": ({"mean", "std"}, {"low", "high"}),
    "lognormal": ({"median", "sigma"}, set()),
}


def _parameter(
    p: ParameterSection, i: int, probs: _Problems, base_dir: Path | None
) -> Parameter | None:
    path = f"parameters[{i}]"
    info = parameter_info(p.name)
    if info is None:
        hint = ""
        if p.name in ("rotor.x", "rotor.y"):
            hint = " (to move every rotor use rotor.x_shift, rotor.x_scale or rotor.y_scale)"
        probs.add(f"{path}.name", f"unknown parameter {p.name!r}{hint}; see docs/sweeps.md")
        return None
    given = {k for k in ParameterSection.model_fields if k != "name"} & p.model_fields_set
    kinds = [k for k, fields in _KIND_FIELDS.items() if given & fields]
    if len(kinds) != 1:
        probs.add(
            path,
            "give one of: a grid (start, stop, num or step), a list (values) or "
            "a random distribution (distribution and its arguments)",
        )
        return None
    mode = kinds[0]
    if info.kind == "vehicle" and mode != "list":
        probs.add(path, "the 'vehicle' parameter takes a list of vehicles (values)")
        return None
    if mode == "grid":
        if p.start is None or p.stop is None:
            probs.add(path, "a grid needs 'start' and 'stop'")
            return None
        values = _grid(p, info, path, probs)
        return Parameter(p.name, info, "grid", values) if values else None
    if mode == "list":
        if info.kind == "vehicle":
            return Parameter(p.name, info, "list", tuple(str(v) for v in p.values))
        values = [probs.value(f"{path}.values[{j}]", v, info) for j, v in enumerate(p.values)]
        if any(v is None for v in values):
            return None
        return Parameter(p.name, info, "list", tuple(values))
    if p.distribution is None:
        probs.add(f"{path}.distribution", "missing field (uniform, normal or lognormal)")
        return None
    need, optional = _DIST_FIELDS[p.distribution]
    extra = (given & _KIND_FIELDS["random"]) - need - optional - {"distribution"}
    for k in sorted(extra):
        probs.add(f"{path}.{k}", f"not an argument of the {p.distribution} distribution")
    for k in sorted(need - given):
        probs.add(f"{path}.{k}", f"missing field (the {p.distribution} distribution needs it)")
    if extra or need - given:
        return None
    args: dict[str, float] = {}
    free = replace(info, sign=None)  # draws outside the range become invalid variants
    for k in sorted((need | optional) & given):
        if k == "sigma":
            args[k] = float(p.sigma)
            continue
        v = probs.value(f"{path}.{k}", getattr(p, k), free)
        if v is None:
            return None
        args[k] = v
    if p.distribution == "uniform" and not args["low"] < args["high"]:
        probs.add(f"{path}.high", "must be greater than low")
        return None
    if p.distribution == "normal":
        if not args["std"] > 0:
            probs.add(f"{path}.std", "must be greater than zero")
            return None
        if "low" in args and "high" in args and not args["low"] < args["high"]:
            probs.add(f"{path}.high", "must be greater than low")
            return None
    if p.distribution == "lognormal" and not args["median"] > 0:
        probs.add(f"{path}.median", "must be greater than zero")
        return None
    return Parameter(p.name, info, "random", (), p.distribution, args)


def _vehicle_ref(name: str, base_dir: Path | None) -> str:
    if name in BUNDLED and not Path(name).exists():
        return name
    path = Path(name)
    if not path.is_absolute() and base_dir is not None:
        path = base_dir / path
    return str(path)


def _load_base(name: str, where: str, base_dir, probs: _Problems) -> Vehicle | None:
    try:
        return load_vehicle(_vehicle_ref(name, base_dir))
    except InputError as exc:
        probs.add(where, f"vehicle {name!r}: {exc.message}")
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
    probs = _Problems()
    params: list[Parameter] = []
    names: set[str] = set()
    for i, p in enumerate(f.parameters):
        if p.name in names:
            probs.add(f"parameters[{i}].name", f"parameter {p.name!r} is given twice")
            continue
        names.add(p.name)
        par = _parameter(p, i, probs, base_dir)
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
    )


def _check_bases(bases, params, f: SweepFile, probs: _Problems) -> None:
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


def read_sweep_text(text: str, source: str | None = None, base_dir: Path | None = None):
    """Parse and validate sweep TOML text (see :func:`parse_sweep`)."""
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


# --------------------------------------------------------------------------- one variant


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
