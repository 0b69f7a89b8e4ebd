"""``hoverlta linearize``: the nonlinear model trimmed in hover and linearized numerically."""

from __future__ import annotations

import math
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    PayloadOpt,
    VehicleArg,
    console,
    fmt,
    load_checked,
    print_json,
    run_guarded,
)

AsLinearOpt = Annotated[
    bool,
    typer.Option(
        "--as-linear-model",
        help="Switch off what the linear model does not have (limits, lags, cyclic thrust "
        "tilt: in-plane force on the trim thrust, yaw trim where cyclic cannot give it): "
        "the eigenvalues are then those of 'hoverlta analyze' (state_space.coupled).",
    ),
]
InflowOpt = Annotated[
    bool, typer.Option("--inflow-dynamics", help="Lag the rotor loads (Pitt-Peters).")
]
ActuatorOpt = Annotated[
    str | None,
    typer.Option("--actuator-time-constant", help='First-order actuators, e.g. "0.2 s".'),
]
InPlaneOpt = Annotated[
    bool,
    typer.Option(
        "--in-plane",
        help="Rotor in-plane forces from flapping (speed stability, dihedral), as "
        "'hoverlta analyze --in-plane'.",
    ),
]
RotorModelOpt = Annotated[
    str | None, typer.Option("--rotor-model", help="annular or uniform (default: the file's).")
]


def _matrix_table(title: str, rows: list[str], cols: list[str], m) -> Table:
    table = Table(title=title, title_justify="left", show_edge=False, pad_edge=False)
    table.add_column("")
    for c in cols:
        table.add_column(escape(c), justify="right")
    for name, row in zip(rows, m, strict=True):
        table.add_row(escape(name), *(fmt(float(v), 4) for v in row))
    return table


def _print_table(result) -> None:
    import numpy as np

    out = console()
    s, t = result.setup, result.setup.trim
    v = s.analysis.vehicle
    out.print(f"[bold]{escape(v.name)}[/]: nonlinear model linearized about its hover trim "
              f"(payload {v.payload_mass:.6g} kg; SI units, radians)")  # fmt: skip
    trim = Table(title="Trim", title_justify="left", show_edge=False, pad_edge=False)
    for c in ("rotor", "thrust [N]", "collective [deg]", "longitudinal cyclic [deg]",
              "lateral cyclic [deg]"):  # fmt: skip
        trim.add_column(escape(c), justify="left" if c == "rotor" else "right")
    u = t.inputs[0].reshape(-1, 3)
    for i, name in enumerate(s.vehicle.rotor_names):
        trim.add_row(escape(name), fmt(float(t.thrust[0, i])),
                     *(fmt(math.degrees(float(x))) for x in u[i]))  # fmt: skip
    out.print()
    out.print(trim)
    out.print(
        f"attitude: phi {fmt(math.degrees(float(t.attitude[0, 0])))} deg, theta "
        f"{fmt(math.degrees(float(t.attitude[0, 1])))} deg; largest acceleration left "
        f"{fmt(float(t.residual[0]), 3)} (yaw {fmt(float(t.yaw_residual[0]), 3)} rad/s^2)"
    )
    eig = Table(title="Eigenvalues of A", title_justify="left", show_edge=False, pad_edge=False)
    for c in ("real [1/s]", "imag [rad/s]", "period [s]", "time to half [s]"):
        eig.add_column(escape(c), justify="right")
    for e in result.eigenvalues:
        period = 2 * math.pi / abs(e.imag) if e.imag != 0 else None
        half = math.log(2) / -e.real if e.real < 0 else None
        eig.add_row(fmt(float(e.real)), fmt(float(e.imag)), fmt(period), fmt(half))
    out.print()
    out.print(eig)
    names = list(result.linear.state_names)
    out.print()
    out.print(_matrix_table("A", names, names, result.A))
    out.print()
    out.print(_matrix_table("B", names, list(result.linear.input_names), np.asarray(result.B)))


def _linearize(vehicle, payload, output, as_linear, inflow, actuator, rotor_model,
               in_plane) -> None:  # fmt: skip
    from hoverlta.analysis.nonlinear import linearize_vehicle
    from hoverlta.cli.response import parse_quantity
    from hoverlta.model.errors import problem

    v = load_checked(vehicle, payload, rotor_model)
    options = {"flapping": True} if in_plane else {}
    if inflow:
        options["inflow_dynamics"] = True
    if actuator is not None:
        tau = parse_quantity(actuator, "time", "--actuator-time-constant")
        if not tau > 0.0:
            raise problem("--actuator-time-constant", "must be positive")
        options["actuator_time_constant"] = tau
    if as_linear and (inflow or actuator is not None):
        raise problem("--as-linear-model", "leaves out the inflow and actuator dynamics")
    result = linearize_vehicle(v, as_linear_model=as_linear, **options)
    if output is OutputFormat.json:
        print_json(result.to_dict())
    else:
        _print_table(result)


def linearize_cmd(
    vehicle: VehicleArg,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    as_linear_model: AsLinearOpt = False,
    inflow_dynamics: InflowOpt = False,
    actuator_time_constant: ActuatorOpt = None,
    rotor_model: RotorModelOpt = None,
    in_plane: InPlaneOpt = False,
) -> None:
    """Trim the nonlinear model in hover and linearize it numerically: A, B, eigenvalues."""
    run_guarded(_linearize, vehicle, payload, output, as_linear_model, inflow_dynamics,
                actuator_time_constant, rotor_model, in_plane)  # fmt: skip
