"""Scenario files for ``hoverlta simulate`` (TOML with units), validated with pydantic.

A scenario says what happens to a vehicle: how long and at what step, where it
starts relative to hover trim, which controls move and how (steps, doublets,
tables per named mixing or per rotor control), the wind (steady, 1-cosine
gusts, Dryden turbulence with a seed and a number of Monte Carlo runs), rotor
failures, a payload offset and a slung load. Every dimensional value carries
its unit; unknown fields are refused; each problem names its field path
(``inputs[1].amplitude``). The format is documented in docs/simulation.md.

This module checks the file alone. Names that depend on the vehicle (mixings,
rotors) are checked by :func:`hoverlta.analysis.simulation.prepare`, which
raises the same :class:`ScenarioError` with the field path.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, Field, ValidationError, model_validator

from hoverlta.core.constants import G0
from hoverlta.core.linear_model import CONTROLS
from hoverlta.core.wind import MAX_ALTITUDE_LOW, TURBULENCE_LEVELS
from hoverlta.model.control_spec import ControlSpec, ControlSpecError, parse_control_spec
from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.model.fields import (
    STRICT,
    Angle,
    Length,
    Limits,
    count,
    number,
    quantity,
    shown,
    si_mass_or_weight,
)
from hoverlta.model.loader import _scan_problem, problems_from_validation
from hoverlta.model.units import UnitError, read_quantity

__all__ = [
    "MAX_RUNS",
    "MAX_STEPS",
    "ScenarioError",
    "ScenarioFile",
    "controller_spec",
    "load_scenario",
    "read_scenario_text",
]

MAX_STEPS = 2_000_000
"""Most time steps a scenario may have [-] (``duration / step``)."""

MAX_RUNS = 10_000
"""Most Monte Carlo runs of one scenario [-]."""

MAX_TABLE = 10_000
"""Most points of one input table [-]."""

MAX_BYTES = 1_000_000
"""Largest scenario file read [bytes]."""


class ScenarioError(InputError):
    """A scenario file (or a command-line override of it) is invalid."""


def _time(value: object) -> float:
    """A time with its unit (``"300 s"``, ``"5 min"``) in seconds."""
    if isinstance(value, bool) or isinstance(value, int | float):
        raise ValueError('missing unit: write it with its unit, e.g. "300 s"')
    try:
        q = read_quantity(value)
        if not q.has_unit:
            raise ValueError('missing unit: write it with its unit, e.g. "300 s"')
        if not q.fits("s"):
            raise ValueError(f'wrong dimension: {shown(value)} is not a time (e.g. "300 s")')
        return q.to("s")
    except UnitError as exc:
        raise ValueError(str(exc)) from None
    except (OverflowError, RecursionError, MemoryError):
        raise ValueError(f"cannot read {shown(value)} as a time: too large") from None


def _nonnegative_time(value: object) -> float:
    t = _time(value)
    if not t >= 0.0:
        raise ValueError(f"must not be negative, got {t:g} s")
    return t


def _positive_time(value: object) -> float:
    t = _time(value)
    if not t > 0.0:
        raise ValueError(f"must be greater than zero, got {t:g} s")
    return t


Time = Annotated[float, BeforeValidator(_time)]
NonNegativeTime = Annotated[float, BeforeValidator(_nonnegative_time)]
PositiveTime = Annotated[float, BeforeValidator(_positive_time)]
Speed = quantity("speed", None, -300.0, 300.0, "beyond any wind on earth (the record gust is "
                 "113 m/s)")  # fmt: skip
NonNegativeSpeed = quantity("speed", "nonnegative", None, 300.0,
                            "beyond any wind on earth (the record gust is 113 m/s)")  # fmt: skip
PositiveLength = quantity("length", "positive")
TurbulenceAltitude = quantity("length", "positive", None, MAX_ALTITUDE_LOW,
                              "the low-altitude Dryden forms hold up to 1000 ft")  # fmt: skip
AngularVelocity = quantity("angular_velocity")
ControlAngle = quantity("angle", None, -math.pi / 2, math.pi / 2,
                        "a control deflection within 90 deg")  # fmt: skip

_LOAD = Limits("mass", "positive")


def _load_mass(value: object) -> float:
    return _LOAD.check(si_mass_or_weight(value, G0))


LoadMass = Annotated[float, BeforeValidator(_load_mass), _LOAD]

Vector3Length = tuple[Length, Length, Length]
Vector3Speed = tuple[Speed, Speed, Speed]
Vector3Angle = tuple[Angle, Angle, Angle]
Vector3Rate = tuple[AngularVelocity, AngularVelocity, AngularVelocity]
Seed = count(0, 2**63 - 1, "a seed is a 64-bit integer")
Runs = count(1, MAX_RUNS, "runs of one batch")
ConvectionSpeed = quantity("speed", "positive", None, 300.0, "beyond any wind on earth")
DragCoefficient = number("positive", 10.0, "a cross-flow drag coefficient is about 1")
RateLimit = quantity("angular_velocity", "positive")
CyclicLimit = quantity("angle", "positive", None, math.pi / 2, "a cyclic within 90 deg")


class ScenarioSection(BaseModel):
    """``[scenario]``: name, duration, time step and output sampling."""

    model_config = STRICT
    name: str = ""
    description: str = ""
    duration: PositiveTime
    step: PositiveTime
    output_step: PositiveTime | None = None

    @model_validator(mode="after")
    def _steps(self):
        if self.step > self.duration:
            raise ValueError(f"step ({self.step:g} s) must not exceed the duration "
                             f"({self.duration:g} s)")  # fmt: skip
        steps = self.duration / self.step
        if steps > MAX_STEPS:
            raise ValueError(f"{steps:.0f} time steps (at most {MAX_STEPS}): use a larger step "
                             "or a shorter duration")  # fmt: skip
        if abs(steps - round(steps)) > 1e-6 * max(1.0, steps):
            raise ValueError(f"the duration ({self.duration:g} s) must be a whole number of "
                             f"steps ({self.step:g} s)")  # fmt: skip
        if self.output_step is not None:
            ratio = self.output_step / self.step
            if ratio < 1.0 - 1e-9 or abs(ratio - round(ratio)) > 1e-6 * ratio:
                raise ValueError(f"output_step ({self.output_step:g} s) must be a whole number "
                                 f"of steps ({self.step:g} s)")  # fmt: skip
        return self


class InitialSection(BaseModel):
    """``[initial]``: offsets from hover trim at t = 0."""

    model_config = STRICT
    position: Vector3Length = (0.0, 0.0, 0.0)
    attitude: Vector3Angle = (0.0, 0.0, 0.0)
    velocity: Vector3Speed = (0.0, 0.0, 0.0)
    angular_velocity: Vector3Rate = (0.0, 0.0, 0.0)


class InputSection(BaseModel):
    """One ``[[inputs]]`` table: a control history added to its trim value."""

    model_config = STRICT
    mixing: str | None = Field(None, min_length=1, max_length=200)
    rotor: str | None = Field(None, min_length=1, max_length=200)
    control: Literal[CONTROLS] | None = None  # type: ignore[valid-type]
    shape: Literal["step", "doublet", "table"] = "step"
    amplitude: ControlAngle | None = None
    start: NonNegativeTime = 0.0
    duration: PositiveTime | None = None
    table: list[tuple[NonNegativeTime, ControlAngle]] | None = Field(None, max_length=MAX_TABLE)

    @model_validator(mode="after")
    def _what(self):
        if (self.mixing is None) == (self.rotor is None):
            raise ValueError("give either 'mixing' or 'rotor' (with 'control')")
        if self.rotor is not None and self.control is None:
            raise ValueError(f"a rotor's input needs 'control' ({', '.join(CONTROLS)})")
        if self.mixing is not None and self.control is not None:
            raise ValueError("'control' goes with 'rotor'; a mixing sets its own controls")
        if self.shape == "table":
            if self.table is None or len(self.table) < 2:
                raise ValueError("shape 'table' needs a table of at least 2 [time, angle] points")
            if self.amplitude is not None or self.duration is not None:
                raise ValueError("a table gives the history itself: drop 'amplitude' and "
                                 "'duration'")  # fmt: skip
            times = [p[0] for p in self.table]
            if any(b <= a for a, b in zip(times, times[1:], strict=False)):
                raise ValueError("table times must increase strictly")
            return self
        if self.table is not None:
            raise ValueError("'table' is only used with shape = 'table'")
        if self.amplitude is None:
            raise ValueError(f"shape '{self.shape}' needs an 'amplitude' (e.g. \"1 deg\")")
        if self.shape == "doublet" and self.duration is None:
            raise ValueError("a doublet needs a 'duration' (both halves)")
        return self


class WindSection(BaseModel):
    """``[wind]``: a steady wind."""

    model_config = STRICT
    speed: NonNegativeSpeed = 0.0
    direction_from: Angle = 0.0
    vertical: Speed = 0.0


class GustSection(BaseModel):
    """One ``[[gusts]]`` table: a 1-cosine gust (MIL-F-8785C 3.7.4)."""

    model_config = STRICT
    start: NonNegativeTime
    duration: PositiveTime | None = None
    length: PositiveLength | None = None
    speed: NonNegativeSpeed = 0.0
    direction_from: Angle = 0.0
    vertical: Speed = 0.0
    hold: NonNegativeTime = 0.0

    @model_validator(mode="after")
    def _one_of(self):
        if (self.duration is None) == (self.length is None):
            raise ValueError("give exactly one of 'duration' or 'length' (the gust's whole "
                             "extent, carried past the vehicle by the mean wind)")  # fmt: skip
        if self.speed == 0.0 and self.vertical == 0.0:
            raise ValueError("a gust needs a 'speed' or a 'vertical' peak")
        return self


class TurbulenceSection(BaseModel):
    """``[turbulence]``: low-altitude Dryden turbulence (MIL-F-8785C)."""

    model_config = STRICT
    level: Literal[tuple(TURBULENCE_LEVELS)] | None = None  # type: ignore[valid-type]
    wind_speed_20ft: NonNegativeSpeed | None = None
    altitude: TurbulenceAltitude
    seed: Seed = 0
    runs: Runs = 1
    convection_speed: ConvectionSpeed | None = None

    @model_validator(mode="after")
    def _one_of(self):
        if (self.level is None) == (self.wind_speed_20ft is None):
            raise ValueError("give exactly one of 'level' (light, moderate, severe) or "
                             "'wind_speed_20ft'")  # fmt: skip
        return self


class FailureSection(BaseModel):
    """One ``[[rotor_failures]]`` table: a rotor stops producing thrust at a time."""

    model_config = STRICT
    rotor: str = Field(min_length=1, max_length=200)
    time: NonNegativeTime


class PayloadSection(BaseModel):
    """``[payload]``: where the payload sits."""

    model_config = STRICT
    offset: Vector3Length = (0.0, 0.0, 0.0)


class SlungLoadSection(BaseModel):
    """``[slung_load]``: a load on a cable below the vehicle (a spherical pendulum)."""

    model_config = STRICT
    cable_length: PositiveLength
    mass: LoadMass | None = None
    hook: Vector3Length | None = None


class ModelSection(BaseModel):
    """``[model]``: options of the nonlinear model (docs/nonlinear.md)."""

    model_config = STRICT
    drag: bool = True
    drag_coefficient: DragCoefficient | None = None
    inflow_dynamics: bool = False
    actuator_time_constant: PositiveTime | None = None
    actuator_rate_limit: RateLimit | None = None
    cyclic_limit: CyclicLimit | None = None
    thrust_limits: bool = True
    cyclic_force: Literal["tilt", "trim_thrust"] = "tilt"
    flapping: bool = False

    @model_validator(mode="after")
    def _actuators(self):
        if self.actuator_rate_limit is not None and self.actuator_time_constant is None:
            raise ValueError("an actuator_rate_limit needs an actuator_time_constant (the "
                             "actuators' dynamics)")  # fmt: skip
        if self.drag_coefficient is not None and not self.drag:
            raise ValueError("a drag_coefficient with drag = false: drop one")
        return self


class ControllerSection(BaseModel):
    """``[controller]``: the station-keeping controller of ``hoverlta control`` flies the run.

    One of ``design = "default"`` (Bryson's rule with the defaults of docs/control.md),
    ``spec`` (a control specification file, relative to the scenario file) or inline
    tables of one (``[controller.limits]``, ``[controller.weights]``,
    ``[controller.gust]``); ``inputs`` and ``model`` override either.
    """

    model_config = STRICT
    design: Literal["default"] | None = None
    spec: str | None = Field(None, min_length=1, max_length=1000)
    inputs: str | list[str] | None = None
    model: str | None = None
    limits: dict[str, Any] | None = None
    weights: dict[str, Any] | None = None
    gust: dict[str, Any] | None = None

    @model_validator(mode="after")
    def _one_of(self):
        inline = [k for k in ("limits", "weights", "gust") if getattr(self, k) is not None]
        given = (["design"] if self.design is not None else []) + (
            ["spec"] if self.spec is not None else []) + (["inline tables"] if inline else [])
        if len(given) > 1:
            raise ValueError(f"give one of design = \"default\", spec = \"FILE.toml\" or "
                             f"inline limits/weights/gust tables, not {' and '.join(given)}")
        if not given and self.inputs is None and self.model is None:
            raise ValueError('say which controller: design = "default" (Bryson\'s rule, '
                             'docs/control.md), spec = "control.toml" or [controller.limits]')
        return self

    def inline_raw(self) -> dict:
        """The inline part as a control specification's parsed TOML."""
        raw: dict = {}
        design = {k: getattr(self, k) for k in ("inputs", "model") if getattr(self, k) is not None}
        if design:
            raw["design"] = design
        for k in ("limits", "weights", "gust"):
            if getattr(self, k) is not None:
                raw[k] = getattr(self, k)
        return raw


class VariantsSection(BaseModel):
    """``[variants]``: vehicle variants flown in the same batch (``--variants`` overrides).

    ``sweep``: a sweep file (docs/sweeps.md), relative to the scenario file; its
    parameters are set on the vehicle simulated, each variant flies every seed.
    """

    model_config = STRICT
    sweep: str = Field(min_length=1, max_length=1000)


class ScenarioFile(BaseModel):
    """A whole scenario file."""

    model_config = STRICT
    scenario: ScenarioSection
    initial: InitialSection = InitialSection()
    inputs: list[InputSection] = Field(default_factory=list, max_length=256)
    wind: WindSection | None = None
    gusts: list[GustSection] = Field(default_factory=list, max_length=256)
    turbulence: TurbulenceSection | None = None
    rotor_failures: list[FailureSection] = Field(default_factory=list, max_length=64)
    payload: PayloadSection | None = None
    slung_load: SlungLoadSection | None = None
    model: ModelSection = ModelSection()
    controller: ControllerSection | None = None
    variants: VariantsSection | None = None

    @model_validator(mode="after")
    def _times(self):
        end = self.scenario.duration
        late = [f"inputs[{i}]" for i, s in enumerate(self.inputs) if s.start > end]
        late += [f"gusts[{i}]" for i, g in enumerate(self.gusts) if g.start > end]
        if late:
            raise ValueError(f"{', '.join(late)} start(s) after the scenario ends "
                             f"({end:g} s)")  # fmt: skip
        return self


def _reason(p: FieldProblem) -> FieldProblem:
    return FieldProblem(p.path, p.reason.replace("docs/vehicle-file.md", "docs/simulation.md"))


def _inline_spec(section: ControllerSection, source: str | None) -> ControlSpec:
    """The inline control specification, its problems under ``controller.``."""
    try:
        return parse_control_spec(section.inline_raw(), source)
    except ControlSpecError as exc:
        problems = [FieldProblem("controller." + p.path.removeprefix("design."), p.reason)
                    for p in exc.problems]  # fmt: skip
        raise ScenarioError(problems, source) from None


def controller_spec(scenario: ScenarioFile, source: str | None = None) -> ControlSpec | None:
    """The control specification of a scenario's ``[controller]`` (None without one).

    Parameters
    ----------
    scenario : ScenarioFile
    source : str, optional
        The scenario file: a ``spec`` file is found relative to its directory (without
        it, relative to the current one).

    Returns
    -------
    ControlSpec or None

    Raises
    ------
    ScenarioError
        A spec file that is missing, or inline fields that are invalid
        (``controller.limits.cyclic``).
    ControlSpecError
        An invalid spec file (its own field paths).
    """
    from dataclasses import replace

    from hoverlta.model.control_spec import load_control_spec

    c = scenario.controller
    if c is None:
        return None
    override = _inline_spec(ControllerSection(inputs=c.inputs, model=c.model, design="default"),
                            source)  # fmt: skip
    if c.spec is None:
        return _inline_spec(c, source)
    base = Path(source).parent if source is not None else Path(".")
    path = base / c.spec
    if not path.is_file():
        raise ScenarioError([FieldProblem("controller.spec", f"no such control specification "
                                          f"file: {str(path)!r}")], source)  # fmt: skip
    spec = load_control_spec(path)
    if c.inputs is not None:
        spec = replace(spec, inputs=override.inputs)
    if c.model is not None:
        spec = replace(spec, model=override.model)
    return spec


def parse_scenario(raw: dict, source: str | None = None) -> ScenarioFile:
    """Validate a scenario file's parsed TOML.

    Raises
    ------
    ScenarioError
        Every problem found, each with its field path.
    """
    if not raw:
        raise ScenarioError([FieldProblem("", "the scenario file is empty")], source)
    try:
        scenario = ScenarioFile.model_validate(raw)
    except ValidationError as exc:
        problems = [_reason(p) for p in problems_from_validation(exc)]
        raise ScenarioError(problems, source) from None
    if scenario.controller is not None:
        _inline_spec(scenario.controller, source)  # the inline fields, checked with the file
    return scenario


def read_scenario_text(text: str, source: str | None = None) -> ScenarioFile:
    """Parse and validate scenario TOML text.

    Raises
    ------
    ScenarioError
        A TOML syntax error, values nested too deeply, or an invalid scenario.
    """
    if not text.strip():
        raise ScenarioError([FieldProblem("", "the scenario file is empty")], source)
    deep = _scan_problem(text)
    if deep is not None:
        raise ScenarioError([FieldProblem(deep.path, deep.reason.replace(
            "a vehicle file", "a scenario file"))], source)  # fmt: skip
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError([FieldProblem("", f"TOML syntax error: {exc}")], source) from None
    except RecursionError:
        raise ScenarioError([FieldProblem("", "values nested too deeply")], source) from None
    return parse_scenario(raw, source)


def load_scenario(path: str | Path) -> ScenarioFile:
    """Read and validate a scenario file.

    Parameters
    ----------
    path : str or pathlib.Path

    Returns
    -------
    ScenarioFile

    Raises
    ------
    ScenarioError
        Missing, unreadable, too large or invalid file.
    """
    key = str(path)
    p = Path(key)

    def fail(reason: str) -> ScenarioError:
        return ScenarioError([FieldProblem("", reason)], key)

    if not p.exists():
        raise fail("no such scenario file")
    if p.is_dir():
        raise fail("is a directory, not a scenario file")
    try:
        with p.open("rb") as fh:
            data = fh.read(MAX_BYTES + 1)
    except OSError as exc:
        raise fail(f"cannot read the file ({exc.strerror})") from None
    if len(data) > MAX_BYTES:
        raise fail(f"larger than {MAX_BYTES // 1000} kB: a scenario file is a few lines")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise fail("not a UTF-8 text file") from None
    return read_scenario_text(text, key)
