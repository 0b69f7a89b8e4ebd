"""``hoverlta report``: a design-review report of one vehicle (HTML, figures, JSON)."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

from hoverlta.cli.check import LimitOpt
from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    PayloadOpt,
    UnitsOpt,
    VehicleArg,
    console,
    err_console,
    load_checked,
    print_json,
    print_warnings,
    run_guarded,
)


def _run(vehicle, out, payload, output, units, limits) -> None:
    from hoverlta.model.files import safe_file_name
    from hoverlta.report.vehicle_report import build_vehicle_report

    v = load_checked(vehicle, payload)
    full = load_checked(vehicle, None) if payload is not None else None  # drag calibration
    # the vehicle's name is text: the default directory is a safe file name in the current one;
    # where the report may go (new, empty or a previous report) build_vehicle_report checks
    out = out if out is not None else f"{safe_file_name(v.name)}-report"

    with Progress(TextColumn("{task.description}", markup=False), BarColumn(), TimeElapsedColumn(),
                  console=err_console(), transient=True) as bar:  # fmt: skip
        task = bar.add_task("starting", total=1)

        def progress(step: str, done: int, total: int) -> None:
            bar.update(task, description=step, completed=done, total=total)

        result = build_vehicle_report(v, out, source=str(vehicle),
                                      units=None if units is None else units.value,
                                      progress=progress, limits=limits,
                                      calibration_vehicle=full)  # fmt: skip
    if output is OutputFormat.json:
        reqs = result.requirements
        print_json({"report": str(result.index), "figures": result.figures,
                    "skipped": result.skipped, "seconds": result.seconds,
                    "requirements": None if reqs is None else reqs.to_dict()})  # fmt: skip
        print_warnings(result.warnings)
        return
    c = console()
    for s in result.skipped:
        c.print(f"not drawn: {escape(s)}")
    c.print(f"{len(result.figures)} figure files, analysis.json, mass.json, layout.json; "
            f"{result.seconds:.1f} s")  # fmt: skip
    if result.requirements is not None:
        r = result.requirements
        failed = [c.limit.text for c in r.checks if not c.passed]
        c.print("requirements: all met" if not failed else
                f"requirements not met: {escape(', '.join(failed))}")  # fmt: skip
    c.print(f"report: {escape(str(result.index))}")
    print_warnings(result.warnings)


def report_cmd(
    vehicle: VehicleArg,
    out: Annotated[
        str | None,
        typer.Option(
            "--out",
            "-o",
            help="Report directory: new, empty or a previous report (default NAME-report).",
        ),
    ] = None,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
    limit: LimitOpt = None,
) -> None:
    """Design-review report of a vehicle: drawings, masses, trim, modes, control, responses."""
    run_guarded(_run, vehicle, out, payload, output, units, limit)
