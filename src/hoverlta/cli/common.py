"""Shared command-line pieces: options, output, and the error boundary.

Start-up: every command module is imported to build ``hoverlta --help``, so the
command modules import only typer, rich and this module at their top; the
numerics, units (pint), plotting and report code are imported inside the
command bodies that use them (``tests/test_cli_startup.py`` checks it).
"""

from __future__ import annotations

import json
import math
import os
import sys
from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from hoverlta.analysis.rows import Row, json_ready
from hoverlta.model.errors import InputError

EXIT_INPUT = 2


class OutputFormat(StrEnum):
    """``--format``: ``table`` (terminal tables) or ``json`` (SI, radians)."""

    table = "table"
    json = "json"


class UnitSystem(StrEnum):
    """``--units``: display units of the tables, ``si`` or ``us`` (US customary)."""

    si = "si"
    us = "us"


VehicleArg = Annotated[
    str, typer.Argument(help="Bundled vehicle name (birotor, trirotor, quadrotor) or a TOML path.")
]
PayloadOpt = Annotated[
    str | None,
    typer.Option(
        "--payload", help='Override the payload: a mass ("2000 kg") or a weight ("5000 lbf").'
    ),
]
FormatOpt = Annotated[
    OutputFormat, typer.Option("--format", "-f", help="table (terminal) or json (SI, radians).")
]
UnitsOpt = Annotated[
    UnitSystem | None,
    typer.Option("--units", help="Table units: si or us (default: the vehicle file's)."),
]


#: line width [characters] when stdout is a file or a pipe: wide enough that no table is cut
FILE_WIDTH = 10_000


def console() -> Console:
    """A rich console on stdout, without automatic highlighting.

    On a terminal, tables fit its width. Written to a file or a pipe (and
    ``COLUMNS`` unset), they keep their full width: rich's default of 80
    columns would cut cells (``longitudi…``) in ``hoverlta analyze > file``.

    Returns
    -------
    rich.console.Console
    """
    out = Console(highlight=False)
    if not out.is_terminal and not os.environ.get("COLUMNS"):
        out.width = FILE_WIDTH
    return out


def err_console() -> Console:
    """A rich console on stderr (messages and errors), without automatic highlighting.

    Returns
    -------
    rich.console.Console
    """
    return Console(stderr=True, highlight=False)


def print_warnings(warnings: list[str]) -> None:
    """Physical warnings about the vehicle (``HoverAnalysis.warnings()``) on stderr.

    Every command that analyses a vehicle prints them, after its output and with
    ``--format json`` too (stdout stays one JSON document).
    """
    err = err_console()
    for w in warnings:
        err.print(f"[yellow]warning:[/] {escape(w)}", soft_wrap=True)


def print_json(data: Any) -> None:
    """Write one JSON document to stdout (no NaN, ever)."""
    sys.stdout.write(json.dumps(json_ready(data), indent=2, allow_nan=False) + "\n")


def fmt(x: float | None, digits: int = 5) -> str:
    """A number for a table cell: ``digits`` significant digits.

    Parameters
    ----------
    x : float or None
        The value, already in its display unit.
    digits : int
        Significant digits [-].

    Returns
    -------
    str
        ``"-"`` for ``None`` or a non-finite value, ``"0"`` for zero.
    """
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    if x == 0:
        return "0"
    return f"{x:.{digits}g}"


def rows_table(title: str, rows: list[Row], system: str, show_given: bool = False) -> Table:
    """A rich table of rows converted to the display units of ``system``."""
    from hoverlta.model.display import to_display

    table = Table(title=title, title_justify="left", show_edge=False, pad_edge=False)
    table.add_column("quantity")
    table.add_column("value", justify="right")
    table.add_column("unit")
    if show_given:
        table.add_column("given in file", justify="right")
        table.add_column("computed", justify="right")
    for r in rows:
        if r.value is None:
            cells = [r.label, "-", ""]
        else:
            value, unit = to_display(r.value, r.kind, system)
            cells = [r.label, fmt(value), unit]
        if show_given:
            given = "" if r.given is None else fmt(to_display(r.given, r.kind, system)[0])
            computed = "" if r.computed is None else fmt(to_display(r.computed, r.kind, system)[0])
            cells += [given, computed]
        table.add_row(*cells)
    return table


def load_checked(
    vehicle: str, payload: str | None, rotor_model: str | None = None, dc: str | None = None
):
    """Load a vehicle, apply command-line overrides, and refuse one the rotors cannot trim."""
    from hoverlta.model.errors import problem
    from hoverlta.model.feasibility import check_trimmable
    from hoverlta.model.loader import load_vehicle
    from hoverlta.model.vehicle import ROTOR_MODELS

    v = load_vehicle(vehicle, payload)
    if rotor_model is not None:
        if rotor_model not in ROTOR_MODELS:
            raise problem("--rotor-model", f"must be one of {', '.join(ROTOR_MODELS)}")
        v = v.with_options(rotor_model=rotor_model)
    if dc is not None:
        if dc not in ("consistent", "paper"):
            raise problem("--dc", "must be 'consistent' or 'paper'")
        v = v.with_options(dc_convention=dc)
    check_trimmable(v, payload_from_cli=payload is not None)
    return v


def run_guarded(fn, *args, **kwargs):
    """Run a command body; bad input exits 2 with a one-line reason, no traceback."""
    try:
        return fn(*args, **kwargs)
    except InputError as exc:
        err_console().print(f"[bold red]error:[/] {escape(exc.message)}", soft_wrap=True)
        raise typer.Exit(EXIT_INPUT) from None
    except ValueError as exc:
        err_console().print(f"[bold red]error:[/] {escape(str(exc))}", soft_wrap=True)
        raise typer.Exit(EXIT_INPUT) from None
    except OSError as exc:  # a path the user named cannot be read or written
        where = f"{exc.filename}: " if exc.filename else ""
        err_console().print(f"[bold red]error:[/] {escape(where + (exc.strerror or str(exc)))}",
                            soft_wrap=True)  # fmt: skip
        raise typer.Exit(EXIT_INPUT) from None
    except KeyboardInterrupt:
        err_console().print("interrupted")
        raise typer.Exit(130) from None
    except (typer.Exit, typer.Abort):
        raise
    except Exception as exc:  # a bug: say so briefly; HOVERLTA_DEBUG=1 shows the traceback
        import hoverlta.cli

        if hoverlta.cli.interrupt_received:  # Ctrl-C surfaced as another exception
            err_console().print("interrupted")
            raise typer.Exit(130) from None
        if os.environ.get("HOVERLTA_DEBUG"):
            raise
        err_console().print(
            f"[bold red]internal error:[/] {type(exc).__name__}: {escape(str(exc))} "
            "(set HOVERLTA_DEBUG=1 for the traceback)",
            soft_wrap=True,
        )
        raise typer.Exit(1) from None


FIGURE_SUFFIXES = ("png", "svg")


def check_figure_path(path: Path, option: str) -> None:
    """Refuse a figure path without .png/.svg or in a missing directory (names ``option``)."""
    from hoverlta.model.errors import problem

    if path.suffix.lower().lstrip(".") not in FIGURE_SUFFIXES:
        raise problem(option, f"{str(path)!r}: the file name must end in .png or .svg")
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise problem(option, f"{str(path)!r}: the directory {str(parent)!r} does not exist")
