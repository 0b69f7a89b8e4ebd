"""How a stored sweep value is shown: the display unit of a kind of quantity, labels, numbers.

Sweep results store SI values; pictures and messages show them in the display
units of the base vehicle (``"si"`` or ``"us"``), with angles in degrees and
control power per degree of control, as the ``hoverlta analyze`` tables.
"""

from __future__ import annotations

import math

from hoverlta.core.constants import G0
from hoverlta.model.display import SI_UNIT, to_display
from hoverlta.model.units import from_si
from hoverlta.sweeps.columns import EXTRA_KINDS

__all__ = ["display_unit_of", "format_value", "pretty_unit", "valid_kind"]


def valid_kind(kind: str | None) -> str | None:
    """The kind of quantity if hoverlta knows it, else None.

    Parameters
    ----------
    kind : str or None
        A kind of quantity as read from a file or found from a column's name.

    Returns
    -------
    str or None
        ``kind`` if it is a kind of :data:`hoverlta.model.display.SI_UNIT` or
        :data:`hoverlta.sweeps.columns.EXTRA_KINDS`, else None.
    """
    return kind if kind in SI_UNIT or kind in EXTRA_KINDS else None


def display_unit_of(kind: str | None, system: str) -> tuple[float, str]:
    """Factor from the stored SI value to the shown value, and the shown unit.

    Parameters
    ----------
    kind : str or None
        Kind of quantity of a column (:mod:`hoverlta.sweeps.columns`);
        None if not known (then the value is shown as stored, unit ``"SI"``).
    system : {"si", "us"}
        Display units.

    Returns
    -------
    tuple of (float, str)
        ``shown = stored * factor`` [shown unit per SI unit]; the unit as pint
        writes it (``"-"`` for a dimensionless quantity, ``""`` for text, flags
        and indices).
    """
    if kind is None:
        return 1.0, "SI"
    if kind in ("text", "flag", "index"):
        return 1.0, ""
    if kind in ("dimensionless", "count"):
        return 1.0, "-"
    us = system == "us"
    if kind == "weight":  # a mass given as a mass or a weight: lbf in US units, as files give it
        return (from_si(G0, "lbf"), "lbf") if us else (1.0, "kg")
    if kind == "per_length_time":  # rad/s^2 per m/s (M_w)
        return (1.0 / from_si(1.0, "ft"), "rad/(s ft)") if us else (1.0, "rad/(s m)")
    if kind in EXTRA_KINDS:
        return 1.0, EXTRA_KINDS[kind]
    factor, unit = to_display(1.0, kind, system)
    return factor, unit or "-"


def pretty_unit(unit: str) -> str:
    """A unit for a label: ``"ft/s^2/deg"`` -> ``"ft/s² per deg"``,
    ``"slug*ft^2"`` -> ``"slug ft²"``.

    Parameters
    ----------
    unit : str
        A unit as pint writes it (:func:`display_unit_of`).

    Returns
    -------
    str
        The unit with superscript powers, spaces for products and ``per deg``
        for a control power.
    """
    u = unit.replace("^2", "²").replace("^3", "³").replace("*", " ")
    if u.count("/") >= 2 and u.endswith("/deg"):
        u = u[: -len("/deg")] + " per deg"
    return u


def format_value(value: float, unit: str = "") -> str:
    """A value for a legend or title: four significant digits, no exponent between 1e-3
    and 1e7 (``format_value(6.5, "deg")`` -> ``"6.5 deg"``, ``format_value(14000, "lbf")``
    -> ``"14000 lbf"``).

    Parameters
    ----------
    value : float
        The value in the display unit [unit].
    unit : str
        Its unit as pint writes it; ``""`` or ``"-"`` for none.

    Returns
    -------
    str
        The number and its (pretty) unit.
    """
    v = float(value)
    if v == 0 or not math.isfinite(v):
        text = "0" if v == 0 else str(v)
    elif 1e-3 <= abs(v) < 1e7:
        digits = max(0, 3 - math.floor(math.log10(abs(v))))
        text = f"{v:.{digits}f}"
        if "." in text:
            text = text.rstrip("0").rstrip(".")
        if text == "-0":
            text = "0"
    else:
        text = f"{v:.4g}"
    unit = pretty_unit(unit) if unit not in ("", "-") else ""
    return f"{text} {unit}".strip()
