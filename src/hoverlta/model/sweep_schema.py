"""The pydantic schema of a sweep definition file: its sections and their fields.

One reason: the shape of the TOML (which tables and keys exist, their types
and simple bounds), checked by pydantic; unknown keys are refused. What the
values mean (units, grids, distributions) is checked in
:mod:`hoverlta.model.sweep_values` and :mod:`hoverlta.model.sweep_parse`.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

__all__ = ["DEFAULT_CHUNK", "ParameterSection", "SweepFile", "SweepSection"]

DEFAULT_CHUNK = 32768

STRICT = ConfigDict(extra="forbid", frozen=True)
Raw = str | int | float


class SweepSection(BaseModel):
    """The ``[sweep]`` table: name, base vehicle, seed, samples, chunks (docs/sweeps.md)."""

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
    coupled: bool = False


class ParameterSection(BaseModel):
    """One ``[[parameters]]`` table: a grid, list or random parameter (docs/sweeps.md)."""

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
    """A whole sweep file: its ``[sweep]`` table and ``[[parameters]]`` tables (docs/sweeps.md)."""

    model_config = STRICT
    sweep: SweepSection
    parameters: list[ParameterSection] = Field(min_length=1)
