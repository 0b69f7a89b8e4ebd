"""``hoverlta steady``: steady climb with hull drag and the balanced lateral gust (Fig. 4)."""

from __future__ import annotations

import math
from pathlib import Path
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


def _table(title: str, *columns: str) -> Table:
    t = Table(title=escape(title), title_justify="left", show_edge=False, pad_edge=False)
    for i, c in enumerate(columns):
        t.add_column(escape(c), justify="left" if i == 0 else "right")
    return t


def _steady(
    vehicle, payload, drag_coefficient, reference_area, gust, cyclic, plot, output, units
) -> None:
    import numpy as np

    from hoverlta.analysis.hover import analyze
    from hoverlta.analysis.steady_states import figure4_steady_states
    from hoverlta.model.display import to_display
    from hoverlta.model.units import from_si

    if plot is not None:
        check_figure_path(Path(plot), "--plot")
    v = load_checked(vehicle, payload)
    kwargs = {}
    if drag_coefficient is not None:
        if not (math.isfinite(drag_coefficient) and drag_coefficient >= 0.0):
            raise problem("--drag-coefficient", "must be a finite number >= 0")
        kwargs["drag_coefficient"] = drag_coefficient
    if reference_area is not None:
        kwargs["reference_area"] = parse_quantity(reference_area, "area", "--reference-area")
        if kwargs["reference_area"] <= 0.0:
            raise problem("--reference-area", "must be positive")
    if gust is not None:
        kwargs["calibration_gust_speed"] = parse_quantity(gust, "speed", "--calibration-gust")
        if kwargs["calibration_gust_speed"] <= 0.0:
            raise problem("--calibration-gust", "must be positive")
    if cyclic is not None:
        kwargs["calibration_cyclic"] = parse_quantity(cyclic, "angle", "--calibration-cyclic")
    if payload is not None:  # the calibrating claim refers to the file's (full) payload
        kwargs["calibration_vehicle"] = load_checked(vehicle, None)
    a = analyze(v)
    curves = figure4_steady_states(a, **kwargs)
    system = units.value if units is not None else v.display_units
    written = []
    if plot is not None:
        from hoverlta.plotting.steady import write_steady_figure

        written = write_steady_figure(curves, plot, units="us" if system == "us" else "si")
    if output is OutputFormat.json:
        data = curves.to_dict()
        data["plot"] = [str(p) for p in written]
        print_json(data)
        print_warnings(a.warnings())
        return
    out = console()
    vc, g = curves.vertical, curves.gust
    su = to_display(1.0, "speed", system)[1]
    out.print(f"[bold]{escape(v.name)}[/]: steady translation with hull cross-flow drag (Fig. 4)")
    out.print(f"drag: {escape(curves.calibration_note)}")
    per_deg = to_display(vc.climb_per_radian * math.pi / 180.0, "speed", system)[0]
    out.print(
        f"climb per degree of collective on all rotors, no drag: {fmt(per_deg, 4)} {su}; "
        f"heave time constant {fmt(vc.heave_time_constant, 4)} s"
    )
    t = _table(
        "Steady climb rate vs collective on all rotors",
        "collective [deg]",
        f"no drag [{su}]",
        f"with drag [{su}]",
    )
    deg = np.degrees(vc.collective)
    for target in (0.5, 1.0, 2.0, 3.0, 5.0):
        i = int(np.argmin(np.abs(deg - target)))
        if abs(deg[i] - target) > 1e-6:
            continue
        t.add_row(
            fmt(float(deg[i]), 3),
            fmt(to_display(float(vc.climb_without_drag[i]), "speed", system)[0], 4),
            fmt(to_display(float(vc.climb_with_drag[i]), "speed", system)[0], 4),
        )
    out.print(t)
    gu = "knot" if system == "us" else "m/s"
    gf = from_si(1.0, "knot") if system == "us" else 1.0
    wt = "lb" if system == "us" else "kg"
    wf = 1.0 / 0.45359237 if system == "us" else 1.0
    cyc = np.degrees(g.lateral_cyclic)
    cols = [c for c in (2.5, 5.0, 10.0, 15.0) if np.any(np.abs(cyc - c) < 1e-6)]
    t = _table(
        "Balanced steady lateral gust [" + gu + "] vs lateral cyclic on all rotors",
        f"payload [{wt}]",
        "beta",
        *[f"{c:g} deg" for c in cols],
    )
    for k, (m, b) in enumerate(zip(g.payloads, g.beta, strict=True)):
        cells = [
            fmt(gf * float(g.gust_vs_cyclic[k, int(np.argmin(np.abs(cyc - c)))]), 4) for c in cols
        ]
        t.add_row(fmt(wf * float(m), 5), fmt(float(b), 4), *cells)
    out.print(t)
    for p in written:
        out.print(f"wrote {escape(str(p))}")
    print_warnings(a.warnings())


def steady_cmd(
    vehicle: VehicleArg,
    drag_coefficient: Annotated[
        float | None,
        typer.Option("--drag-coefficient", help="Hull cross-flow C_D (default: calibrated)."),
    ] = None,
    reference_area: Annotated[
        str | None,
        typer.Option("--reference-area", help='Area of C_D (default: hull planform), "m^2".'),
    ] = None,
    gust: Annotated[
        str | None,
        typer.Option(
            "--calibration-gust", help='Calibrating gust (default: the paper\'s "6.5 knot").'
        ),
    ] = None,
    cyclic: Annotated[
        str | None,
        typer.Option("--calibration-cyclic", help='Calibrating cyclic (default: "10 deg").'),
    ] = None,
    plot: Annotated[str | None, typer.Option("--plot", help="Write Fig. 4 (.png or .svg).")] = None,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
) -> None:
    """Steady climb vs collective with and without hull drag, and the balanced lateral gust."""
    run_guarded(
        _steady,
        vehicle,
        payload,
        drag_coefficient,
        reference_area,
        gust,
        cyclic,
        plot,
        output,
        units,
    )
