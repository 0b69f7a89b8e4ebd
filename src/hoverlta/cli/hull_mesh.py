"""``hoverlta hull-mesh``: volume, centroid and added-mass matrix of a hull from a mesh file."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.markup import escape

from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    console,
    print_json,
    rows_table,
    run_guarded,
)

TITLES = {
    "body": "Mesh",
    "added_mass": "Added masses (3-D panel method; hull axis = the mesh's x axis)",
}


def _hull_mesh(mesh: str, unit: str, density: str, output: OutputFormat) -> None:
    from hoverlta.analysis.hull_mesh import hull_mesh
    from hoverlta.model.errors import problem
    from hoverlta.model.fields import si_value

    try:
        scale = si_value(f"1 {unit}", "length")
    except ValueError as exc:
        raise problem("--unit", str(exc)) from None
    try:
        rho = si_value(density, "density")
    except ValueError as exc:
        raise problem("--density", str(exc)) from None
    if not rho > 0:
        raise problem("--density", "must be positive")
    result = hull_mesh(mesh, rho, scale)
    if output is OutputFormat.json:
        print_json(result.to_dict())
        return
    out = console()
    out.print(f"[bold]{escape(mesh)}[/]")
    for key, rows in result.sections().items():
        out.print()
        out.print(rows_table(TITLES[key], rows, "si"))


def hull_mesh_cmd(
    mesh: Annotated[str, typer.Argument(help="A closed triangulated surface, .stl or .obj.")],
    unit: Annotated[
        str, typer.Option("--unit", help='Length unit of the file ("m", "ft", "mm").')
    ] = "m",  # fmt: skip
    density: Annotated[str, typer.Option("--density", help="Air density.")] = "1.225 kg/m^3",
    output: FormatOpt = OutputFormat.table,
) -> None:
    """Added-mass matrix of a hull from a mesh file (3-D panel method).

    Prints the volume, centroid, the 6x6 added-mass matrix about the centroid
    (JSON) and the [added_mass] values of a vehicle file for a hull along x.
    """
    run_guarded(_hull_mesh, mesh, unit, density, output)
