"""``hoverlta simulate``: fly a scenario file in the nonlinear 6-DOF model."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table

from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    PayloadOpt,
    UnitsOpt,
    VehicleArg,
    console,
    err_console,
    fmt,
    load_checked,
    print_json,
    print_warnings,
    run_guarded,
)

#: the files of a simulation directory besides the figures
HISTORY_PARQUET = "history.parquet"
HISTORY_CSV = "history.csv"
SUMMARY = "summary.json"
SCENARIO_COPY = "scenario.toml"


def _write_histories(result, directory) -> None:
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    table = pa.table(result.history_columns())
    pq.write_table(table, directory / HISTORY_PARQUET)
    pacsv.write_csv(table, directory / HISTORY_CSV)


def _fill(result, scenario_text: str, units: str, formats):
    import json

    from hoverlta.analysis.rows import json_ready
    from hoverlta.plotting.simulation import write_simulation_figures

    def fill(directory) -> None:
        _write_histories(result, directory)
        data = json_ready(result.to_dict())
        (directory / SUMMARY).write_text(json.dumps(data, indent=1, allow_nan=False) + "\n",
                                         encoding="utf-8")  # fmt: skip
        (directory / SCENARIO_COPY).write_text(scenario_text, encoding="utf-8")
        write_simulation_figures(result, directory, units=units, formats=formats)

    return fill


def _print(result, system: str, out_dir) -> None:
    from hoverlta.analysis.simulation import OUTPUT_KINDS, OUTPUTS
    from hoverlta.plotting.style import display_factor

    c = console()
    p = result.plan
    head = f"[bold]{escape(p.vehicle_name)}[/]: {escape(p.name or 'scenario')}, "
    head += f"{fmt(float(p.t[-1]), 4)} s at {fmt(p.dt, 4)} s"
    if p.variants is not None:
        head += f", {len(p.variants)} vehicle variants"
        if p.seeds is not None:
            head += f" x {result.runs // len(p.variants)} seeds"
    elif result.runs > 1:
        head += f", {result.runs} runs (seeds {p.seeds[0]}..{p.seeds[-1]})"
    c.print(head + f"; {result.seconds:.1f} s of computing")
    ctl = result.controller
    if ctl is not None:
        slowest = min(-p[0] for p in ctl["controlled_poles"])  # of the states controlled
        clipped = max(r["clipped_fraction"] for r in ctl["runs"])
        peak = max(r["peak_limit_fraction"] for r in ctl["runs"])
        c.print(f"closed loop: station-keeping LQR over {escape(str(ctl['input_set']))} "
                f"({len(ctl['inputs'])} inputs, slowest closed-loop time constant "
                f"{fmt(1.0 / slowest, 3)} s); largest command {100 * peak:.3g} % of its limit, "
                f"clipped in {100 * clipped:.3g} % of the steps")  # fmt: skip
        if ctl["uncontrollable"]:
            left = ", ".join(e["state"] for e in ctl["uncontrollable"])
            c.print(f"not controlled: {escape(left)} "
                    f"({escape(ctl['uncontrollable'][0]['reason'])})")  # fmt: skip

    def shown(o, x):
        if x is None:
            return "-"
        f, _ = display_factor(OUTPUT_KINDS[o], system)
        return fmt(f * x, 4)

    if result.runs == 1:
        s = result.summaries[0]
        t = Table(title="Peaks from trim, final values, settling", title_justify="left",
                  show_edge=False, pad_edge=False)  # fmt: skip
        for col in ("output", "peak", "at [s]", "final", "settled after [s]", "unit"):
            t.add_column(col, justify="left" if col in ("output", "unit") else "right")
        for o in OUTPUTS:
            unit = display_factor(OUTPUT_KINDS[o], system)[1]
            settle = s.settling_time[o]
            t.add_row(o, shown(o, s.peak[o]), fmt(s.peak_time[o], 4), shown(o, s.final[o]),
                      "not settled" if settle is None else fmt(settle, 4), unit)  # fmt: skip
        c.print(t)
        lin = result.linear_comparison()
        if lin is not None:
            parts = []
            for o in ("roll", "pitch", "yaw", "p", "q", "r"):
                floor = 1e-3 if o in ("roll", "pitch", "yaw") else 1e-4  # [rad], [rad/s]
                if abs(lin["peak"][o]) >= floor:  # the outputs the input moves
                    parts.append(f"{o} {100 * lin['relative_difference'][o]:.3g} %")
            c.print("nonlinear against the coupled linear model, same inputs (largest "
                    "difference over the linear peak): " + ", ".join(parts))  # fmt: skip
        hit = ", ".join(s.limits_hit) or "none"
        c.print(f"limits hit: {hit} (thrust {100 * s.thrust_limit_fraction:.1f} %, power "
                f"{100 * s.power_limit_fraction:.1f} %, actuators "
                f"{100 * s.saturation_fraction:.1f} % of the steps)")  # fmt: skip
    else:
        mc = result.monte_carlo()
        t = Table(title=f"Peak magnitudes from trim over {result.runs} runs", title_justify="left",
                  show_edge=False, pad_edge=False)  # fmt: skip
        for col in ("output", "mean", "std", "median", "95 %", "max", "unit"):
            t.add_column(col, justify="left" if col in ("output", "unit") else "right")
        for o in OUTPUTS:
            m = mc["peak_magnitude"][o]
            unit = display_factor(OUTPUT_KINDS[o], system)[1]
            t.add_row(o, *(shown(o, m[k]) for k in ("mean", "std", "p50", "p95", "max")), unit)
        c.print(t)
        parts = []
        for key, label in (("thrust_limit_fraction", "thrust"), ("power_limit_fraction", "power"),
                           ("saturation_fraction", "actuators")):  # fmt: skip
            parts.append(f"{label} in {mc[key]['runs_hit']} runs")
        c.print("limits hit: " + ", ".join(parts))
    if p.variants is not None:
        _print_variants(result, system, c)
    c.print(f"wrote {escape(str(out_dir))}")


#: Variants listed in the terminal (all are in summary.json).
SHOWN_VARIANTS = 30


def _print_variants(result, system: str, c) -> None:
    from hoverlta.analysis.simulation import OUTPUT_KINDS
    from hoverlta.core.constants import G0
    from hoverlta.model.display import SI_UNIT, to_display
    from hoverlta.model.parameters import parameter_info
    from hoverlta.plotting.style import display_factor

    rows = result.variants_summary()
    names = list(rows[0]["parameters"])
    shown_out = ("north", "east", "down", "roll", "pitch", "yaw")
    t = Table(title="Largest peak from trim per variant (over its runs)", title_justify="left",
              show_edge=False, pad_edge=False)  # fmt: skip
    t.add_column("variant", justify="right")
    for n in names:
        t.add_column(escape(n), justify="right")
    for o in shown_out:
        t.add_column(f"{o} [{display_factor(OUTPUT_KINDS[o], system)[1]}]", justify="right")
    t.add_column("limits hit")
    for r in rows[:SHOWN_VARIANTS]:
        cells = [str(r["variant"])]
        for n in names:
            info = parameter_info(n)
            kind = info.kind if info is not None else "dimensionless"
            x = r["parameters"][n]
            if kind == "mass_or_weight":  # a payload: as the file gives it, kg or lbf
                kind, x = ("force", x * G0) if system == "us" else ("mass", x)
            value, unit = to_display(x, kind, system) if kind in SI_UNIT else (x, "")
            cells.append(f"{value:.6g}" + (f" {escape(unit)}" if unit and unit != "-" else ""))
        for o in shown_out:
            f, _ = display_factor(OUTPUT_KINDS[o], system)
            cells.append(fmt(f * r["peak_magnitude"][o], 4))
        cells.append(", ".join(r["limits_hit"]) or "none")
        t.add_row(*cells)
    c.print(t)
    if len(rows) > SHOWN_VARIANTS:
        c.print(f"({len(rows) - SHOWN_VARIANTS} more variants in summary.json)")


def _variants(sweep: str | None, sc, scenario: str, v, full):
    """The vehicle variants of ``--variants`` or the scenario's ``[variants]`` (or None)."""
    if sweep is None and sc.variants is None:
        return None
    from hoverlta.model.errors import FieldProblem
    from hoverlta.model.scenario import ScenarioError
    from hoverlta.sweeps.parse import load_sweep
    from hoverlta.sweeps.scenario_variants import scenario_variants

    if sweep is None:  # the scenario's, relative to the scenario file
        path = Path(scenario).parent / sc.variants.sweep
        if not path.is_file():
            raise ScenarioError([FieldProblem("variants.sweep", "no such sweep file: "
                                              f"{str(path)!r}")], scenario)  # fmt: skip
        sweep = str(path)
    return scenario_variants(load_sweep(sweep), v, full)


def _run(vehicle, scenario, out, seeds, payload, output, units, svg, variants) -> None:
    from hoverlta.analysis.simulation import fly_plan, plan_scenario
    from hoverlta.model.files import safe_file_name
    from hoverlta.model.scenario import load_scenario
    from hoverlta.report.atomic import output_directory, write_directory_atomically

    sc = load_scenario(scenario)
    v = load_checked(vehicle, payload)
    full = load_checked(vehicle, None) if payload is not None else v  # the drag calibration's
    variant_list = _variants(variants, sc, scenario, v, full)
    # names from files are text: the default directory is a safe file name in the current one
    stem = sc.scenario.name or Path(scenario).stem
    out = out if out is not None else f"{safe_file_name(stem)}-simulation"
    output_directory(out)  # refuse a directory that is not ours before flying
    with Progress(TextColumn("{task.description}", markup=False), BarColumn(), TimeElapsedColumn(),
                  TimeRemainingColumn(), console=err_console(), transient=True) as bar:  # fmt: skip
        task = bar.add_task("trimming", total=1)

        def progress(step: str, done: int, total: int) -> None:
            bar.update(task, description=step, completed=done, total=total)

        if variant_list is not None:
            bar.update(task, description=f"trimming {len(variant_list)} variants")
        plan = plan_scenario(v, sc, runs=seeds, source=scenario, calibration_vehicle=full,
                             variants=variant_list)  # fmt: skip
        result = fly_plan(plan, progress)
        bar.update(task, description="writing")
        system = units.value if units is not None else v.display_units
        with open(scenario, encoding="utf-8") as fh:
            text = fh.read()
        formats = ("png", "svg") if svg else ("png",)
        target = write_directory_atomically(out, _fill(result, text, system, formats),
                                            kind="simulation")  # fmt: skip
    warnings = plan.setup.analysis.warnings()
    if output is OutputFormat.json:
        data = result.to_dict()
        data["out"] = str(target)
        data["files"] = sorted(p.name for p in target.iterdir() if not p.name.startswith("."))
        print_json(data)
    else:
        _print(result, system, target)
    print_warnings(warnings)


def simulate_cmd(
    vehicle: VehicleArg,
    scenario: Annotated[str, typer.Argument(help="Scenario file (TOML; docs/simulation.md).")],
    out: Annotated[
        str | None,
        typer.Option("--out", "-o", help="Output directory: new, empty or a previous "
                     "simulation (default NAME-simulation)."),
    ] = None,
    seeds: Annotated[
        int | None,
        typer.Option("--seeds", help="Monte Carlo runs: turbulence seeds seed, seed+1, ... "
                     "(overrides the turbulence table's runs)."),
    ] = None,
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
    svg: Annotated[bool, typer.Option("--svg", help="Also write the figures as SVG.")] = False,
    variants: Annotated[
        str | None,
        typer.Option("--variants", help="Sweep file (docs/sweeps.md): fly each of its vehicle "
                     "variants (its parameters set on VEHICLE) in the same batch."),
    ] = None,
) -> None:
    """Fly a scenario in the nonlinear 6-DOF model: time histories, summary, figures."""
    run_guarded(_run, vehicle, scenario, out, seeds, payload, output, units, svg, variants)
