"""``hoverlta reproduce``: regenerate the paper's tables and figures as a report."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    console,
    err_console,
    fmt,
    print_json,
    run_guarded,
)

OutOpt = Annotated[
    str,
    typer.Option("--out", "-o", help="Report directory to write: new, empty or a previous report."),
]


def _run(out: str, output: OutputFormat) -> None:
    from hoverlta.report.build import build_report

    with Progress(
        TextColumn("{task.description}", markup=False),
        BarColumn(),
        TimeElapsedColumn(),
        console=err_console(),
        transient=True,
    ) as bar:
        task = bar.add_task("starting", total=1)

        def progress(step: str, done: int, total: int) -> None:
            bar.update(task, description=step, completed=done, total=total)

        result = build_report(out, progress)
    rep = result.reproduction
    if output is OutputFormat.json:
        print_json({"report": str(result.index), "figures": result.figures, **rep.to_dict()})
        return
    c = console()
    counts = rep.counts
    t = Table(
        title="Published values hoverlta does not reproduce at their printed precision",
        title_justify="left",
        show_edge=False,
    )
    for col in ("id", "quantity", "paper", "hoverlta", "unit"):
        t.add_column(col, justify="left" if col in ("id", "quantity", "unit") else "right")
    for row in rep.comparisons:
        if row.status != "differs":
            continue
        t.add_row(row.id, row.quantity, row.paper_text, fmt(row.hoverlta, 5), row.unit)
    c.print(t)
    c.print(
        f"{counts.get('agrees', 0)} agree, {counts.get('differs', 0)} differ (listed above; "
        "the report gives the reason for each), "
        f"{counts.get('input', 0)} inputs, {counts.get('not computed', 0)} not computed; "
        f"{len(result.figures)} figure files; {result.seconds:.1f} s"
    )
    from rich.markup import escape  # a path the user named is text

    pngs = [n for n in result.figures if n.endswith(".png")]
    c.print("figures (PNG, SVG beside): " + ", ".join(escape(n) for n in pngs))
    c.print(f"report: {escape(str(result.index))}")


def reproduce(
    out: OutOpt = "hoverlta-report",
    output: FormatOpt = OutputFormat.table,
) -> None:
    """Regenerate the paper's tables and figures; write an HTML report with PNG/SVG figures."""
    run_guarded(_run, out, output)
