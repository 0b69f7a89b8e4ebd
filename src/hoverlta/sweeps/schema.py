"""The pydantic schema of a sweep definition file: its sections and their fields.

One reason: the shape of the TOML (which tables and keys exist, their types
and simple bounds), checked by pydantic as strictly as a vehicle file
(:mod:`hoverlta.model.schema`): unknown keys are refused, and nothing is
coerced — a flag is ``true`` or ``false`` (not ``"yes"``, ``"true"`` or ``1``),
a count a whole number (not ``true``, ``3.0`` or ``"3"``), a value a quantity
text or a number (not a flag). What the values mean (units, grids,
distributions) is checked in :mod:`hoverlta.sweeps.values` and
:mod:`hoverlta.sweeps.parse`.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field

from hoverlta.model.fields import PositiveNumber

__all__ = [
    "DEFAULT_CHUNK",
    "MAX_CHUNK",
    "MAX_VARIANTS",
    "ParameterSection",
    "SweepFile",
    "SweepSection",
    "check_chunk_size",
]

DEFAULT_CHUNK = 32768
"""Variants per chunk unless the file or ``--chunk-size`` says otherwise [-]."""

MAX_CHUNK = 262_144
"""Largest chunk [-], in the file and on the command line alike: a chunk's arrays and
table take about 2-3 kB per variant (bundled vehicles), so at most about 0.8 GB."""

MAX_VARIANTS = 10**12
"""Largest number of variants of a sweep, and of values of one grid parameter [-]."""

STRICT = ConfigDict(extra="forbid", frozen=True)


def _toml(value: object) -> str:
    """A value as it is written in TOML, for messages."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, list | tuple):
        return "an array"
    if isinstance(value, dict):
        return "a table"
    return repr(value)


def _quantity(value: object) -> object:
    if isinstance(value, bool) or not isinstance(value, str | int | float):
        raise ValueError(f'expected a value with its unit (e.g. "6 ft") or a number, '
                         f"got {_toml(value)}")  # fmt: skip
    return value


def _flag(value: object) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"expected true or false, got {_toml(value)}")
    return value


def _text(value: object) -> str:
    if not isinstance(value, str):
        raise ValueError(f"expected a text in quotes, got {_toml(value)}")
    return value


def check_chunk_size(value: object, minimum: int = 1, maximum: int = MAX_CHUNK) -> int:
    """A chunk size (or another count) as the file and the command line accept it.

    Parameters
    ----------
    value : object
        The value given.
    minimum, maximum : int
        Allowed range [-].

    Returns
    -------
    int

    Raises
    ------
    ValueError
        Not a whole number (``true``, ``3.0``, ``"3"``), or outside the range.
    """
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError(f"expected a whole number, got {_toml(value)}")
    if value < minimum:
        raise ValueError(f"must be at least {minimum}, got {value}")
    if value > maximum:
        raise ValueError(f"must be at most {maximum:,}, got {value:,}")
    return value


def _count(minimum: int, maximum: int):
    """An annotated whole number in ``[minimum, maximum]`` (no floats, flags or texts)."""
    return Annotated[int, BeforeValidator(lambda v: check_chunk_size(v, minimum, maximum))]


Quantity = Annotated[str | int | float, BeforeValidator(_quantity)]
Flag = Annotated[bool, BeforeValidator(_flag)]
Text = Annotated[str, BeforeValidator(_text)]


class SweepSection(BaseModel):
    """The ``[sweep]`` table: name, base vehicle, seed, samples, chunks (docs/sweeps.md)."""

    model_config = STRICT
    name: Text = Field(min_length=1)
    description: Text = ""
    base: Text | None = None
    seed: _count(0, 2**63 - 1) = 0
    samples: _count(1, MAX_VARIANTS) | None = None
    chunk_size: _count(1, MAX_CHUNK) = DEFAULT_CHUNK
    rotor_model: Literal["annular", "uniform"] | None = None
    dc_convention: Literal["consistent", "paper"] | None = None
    max_thrust: Flag = True
    coupled: Flag = False


class ParameterSection(BaseModel):
    """One ``[[parameters]]`` table: a grid, list or random parameter (docs/sweeps.md)."""

    model_config = STRICT
    name: Text = Field(min_length=1)
    # grid
    start: Quantity | None = None
    stop: Quantity | None = None
    num: _count(1, MAX_VARIANTS) | None = None
    step: Quantity | None = None
    spacing: Literal["linear", "log"] = "linear"
    # list
    values: list[Quantity] | None = Field(default=None, min_length=1)
    # random
    distribution: Literal["uniform", "normal", "lognormal"] | None = None
    low: Quantity | None = None
    high: Quantity | None = None
    mean: Quantity | None = None
    std: Quantity | None = None
    median: Quantity | None = None
    sigma: PositiveNumber | None = None


class SweepFile(BaseModel):
    """A whole sweep file: its ``[sweep]`` table and ``[[parameters]]`` tables (docs/sweeps.md)."""

    model_config = STRICT
    sweep: SweepSection
    parameters: list[ParameterSection] = Field(min_length=1)
