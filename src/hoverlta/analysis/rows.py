"""Named quantities for tables and JSON: what a result shows, with its kind."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Row:
    """One named quantity of a result.

    Attributes
    ----------
    key : str
        JSON key (names the quantity, e.g. ``"Z_DC"``).
    label : str
        Human label for tables.
    value : float or None
        Value in SI units and radians (``None``: not defined here).
    kind : str
        Kind of quantity (see :data:`hoverlta.model.display.SI_UNIT`).
    given : float or None
        The vehicle file's given value where one exists beside a computed one.
    computed : float or None
        The value hoverlta computes from geometry, where it does (shown beside
        ``given``).
    note : str
        Short remark (source, convention).
    """

    key: str
    label: str
    value: float | None
    kind: str = "dimensionless"
    given: float | None = None
    note: str = ""
    computed: float | None = None


def finite_or_none(x: float | None) -> float | None:
    """A float for JSON: ``None`` for missing or non-finite values (never NaN)."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def rows_to_dict(rows: list[Row]) -> dict[str, float | None]:
    """``{key: SI value}`` with NaN mapped to ``None``."""
    return {r.key: finite_or_none(r.value) for r in rows}


def json_ready(obj: object) -> object:
    """A JSON document with every non-finite float replaced by ``None`` (never NaN).

    Parameters
    ----------
    obj : object
        Nested dicts, lists and tuples of plain values.

    Returns
    -------
    object
        The same structure (tuples become lists).
    """
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: json_ready(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [json_ready(v) for v in obj]
    return obj
