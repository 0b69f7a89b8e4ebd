"""The vehicle file schema (TOML), validated with pydantic.

Unknown fields are refused (a typo must not pass silently); every dimensional
value carries its unit and is converted to SI here. The schema mirrors the
sections of a vehicle file; :mod:`hoverlta.model.build` turns a validated file
into a :class:`hoverlta.model.vehicle.Vehicle`. The file format is documented in
docs/vehicle-file.md.
"""

from __future__ import annotations

import math
import re
from typing import Annotated, Literal

from pydantic import BaseModel, BeforeValidator, Field, field_validator, model_validator

from hoverlta.core.constants import G0
from hoverlta.model.fields import (
    STRICT,
    AirDensity,
    Blades,
    FinCount,
    Fraction,
    HullLength,
    Inertia,
    Length,
    LiftSlope,
    Limits,
    NonNegativeForce,
    NonNegativeInertia,
    NonNegativeLength,
    NonNegativeMass,
    PositiveAngularVelocity,
    PositiveForce,
    PositiveInertia,
    PositiveLength,
    PositiveMass,
    PositiveSpecificLift,
    PositiveVolume,
    ProfileDrag,
    RotorPower,
    TwistAngle,
    number,
    shown,
    si_mass_or_weight,
    si_value,
)

MAX_ROTORS = 64
"""Most rotors a vehicle file may have [-]."""


def _altitude(value: object) -> float:
    h = si_value(value, "length")
    if not -610.0 <= h <= 20_000.0:
        raise ValueError(f"the standard atmosphere covers -610 m to 20 km, got {h:g} m")
    return h


Altitude = Annotated[float, BeforeValidator(_altitude)]


_PAYLOAD = Limits("mass", "nonnegative")


def _payload(value: object) -> float:
    return _PAYLOAD.check(si_mass_or_weight(value, G0))


PayloadMass = Annotated[float, BeforeValidator(_payload), _PAYLOAD]


class VehicleSection(BaseModel):
    """The ``[vehicle]`` table: name, display units and model options (docs/vehicle-file.md)."""

    model_config = STRICT
    name: str = Field(min_length=1)
    description: str = ""
    units: Literal["si", "us"] = "si"
    rotor_model: Literal["annular", "uniform"] = "annular"
    dc_convention: Literal["consistent", "paper"] = "consistent"
    notes: list[str] = Field(default_factory=list)


class AtmosphereSection(BaseModel):
    """The ``[atmosphere]`` table: air density or altitude, exactly one (docs/vehicle-file.md)."""

    model_config = STRICT
    density: AirDensity | None = None
    altitude: Altitude | None = None

    @model_validator(mode="after")
    def _one_of(self):
        if (self.density is None) == (self.altitude is None):
            raise ValueError("give exactly one of 'density' or 'altitude'")
        return self


class HullSection(BaseModel):
    """The ``[hull]`` table: length, maximum diameter, volume and shape (docs/vehicle-file.md)."""

    model_config = STRICT
    length: HullLength
    max_diameter: HullLength
    volume: PositiveVolume
    shape: Literal["spheroid", "custom"] = "spheroid"
    profile: list[tuple[float, float]] | None = None

    @model_validator(mode="after")
    def _prolate(self):
        if self.shape == "spheroid" and self.length < self.max_diameter:
            raise ValueError("a spheroid hull needs length >= max_diameter (prolate)")
        return self

    @field_validator("profile")
    @classmethod
    def _outline(cls, value):
        if value is not None:
            _check_profile(value)
        return value

    @model_validator(mode="after")
    def _profile(self):
        if self.profile is not None and self.shape != "custom":
            raise ValueError("'profile' is only used with shape = 'custom' (a spheroid's outline "
                             "is its equation)")  # fmt: skip
        return self


def _check_profile(profile: list[tuple[float, float]]) -> None:
    """A hull profile: [x/L from the nose, r/(D_m/2)] pairs along the hull."""
    if len(profile) < 3:
        raise ValueError("'profile' needs at least 3 [x/L, r/R] points, nose to tail")
    xs = [p[0] for p in profile]
    rs = [p[1] for p in profile]
    if not all(math.isfinite(v) for v in xs + rs):
        raise ValueError("'profile' values must be finite numbers")
    if xs[0] != 0.0 or xs[-1] != 1.0:
        raise ValueError("'profile' x/L must run from 0 (nose) to 1 (tail)")
    if any(b <= a for a, b in zip(xs, xs[1:], strict=False)):
        raise ValueError("'profile' x/L must increase strictly")
    if min(rs) < 0.0 or abs(max(rs) - 1.0) > 1e-6:
        raise ValueError("'profile' r/R must lie in [0, 1] with largest value 1 (R = "
                         "max_diameter / 2)")  # fmt: skip
    pinched = [i for i, r in enumerate(rs[1:-1], start=1) if r == 0.0]
    if pinched:
        raise ValueError(f"'profile' point {pinched[0]} has r/R = 0 between the ends: the "
                         "outline would touch the axis and cut the hull in two (only the "
                         "nose and tail points may be on the axis)")  # fmt: skip


class MassSection(BaseModel):
    """The ``[mass]`` table: empty weight or mass, payload and inertias (docs/vehicle-file.md)."""

    model_config = STRICT
    empty_weight: PositiveForce | None = None
    empty_mass: PositiveMass | None = None
    payload: PayloadMass = 0.0
    I_xx: PositiveInertia
    I_yy: PositiveInertia
    I_zz: PositiveInertia
    I_xz: Inertia = 0.0

    @model_validator(mode="after")
    def _one_of(self):
        if (self.empty_weight is None) == (self.empty_mass is None):
            raise ValueError("give exactly one of 'empty_weight' or 'empty_mass'")
        return self


class BuoyancySection(BaseModel):
    """The ``[buoyancy]`` table: buoyant force or gas lift, and the CB (docs/vehicle-file.md)."""

    model_config = STRICT
    buoyant_force: NonNegativeForce | None = None
    gas_volume: PositiveVolume | None = None
    lift_per_volume: PositiveSpecificLift | None = None
    Z_B: Length
    X_B: Length = 0.0

    @model_validator(mode="after")
    def _one_of(self):
        by_gas = self.gas_volume is not None or self.lift_per_volume is not None
        if by_gas and (self.gas_volume is None or self.lift_per_volume is None):
            raise ValueError("'gas_volume' and 'lift_per_volume' go together")
        if by_gas == (self.buoyant_force is not None):
            raise ValueError(
                "give either 'buoyant_force' or both 'gas_volume' and 'lift_per_volume'"
            )
        return self


class AddedMassSection(BaseModel):
    """Optional ``[added_mass]`` table: hull added-mass overrides (docs/vehicle-file.md)."""

    model_config = STRICT
    M_Ax: NonNegativeMass | None = None
    M_Ay: NonNegativeMass | None = None
    M_Az: NonNegativeMass | None = None
    I_A: NonNegativeInertia | None = None


class FinsSection(BaseModel):
    """The optional ``[tail.fins]`` table: tail fin geometry (docs/vehicle-file.md)."""

    model_config = STRICT
    root_chord: PositiveLength
    tip_chord: NonNegativeLength
    span: PositiveLength
    vertical: FinCount = 2
    horizontal: FinCount = 2
    factor_3d: number("positive", 1.0, "it reduces the two-dimensional strip value") = 0.8


Axis = Literal["roll", "pitch", "yaw"]


class TailSection(BaseModel):
    """The ``[tail]`` table: tail arm and added masses (docs/vehicle-file.md)."""

    model_config = STRICT
    arm: Length
    added_mass: NonNegativeMass | None = None
    added_inertia: NonNegativeInertia | None = None
    added_inertia_axes: list[Axis] = Field(default_factory=lambda: ["roll"], min_length=1)
    fins: FinsSection | None = None

    @model_validator(mode="after")
    def _source(self):
        if self.added_mass is None and self.fins is None:
            raise ValueError("give the tail's 'added_mass' or its [tail.fins] geometry")
        return self


class RotorDefaults(BaseModel):
    """Rotor fields shared by all rotors (any may be overridden per rotor)."""

    model_config = STRICT
    spin: Literal["ccw", "cw"] | None = None
    diameter: PositiveLength | None = None
    blades: Blades | None = None
    solidity: Fraction | None = None
    lift_slope: LiftSlope | None = None
    rotor_speed: PositiveAngularVelocity | None = None
    twist_law: Literal["hyperbolic", "linear", "tabulated"] | None = None
    twist: TwistAngle | None = None
    twist_table: list[tuple[float, TwistAngle]] | None = None
    figure_of_merit: Fraction | None = None
    transmission_efficiency: Fraction | None = None
    installed_power: RotorPower | None = None
    profile_drag_coefficient: ProfileDrag | None = None


class RotorSection(BaseModel):
    """A ``[[rotors]]`` table, ``[rotor_defaults]`` merged in (docs/vehicle-file.md)."""

    model_config = STRICT
    #: letters, digits, ``_`` and ``-``: a rotor's name becomes its input names
    #: (``<rotor>_collective``, python-control allows no dots) and sweep parameter paths
    #: (``rotor.<name>.diameter``)
    name: str = Field(min_length=1)
    x: Length
    y: Length
    z: Length
    spin: Literal["ccw", "cw"]
    diameter: PositiveLength
    blades: Blades
    solidity: Fraction
    lift_slope: LiftSlope
    rotor_speed: PositiveAngularVelocity
    twist_law: Literal["hyperbolic", "linear", "tabulated"] = "hyperbolic"
    twist: TwistAngle = 0.0
    twist_table: list[tuple[float, TwistAngle]] | None = None
    figure_of_merit: Fraction
    transmission_efficiency: Fraction
    installed_power: RotorPower
    profile_drag_coefficient: ProfileDrag = 0.01

    @field_validator("name")
    @classmethod
    def _name(cls, value: str) -> str:
        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_-]{0,63}", value):
            raise ValueError(
                f"{value!r}: a rotor name starts with a letter and has only letters, digits, "
                "'_' and '-' (at most 64)"
            )
        return value

    @model_validator(mode="after")
    def _table(self):
        if self.twist_law != "tabulated" and self.twist_table is not None:
            raise ValueError("twist_table is only used with twist_law = 'tabulated'")
        if self.twist_law == "tabulated" and self.twist != 0.0:
            raise ValueError("with twist_law = 'tabulated' the twist is the table: drop 'twist'")
        if self.twist_law == "tabulated":
            if not self.twist_table or len(self.twist_table) < 2:
                raise ValueError("twist_law 'tabulated' needs a twist_table of >= 2 [x, angle]")
            xs = [p[0] for p in self.twist_table]
            if any(b <= a for a, b in zip(xs, xs[1:], strict=False)) or xs[0] < 0 or xs[-1] > 1:
                raise ValueError("twist_table x must increase strictly within [0, 1]")
        return self


MAX_GEARING = 1000.0
"""Largest mixing gearing accepted [-] (``"1 rad"`` per degree of mixing is 57.3)."""


def _gearing(value: object) -> float:
    """A mixing weight: a plain gearing ratio, or the deflection per degree of mixing."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        if isinstance(value, int) and abs(value) > 1e308:
            raise ValueError(f"number too large: {shown(value)}")
        if not math.isfinite(value):
            raise ValueError(f"value must be finite, got {value!r}")
        gearing = float(value)
    else:
        # "0.73 deg" is read as in the paper's Table 2: 0.73 deg of control per deg of mixing
        gearing = si_value(value, "angle") / (math.pi / 180.0)
    if abs(gearing) > MAX_GEARING:
        raise ValueError(f"a gearing (control per unit of mixing) of at most {MAX_GEARING:g} in "
                         f"size; '1 rad' per degree is 57.3; got {gearing:.4g}")  # fmt: skip
    return gearing


ControlMap = dict[str, Annotated[float, BeforeValidator(_gearing)]]


class MixingSection(BaseModel):
    """One ``[[mixings]]`` table: a named mixing's control weights (docs/vehicle-file.md)."""

    model_config = STRICT
    name: str = Field(min_length=1)
    description: str = ""
    collective: ControlMap = Field(default_factory=dict)
    longitudinal_cyclic: ControlMap = Field(default_factory=dict)
    lateral_cyclic: ControlMap = Field(default_factory=dict)


class VehicleFile(BaseModel):
    """A whole vehicle file."""

    model_config = STRICT
    vehicle: VehicleSection
    atmosphere: AtmosphereSection
    hull: HullSection
    mass: MassSection
    buoyancy: BuoyancySection
    added_mass: AddedMassSection = AddedMassSection()
    tail: TailSection
    rotor_defaults: RotorDefaults = RotorDefaults()
    rotors: list[RotorSection] = Field(min_length=1, max_length=MAX_ROTORS)
    mixings: list[MixingSection] = Field(default_factory=list)
