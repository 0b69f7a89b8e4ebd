"""The control specification file (TOML with units) of ``hoverlta control``.

Every field is optional; the defaults are those of :data:`DEFAULTS` (documented in
``docs/control.md``)::

    [design]
    inputs = "dc_mixings"       # "dc_mixings", "cg_mixings", "table2_mixings", "rotors" or names
    model = "coupled"           # "coupled" or "paper" (Eqs. 8-9)
    bandwidth = "bryson"        # or "gust_limited": the largest bandwidth keeping the
                                # discrete gust within every actuator limit

    [limits]                    # Bryson's rule: weight 1/limit^2
    position = "5 m"            # CG position error, north and east
    height = "5 m"
    heading = "5 deg"
    attitude = "5 deg"          # roll and pitch
    speed = "1 m/s"             # DC velocities
    rate = "2 deg/s"            # body rates
    integral_time = "60 s"      # integral state limit = error limit x this time
    collective = "10 deg"       # per rotor, further limited by the installed power
    cyclic = "10 deg"           # per rotor, longitudinal and lateral

    [weights]                   # multipliers of the Bryson weights (default 1)
    position = 1.0

    [gust]
    speed = "6.5 knot"          # the gust to check (the paper's)
    cross_flow_drag_coefficient = 0.65   # on the hull planform; default: calibrated
    axial_drag_coefficient = 0.025       # on volume^(2/3)
    rise_time = "20 s"          # 1-cosine build-up of the checked gust
    duration = "300 s"
    discrete_duration = "40 s"  # the discrete gust: 1-cosine up and back down (MIL-F-8785C)

    [turbulence]                # Dryden, flown on the nonlinear model (--turbulence)
    wind_speed_20ft = "15 knot" # intensity: 15, 30, 45 knot light, moderate, severe
    altitude = "100 ft"
    mean_wind = "0 knot"        # steady wind with it, blowing from wind_from
    wind_from = "90 deg"        # from the east: across the hull
    seeds = 8
    duration = "300 s"
    step = "0.1 s"              # default: 0.5 / the fastest closed-loop pole, at most 0.1 s

Bad files are refused like vehicle files: every problem with its field path
(``limits.cyclic``), :class:`ControlSpecError` (exit code 2).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

from hoverlta.core.constants import AXIAL_DRAG_COEFFICIENT, KNOT
from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.model.units import UnitError, parse_unit, read_quantity, to_si

__all__ = [
    "BANDWIDTHS",
    "DEFAULTS",
    "INPUT_SETS",
    "LIMIT_KINDS",
    "TURBULENCE_KINDS",
    "WEIGHT_NAMES",
    "ControlSpec",
    "ControlSpecError",
    "load_control_spec",
    "parse_control_spec",
]

BANDWIDTHS = ("bryson", "gust_limited")
"""Design bandwidths: Bryson's rule from the stated limits, or the largest bandwidth (at
most Bryson's) keeping the discrete gust within every actuator limit."""

INPUT_SETS = ("dc_mixings", "cg_mixings", "table2_mixings", "rotors")
"""Named input sets: mixings that act about the DC (one acceleration each), the same
about the CG (the naive mixing), the paper's Table 2 mixings, every rotor's collective
and cyclic."""

LIMIT_KINDS = {
    "position": "length",
    "height": "length",
    "heading": "angle",
    "attitude": "angle",
    "speed": "speed",
    "rate": "angular_velocity",
    "integral_time": "time",
    "collective": "angle",
    "cyclic": "angle",
}
WEIGHT_NAMES = tuple(k for k in LIMIT_KINDS if k != "integral_time") + ("integral",)
_GUST = {"speed": "speed", "rise_time": "time", "duration": "time", "discrete_duration": "time"}
TURBULENCE_KINDS = {
    "wind_speed_20ft": "speed",
    "altitude": "length",
    "mean_wind": "speed",
    "wind_from": "angle",
    "seeds": "count",
    "duration": "time",
    "step": "time",
}
_DEG = math.pi / 180.0


class ControlSpecError(InputError):
    """A control specification file is invalid."""


@dataclass(frozen=True)
class ControlSpec:
    """A station-keeping design specification (SI, rad).

    Attributes
    ----------
    inputs : str or tuple of str
        One of :data:`INPUT_SETS`, or mixing / per-rotor input names.
    model : str
        ``"coupled"`` or ``"paper"``.
    bandwidth : str
        One of :data:`BANDWIDTHS`.
    limits : dict of str to float
        :data:`LIMIT_KINDS` [m, rad, m/s, rad/s, s].
    weights : dict of str to float
        Multipliers of the Bryson weights, :data:`WEIGHT_NAMES` [-].
    gust_speed : float
        Steady gust to check [m/s].
    cross_flow_drag_coefficient : float or None
        Hull cross-flow C_D on the planform area [-] (None: calibrated from the paper's
        claim, as ``hoverlta steady``).
    axial_drag_coefficient : float
        Hull axial C_D on volume^(2/3) [-].
    rise_time, duration : float
        1-cosine build-up of the checked gust and the simulated time [s].
    discrete_duration : float
        The discrete gust (1-cosine up and back down, MIL-F-8785C 3.7.4): its whole
        duration [s].
    source : str or None
        The file read.
    """

    inputs: str | tuple[str, ...] = "dc_mixings"
    model: str = "coupled"
    bandwidth: str = "bryson"
    limits: dict[str, float] = field(default_factory=dict)
    weights: dict[str, float] = field(default_factory=dict)
    gust_speed: float = 6.5 * KNOT
    cross_flow_drag_coefficient: float | None = None
    axial_drag_coefficient: float = AXIAL_DRAG_COEFFICIENT
    rise_time: float = 20.0
    duration: float = 300.0
    discrete_duration: float = 40.0
    turbulence: dict[str, float] = field(default_factory=dict)
    source: str | None = None

    def limit(self, name: str) -> float:
        """A limit [SI] (the file's or :data:`DEFAULTS`)."""
        return self.limits.get(name, DEFAULTS.limits[name])

    def weight(self, name: str) -> float:
        """A weight multiplier [-] (1 unless the file gives one)."""
        return self.weights.get(name, 1.0)

    def with_inputs(self, inputs: str | tuple[str, ...]) -> ControlSpec:
        """The same specification over another input set."""
        return replace(self, inputs=inputs)


DEFAULTS = ControlSpec(
    limits={
        "position": 5.0,
        "height": 5.0,
        "heading": 5.0 * _DEG,
        "attitude": 5.0 * _DEG,
        "speed": 1.0,
        "rate": 2.0 * _DEG,
        "integral_time": 60.0,
        "collective": 10.0 * _DEG,
        "cyclic": 10.0 * _DEG,
    }
)
"""The default specification (Bryson limits; the paper's 10 deg of cyclic and 6.5-knot
gust; the axial drag coefficient of a classic airship hull, about 0.025 on
volume^(2/3))."""


def _quantity(value: object, kind: str) -> float:
    if kind != "time":
        return to_si(value, kind)
    if type(value) in (int, float):
        raise UnitError('missing unit: write it with its unit, e.g. "60 s"')
    q = read_quantity(value)
    if q.unit is None or not q.unit.fits(parse_unit("s")):
        raise UnitError(f'wrong dimension: {value!r} is not a time (e.g. "60 s")')
    return q.si()


def _number(value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"must be a number, got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"must be finite, got {value!r}")
    return x


def parse_control_spec(raw: dict, source: str | None = None) -> ControlSpec:
    """Validate a parsed control specification.

    Parameters
    ----------
    raw : dict
        Parsed TOML.
    source : str, optional
        File name for messages.

    Returns
    -------
    ControlSpec

    Raises
    ------
    ControlSpecError
        Naming every problem with its field path.
    """
    probs: list[FieldProblem] = []

    def bad(path: str, reason: str) -> None:
        probs.append(FieldProblem(path, reason))

    allowed = {"design", "limits", "weights", "gust", "turbulence"}
    for key in raw:
        if key not in allowed:
            bad(key, f"unknown section (use {', '.join(sorted(allowed))})")
    kw: dict = {}
    design = raw.get("design", {})
    if not isinstance(design, dict):
        bad("design", "must be a table")
        design = {}
    for key in design:
        if key not in ("inputs", "model", "bandwidth"):
            bad(f"design.{key}", "unknown field (use inputs, model, bandwidth)")
    if "inputs" in design:
        v = design["inputs"]
        if isinstance(v, str):
            if v not in INPUT_SETS:
                bad("design.inputs", f"{v!r}: use one of {', '.join(INPUT_SETS)} or a list of "
                    "mixing or per-rotor input names")  # fmt: skip
            else:
                kw["inputs"] = v
        elif isinstance(v, list) and v and all(isinstance(x, str) and x for x in v):
            if len(set(v)) != len(v):
                bad("design.inputs", "names must not repeat")
            else:
                kw["inputs"] = tuple(v)
        else:
            bad("design.inputs", "must be a name or a non-empty list of names")
    if "model" in design:
        if design["model"] not in ("coupled", "paper"):
            bad("design.model", f"{design['model']!r}: use 'coupled' or 'paper'")
        else:
            kw["model"] = design["model"]
    if "bandwidth" in design:
        if design["bandwidth"] not in BANDWIDTHS:
            bad("design.bandwidth", f"{design['bandwidth']!r}: use {' or '.join(BANDWIDTHS)}")
        else:
            kw["bandwidth"] = design["bandwidth"]
    limits: dict[str, float] = {}
    sec = raw.get("limits", {})
    if not isinstance(sec, dict):
        bad("limits", "must be a table")
        sec = {}
    for key, value in sec.items():
        if key not in LIMIT_KINDS:
            bad(f"limits.{key}", f"unknown limit (use {', '.join(LIMIT_KINDS)})")
            continue
        try:
            x = _quantity(value, LIMIT_KINDS[key])
        except (UnitError, ValueError) as exc:
            bad(f"limits.{key}", str(exc))
            continue
        if not x > 0.0:
            bad(f"limits.{key}", "must be positive")
        elif key in ("collective", "cyclic", "attitude", "heading") and x > 0.5 * math.pi:
            bad(f"limits.{key}", "must be below 90 deg (a linear design)")
        else:
            limits[key] = x
    weights: dict[str, float] = {}
    sec = raw.get("weights", {})
    if not isinstance(sec, dict):
        bad("weights", "must be a table")
        sec = {}
    for key, value in sec.items():
        if key not in WEIGHT_NAMES:
            bad(f"weights.{key}", f"unknown weight (use {', '.join(WEIGHT_NAMES)})")
            continue
        try:
            x = _number(value)
        except ValueError as exc:
            bad(f"weights.{key}", str(exc))
            continue
        if not 0.0 < x <= 1e6:
            bad(f"weights.{key}", "must be in (0, 1e6] (a multiplier of the Bryson weight)")
        else:
            weights[key] = x
    sec = raw.get("gust", {})
    if not isinstance(sec, dict):
        bad("gust", "must be a table")
        sec = {}
    names = {"speed": "gust_speed", "rise_time": "rise_time", "duration": "duration",
             "discrete_duration": "discrete_duration"}  # fmt: skip
    for key, value in sec.items():
        if key in _GUST:
            try:
                x = _quantity(value, _GUST[key])
            except (UnitError, ValueError) as exc:
                bad(f"gust.{key}", str(exc))
                continue
            if not x > 0.0:
                bad(f"gust.{key}", "must be positive")
            elif key == "duration" and x > 36000.0:
                bad(f"gust.{key}", "at most 10 h")
            elif key == "discrete_duration" and x > 3600.0:
                bad(f"gust.{key}", "at most 1 h")
            else:
                kw[names[key]] = x
        elif key in ("cross_flow_drag_coefficient", "axial_drag_coefficient"):
            try:
                x = _number(value)
            except ValueError as exc:
                bad(f"gust.{key}", str(exc))
                continue
            if not 0.0 <= x <= 10.0:
                bad(f"gust.{key}", "must be in [0, 10]")
            else:
                kw[key] = x
        else:
            bad(f"gust.{key}", "unknown field (use speed, cross_flow_drag_coefficient, "
                "axial_drag_coefficient, rise_time, duration, discrete_duration)")  # fmt: skip
    if "rise_time" in kw or "duration" in kw:
        rise = kw.get("rise_time", DEFAULTS.rise_time)
        if rise >= kw.get("duration", DEFAULTS.duration):
            bad("gust.rise_time", "must be shorter than gust.duration")
    turbulence: dict[str, float] = {}
    sec = raw.get("turbulence", {})
    if not isinstance(sec, dict):
        bad("turbulence", "must be a table")
        sec = {}
    for key, value in sec.items():
        kind = TURBULENCE_KINDS.get(key)
        where = f"turbulence.{key}"
        if kind is None:
            bad(where, f"unknown field (use {', '.join(TURBULENCE_KINDS)})")
            continue
        if kind == "count":
            if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= 1000:
                bad(where, "must be a whole number from 1 to 1000")
            else:
                turbulence[key] = value
            continue
        try:
            x = _quantity(value, kind)
        except (UnitError, ValueError) as exc:
            bad(where, str(exc))
            continue
        if key == "wind_from":
            turbulence[key] = x
        elif key in ("mean_wind", "wind_speed_20ft") and x < 0.0:
            bad(where, "must not be negative")
        elif key == "altitude" and not 0.0 < x <= 304.8:
            bad(where, "must be above the ground and at most 1000 ft (the low-altitude forms)")
        elif key in ("duration", "step") and not 0.0 < x <= 36000.0:
            bad(where, "must be positive and at most 10 h")
        else:
            turbulence[key] = x
    if turbulence.get("step", 0.0) > turbulence.get("duration", math.inf):
        bad("turbulence.step", "must not exceed turbulence.duration")
    if probs:
        raise ControlSpecError(probs, source)
    return ControlSpec(limits=limits, weights=weights, turbulence=turbulence, source=source,
                       **kw)  # fmt: skip


def load_control_spec(path: str | Path) -> ControlSpec:
    """Read and validate a control specification file.

    Raises
    ------
    ControlSpecError
        Unreadable TOML, or any invalid field (with its path).
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        problems = [FieldProblem("", f"not UTF-8 text ({exc.reason})")]
        raise ControlSpecError(problems, str(p)) from None
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ControlSpecError([FieldProblem("", f"not valid TOML: {exc}")], str(p)) from None
    return parse_control_spec(raw, str(p))
