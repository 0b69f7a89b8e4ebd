"""``hoverlta reproduce``: the paper regenerated from first principles, as a report.

Runs every analysis on the bundled birotor, trirotor and quadrotor, draws the
paper's figures, compares every published value with hoverlta's, and writes one
self-contained HTML page (figures embedded) with the figures as PNG and SVG
beside it, and the comparison as JSON, atomically.
"""

from __future__ import annotations

import datetime as _dt
import json
import multiprocessing
import os
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

from hoverlta import __version__
from hoverlta.analysis.reproduction import CONFIGS, Context, Reproduction, compare_with_paper
from hoverlta.report import sections
from hoverlta.report.atomic import write_directory_atomically
from hoverlta.report.figures import FIGURES, FigureSpec
from hoverlta.report.html import esc, figure, page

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
        return self.out / "index.html"


_WORKER_CONTEXT: Context | None = None


def _draw_one(k: int, figdir: Path) -> tuple[int, Path, Path]:
    """Draw figure ``k`` in a worker process (forked: it inherits the analyses)."""
    ctx = _WORKER_CONTEXT if _WORKER_CONTEXT is not None else Context()
    png, svg = FIGURES[k].draw(ctx, figdir / FIGURES[k].stem)
    return k, png, svg


def _draw_figures(
    ctx: Context, figdir: Path, workers: int, step: Callable[[str, int], None]
) -> list[tuple[Path, Path]]:
    """Draw every figure, in ``workers`` forked processes when there are several.

    Drawing (text layout and rasterising in matplotlib) is most of a report's
    time and each figure is independent, so two cores halve it. Processes are
    forked after the analyses are computed, so they reuse them; where fork is
    not available the figures are drawn one after the other.
    """
    global _WORKER_CONTEXT
    n = len(FIGURES)
    if workers <= 1 or n <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        out = []
        for k, spec in enumerate(FIGURES):
            step(f"drawing {spec.title}", k)
            out.append(spec.draw(ctx, figdir / spec.stem))
        return out
    for cfg in CONFIGS:  # the analyses every figure uses, computed once before forking
        ctx.hover(cfg)
    _WORKER_CONTEXT = ctx
    results: list[tuple[Path, Path] | None] = [None] * n
    try:
        pool = ProcessPoolExecutor(min(workers, n), mp_context=multiprocessing.get_context("fork"))
        with pool:
            futures = [pool.submit(_draw_one, k, figdir) for k in range(n)]
            for done, fut in enumerate(as_completed(futures)):
                k, png, svg = fut.result()
                results[k] = (png, svg)
                step(f"drew {FIGURES[k].title}", done)
    finally:
        _WORKER_CONTEXT = None
    return [r for r in results if r is not None]


def default_workers() -> int:
    """Processes for drawing: ``HOVERLTA_WORKERS`` or the available cores (at most 4)."""
    env = os.environ.get("HOVERLTA_WORKERS")
    if env is not None and env.strip().isdigit() and int(env) >= 1:
        return int(env)
    return max(1, min(4, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                      else (os.cpu_count() or 1)))  # fmt: skip


def build_report(
    out: Path, progress: Progress | None = None, workers: int | None = None
) -> ReportResult:
    """Regenerate the paper's tables and figures and write the report directory.

    Parameters
    ----------
    out : pathlib.Path
        Report directory (replaced atomically when the run succeeds).
    progress : callable, optional
        ``progress(step, done, total)`` after each step.
    workers : int, optional
        Processes drawing the figures (default :func:`default_workers`).

    Returns
    -------
    ReportResult
    """
    t0 = time.perf_counter()
    workers = default_workers() if workers is None else int(workers)
    report = progress or (lambda *_: None)
    ctx = Context()
    total = 2 + len(FIGURES)
    report("comparing every published value", 0, total)
    rep = compare_with_paper(ctx)
    report("comparing every published value", 1, total)
    written: list[str] = []
    html_figs: dict[str, str] = {}

    def fill(tmp: Path) -> None:
        figdir = tmp / "figures"
        figdir.mkdir()
        drawn = _draw_figures(ctx, figdir, workers, lambda title, k: report(title, 1 + k, total))
        for spec, (png, svg) in zip(FIGURES, drawn, strict=True):
            written.extend([png.name, svg.name])
            html_figs[spec.section] = html_figs.get(spec.section, "") + figure(
                png, spec.caption, svg.name
            )
        (tmp / "comparison.json").write_text(json.dumps(rep.to_dict(), indent=2) + "\n")
        (tmp / "index.html").write_text(_page(rep, ctx, html_figs), encoding="utf-8")
        report("writing the page", total, total)

    path = write_directory_atomically(out, fill)
    return ReportResult(path, rep, written, time.perf_counter() - t0)


def _page(rep: Reproduction, ctx: Context, figs: dict[str, str]) -> str:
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
        sections.mixing(ctx),
        sections.all_values(rep),
    ]
    return page("hoverlta: the paper reproduced", "\n".join(body))


__all__ = ["FigureSpec", "ReportResult", "build_report"]
