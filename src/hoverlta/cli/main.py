"""The ``hoverlta`` command line: a thin layer over the documented Python API."""

from __future__ import annotations

import typer

from hoverlta.cli import analyze as analyze_cmd
from hoverlta.cli import check as check_cmd
from hoverlta.cli import control as control_cmd
from hoverlta.cli import draw as draw_cmd
from hoverlta.cli import explore as explore_cmd
from hoverlta.cli import help as help_cls
from hoverlta.cli import hull_mesh as hull_mesh_cmd
from hoverlta.cli import linearize as linearize_cmd
from hoverlta.cli import mass as mass_cmd
from hoverlta.cli import mix as mix_cmd
from hoverlta.cli import report as report_cmd
from hoverlta.cli import reproduce as reproduce_cmd
from hoverlta.cli import response as response_cmd
from hoverlta.cli import rotor as rotor_cmd
from hoverlta.cli import simulate as simulate_cmd
from hoverlta.cli import steady as steady_cmd
from hoverlta.cli import sweep as sweep_cmd
from hoverlta.cli import vehicles as vehicles_cmd

app = typer.Typer(
    name="hoverlta",
    help="Flight dynamics of buoyant VTOL airships in hover.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    cls=help_cls.HelpGroup,
)
app.add_typer(vehicles_cmd.app, name="vehicles")
for _name, _function in (
    ("mass", mass_cmd.mass),
    ("analyze", analyze_cmd.analyze_cmd),
    ("draw", draw_cmd.draw_cmd),
    ("check", check_cmd.check_cmd),
    ("reproduce", reproduce_cmd.reproduce),
    ("report", report_cmd.report_cmd),
    ("response", response_cmd.response_cmd),
    ("linearize", linearize_cmd.linearize_cmd),
    ("simulate", simulate_cmd.simulate_cmd),
    ("steady", steady_cmd.steady_cmd),
    ("mix", mix_cmd.mix_cmd),
    ("control", control_cmd.control_cmd),
    ("rotor", rotor_cmd.rotor),
    ("rotor-curve", rotor_cmd.rotor_curve),
    ("sweep", sweep_cmd.sweep),
    ("sweep-plot", sweep_cmd.sweep_plot),
    ("explore", explore_cmd.explore_cmd),
    ("hull-mesh", hull_mesh_cmd.hull_mesh_cmd),
):
    app.command(_name, cls=help_cls.HelpCommand)(_function)


def main() -> None:
    """Console-script entry point; Ctrl-C is one line (``interrupted``) and exit 130."""
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        raise SystemExit(130) from None
    except SystemExit as exc:  # typer makes Ctrl-C outside a command's body a silent exit 130
        if isinstance(getattr(exc.__context__, "__cause__", None), KeyboardInterrupt):
            typer.echo("interrupted", err=True)
        raise


if __name__ == "__main__":
    main()
