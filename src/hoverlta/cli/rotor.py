"""``hoverlta rotor`` (per-rotor hover state) and ``hoverlta rotor-curve`` (paper Fig. 3)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.markup import escape
from rich.table import Table

from hoverlta.cli.analyze import RotorModelOpt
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
    from hoverlta.analysis.rotor_curve import RotorCurve
    from hoverlta.analysis.rotor_report import RotorReport

#: (key, label, kind) of the ``hoverlta rotor`` tables
_STATE_ROWS = (
    ("thrust", "trim thrust T", "force"),
    ("C_T", "thrust coefficient C_T", "dimensionless"),
    ("theta0", "trim collective theta0", "angle"),
    ("induced_velocity", "induced velocity v_i (ideal, uniform)", "speed"),
    ("induced_power", "induced power T v_i", "power"),
    ("figure_of_merit", "figure of merit FM", "dimensionless"),
    ("transmission_efficiency", "transmission efficiency eta", "dimensionless"),
    ("shaft_power", "shaft power T v_i / (FM eta)", "power"),
    ("torque", "torque Q (blade element, Cd0)", "moment"),
    ("torque_power", "torque power Q Omega", "power"),
    ("torque_figure_of_merit", "FM implied by the torque, T v_i / (Q Omega)", "dimensionless"),
    ("C_Q", "torque coefficient C_Q", "dimensionless"),
)
_DERIVATIVE_ROWS = (
    ("T_theta0", "T_theta0 = dT/dtheta0", "force_per_angle"),
    ("T_w", "T_w = dT/dw_s (w_s down)", "force_per_speed"),
    ("T_Omega", "T_Omega = dT/dOmega", "force_per_rate"),
    ("Q_theta0", "Q_theta0 = dQ/dtheta0", "moment_per_angle"),
    ("Q_w", "Q_w = dQ/dw_s (w_s down)", "moment_per_speed"),
    ("Q_Omega", "Q_Omega = dQ/dOmega", "moment_per_rate"),
)
_TABLE_STEP = 0.001  # C_T spacing of the rotor-curve tables

VehicleOpt = Annotated[
    str | None,
    typer.Option(
        "--vehicle",
        help="Take the blade (sigma, a) from this vehicle: bundled name or TOML path "
        "(default: birotor, sigma 0.089, a 5.73/rad).",
    ),
]
RotorOpt = Annotated[
    str | None, typer.Option("--rotor", help="Rotor of the vehicle (default: its first).")
]
TwistOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--twist",
        help='Hyperbolic wash-out twist with its unit, repeatable (default: "0 deg" "3 deg" '
        '"6.5 deg" "10 deg").',
    ),
]
OutOpt = Annotated[
    Path, typer.Option("--out", "-o", help="Figure file, .png or .svg (written atomically).")
]
SvgOpt = Annotated[bool, typer.Option("--svg", help="Also write the figure as SVG.")]


def _table(title: str, *columns: str) -> Table:
    """A table whose title and headers are plain text ("[deg]" is not rich markup)."""
    t = Table(title=escape(title), title_justify="left", show_edge=False, pad_edge=False)
    for i, c in enumerate(columns):
        t.add_column(escape(c), justify="left" if i == 0 else "right")
    return t


def _add_row(t: Table, *cells: str) -> None:
    t.add_row(*(escape(str(c)) for c in cells))


# ---------------------------------------------------------------- hoverlta rotor


def _print_report(report: RotorReport, system: str) -> None:
    from hoverlta.model.display import to_display

    out = console()
    names = [r["rotor"] for r in report.rotors]
    payload, mu = to_display(report.payload_mass, "mass", system)
    weight, wu = to_display(report.payload_mass * report.g, "force", system)
    model = "annular momentum" if report.rotor_model == "annular" else "uniform inflow, Eq. 10"
    out.print(
        f"[bold]{escape(report.vehicle)}[/]: payload {fmt(payload)} {mu} ({fmt(weight)} {wu}), "
        f"rotor model {report.rotor_model} ({model})"
    )
    for title, rows in (
        ("Rotor trim and power (hover)", _STATE_ROWS),
        ("Rotor derivatives (inputs of the paper's Eqs. 8-9)", _DERIVATIVE_ROWS),
    ):
        t = _table(title, "quantity", "unit", *names)
        for key, label, kind in rows:
            unit = to_display(1.0, kind, system)[1]
            cells = [fmt(to_display(r[key], kind, system)[0]) for r in report.rotors]
            _add_row(t, label, unit, *cells)
        out.print()
        out.print(t)


def _rotor(vehicle, payload, output, units, rotor_model) -> None:
    from hoverlta.analysis.hover import analyze
    from hoverlta.analysis.rotor_report import rotor_report

    v = load_checked(vehicle, payload, rotor_model=rotor_model)
    a = analyze(v)
    report = rotor_report(a)
    if output is OutputFormat.json:
        print_json(report.to_dict())
    else:
        _print_report(report, units.value if units is not None else v.display_units)
        console().print(f"Power: {escape(a.power()['note'])}.")
    print_warnings(a.warnings())


def rotor(
    vehicle: VehicleArg,
    payload: PayloadOpt = None,
    rotor_model: RotorModelOpt = None,
    units: UnitsOpt = None,
    output: FormatOpt = OutputFormat.table,
) -> None:
    """Per-rotor trim thrust, C_T, collective, induced velocity, power and six derivatives."""
    run_guarded(_rotor, vehicle, payload, output, units, rotor_model)


# ---------------------------------------------------------- hoverlta rotor-curve


def _parse_twists(values: list[str] | None) -> tuple[float, ...]:
    from hoverlta.analysis.rotor_curve import DEFAULT_TWISTS
    from hoverlta.model.units import UnitError, to_si

    if not values:
        return DEFAULT_TWISTS
    out = []
    for value in values:
        try:
            out.append(to_si(value, "angle"))
        except UnitError as exc:
            raise problem("--twist", str(exc)) from None
    return tuple(out)


def _f4(value: float) -> str:
    return f"{float(value) + 0.0:.4f}"  # + 0.0: no "-0.0000"


def _rotor_group(names: tuple[str, ...]) -> str:
    """ "front" for front_left/front_right; "left/right" otherwise."""
    heads = {n.split("_", 1)[0] for n in names}
    return heads.pop() if len(heads) == 1 and len(names) > 1 else "/".join(names)


def _twist_cell(p) -> str:
    """Twist of a trim point with its law: "hyp 6.5", "lin -10", "table"."""
    import numpy as np

    if p.twist_law == "tabulated":
        return "table"
    return f"{p.twist_law[:3]} {np.rad2deg(p.twist):g}"


def _print_curve(curve: RotorCurve, files: list[Path]) -> None:
    import numpy as np

    out = console()
    sa2 = 0.5 * curve.solidity * curve.lift_slope
    twists = [f"{np.rad2deg(t):g} deg" for t in curve.twists]
    out.print(
        f"[bold]Fig. 3[/]: blade of {escape(curve.rotor)} (sigma {curve.solidity:g}, "
        f"a {curve.lift_slope:g}/rad), annular momentum, hyperbolic wash-out twist theta_h; "
        f"Eq. 10 = uniform inflow"
    )
    blade = curve.blade
    own_column: list[str] = []
    if blade is not None:
        own_column = ["file's blade"]
        out.print(
            f"file's blade: {escape(blade.configuration)} rotors "
            f"{escape(', '.join(blade.rotors))}, {escape(blade.twist_description)} "
            '(column "file\'s blade", same trim and model)'
        )
        if not np.all(blade.reachable):
            lo, hi = blade.reachable_C_T
            out.print(
                f"file's blade: collective within +-0.5 rad reaches only {lo:.4f} <= C_T <= "
                f"{hi:.4f}; '-' outside"
            )
    steps = np.arange(
        np.ceil(curve.C_T.min() / _TABLE_STEP - 1e-9), np.floor(curve.C_T.max() / _TABLE_STEP) + 1
    )
    idx = sorted({curve.index(k * _TABLE_STEP) for k in steps})
    for title, ys, eq, own in (
        (
            f"(2/(a sigma)) dC_T/dtheta0 [1/rad]; dC_T/dtheta0 = value x {sa2:.4g}",
            curve.normalised_theta0,
            curve.eq10_normalised_theta0,
            None if blade is None else blade.normalised_theta0,
        ),
        (
            f"(2/(a sigma)) dC_T/dwbar [-], wbar = w_s/(Omega R); dC_T/dwbar = value x {sa2:.4g}",
            curve.normalised_wbar,
            curve.eq10_normalised_wbar,
            None if blade is None else blade.normalised_wbar,
        ),
    ):
        t = _table(title, "C_T", *twists, *own_column, "Eq. 10")
        for i in idx:
            own_cell = [] if own is None else [_f4(own[i]) if np.isfinite(own[i]) else "-"]
            _add_row(
                t,
                f"{curve.C_T[i] + 0.0:.4f}",
                *[_f4(ys[j, i]) for j in range(len(twists))],
                *own_cell,
                _f4(eq[i]),
            )
        out.print()
        out.print(t)
    ref = curve.reference_C_T
    if ref is not None:
        z = curve.index(0.0)
        t = _table(
            f"dC_T/dtheta0 [1/rad] at zero thrust and at C_T = {ref:.4f} (largest trim "
            "point); paper: 'decrease by about a factor of 2'",
            "twist",
            "theta0 at C_T = 0 [deg]",
            "at C_T = 0",
            f"at {ref:.4f}",
            "ratio",
        )
        out.print()
        for j, label in enumerate(twists):
            theta_zero = np.rad2deg(curve.theta0[j, z]) if curve.C_T[z] == 0.0 else np.nan
            _add_row(
                t,
                label,
                fmt(float(theta_zero), 4),
                _f4(curve.zero_C_T_theta0[j]),
                _f4(curve.reference_C_T_theta0[j]),
                f"{curve.zero_thrust_ratio[j]:.3f}",
            )
        out.print(t)
    twist_set = {(p.twist_law, p.twist) for p in curve.trim_points}
    one_twist = len(twist_set) == 1
    title = "Trim points marked (annular momentum, each rotor's own blade"
    if one_twist:
        law, tw = twist_set.pop()
        title += f", {law} twist {np.rad2deg(tw):g} deg"
    columns = ["vehicle", "rotors", "C_T", "theta0\n[deg]"]
    columns += [] if one_twist else ["twist\n[deg]"]
    on_blade = () if blade is None else blade.trim_points
    columns += ["N dC_T/\ndtheta0", "dC_T/dtheta0\n[1/rad]", "N dC_T/\ndwbar"]
    t = _table(title + "; N = 2/(a sigma))", *columns)
    for p in curve.trim_points:
        mark = " *" if p in on_blade else ""
        cells = [p.configuration + mark, _rotor_group(p.rotors), f"{p.C_T:.4f}"]
        cells += [f"{np.rad2deg(p.theta0):.3f}"]
        cells += [] if one_twist else [_twist_cell(p)]
        cells += [_f4(p.normalised_theta0), _f4(p.C_T_theta0), _f4(p.normalised_wbar)]
        _add_row(t, *cells)
    out.print()
    out.print(t)
    if on_blade:
        out.print("* on the file's blade curve")
    out.print()
    out.print("figure: " + escape(", ".join(str(f) for f in files)))


def _rotor_curve(vehicle, rotor_name, twist, out, svg, output) -> None:
    from hoverlta.analysis.rotor_curve import CurveTrimError, rotor_curve_for_vehicle
    from hoverlta.plotting.rotor import write_fig3

    twists = _parse_twists(twist)
    check_figure_path(out, "--out")
    v = None if vehicle is None else load_checked(vehicle, None)
    try:
        curve = rotor_curve_for_vehicle(v, rotor=rotor_name, twists=twists)
    except CurveTrimError as exc:
        raise problem("--twist", str(exc)) from None
    files = write_fig3(curve, out, svg=svg)
    if output is OutputFormat.json:
        print_json({"files": [str(f) for f in files], **curve.to_dict()})
        return
    _print_curve(curve, files)


def rotor_curve(
    vehicle: VehicleOpt = None,
    rotor_name: RotorOpt = None,
    twist: TwistOpt = None,
    out: OutOpt = Path("fig3.png"),
    svg: SvgOpt = False,
    output: FormatOpt = OutputFormat.table,
) -> None:
    """Paper Fig. 3: dC_T/dtheta0 and dC_T/dwbar vs trim C_T per twist (figure and numbers)."""
    run_guarded(_rotor_curve, vehicle, rotor_name, twist, out, svg, output)
