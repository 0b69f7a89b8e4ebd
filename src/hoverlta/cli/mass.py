"""``hoverlta mass``: mass properties, added masses, dynamic and instant centers."""

from __future__ import annotations

from rich.markup import escape

from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    PayloadOpt,
    UnitsOpt,
    VehicleArg,
    console,
    load_checked,
    print_json,
    print_warnings,
    rows_table,
    run_guarded,
)

TITLES = {
    "totals": "Mass and buoyancy",
    "primed": "Masses and inertias with added mass, about the CG",
    "dynamic_center": "Dynamic centers (Eqs. 4-6) and inertias about them",
    "springs": "Attitude springs and undamped frequencies",
    "instant_centers": "Instant centers of the oscillatory modes",
}


def added_mass_title(method: str) -> str:
    """The added-mass table's title, naming the hull's method (``AddedMasses.method``)."""
    from hoverlta.analysis.added_mass import HULL_METHODS

    return f"Added masses (hull: {HULL_METHODS[method]}; given values override)"


def _mass(vehicle: str, payload: str | None, output: OutputFormat, units) -> None:
    from hoverlta.analysis.mass import analyze_mass

    v = load_checked(vehicle, payload)
    result = analyze_mass(v)
    if output is OutputFormat.json:
        print_json(result.to_dict())
    else:
        system = units.value if units is not None else v.display_units
        out = console()
        out.print(f"[bold]{escape(v.name)}[/]: {escape(v.description)}")
        titles = TITLES | {"added_mass": added_mass_title(result.added.method)}
        for key, rows in result.sections().items():
            out.print()
            out.print(rows_table(titles[key], rows, system, show_given=(key == "added_mass")))
    print_warnings(result.warnings())


def mass(
    vehicle: VehicleArg,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
) -> None:
    """Mass properties, added masses, dynamic centers and instant centers."""
    run_guarded(_mass, vehicle, payload, output, units)
