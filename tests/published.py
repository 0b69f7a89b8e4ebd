"""Published values of the paper (tests/data/published-values.csv) and unit constants.

The CSV is a copy of shared/spec/published-values.csv; each test that checks a
published number names its ``id``. Tolerances come from the printed digits:
half a unit of the last printed digit (:func:`printed_tolerance`).
"""

from __future__ import annotations

import csv
from decimal import Decimal
from functools import lru_cache
from pathlib import Path

DATA = Path(__file__).parent / "data"

FT = 0.3048  # m
SLUG = 14.593902937206364  # kg
LBF = 4.4482216152605  # N
HP = 745.6998715822702  # W
DEG = 0.017453292519943295  # rad
KNOT = 0.5144444444444445  # m/s
G0 = 9.80665  # m/s^2


@lru_cache(maxsize=1)
def _rows() -> dict[str, dict[str, str]]:
    with open(DATA / "published-values.csv", newline="", encoding="utf-8") as fh:
        return {row["id"]: row for row in csv.DictReader(fh)}


def published(id_: str) -> float:
    """The published value with this id, as printed (paper units)."""
    return float(_rows()[id_]["value"])


def printed(id_: str) -> str:
    """The value string as printed."""
    return _rows()[id_]["value"]


def printed_tolerance(id_: str) -> float:
    """Half a unit of the last printed digit of a published value (paper units).

    ``62.7`` -> 0.05; ``3.0`` -> 0.05; ``0.016`` -> 0.0005; ``14800`` -> 50
    (trailing zeros of an integer are not significant); ``0.89e6`` -> 0.005e6.
    """
    text = printed(id_)
    d = Decimal(text)
    if "." not in text and "e" not in text.lower():
        d = d.normalize()
    return 0.5 * 10.0 ** d.as_tuple().exponent
