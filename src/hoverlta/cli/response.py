"""``hoverlta response``: time response of a vehicle to a step of a control (Figs. 6-9)."""

from __future__ import annotations

import math
from dataclasses import replace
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
from hoverlta.model.errors import problem

if TYPE_CHECKING:
    from hoverlta.analysis.response_results import VehicleResponse

_DIMENSION = {
    "angle": ("rad", "1 deg"),
    "time": ("s", "300 s"),
    "length": ("m", "10 ft"),
    "speed": ("m/s", "6.5 knot"),
    "area": ("m^2", "1000 m^2"),
}

InputOpt = Annotated[
    str,
    typer.Option(
        "--input",
        "-i",
        help="A mixing (collective, lateral_cyclic, differential_cyclic, ...; see "
        "'hoverlta analyze') or one rotor's control, e.g. 'tail_lateral_cyclic'.",
    ),
]
ModelOpt = Annotated[
    str, typer.Option("--model", help="paper (Eqs. 8-9, default) or coupled (no simplifications).")
]


def parse_quantity(text: str, kind: str, option: str) -> float:
    """A command-line quantity with its unit (``"1 deg"``, ``"300 s"``) in SI [rad, s, ...].

    Raises
    ------
    VehicleError
        Missing or wrong unit, or a value that is not finite (names ``option``).
    """
    from hoverlta.model.units import UnitError, read_quantity

    si, example = _DIMENSION[kind]
    try:
        q = read_quantity(text)
    except UnitError as exc:
        raise problem(option, f'{exc} (e.g. "{example}")') from None
    if not q.has_unit:
        if kind == "angle":
            raise problem(option, f'give the unit, e.g. "{example}" (a bare number is ambiguous)')
        raise problem(option, f'missing unit: e.g. "{example}"')
    if not q.fits(si):
        article = "an" if kind[0] in "aeiou" else "a"
        raise problem(option, f'{text!r} is not {article} {kind} (e.g. "{example}")')
    try:
        return q.to(si)
    except UnitError as exc:  # beyond MAX_MAGNITUDE
        raise problem(option, str(exc)) from None


def _disp(value: float, kind: str, system: str) -> tuple[float, str]:
    from hoverlta.model.display import to_display

    if kind == "angular_velocity":
        v, _ = to_display(value, "angle", system)
        return v, "deg/s"
    return to_display(value, kind, system)


def _table(title: str, *columns: str) -> Table:
    t = Table(title=escape(title), title_justify="left", show_edge=False, pad_edge=False)
    for i, c in enumerate(columns):
        t.add_column(escape(c), justify="left" if i == 0 else "right")
    return t


def _moving(r: VehicleResponse) -> list[str]:
    out = []
    for o, v in r.outputs.items():
        if float(max(abs(v.max()), abs(v.min()))) > 1e-12 * (1.0 if o.endswith("DC") else 0.01):
            out.append(o)
    return out or list(r.outputs)


def _print(r: VehicleResponse, system: str, duration: float) -> None:
    from hoverlta.analysis.response_results import OUTPUT_KINDS
    from hoverlta.model.display import to_display

    out = console()
    ci = r.input
    amp = to_display(ci.amplitude or 0.0, "angle", system)[0]
    out.print(
        f"[bold]{escape(r.vehicle)}[/]: {fmt(amp, 4)}-deg step of {escape(ci.description)} at "
        "t = 0 from trim "
        f"(beta = {r.beta:.4f}, {r.model} model, exact zero-order hold)"
    )
    w = _table("Per-rotor input per unit", "rotor", "collective", "long. cyclic", "lat. cyclic")
    for name, row in zip(ci.rotor_names, ci.weights, strict=True):
        w.add_row(escape(name), *[fmt(float(x), 4) for x in row])
    out.print(w)
    outs = _moving(r)
    units = [_disp(1.0, OUTPUT_KINDS[o], system)[1] for o in outs]
    heads = [f"{o} [{u}]" for o, u in zip(outs, units, strict=True)]
    t = _table("Response at selected times", "t [s]", *heads)
    times = sorted(
        {x for x in (0.0, 5.0, 10.0, 30.0, 60.0, 120.0, 300.0) if x < duration} | {float(r.t[-1])}
    )
    for time in times:
        vals = r.at(time)
        t.add_row(fmt(time, 4), *[fmt(_disp(vals[o], OUTPUT_KINDS[o], system)[0], 4) for o in outs])
    out.print(t)
    s = _table(
        "Long-time behaviour (linear model, from trim)",
        "output",
        "final value",
        "rate at end",
        "limit t -> inf",
        "drift rate",
        "unit (rates: /s)",
    )
    final, rate = r.final(), r.final_rate()
    for o, u in zip(outs, units, strict=True):
        k = OUTPUT_KINDS[o]
        ss = r.steady_value[o]
        order = r.growth_order[o]
        if math.isfinite(ss):
            steady = fmt(_disp(ss, k, system)[0], 4)
        else:
            steady = {1: "ramps", 2: "t^2"}.get(order, "grows" if order > 2 else "-")
        drift = fmt(_disp(r.drift_rate[o], k, system)[0], 4) if order >= 1 else "0"
        s.add_row(
            o,
            fmt(_disp(final[o], k, system)[0], 4),
            fmt(_disp(rate[o], k, system)[0], 4),
            steady,
            drift,
            u,
        )
    out.print(s)
    out.print(
        "limits of the linear model are approached on time scales up to "
        f"{fmt(r.settling_time_constant, 4)} s (slowest non-integrator pole); this run: "
        f"{fmt(float(r.t[-1]), 4)} s"
    )


def _response(vehicle, payload, control, amplitude, duration, dt, plot, output, units, model):
    from hoverlta.analysis.hover import analyze
    from hoverlta.analysis.responses import step_responses

    if model not in ("paper", "coupled"):
        raise problem("--model", "must be 'paper' or 'coupled'")
    if plot is not None:
        check_figure_path(Path(plot), "--plot")
    amp = parse_quantity(amplitude, "angle", "--amplitude")
    dur = parse_quantity(duration, "time", "--duration")
    step = parse_quantity(dt, "time", "--dt")
    if dur <= 0.0 or step <= 0.0:
        raise problem("--duration/--dt", "must be positive")
    if step > dur:
        raise problem("--dt", "must not exceed the duration")
    if dur / step > 200_000:
        raise problem("--dt", f"{dur / step:.0f} steps: use a larger step or a shorter duration")
    v = load_checked(vehicle, payload)
    a = analyze(v)
    rs = step_responses(a, control, amplitude=amp, duration=dur, dt=step, model=model)
    r = rs.responses[0]
    system = units.value if units is not None else v.display_units
    written = []
    if plot is not None:
        from hoverlta.plotting.responses import write_response_figure

        title = f"{v.name}: {math.degrees(amp):g}-deg step of {r.input.description}"
        rs = replace(rs, title=title)
        written = write_response_figure(rs, plot, units="us" if system == "us" else "si")
    if output is OutputFormat.json:
        data = r.to_dict()
        data["plot"] = [str(p) for p in written]
        print_json(data)
    else:
        _print(r, system, dur)
        for p in written:
            console().print(f"wrote {escape(str(p))}")
    print_warnings(a.warnings())


def response_cmd(
    vehicle: VehicleArg,
    control: InputOpt,
    amplitude: Annotated[str, typer.Option("--amplitude", help='Step size, e.g. "1 deg".')] = (
        "1 deg"
    ),
    duration: Annotated[str, typer.Option("--duration", help='e.g. "300 s".')] = "300 s",
    dt: Annotated[str, typer.Option("--dt", help='Sample interval, e.g. "0.5 s".')] = "0.5 s",
    plot: Annotated[
        str | None, typer.Option("--plot", help="Write a figure (.png or .svg).")
    ] = None,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
    model: ModelOpt = "paper",
) -> None:
    """Step response of the linear hover model to a control mixing or one rotor's control."""
    run_guarded(
        _response, vehicle, payload, control, amplitude, duration, dt, plot, output, units, model
    )
