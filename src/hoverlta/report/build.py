"""``hoverlta reproduce``: the paper regenerated from first principles, as a report.

Runs every analysis on the bundled birotor, trirotor and quadrotor, draws the
paper's figures, compares every published value with hoverlta's, and writes one
self-contained HTML page (figures embedded) with the figures as PNG and SVG
beside it, and the comparison as JSON, atomically and only where
:func:`~hoverlta.report.atomic.output_directory` allows.
"""

from __future__ import annotations

import datetime as _dt
import json
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from hoverlta import __version__
from hoverlta.paper.reproduction import CONFIGS, Context, Reproduction, compare_with_paper
from hoverlta.report import sections
from hoverlta.report.atomic import output_directory, write_directory_atomically
from hoverlta.report.figures import FIGURES
from hoverlta.report.html import esc, figure, page
from hoverlta.report.nonlinear_section import SECTION, case_specs, nonlinear_section
from hoverlta.report.parallel import default_workers, draw_figures

Progress = Callable[[str, int, int], None]


@dataclass
class ReportResult:
    """What ``build_report`` wrote.

    Attributes
    ----------
    out : pathlib.Path
        The report directory.
    reproduction : Reproduction
        The comparison with the paper.
    figures : list of str
        Figure file names written (PNG and SVG).
    seconds : float
        Wall time of the run [s].
    """

    out: Path
    reproduction: Reproduction
    figures: list[str] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def index(self) -> Path:
        """The report's page, ``<out>/index.html``."""
        return self.out / "index.html"


def _draw_figures(
    ctx: Context, figdir: Path, workers: int, step: Callable[[str, int], None], extra=()
) -> list[tuple[Path, Path]]:
    """The paper's figures (:data:`FIGURES`, then ``extra``), drawn by :func:`draw_figures`."""
    if workers > 1:
        for cfg in CONFIGS:  # the analyses every figure uses, computed once before forking
            ctx.hover(cfg)
    return draw_figures([*FIGURES, *extra], ctx, figdir, workers, step)


#: The configuration of the report's "Nonlinear simulation" section (the paper's Fig. 4 one).
NONLINEAR_CONFIG = "quad"


def _nonlinear(ctx: Context) -> list:
    """The large-input cases of the quadrotor, and every configuration's nonlinear model
    built before the figures' workers fork (Figs. 6-9 fly them)."""
    from hoverlta.analysis.nonlinear_comparison import large_input_cases, nonlinear_setup

    for cfg in CONFIGS:
        nonlinear_setup(ctx.hover(cfg))
    return large_input_cases(ctx.hover(NONLINEAR_CONFIG))


def build_report(
    out: str | os.PathLike, progress: Progress | None = None, workers: int | None = None
) -> ReportResult:
    """Regenerate the paper's tables and figures and write the report directory.

    Parameters
    ----------
    out : str or path-like
        Report directory: new, empty or a previous hoverlta report, replaced
        atomically when the run succeeds (:func:`~hoverlta.report.atomic.output_directory`;
        anything else is refused before any work).
    progress : callable, optional
        ``progress(step, done, total)`` after each step.
    workers : int, optional
        Processes drawing the figures (default :func:`default_workers`).

    Returns
    -------
    ReportResult
    """
    t0 = time.perf_counter()
    output_directory(out)
    workers = default_workers() if workers is None else int(workers)
    report = progress or (lambda *_: None)
    ctx = Context()
    report("comparing every published value", 0, 3 + len(FIGURES))
    rep = compare_with_paper(ctx)
    report("flying the nonlinear model", 1, 3 + len(FIGURES))
    cases = _nonlinear(ctx)
    extra = case_specs(cases, "us")
    total = 2 + len(FIGURES) + len(extra)
    written: list[str] = []
    html_figs: dict[str, str] = {}

    def fill(tmp: Path) -> None:
        figdir = tmp / "figures"
        figdir.mkdir()
        drawn = _draw_figures(ctx, figdir, workers, lambda title, k: report(title, 1 + k, total),
                              extra)  # fmt: skip
        for spec, (png, svg) in zip([*FIGURES, *extra], drawn, strict=True):
            written.extend([png.name, svg.name])
            html_figs[spec.section] = html_figs.get(spec.section, "") + figure(
                png, spec.caption, svg.name
            )
        (tmp / "comparison.json").write_text(json.dumps(rep.to_dict(), indent=2) + "\n")
        (tmp / "index.html").write_text(_page(rep, ctx, html_figs, cases), encoding="utf-8")
        report("writing the page", total, total)

    path = write_directory_atomically(out, fill, kind="reproduction")
    return ReportResult(path, rep, written, time.perf_counter() - t0)


def _page(rep: Reproduction, ctx: Context, figs: dict[str, str], cases=()) -> str:
    stamp = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC")
    body = [
        "<h1>Stability and Control of VTOL Capable Airships in Hovering Flight, "
        "regenerated by hoverlta</h1>",
        f"<p>hoverlta {esc(__version__)}, {esc(stamp)}. Every number below is computed from "
        "the bundled vehicle files (the paper's Appendix and inferred rotor geometry); the "
        "paper's published values are read only to be compared with.</p>",
        sections.summary(rep),
        sections.geometry(ctx),
        figs.get("geometry", ""),
        sections.table1(rep, ctx),
        sections.table2(rep, ctx),
        figs.get("rotor", ""),
        sections.modes(ctx),
        figs.get("modes", ""),
        sections.mode_shapes(figs.get("mode_shapes", "")),
        sections.centers(ctx),
        figs.get("steady", ""),
        figs.get("responses", ""),
        nonlinear_section(cases, figs.get(SECTION, ""), "us",
                          '<p class="note">The quadrotor at full payload (beta = 0.85).</p>'),
        sections.mixing(ctx),
        sections.all_values(rep),
    ]
    return page("hoverlta: the paper reproduced", "\n".join(body))


__all__ = ["ReportResult", "build_report"]
