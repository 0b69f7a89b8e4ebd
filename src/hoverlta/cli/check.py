"""``hoverlta check``: a vehicle against design requirements, pass or fail (exit 1 on fail)."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    PayloadOpt,
    UnitsOpt,
    VehicleArg,
    console,
    load_checked,
    print_json,
    run_guarded,
)
from hoverlta.model.errors import problem

EXIT_FAILED = 1

LimitOpt = Annotated[
    list[str] | None,
    typer.Option("--limit", help='Requirement COLUMN OP VALUE, e.g. "pitch_damping_ratio>=0.05", '
                 '"thrust_margin>=2000 lbf" (repeat; the columns of a sweep).'),
]  # fmt: skip


def _check(vehicle, limits, payload, output, units) -> bool:
    if not limits:
        raise problem("--limit", 'give at least one requirement, e.g. "pitch_damping_ratio>=0.05"')
    v = load_checked(vehicle, payload)
    system = units.value if units is not None else v.display_units
    from hoverlta.sweeps.requirements import check_requirements

    r = check_requirements(v, list(limits))
    if output is OutputFormat.json:
        print_json(r.to_dict(system))
        return r.passed
    t = Table(title=f"{escape(v.name)}: design requirements", title_justify="left",
              show_edge=False, pad_edge=False)  # fmt: skip
    for c in ("requirement", "value", "result"):
        t.add_column(c, justify="left" if c == "requirement" else "right")
    for c in r.checks:
        mark = "[green]pass[/]" if c.passed else "[bold red]FAIL[/]"
        t.add_row(escape(c.limit.shown(system)), escape(c.shown_value(system)), mark)
    out = console()
    out.print(t)
    if r.reason:
        out.print(f"the vehicle cannot be trimmed: {escape(r.reason)}")
    n_fail = sum(not c.passed for c in r.checks)
    out.print("all requirements met" if r.passed else f"{n_fail} of {len(r.checks)} not met")
    return r.passed


def check_cmd(
    vehicle: VehicleArg,
    limit: LimitOpt = None,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
) -> None:
    """Check a vehicle against requirements (the figures of a sweep); exit 1 if one fails."""
    if not run_guarded(_check, vehicle, limit, payload, output, units):
        raise typer.Exit(EXIT_FAILED)
