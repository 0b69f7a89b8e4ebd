"""The ``hoverlta`` command line: a thin layer over the documented Python API."""

from __future__ import annotations

import typer

from hoverlta.cli import analyze as analyze_cmd
from hoverlta.cli import check as check_cmd
from hoverlta.cli import draw as draw_cmd
from hoverlta.cli import mass as mass_cmd
from hoverlta.cli import mix as mix_cmd
from hoverlta.cli import report as report_cmd
from hoverlta.cli import reproduce as reproduce_cmd
from hoverlta.cli import response as response_cmd
from hoverlta.cli import rotor as rotor_cmd
from hoverlta.cli import steady as steady_cmd
from hoverlta.cli import sweep as sweep_cmd
from hoverlta.cli import vehicles as vehicles_cmd

app = typer.Typer(
    name="hoverlta",
    help="Flight dynamics of buoyant VTOL airships in hover.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
app.add_typer(vehicles_cmd.app, name="vehicles")
app.command("mass")(mass_cmd.mass)
app.command("analyze")(analyze_cmd.analyze_cmd)
app.command("draw")(draw_cmd.draw_cmd)
app.command("check")(check_cmd.check_cmd)
app.command("reproduce")(reproduce_cmd.reproduce)
app.command("report")(report_cmd.report_cmd)
app.command("response")(response_cmd.response_cmd)
app.command("steady")(steady_cmd.steady_cmd)
app.command("mix")(mix_cmd.mix_cmd)
app.command("rotor")(rotor_cmd.rotor)
app.command("rotor-curve")(rotor_cmd.rotor_curve)
app.command("sweep")(sweep_cmd.sweep)
app.command("sweep-plot")(sweep_cmd.sweep_plot)


def main() -> None:
    """Console-script entry point."""
    app()


if __name__ == "__main__":
    main()
