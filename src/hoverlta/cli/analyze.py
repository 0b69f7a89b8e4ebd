"""``hoverlta analyze``: trim, derivatives, modes and control sensitivity."""

from __future__ import annotations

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
    console,
    fmt,
    load_checked,
    print_json,
    print_warnings,
    run_guarded,
)

if TYPE_CHECKING:
    from hoverlta.analysis.hover import HoverAnalysis

RotorModelOpt = Annotated[
    str | None,
    typer.Option("--rotor-model", help="annular (valid at every thrust) or uniform (Eq. 10)."),
]
DcOpt = Annotated[
    str | None,
    typer.Option("--dc", help="DC convention: consistent (loaded vehicle) or paper (empty)."),
]

InPlaneOpt = Annotated[
    bool,
    typer.Option("--in-plane", help="Add rotor in-plane (flapping) terms to the coupled model."),
]

_RESPONSES = (("u_dot", "accel_per_angle"), ("w_dot", "accel_per_angle"),
              ("q_dot", "angaccel_per_angle"), ("v_dot", "accel_per_angle"),
              ("p_dot", "angaccel_per_angle"), ("r_dot", "angaccel_per_angle"))  # fmt: skip
_DERIV_KIND = {"u": "per_time", "v": "per_time", "w": "per_time", "p": "per_time",
               "q": "per_time", "r": "per_time", "theta": "angaccel_per_angle",
               "phi": "angaccel_per_angle"}  # fmt: skip


def _table(title: str, *columns: str) -> Table:
    t = Table(title=title, title_justify="left", show_edge=False, pad_edge=False)
    for i, c in enumerate(columns):
        t.add_column(c, justify="left" if i == 0 else "right")
    return t


def _print_tables(a: HoverAnalysis, system: str) -> None:
    from hoverlta.model.display import derivative_display, to_display

    out = console()
    v = a.vehicle
    d = a.to_dict()
    out.print(
        f"[bold]{escape(v.name)}[/]: payload {fmt(to_display(v.payload_mass, 'mass', system)[0])} "
        f"{to_display(1, 'mass', system)[1]}, beta = {d['beta']:.4f}, rotor model "
        f"{d['rotor_model']}, DC convention {d['dc_convention']}"
    )
    t = _table("Trim", "rotor", "thrust", "C_T", "collective", "trim cyclic B1", "shaft power")
    for r in d["trim"]:
        thrust, tu = to_display(r["thrust"], "force", system)
        p, pu = to_display(r["shaft_power"], "power", system)
        t.add_row(
            escape(r["rotor"]),
            f"{fmt(thrust)} {tu}",
            fmt(r["C_T"], 4),
            f"{fmt(to_display(r['collective'], 'angle', system)[0], 4)} deg",
            f"{fmt(to_display(r['longitudinal_cyclic'], 'angle', system)[0], 3)} deg",
            f"{fmt(p, 4)} {pu}",
        )
    out.print(t)
    t = _table("Rotor power: two estimates", "rotor", "shaft power",
               "torque power Q Omega", "FM of the torque")  # fmt: skip
    for r in d["trim"]:
        p, pu = to_display(r["shaft_power"], "power", system)
        q = to_display(r["torque_power"], "power", system)[0]
        t.add_row(escape(r["rotor"]), f"{fmt(p, 4)} {pu}", f"{fmt(q, 4)} {pu}",
                  fmt(r["torque_figure_of_merit"], 3))  # fmt: skip
    out.print(t)
    out.print(f"Power: {escape(d['power']['note'])}.")
    t = _table(
        "Stability derivatives (paper's Eqs. 8-9, normalised by mass and inertia)",
        "derivative",
        "value",
        "unit",
    )
    for name, value in d["derivatives"].items():
        val, unit = derivative_display(name, value, system)
        t.add_row(name, fmt(val), unit)
    out.print(t)
    t = _table(
        "Modes",
        "axis",
        "mode",
        "eigenvalue [1/s]",
        "omega_n [rad/s]",
        "zeta",
        "period [s]",
        "time constant [s]",
    )
    for m in d["modes"]:
        re, im = m["eigenvalue"]
        ev = "0 (origin)" if m["at_origin"] else f"{re:.4g}" + (f" ± {im:.4g}j" if im else "")
        t.add_row(
            m["axis"],
            m["name"],
            ev,
            fmt(m["natural_frequency"], 4),
            fmt(m["damping_ratio"], 3),
            fmt(m["period"], 4),
            fmt(m["time_constant"], 4),
        )
    out.print(t)
    tu = to_display(1.0, "accel_per_angle", system)[1]
    au = to_display(1.0, "angaccel_per_angle", system)[1]
    t = _table(
        f"Control sensitivity (Table 2): DC accelerations ({tu}), angular ({au})",
        "mixing",
        *[r for r, _ in _RESPONSES],
    )
    for name, resp in d["control_sensitivity"].items():
        if resp is None:
            t.add_row(escape(name), *(["n/a"] * len(_RESPONSES)))
            continue
        t.add_row(escape(name), *[fmt(to_display(resp[r], k, system)[0], 3)
                                  for r, k in _RESPONSES])  # fmt: skip
    out.print(t)
    t = _table("Dynamic and instant centers (body axes from the CG)", "point", "x", "z", "unit")
    lu = to_display(1, "length", system)[1]
    pts = [
        ("longitudinal DC", d["dynamic_center"]["longitudinal"]),
        ("lateral DC", d["dynamic_center"]["lateral"]),
        ("longitudinal IC (closed form)", d["instant_center"]["longitudinal"]),
        ("longitudinal IC (eigenvector)", d["instant_center"]["from_eigenvectors"]["longitudinal"]),
        ("lateral IC (closed form)", d["instant_center"]["lateral"]),
        ("lateral IC (eigenvector)", d["instant_center"]["from_eigenvectors"]["lateral"]),
    ]
    for label, pos in pts:
        if pos is None:
            t.add_row(label, "-", "-", lu)
        else:
            t.add_row(
                label,
                fmt(to_display(pos[0], "length", system)[0], 4),
                fmt(to_display(pos[2], "length", system)[0], 4),
                lu,
            )
    out.print(t)
    mt = d["max_thrust"]
    t = _table("Maximum total rotor thrust from installed power (Table 1)", "case", "thrust")
    for label, key in (
        ("untrimmed", "untrimmed"),
        ("trimmed, shared power", "trimmed"),
        ("trimmed, independent engines", "trimmed_independent"),
    ):
        val, u = to_display(mt[key], "force", system) if mt[key] is not None else (None, "")
        t.add_row(label, f"{fmt(val)} {u}")
    out.print(t)


def _analyze(vehicle, payload, output, units, rotor_model, dc, in_plane) -> None:
    from hoverlta.analysis.hover import analyze

    v = load_checked(vehicle, payload, rotor_model=rotor_model, dc=dc)
    result = analyze(v, in_plane=in_plane)
    if output is OutputFormat.json:
        print_json(result.to_dict())
    else:
        _print_tables(result, units.value if units is not None else v.display_units)
    print_warnings(result.warnings())


def analyze_cmd(
    vehicle: VehicleArg,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
    rotor_model: RotorModelOpt = None,
    dc: DcOpt = None,
    in_plane: InPlaneOpt = False,
) -> None:
    """Trim, stability derivatives, modes and control sensitivity of a vehicle in hover."""
    run_guarded(_analyze, vehicle, payload, output, units, rotor_model, dc, in_plane)
