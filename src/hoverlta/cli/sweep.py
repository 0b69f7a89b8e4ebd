"""``hoverlta sweep`` and ``hoverlta sweep-plot``: design sweeps at scale and their pictures."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    ProgressColumn,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)
from rich.text import Text

from hoverlta.cli.common import (
    EXIT_INPUT,
    UnitSystem,
    console,
    err_console,
    print_json,
    run_guarded,
)
from hoverlta.model.errors import FieldProblem, InputError


class _Rate(ProgressColumn):
    """Variants per second (rich's moving estimate)."""

    def render(self, task) -> Text:
        speed = task.finished_speed or task.speed
        if speed is None and task.elapsed:
            speed = task.completed / task.elapsed
        return Text("-- variants/s" if not speed else f"{speed:,.0f} variants/s")


def _write_variant(spec, index: int, vehicle, path: str) -> None:
    """Write variant ``index``'s vehicle file atomically (SI units, reads back exactly)."""
    from hoverlta.model.files import write_text_atomically
    from hoverlta.model.writer import vehicle_to_toml
    from hoverlta.sweeps.variants import variant_values

    target = Path(path)
    if target.suffix.lower() != ".toml":
        raise InputError([FieldProblem("--vehicle-file", f"{path!r}: must end in .toml")])
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise InputError([FieldProblem("--vehicle-file", f"the directory {str(parent)!r} "
                                       "does not exist")])  # fmt: skip
    values = ", ".join(f"{k} = {v!r}" for k, v in variant_values(spec, index).items())
    text = vehicle_to_toml(vehicle, f"Variant {index} of the sweep {spec.name!r} "
                           f"({spec.source}); parameters (SI): {values}")  # fmt: skip
    write_text_atomically(target, text)


def _variant(spec, index: int, vehicle_file: str | None = None) -> None:
    """Print one variant's parameters and its ``hoverlta analyze`` result (JSON).

    With ``vehicle_file``, also write the variant as a vehicle file.
    """
    from hoverlta.analysis.hover import analyze
    from hoverlta.model.bounds import vehicle_bounds
    from hoverlta.model.feasibility import check_trimmable
    from hoverlta.sweeps.variants import variant_values, variant_vehicle

    if not 0 <= index < spec.size:
        raise InputError([FieldProblem("--variant", f"must be in 0 .. {spec.size - 1}")])
    vehicle = variant_vehicle(spec, index)
    # its vehicle file would be refused: say why (the sweep gives it no figures either)
    beyond = [FieldProblem(f"variant {index}: {c.path}", c.message())
              for c in vehicle_bounds(vehicle)]  # fmt: skip
    if beyond:
        raise InputError(beyond, spec.source)
    if vehicle_file is not None:
        _write_variant(spec, index, vehicle, vehicle_file)
        err_console().print(f"wrote {escape(vehicle_file)} (variant {index})")
        return
    check_trimmable(vehicle)
    print_json(
        {
            "variant": index,
            "parameters": variant_values(spec, index),
            "analysis": analyze(vehicle).to_dict(),
        }
    )


class _Ticker:
    """Progress lines on a stderr that is not a terminal (a log file, a pipe): one every
    :attr:`every` seconds, where a terminal shows the bar."""

    every = 10.0

    def __init__(self, console, total: int, done: int):
        import time

        self.console, self.total, self.done, self.clock = console, total, done, time.monotonic
        self.t0 = self.last = self.clock()
        self.computed = 0

    def advance(self, rows: int) -> None:
        self.done += rows
        self.computed += rows
        now = self.clock()
        if now - self.last < self.every or self.done >= self.total:
            return
        from hoverlta.sweeps.estimate import format_seconds

        self.last = now
        rate = self.computed / max(now - self.t0, 1e-9)
        left = (self.total - self.done) / rate if rate > 0 else float("inf")
        self.console.print(
            f"{self.done:,} of {self.total:,} variants ({100 * self.done / self.total:.1f} %), "
            f"{rate:,.0f} variants/s, about {format_seconds(left)} left",
            soft_wrap=True,
        )


def _chunk_option(chunk_size: int) -> int:
    """``--chunk-size`` within the same bounds as the file's ``chunk_size``."""
    from hoverlta.sweeps.schema import check_chunk_size

    try:
        return check_chunk_size(chunk_size)
    except ValueError as exc:
        raise InputError([FieldProblem("--chunk-size", str(exc))]) from None


def _sweep(
    spec_path, out, scheduler, workers, restart, overwrite, chunk_size, progress, as_json, variant,
    vehicle_file=None, force=False,
):  # fmt: skip
    from hoverlta.sweeps.parse import load_sweep
    from hoverlta.sweeps.runner import DaskRunError, run_sweep

    spec = load_sweep(spec_path)
    if vehicle_file is not None and variant is None:
        raise InputError([FieldProblem("--vehicle-file", "needs --variant I")])
    if variant is not None:
        _variant(spec, variant, vehicle_file)
        return
    if out is None:
        raise InputError([FieldProblem("--out", "missing option: the results file (.parquet)")])
    if chunk_size is not None:
        spec = dataclasses.replace(spec, chunk_size=_chunk_option(chunk_size))
    err = err_console()
    live = progress and err.is_terminal
    bar = Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        _Rate(),
        TimeElapsedColumn(),
        TextColumn("eta"),
        TimeRemainingColumn(),
        console=err,
        disable=not live,
        transient=False,
    )
    state = {"task": None, "ticker": None, "started": False, "total": spec.size}

    def on_estimate(estimate):
        if force or not estimate.problems():
            err.print(f"{estimate.variants:,} variants to compute: {estimate.text()}",
                      soft_wrap=True)  # fmt: skip

    def on_start(total, done):
        if done:
            err.print(f"resuming: {done:,} of {total:,} variants already on disk")
        if live:
            bar.start()
            state["started"] = True
            state["task"] = bar.add_task(escape(spec.name), total=total - done)
        elif progress:
            state["ticker"] = _Ticker(err, total, done)

    def on_chunk(rows):
        if state["started"]:
            bar.update(state["task"], advance=rows)
        elif state["ticker"] is not None:
            state["ticker"].advance(rows)

    try:
        run = run_sweep(
            spec,
            Path(out),
            scheduler=scheduler,
            workers=workers,
            restart=restart,
            overwrite=overwrite,
            force=force,
            on_estimate=on_estimate,
            on_start=on_start,
            on_chunk=on_chunk,
        )
    except (KeyboardInterrupt, DaskRunError) as exc:
        if state["started"]:
            bar.stop()
            state["started"] = False
        from hoverlta.sweeps.store import chunks_on_disk

        done = sum(spec.chunk(i)[1] - spec.chunk(i)[0] for i in chunks_on_disk(Path(out), spec))
        kept = "nothing was written"
        if done:
            kept = (f"{done:,} of {state['total']:,} variants are on disk in "
                    f"{escape(str(out))}.parts; run the same command again to resume")  # fmt: skip
        if isinstance(exc, DaskRunError):
            err.print(f"[bold red]error:[/] the Dask run failed ({escape(str(exc))}); {kept}",
                      soft_wrap=True)  # fmt: skip
            raise typer.Exit(1) from None
        err.print(f"interrupted: {kept}", soft_wrap=True)
        raise typer.Exit(130) from None
    finally:
        if state["started"]:
            bar.stop()
    summary = _summary(run, spec)
    if as_json:
        print_json(summary)
        return
    console().print(
        f"{summary['variants']:,} variants, {summary['feasible']:,} feasible: "
        f"{escape(str(run.out))}\n"
        f"{summary['computed']:,} computed in {run.seconds:.2f} s "
        f"({summary['variants_per_s']:,.0f} variants/s)",
        soft_wrap=True,
    )


def _summary(run, spec) -> dict:
    return {
        "sweep": spec.name,
        "out": str(run.out),
        "variants": run.variants,
        "feasible": run.feasible,
        "computed": run.computed,
        "seconds": run.seconds,
        "variants_per_s": run.rate if run.computed else 0.0,
    }


def sweep(
    spec: Annotated[str, typer.Argument(help="Sweep definition file (TOML); see docs/sweeps.md.")],
    out: Annotated[
        str | None, typer.Option("--out", "-o", help="Results: .parquet or .csv (small).")
    ] = None,
    scheduler: Annotated[
        str | None, typer.Option("--scheduler", help="Dask scheduler address, tcp://HOST:PORT.")
    ] = None,
    workers: Annotated[
        int | None, typer.Option("--workers", help="Run on a local Dask cluster of N processes.")
    ] = None,
    restart: Annotated[
        bool, typer.Option("--restart", help="Discard the partial results of an earlier run.")
    ] = False,
    overwrite: Annotated[
        bool, typer.Option("--overwrite", help="Replace an existing output file.")
    ] = False,
    chunk_size: Annotated[
        int | None,
        typer.Option("--chunk-size", help="Variants per chunk (default: the file's; 1 to 262144)."),
    ] = None,
    force: Annotated[
        bool,
        typer.Option(
            "--force", help="Run even above the limits (an hour of computing, the free disk)."
        ),
    ] = False,
    progress: Annotated[
        bool, typer.Option("--progress/--no-progress", help="Show the progress bar (stderr).")
    ] = True,
    as_json: Annotated[bool, typer.Option("--json", help="Print the run summary as JSON.")] = False,
    variant: Annotated[
        int | None,
        typer.Option(
            "--variant", help="Print variant I's parameters and its analyze JSON instead."
        ),
    ] = None,
    vehicle_file: Annotated[
        str | None,
        typer.Option(
            "--vehicle-file",
            help="With --variant: write that variant as a vehicle "
            "file (.toml) for analyze, draw, report.",
        ),
    ] = None,
) -> None:
    """Evaluate every variant of a sweep (trim, derivatives, modes, control power) to a file.

    Interrupt with Ctrl-C at any time: finished chunks stay on disk and the same
    command resumes. A run estimated at more than an hour of computing, or more
    disk than is free, is refused unless --force.
    """
    run_guarded(
        _sweep,
        spec,
        out,
        scheduler,
        workers,
        restart,
        overwrite,
        chunk_size,
        progress,
        as_json,
        variant,
        vehicle_file,
        force,
    )


# --------------------------------------------------------------------------- plots


def _sweep_plot(results, x, y, color, limits, kind, modes, out, fmt, title, where, units):
    from hoverlta.plotting.sweep.figure import sweep_plot
    from hoverlta.sweeps.results import SweepResults

    system = units.value if units is not None else None
    notes = []
    if where:  # refused off the values present before drawing; say which value is used
        d = SweepResults(Path(results), system)
        d.select([d.limit(w, "--where") for w in where])
        notes = d.notes
    paths = sweep_plot(
        results,
        x=x,
        y=y,
        color=color,
        limits=list(limits or []),
        kind=kind,
        modes=tuple(modes or ("pitch", "roll")),
        out=out,
        fmt=fmt,
        title=title,
        where=list(where or []),
        units=system,
    )
    for note in notes:
        err_console().print(f"note: {escape(note)}", soft_wrap=True)
    for p in paths:
        console().print(f"wrote {escape(str(p))}", soft_wrap=True)


def sweep_plot(
    results: Annotated[str, typer.Argument(help="Sweep results (.parquet or .csv).")],
    x: Annotated[str, typer.Option("--x", help="Parameter (column) on the horizontal axis.")],
    y: Annotated[
        str | None, typer.Option("--y", help="Second parameter: a map over (x, y).")
    ] = None,
    kind: Annotated[
        str,
        typer.Option(
            "--kind",
            help="modes (damping ratio and period of the oscillatory modes), control "
            "(control power), feasible (region meeting the limits), or a column name.",
        ),
    ] = "modes",
    mode: Annotated[
        list[str] | None,
        typer.Option("--mode", help="Mode(s) for --kind modes: pitch, roll (default both)."),
    ] = None,
    limit: Annotated[
        list[str] | None,
        typer.Option("--limit", help='Requirement, e.g. "pitch_damping_ratio>=0.05" (repeat).'),
    ] = None,
    where: Annotated[
        list[str] | None,
        typer.Option(
            "--where",
            help='Select variants first, e.g. "Z_B==24 ft", "payload==5000 lbf" (repeat; '
            "a bare number is SI).",
        ),
    ] = None,
    color: Annotated[
        str | None, typer.Option("--color", help="Column for separate curves (1-D plots).")
    ] = None,
    out: Annotated[
        str | None, typer.Option("--out", "-o", help="Output file (default: next to RESULTS).")
    ] = None,
    fmt: Annotated[str, typer.Option("--format", "-f", help="png or svg.")] = "png",
    title: Annotated[str | None, typer.Option("--title", help="Figure title.")] = None,
    units: Annotated[
        UnitSystem | None,
        typer.Option(
            "--units", help="Plot units: si or us (default: the base vehicle file's units)."
        ),
    ] = None,
) -> None:
    """Draw the common pictures of a sweep: modes, control power, feasible region."""
    if fmt not in ("png", "svg"):
        err_console().print("[bold red]error:[/] --format: must be png or svg")
        raise typer.Exit(EXIT_INPUT)
    run_guarded(_sweep_plot, results, x, y, color, limit, kind, mode, out, fmt, title, where, units)
