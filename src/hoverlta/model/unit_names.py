"""The unit names hoverlta reads without pint, and the script that tabulates them from pint.

:data:`UNIT_NAMES` maps each accepted name to its definition in pint's words.
Running this module asks pint for each definition's SI factor and dimension and
writes them to :mod:`hoverlta.model.unit_table`, the table that
:mod:`hoverlta.model.units` reads at run time (pint stays the source of truth;
``tests/test_units.py`` checks every entry against it)::

    python -m hoverlta.model.unit_names          # rewrite src/hoverlta/model/unit_table.py
    python -m hoverlta.model.unit_names --check  # exit 1 if the file is out of date

Add a name here (and run the command) when users need it; any other name pint
knows still works, through pint, at the cost of importing it (about 0.4 s).
The US short ton is deliberately absent under the name ``ton``
(:data:`hoverlta.model.units.AMBIGUOUS`).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

#: name hoverlta accepts -> the same unit as pint defines it
UNIT_NAMES: dict[str, str] = {
    # length
    "m": "meter",
    "meter": "meter",
    "meters": "meter",
    "metre": "meter",
    "metres": "meter",
    "mm": "millimeter",
    "millimeter": "millimeter",
    "millimeters": "millimeter",
    "millimetre": "millimeter",
    "millimetres": "millimeter",
    "cm": "centimeter",
    "centimeter": "centimeter",
    "centimeters": "centimeter",
    "centimetre": "centimeter",
    "centimetres": "centimeter",
    "km": "kilometer",
    "kilometer": "kilometer",
    "kilometers": "kilometer",
    "kilometre": "kilometer",
    "kilometres": "kilometer",
    "in": "inch",
    "inch": "inch",
    "inches": "inch",
    "ft": "foot",
    "foot": "foot",
    "feet": "foot",
    "kft": "kilofoot",
    "yd": "yard",
    "yard": "yard",
    "yards": "yard",
    "mi": "mile",
    "mile": "mile",
    "miles": "mile",
    "nmi": "nautical_mile",
    "nautical_mile": "nautical_mile",
    "nautical_miles": "nautical_mile",
    # volume
    "L": "liter",
    "liter": "liter",
    "liters": "liter",
    "litre": "liter",
    "litres": "liter",
    # mass
    "kg": "kilogram",
    "kilogram": "kilogram",
    "kilograms": "kilogram",
    "g": "gram",
    "gram": "gram",
    "grams": "gram",
    "t": "metric_ton",
    "tonne": "metric_ton",
    "tonnes": "metric_ton",
    "metric_ton": "metric_ton",
    "metric_tons": "metric_ton",
    "lb": "pound",
    "lbs": "pound",
    "lbm": "pound",
    "pound": "pound",
    "pounds": "pound",
    "slug": "slug",
    "slugs": "slug",
    "short_ton": "short_ton",
    "short_tons": "short_ton",
    "long_ton": "long_ton",
    "long_tons": "long_ton",
    # force
    "N": "newton",
    "newton": "newton",
    "newtons": "newton",
    "kN": "kilonewton",
    "kilonewton": "kilonewton",
    "kilonewtons": "kilonewton",
    "MN": "meganewton",
    "meganewton": "meganewton",
    "meganewtons": "meganewton",
    "lbf": "pound_force",
    "pound_force": "pound_force",
    "kip": "kip",
    "kips": "kip",
    "kgf": "kilogram_force",
    # power
    "W": "watt",
    "watt": "watt",
    "watts": "watt",
    "kW": "kilowatt",
    "kilowatt": "kilowatt",
    "kilowatts": "kilowatt",
    "MW": "megawatt",
    "megawatt": "megawatt",
    "megawatts": "megawatt",
    "hp": "horsepower",
    "horsepower": "horsepower",
    # pressure
    "Pa": "pascal",
    "pascal": "pascal",
    "kPa": "kilopascal",
    "psf": "pound_force / foot ** 2",
    "psi": "pound_force / inch ** 2",
    # time
    "s": "second",
    "sec": "second",
    "second": "second",
    "seconds": "second",
    "ms": "millisecond",
    "min": "minute",
    "minute": "minute",
    "minutes": "minute",
    "h": "hour",
    "hr": "hour",
    "hour": "hour",
    "hours": "hour",
    # angle
    "rad": "radian",
    "radian": "radian",
    "radians": "radian",
    "deg": "degree",
    "degree": "degree",
    "degrees": "degree",
    "rev": "revolution",
    "revolution": "revolution",
    "revolutions": "revolution",
    "turn": "turn",
    "turns": "turn",
    # angular velocity and frequency
    "rpm": "revolution / minute",
    "Hz": "hertz",
    "hertz": "hertz",
    # speed
    "knot": "knot",
    "knots": "knot",
    "kt": "knot",
    "kn": "knot",
    "mph": "mile / hour",
}

#: pint base unit -> index in the table's dimension exponents (length, mass, time, angle)
BASE_UNITS = {"meter": 0, "kilogram": 1, "second": 2, "radian": 3}

TABLE_PATH = Path(__file__).with_name("unit_table.py")


def pint_entry(definition: str, ureg=None) -> tuple[float, int, int, int, int]:
    """SI factor and dimension exponents of a unit, as pint computes them.

    Parameters
    ----------
    definition : str
        A unit in pint's syntax (``"foot"``, ``"revolution / minute"``).
    ureg : pint.UnitRegistry, optional
        The registry to ask (a new default one if None).

    Returns
    -------
    tuple of (float, int, int, int, int)
        ``factor`` [SI unit per unit] (1 ft = 0.3048 m) and the exponents of
        length, mass, time and angle (radian) of the SI unit.

    Raises
    ------
    ValueError
        The unit is not multiplicative or has a base unit other than m, kg, s, rad.
    """
    if ureg is None:
        import pint

        ureg = pint.UnitRegistry()
    units = ureg.parse_units(definition)
    base = ureg.Quantity(1.0, units).to_base_units()
    if ureg.Quantity(0.0, units).to_base_units().magnitude != 0.0:
        raise ValueError(f"{definition!r} is not a multiplicative unit")
    dims = [0, 0, 0, 0]
    for name, exponent in base.unit_items():
        if name not in BASE_UNITS or exponent != int(exponent):
            raise ValueError(f"{definition!r} has the base unit {name}**{exponent}")
        dims[BASE_UNITS[name]] = int(exponent)
    return (float(base.magnitude), *dims)


def table_text() -> str:
    """The text of :mod:`hoverlta.model.unit_table` made from pint now."""
    import pint

    ureg = pint.UnitRegistry()
    lines = [
        '"""Unit names hoverlta reads without pint: SI factor and dimension exponents.',
        "",
        f"Generated from pint {pint.__version__} by ``python -m hoverlta.model.unit_names``"
        " from its",
        "``UNIT_NAMES``; do not edit by hand (``tests/test_units.py`` checks every entry",
        "against pint).",
        '"""',
        "",
        "#: name -> (factor [SI unit per unit], exponents of length, mass, time, angle)",
        "UNITS: dict[str, tuple[float, int, int, int, int]] = {",
    ]
    for name, definition in UNIT_NAMES.items():
        factor, *dims = pint_entry(definition, ureg)
        lines.append(f'    "{name}": ({factor!r}, {", ".join(str(d) for d in dims)}),')
    lines.append("}")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Write (or with ``--check`` compare) the unit table; return the exit code."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only compare, write nothing")
    args = parser.parse_args(argv)
    text = table_text()
    current = TABLE_PATH.read_text(encoding="utf-8") if TABLE_PATH.exists() else ""
    if args.check:
        if text != current:
            print(f"{TABLE_PATH} is out of date: run python -m hoverlta.model.unit_names")
            return 1
        print(f"{TABLE_PATH} is up to date ({len(UNIT_NAMES)} names)")
        return 0
    from hoverlta.model.files import write_text_atomically

    write_text_atomically(TABLE_PATH, text)
    print(f"wrote {TABLE_PATH} ({len(UNIT_NAMES)} names)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
