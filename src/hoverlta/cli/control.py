"""``hoverlta control``: station-keeping LQR, closed-loop modes, margins and gust hold."""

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
    fmt,
    load_checked,
    print_json,
    print_warnings,
    run_guarded,
)


def _table(title: str, *columns: str) -> Table:
    t = Table(title=escape(title), title_justify="left", show_edge=False, pad_edge=False)
    for i, c in enumerate(columns):
        t.add_column(escape(c), justify="left" if i == 0 else "right")
    return t


def _control(vehicle, payload, spec_path, inputs, model, gust_limited, turbulence, output,
             units) -> None:  # fmt: skip
    import math

    import numpy as np

    from hoverlta.analysis.control import (
        AXES,
        STATES,
        compare_input_sets,
        design_station_keeping,
    )
    from hoverlta.analysis.hover import analyze
    from hoverlta.core.control_design import ControlDesignError
    from hoverlta.model.control_spec import DEFAULTS, INPUT_SETS, load_control_spec
    from hoverlta.model.display import to_display
    from hoverlta.model.errors import problem

    spec = DEFAULTS if spec_path is None else load_control_spec(spec_path)
    if inputs is not None:
        if inputs not in INPUT_SETS:
            raise problem("--inputs", f"must be one of {', '.join(INPUT_SETS)}")
        spec = spec.with_inputs(inputs)
    if model is not None:
        if model not in ("coupled", "paper"):
            raise problem("--model", "must be 'coupled' or 'paper'")
        from dataclasses import replace

        spec = replace(spec, model=model)
    if gust_limited:
        from dataclasses import replace

        spec = replace(spec, bandwidth="gust_limited")
    v = load_checked(vehicle, payload)
    full = load_checked(vehicle, None) if payload is not None else v
    a = analyze(v)
    try:
        design = design_station_keeping(a, spec, full)
    except ControlDesignError as exc:
        raise ValueError(str(exc)) from None
    comparison = compare_input_sets(a, spec, full)
    turb = None
    if turbulence:
        from hoverlta.analysis.control_simulation import TurbulenceCase, turbulence_monte_carlo

        turb = turbulence_monte_carlo(
            design, TurbulenceCase.from_spec(spec.turbulence), calibration_vehicle=full
        )
    if output is OutputFormat.json:
        data = design.to_dict()
        data["comparison"] = comparison
        if turb is not None:
            data["turbulence"] = turb
            del data["undefined"]["turbulence"]
        print_json(data)
        print_warnings(a.warnings())
        return
    system = units.value if units is not None else v.display_units
    su = "knot" if system == "us" else "m/s"

    def speed(x):
        if x is None:
            return "-"
        return fmt(x / (1852.0 / 3600.0) if system == "us" else x, 4)

    def length(x):
        return to_display(x, "length", system)

    out = console()
    lu = length(1.0)[1]
    out.print(
        f"[bold]{escape(v.name)}[/]: station keeping, LQR with integral action on position "
        f"and heading ({escape(spec.model)} model, inputs {escape(str(spec.inputs))})"
    )
    for note in design.inputs.notes:
        out.print(f"note: {escape(note)}")
    if design.uncontrollable:
        states = ", ".join(st for st, _ in design.uncontrollable)
        out.print(
            f"[bold]not controlled[/]: {escape(states)} ({escape(design.uncontrollable[0][1])}); "
            "their gains are zero and their poles stay at 0: height, heading and attitude "
            "are held, the horizontal position drifts with the air"
        )
    g_lim = design.gust_limited
    if g_lim is not None:
        w = g_lim["weight_scales"]
        state = "within" if g_lim["within_limits"] else "[bold]beyond[/]"
        ret = g_lim["return_time"]
        out.print(
            f"gust-limited design: bandwidth {fmt(g_lim['bandwidth_scale'], 3)} x Bryson's "
            f"(weights x{fmt(w['velocities_and_yaw_rate'], 3)} on the velocities and yaw rate, "
            f"x{fmt(w['positions_and_heading'], 3)} on the positions and heading, "
            f"x{fmt(w['integrals'], 3)} on their integrals); the discrete gust "
            f"({speed(spec.gust_speed)} {su} over {fmt(spec.discrete_duration, 3)} s) is {state} "
            f"the limits: largest share {fmt(g_lim['peak_limit_fraction'], 3)} "
            f"({g_lim['limiting_axis']} gust), position error up to "
            f"{fmt(length(g_lim['peak_position_error'])[0], 3)} {lu}, heading "
            f"{fmt(math.degrees(g_lim['peak_heading_error']), 3)} deg, "
            + (
                f"carried up to {fmt(length(g_lim['drift'])[0], 3)} {lu} with the air (the "
                "horizontal position is not controlled)"
                if g_lim["drift"] is not None
                else "back within 10 % "
                + ("not within the time simulated" if ret is None else f"after {fmt(ret, 4)} s")
            )
        )
    out.print(f"hull drag: {escape(design.drag_note)}")
    t = _table("Closed-loop modes", "eigenvalue [1/s]", "frequency [rad/s]", "damping",
               "period [s]", "dominant state")  # fmt: skip
    for m in design.modes():
        re_, im = m["eigenvalue"]
        ev = f"{re_:.4g}" + (f" ± {im:.4g}j" if im > 0 else "")
        ev += f" (x{m['multiplicity']})" if m["multiplicity"] > 1 else ""
        dominant = m["dominant_state"] + ("" if m["controlled"] else " (not controlled)")
        t.add_row(ev, fmt(m["natural_frequency"], 4), fmt(m["damping_ratio"], 3),
                  fmt(m["period"], 4), dominant)  # fmt: skip
    out.print(t)
    t = _table(
        "Loop margins (each input's loop broken, the others closed)",
        "input",
        "gain reduction",
        "gain increase",
        "phase margin [deg]",
        "crossover [rad/s]",
    )
    for m in design.margins_dict():
        low = m["gain_margin_lower"]
        t.add_row(escape(m["input"]),
                  "any" if low == 0 else f"{fmt(low, 3)} ({fmt(m['gain_margin_lower_db'], 3)} dB)",
                  "inf" if m["gain_margin_upper"] is None else fmt(m["gain_margin_upper"], 3),
                  fmt(m["phase_margin_deg"], 3), fmt(m["crossover_frequency"], 3))  # fmt: skip
    out.print(t)
    act = design.margins_dict(actuators=True)
    if design.inputs.names != tuple(a.input_names) and act:
        worst = min(act, key=lambda m: m["phase_margin_deg"] or math.inf)
        low = max(act, key=lambda m: m["gain_margin_lower"])
        up = min(act, key=lambda m: m["gain_margin_upper"] or math.inf)
        lows = (
            "any gain reduction"
            if low["gain_margin_lower"] == 0
            else (f"gain reduction to {fmt(low['gain_margin_lower'], 3)} ({escape(low['input'])})")
        )
        ups = (
            "any gain increase"
            if up["gain_margin_upper"] is None
            else (f"gain increase to {fmt(up['gain_margin_upper'], 3)} ({escape(up['input'])})")
        )
        pms = (
            "no gain crossover at any (the other actuators carry each loop)"
            if worst["phase_margin_deg"] is None
            else f"smallest phase margin {fmt(worst['phase_margin_deg'], 3)} deg "
            f"({escape(worst['input'])})"
        )
        out.print(f"at the rotor actuators (each broken, the others closed): {pms}; {lows}; {ups}")
    ins = list(design.inputs.names)
    t = _table("Gains K (u = -K z) [rad per SI unit of the state]", "state", *ins)
    for i, s in enumerate(STATES):
        t.add_row(s, *[fmt(float(design.K[j, i]), 3) for j in range(len(ins))])
    out.print(t)
    t = _table(f"Steady gust held within the limits [{su}]", "axis", "held", "limited by",
               "+ sense", "- sense")  # fmt: skip
    names = {"x": "x (north, along the hull)", "y": "y (east, lateral)", "z": "z (down)"}
    for ax in AXES:
        g = design.gust_hold[ax]
        t.add_row(names[ax], speed(g["speed"]), escape(str(g["limited_by"])),
                  speed(g["positive"]["speed"]), speed(g["negative"]["speed"]))  # fmt: skip
    out.print(t)
    sg = design.steady_gust(1, spec.gust_speed)
    if sg["held"]:
        out.print(
            f"steady lateral gust {speed(spec.gust_speed)} {su}: largest share of a limit "
            f"{fmt(sg['largest_limit_fraction'], 3)}, roll {fmt(math.degrees(sg['phi']), 3)} deg"
        )
    else:
        out.print(f"steady lateral gust {speed(spec.gust_speed)} {su}: {escape(sg['reason'])}")
    t = _table(
        f"Gust build-up (1-cosine over {fmt(spec.rise_time, 3)} s to "
        f"{speed(spec.gust_speed)} {su}), linear closed loop",
        "axis",
        f"peak x [{lu}]",
        f"peak y [{lu}]",
        f"peak h [{lu}]",
        "peak roll [deg]",
        "peak pitch [deg]",
        "peak heading [deg]",
        "share of limit",
        "time beyond",
    )
    for k in range(3):
        r = design.gust_response(k)
        p = r["peak"]
        t.add_row(
            names[AXES[k]],
            *[fmt(length(p[s])[0], 3) for s in ("x", "y", "h")],
            *[fmt(math.degrees(p[s]), 3) for s in ("phi", "theta", "psi")],
            fmt(r["peak_limit_fraction"], 3),
            f"{100 * r['saturated_fraction']:.0f} %",
        )
    out.print(t)
    t = _table(
        f"Discrete gust (1-cosine up and back down over {fmt(spec.discrete_duration, 3)} s, "
        f"peak {speed(spec.gust_speed)} {su}), linear closed loop",
        "axis",
        f"peak x [{lu}]",
        f"peak y [{lu}]",
        f"peak h [{lu}]",
        "peak roll [deg]",
        "peak heading [deg]",
        "share of limit",
        "back within 10 % [s]",
        f"drift [{lu}]",
    )
    worst = 0.0
    for k in range(3):
        r = design.discrete_gust(k)
        worst = max(worst, r["peak_limit_fraction"] or math.inf)
        p = r["peak"]
        drift = r["drift"]
        t.add_row(
            names[AXES[k]],
            *[fmt(length(p[s])[0], 3) for s in ("x", "y", "h")],
            *[fmt(math.degrees(p[s]), 3) for s in ("phi", "psi")],
            fmt(r["peak_limit_fraction"], 3),
            "-" if r["return_time"] is None else fmt(r["return_time"], 4),
            "-" if drift is None else
            f"{fmt(length(float(np.hypot(*drift['final'])))[0], 3)}"
            + (" (at rest)" if drift["at_rest"] else " (still moving)"),
        )  # fmt: skip
    out.print(t)
    if worst > 1.0 and g_lim is None:
        out.print(
            f"the discrete gust asks for {fmt(worst, 3)} x a limit: --gust-limited (or "
            + escape('[design] bandwidth = "gust_limited"')
            + ") designs the largest bandwidth within them"
        )
    t = _table(
        f"Input sets side by side (lateral gust {speed(spec.gust_speed)} {su})",
        "inputs",
        "n",
        f"gust held [{su}]",
        "coupling",
        "peak share of limit",
        "rms deflection [deg]",
        f"peak y [{lu}]",
        "peak roll [deg]",
        "min PM [deg]",
        f"single-axis loops: held [{su}]",
        "bandwidth k",
        "discrete: share",
        f"discrete: CG moved [{lu}]",
    )
    for row in comparison:
        if row.get("design", True) is None:
            t.add_row(escape(row["inputs"]), *["-"] * 12)
            continue
        ax = row["single_axis_loops"]
        ax_cell = "-" if ax is None else (speed(ax["lateral_gust_hold"]) if ax["stable"]
                                          else "unstable")  # fmt: skip
        t.add_row(
            escape(row["inputs"]),
            str(row["n_inputs"]),
            speed(row["lateral_gust_hold"]),
            fmt(row["mean_coupling"], 2),
            fmt(row["peak_limit_fraction"], 3),
            fmt(math.degrees(row["rms_deflection"]), 3),
            fmt(length(row["peak"]["y"])[0], 3),
            fmt(math.degrees(row["peak"]["phi"]), 3),
            fmt(row["min_phase_margin_deg"], 3),
            ax_cell,
            fmt(row["bandwidth_scale"], 3),
            fmt(row["discrete_gust"]["peak_limit_fraction"], 3),
            fmt(length(row["discrete_gust"]["peak_position_error"])[0], 3),
        )
    out.print(t)
    for row in comparison:
        if row.get("design", True) is None:
            out.print(f"{escape(row['inputs'])}: {escape(row['reason'])}")
    if turb is None:
        out.print("turbulence: not run (--turbulence flies the design on the nonlinear model)")
    else:
        c = turb["case"]
        out.print(
            f"Dryden turbulence on the nonlinear model: W20 {speed(c['wind_speed_20ft'])} {su} "
            f"at {fmt(length(c['altitude'])[0], 4)} {lu}, mean wind "
            f"{speed(c['mean_wind'])} {su}, {c['seeds']} seeds x {fmt(c['duration'], 4)} s, "
            f"step {fmt(c['step'], 3)} s"
        )
        t = _table("Errors in turbulence", "state", "rms", "peak")
        for s_name, label in (("x", f"x [{lu}]"), ("y", f"y [{lu}]"), ("h", f"h [{lu}]")):
            e = turb["states"][s_name]
            t.add_row(label, fmt(length(e["rms"])[0], 3), fmt(length(e["peak"])[0], 3))
        for s_name, label in (("phi", "roll [deg]"), ("theta", "pitch [deg]"),
                              ("psi", "heading [deg]")):  # fmt: skip
            e = turb["states"][s_name]
            t.add_row(label, fmt(math.degrees(e["rms"]), 3), fmt(math.degrees(e["peak"]), 3))
        out.print(t)
        out.print(
            f"largest share of a limit {fmt(turb['peak_limit_fraction'], 3)}; an actuator beyond "
            f"its limit {100 * turb['saturated_fraction']:.1f} % of the time"
        )
    print_warnings(a.warnings())


def control_cmd(
    vehicle: VehicleArg,
    spec: Annotated[
        str | None,
        typer.Option("--spec", help="Control specification (TOML: limits, weights, inputs)."),
    ] = None,
    inputs: Annotated[
        str | None,
        typer.Option(
            "--inputs",
            help="dc_mixings, cg_mixings, table2_mixings or rotors (overrides --spec).",
        ),
    ] = None,
    model: Annotated[
        str | None, typer.Option("--model", help="coupled (default) or paper (Eqs. 8-9).")
    ] = None,
    gust_limited: Annotated[
        bool,
        typer.Option(
            "--gust-limited",
            help="The largest bandwidth keeping the discrete gust within every actuator limit "
            "(overrides --spec's design.bandwidth).",
        ),
    ] = False,
    turbulence: Annotated[
        bool,
        typer.Option("--turbulence", help="Fly the design in Dryden turbulence (nonlinear model)."),
    ] = False,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
) -> None:
    """Station keeping: LQR with integral action, closed-loop modes, margins, gust hold."""
    run_guarded(_control, vehicle, payload, spec, inputs, model, gust_limited, turbulence, output,
                units)  # fmt: skip
