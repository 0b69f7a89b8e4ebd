"""``hoverlta vehicles``: list the bundled vehicles, export one as TOML."""

from __future__ import annotations

import sys
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from hoverlta.cli.common import FormatOpt, OutputFormat, console, print_json, run_guarded
from hoverlta.cli.help import HelpCommand, HelpGroup

app = typer.Typer(
    help="List the bundled vehicles or export one as TOML.",
    invoke_without_command=True,
    cls=HelpGroup,
)


def _list(output: OutputFormat) -> None:
    from hoverlta.model.catalogue import bundled_catalogue

    items = bundled_catalogue()
    if output is OutputFormat.json:
        print_json(items)
        return
    table = Table(title="Bundled vehicles", title_justify="left", show_edge=False)
    table.add_column("name")
    table.add_column("rotors", justify="right")
    table.add_column("description")
    for it in items:
        table.add_row(escape(str(it["name"])), str(it["rotors"]), escape(str(it["description"])))
    console().print(table)
    console().print("Export one with: hoverlta vehicles export NAME > my-vehicle.toml")


@app.callback()
def vehicles(ctx: typer.Context, output: FormatOpt = OutputFormat.table) -> None:
    """List the bundled vehicles (birotor, trirotor, quadrotor of the paper)."""
    if ctx.invoked_subcommand is None:
        run_guarded(_list, output)


@app.command("export", cls=HelpCommand)
def export(name: Annotated[str, typer.Argument(help="Bundled vehicle name.")]) -> None:
    """Print a bundled vehicle as TOML (a starting point for your own file)."""
    from hoverlta.model.catalogue import bundled_text

    run_guarded(lambda: sys.stdout.write(bundled_text(name)))
