"""``hoverlta draw``: three views of a vehicle, its centers and its mode shapes."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.markup import escape
from rich.table import Table

from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    PayloadOpt,
    UnitsOpt,
    VehicleArg,
    check_figure_path,
    console,
    fmt,
    load_checked,
    print_json,
    print_warnings,
    run_guarded,
)
from hoverlta.cli.response import parse_quantity
from hoverlta.model.errors import problem

if TYPE_CHECKING:
    from hoverlta.drawing.layout import VehicleLayout
    from hoverlta.drawing.mode_shapes import ModeShape


def _print(lay: VehicleLayout, shapes: list[ModeShape], system: str, files: list[Path]) -> None:
    from hoverlta.model.display import to_display

    out = console()
    lu = to_display(1.0, "length", system)[1]

    def length(x: float) -> str:
        return fmt(to_display(x, "length", system)[0], 5)

    v = lay.vehicle
    out.print(f"[bold]{escape(v.name)}[/]: {escape(lay.hull.description)}, "
              f"length {length(v.hull.length)} {lu}, diameter {length(v.hull.max_diameter)} "
              f"{lu}")  # fmt: skip
    t = Table(title="Points (body axes from the CG, z down)", title_justify="left",
              show_edge=False, pad_edge=False)  # fmt: skip
    for c in ("point", f"x [{lu}]", f"y [{lu}]", f"z [{lu}]", "what"):
        t.add_column(escape(c), justify="left" if c in ("point", "what") else "right")
    for p in lay.points:
        t.add_row(p.label, *(length(float(c)) for c in p.position), escape(p.description))
    for r in lay.rotors:
        t.add_row(escape(r.name), *(length(float(c)) for c in r.center),
                  f"rotor hub, D = {length(2 * r.radius)} {lu}, "
                  f"{'ccw' if r.spin > 0 else 'cw'}")  # fmt: skip
    out.print(t)
    if shapes:
        t = Table(title="Oscillatory modes drawn", title_justify="left", show_edge=False,
                  pad_edge=False)  # fmt: skip
        for c in ("mode", "T [s]", "zeta", "view", "IC above DC", "decay/T"):
            t.add_column(escape(c), justify="left" if c in ("mode", "view") else "right")
        for s in shapes:
            h = None if s.instant_center is None else float(s.pivot[2] - s.instant_center[2])
            ic = "-" if h is None else f"{length(h)} {lu}"
            t.add_row(escape(s.name), fmt(s.period, 4), fmt(s.damping_ratio, 3), s.view, ic,
                      fmt(s.decay_per_period, 3))  # fmt: skip
        out.print(t)
    for n in lay.notes:
        out.print(f"note: {escape(n)}")
    for f in files:
        out.print(f"wrote {escape(str(f))}")


def _draw(vehicle, out, modes, centers, amplitude, snapshots, no_decay, payload, output,
          units) -> None:  # fmt: skip
    from hoverlta.analysis.hover import analyze
    from hoverlta.drawing.layout import vehicle_layout
    from hoverlta.drawing.mode_shapes import mode_shapes

    amp = parse_quantity(amplitude, "angle", "--amplitude")
    if not 0.0 < amp < 0.5 * math.pi:
        raise problem("--amplitude", f"must lie between 0 and 90 deg, got {amplitude!r}")
    if snapshots < 2 or snapshots > 12:
        raise problem("--snapshots", f"must be between 2 and 12, got {snapshots}")
    v = load_checked(vehicle, payload)
    from hoverlta.model.files import safe_file_name  # the name is text, never a path

    out = out if out is not None else Path(f"{safe_file_name(v.name)}-views.png")
    for path, option in ((out, "--out"), (modes, "--modes"), (centers, "--centers")):
        if path is not None:
            check_figure_path(path, option)
    system = units.value if units is not None else v.display_units
    a = analyze(v)
    lay = vehicle_layout(a)
    shapes = mode_shapes(a, amplitude=amp, snapshots=snapshots, decay=not no_decay, layout=lay)
    from hoverlta.plotting.mode_shapes import write_mode_shape_figure
    from hoverlta.plotting.vehicle.centers import write_centers_figure
    from hoverlta.plotting.vehicle.three_views import write_layout_figure

    if modes is not None and not shapes:  # refuse before writing anything
        raise problem("--modes", f"{v.name} has no oscillatory mode to draw (every root is "
                      "real: see hoverlta analyze)")  # fmt: skip
    files = list(write_layout_figure(lay, out, units=system))
    if centers is not None:
        files += write_centers_figure(lay, centers, units=system)
    if modes is not None:
        files += write_mode_shape_figure(shapes, modes, units=system)
    if output is OutputFormat.json:
        print_json({"files": [str(f) for f in files], "layout": lay.to_dict(),
                    "mode_shapes": [s.to_dict() for s in shapes]})  # fmt: skip
    else:
        _print(lay, shapes, system, files)
    print_warnings(a.warnings())


def draw_cmd(
    vehicle: VehicleArg,
    out: Annotated[
        Path | None,
        typer.Option(
            "--out", "-o", help="Three views of the vehicle (.png or .svg; default NAME-views.png)."
        ),
    ] = None,
    modes: Annotated[
        Path | None,
        typer.Option("--modes", help="Also draw the mode shapes (.png or .svg)."),
    ] = None,
    centers: Annotated[
        Path | None,
        typer.Option("--centers", help="Also draw the CG, CB, DC and IC close up (.png or .svg)."),
    ] = None,
    amplitude: Annotated[
        str, typer.Option("--amplitude", help='Exaggerated mode amplitude at t = 0, e.g. "10 deg".')
    ] = "10 deg",
    snapshots: Annotated[
        int, typer.Option("--snapshots", help="Snapshots per mode over one period (2-12).")
    ] = 5,
    no_decay: Annotated[
        bool, typer.Option("--no-decay", help="Draw the undamped mode shape (no decay).")
    ] = False,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
) -> None:
    """Draw a vehicle to scale (side, top, front): hull, tail, rotors, CG, CB, DCs and ICs.

    With --modes, also a strip of snapshots over one period of each oscillatory
    mode with its eigenvector table; with --centers, the paper's Fig. 2 close up.
    """
    run_guarded(_draw, vehicle, out, modes, centers, amplitude, snapshots, no_decay, payload,
                output, units)  # fmt: skip
