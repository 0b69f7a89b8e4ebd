"""``hoverlta report``: a design-review report of one vehicle, as one HTML page.

One reason: put every analysis of one vehicle file on one self-contained page
for a design review: the drawings (three views, the centers close up, mode
shapes), mass properties and dynamic centers, trim and thrust limits,
stability derivatives, the modes of the paper's and the coupled models,
control power of every mixing (Table 2 and the file's own) and the step
responses to the principal mixings; beside it the figures as PNG and SVG and
the numbers as JSON. The directory is written atomically, only where
:func:`~hoverlta.report.atomic.output_directory` allows (new, empty or a
previous report); a name from the file becomes a file name only through
:func:`~hoverlta.model.files.safe_file_name`.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from hoverlta import __version__
from hoverlta.analysis.hover import HoverAnalysis, analyze
from hoverlta.analysis.mass import MassResult, mass_result
from hoverlta.analysis.nonlinear_comparison import (
    large_input_cases,
    nonlinear_response_set,
    nonlinear_setup,
)
from hoverlta.analysis.responses import step_responses
from hoverlta.analysis.rows import json_ready
from hoverlta.drawing.layout import VehicleLayout, vehicle_layout
from hoverlta.drawing.mode_shapes import ModeShape, mode_shapes
from hoverlta.model.files import safe_file_name
from hoverlta.model.vehicle import Vehicle
from hoverlta.plotting.mode_shapes import write_mode_shape_figure
from hoverlta.plotting.responses import write_response_figure
from hoverlta.plotting.s_plane import write_mode_figure
from hoverlta.plotting.vehicle.centers import write_centers_figure
from hoverlta.plotting.vehicle.three_views import write_layout_figure
from hoverlta.report import vehicle_sections as sec
from hoverlta.report.atomic import output_directory, write_directory_atomically
from hoverlta.report.control_section import station_keeping
from hoverlta.report.html import esc, figure, page
from hoverlta.report.nonlinear_section import SECTION as NONLINEAR
from hoverlta.report.nonlinear_section import case_specs, nonlinear_section
from hoverlta.report.parallel import FigureSpec, default_workers, draw_figures, png_svg
from hoverlta.sweeps.requirements import Requirements, check_requirements

__all__ = ["VehicleReport", "build_vehicle_report", "response_controls"]

FORMATS = ("png", "svg")
Progress = Callable[[str, int, int], None]

#: the mixings whose step responses the report shows, with their duration [s]
_RESPONSES = (("collective", 300.0), ("longitudinal_cyclic", 300.0),
              ("lateral_cyclic", 120.0), ("differential_cyclic", 120.0))  # fmt: skip


@dataclass(frozen=True)
class _Context:
    analysis: HoverAnalysis
    layout: VehicleLayout
    shapes: list[ModeShape]
    system: str
    nonlinear: bool = False
    calibration_vehicle: Vehicle | None = None


@dataclass
class VehicleReport:
    """What :func:`build_vehicle_report` wrote.

    Attributes
    ----------
    out : pathlib.Path
        The report directory.
    figures : list of str
        Figure files written (PNG and SVG).
    skipped : list of str
        Figures left out, with the reason (e.g. a mixing the layout cannot form).
    requirements : Requirements or None
        The design requirements checked (``limits``), if any.
    warnings : list of str
        Physical warnings about the vehicle (:meth:`HoverAnalysis.warnings`), as the
        page gives them.
    seconds : float
        Wall time [s].
    """

    out: Path
    figures: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)
    requirements: Requirements | None = None
    warnings: list[str] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def index(self) -> Path:
        """The report's page, ``<out>/index.html``."""
        return self.out / "index.html"


def response_controls(a: HoverAnalysis) -> tuple[list[tuple[str, float]], list[str]]:
    """Controls whose 1-deg step responses the report draws, and those it leaves out.

    Returns
    -------
    tuple of (list of (str, float), list of str)
        ``(mixing name, duration [s])`` of the principal Table 2 mixings the
        layout can form and of the file's own mixings (300 s); the reasons for
        those left out.
    """
    weights = a.mixing_weights()
    out, skipped = [], []
    for name, duration in _RESPONSES:
        if weights.get(name) is None:
            skipped.append(f"{name}: the rotor layout cannot form this mixing")
        else:
            out.append((name, duration))
    out += [(m.name, 300.0) for m in a.vehicle.mixings]
    return out, skipped


def _response_spec(name: str, duration: float, stem: str, nonlinear: bool) -> FigureSpec:
    def draw(ctx: _Context, stem: Path) -> tuple[Path, Path]:
        rs = step_responses(ctx.analysis, name, duration=duration, dt=0.5,
                            title=f"{ctx.analysis.vehicle.name}: response to a 1-deg step of "
                            f"{name.replace('_', ' ')} (paper's model, Eqs. 8-9)")  # fmt: skip
        nl = nonlinear_response_set(rs, [ctx.analysis]) if ctx.nonlinear else None
        return png_svg(write_response_figure(rs, stem, FORMATS, units=ctx.system, overlay=nl,
                                             labels=("linear, the paper's model (solid)",
                                                     "nonlinear 6-DOF (dashed)")))  # fmt: skip

    dashed = (" Dashed: the same step flown in the nonlinear 6-DOF model (hoverlta simulate; "
              "integrated at 0.5 s)." if nonlinear else "")  # fmt: skip
    return FigureSpec(stem, f"response to {name}",
                 f"Step response to 1 deg of {name.replace('_', ' ')} from trim, "
                 f"{duration:g} s (exact zero-order-hold samples every 0.5 s).{dashed}",
                 "responses", draw)  # fmt: skip


def _specs(ctx: _Context, controls: list[tuple[str, float]]) -> list[FigureSpec]:
    name = ctx.analysis.vehicle.name
    specs = [
        FigureSpec("views", "three views", "The vehicle to scale: side, top and front views with "
              "rotors (spin seen from above), CG, CB, dynamic centers (DC) and instant centers "
              "(IC).", "geometry",
              lambda c, s: png_svg(write_layout_figure(c.layout, s, units=c.system,
                                                     formats=FORMATS))),
        FigureSpec("centers", "centers", "CG, CB, dynamic and instant centers close up, with their "
              "heights above the CG.", "geometry",
              lambda c, s: png_svg(write_centers_figure(c.layout, s, units=c.system,
                                                      formats=FORMATS))),
        FigureSpec("roots", "characteristic roots", "Characteristic roots of the paper's "
              "longitudinal and lateral-directional models.", "modes",
              lambda c, s: png_svg(write_mode_figure({name: c.analysis}, s, FORMATS,
                                                   title=f"{name}: characteristic roots "
                                                   "(paper's Eqs. 8-9)"))),
    ]  # fmt: skip
    if ctx.shapes:
        specs.append(FigureSpec("mode_shapes", "mode shapes", "Each oscillatory mode over one "
                           "period (decay included), exaggerated to 10 deg at t = 0, about its "
                           "instant center; the eigenvector tables beside.", "modes",
                           lambda c, s: png_svg(write_mode_shape_figure(
                               c.shapes, s, units=c.system, formats=FORMATS))))  # fmt: skip
    taken: set[str] = set()
    for n, d in controls:  # a mixing's name is text: its figure's file name is a safe one
        taken.add(slug := safe_file_name(n, taken))
        specs.append(_response_spec(n, d, f"response_{slug}", ctx.nonlinear))
    return specs


def build_vehicle_report(
    vehicle: Vehicle,
    out: str | os.PathLike,
    source: str = "",
    units: str | None = None,
    progress: Progress | None = None,
    workers: int | None = None,
    limits: list[str] | None = None,
    calibration_vehicle: Vehicle | None = None,
) -> VehicleReport:
    """Analyse ``vehicle`` and write its design-review report directory.

    Parameters
    ----------
    vehicle : Vehicle
    out : str or path-like
        Report directory: new, empty or a previous hoverlta report, replaced
        atomically when the run succeeds (:func:`~hoverlta.report.atomic.output_directory`;
        anything else is refused before the analysis).
    source : str, optional
        Where the vehicle came from (printed on the page).
    units : {"si", "us"}, optional
        Display units (default: the vehicle file's).
    progress : callable, optional
        ``progress(step, done, total)``.
    workers : int, optional
        Processes drawing the figures (default: one per core, at most 4).
    limits : list of str, optional
        Design requirements ``COLUMN OP VALUE`` (:mod:`hoverlta.sweeps.requirements`),
        checked and tabulated first on the page; bad ones raise before anything is drawn.
    calibration_vehicle : Vehicle, optional
        The vehicle at the payload the station-keeping section's hull-drag calibration
        refers to (as ``hoverlta control``: the file's payload; default ``vehicle``).

    Returns
    -------
    VehicleReport
    """
    t0 = time.perf_counter()
    report = progress or (lambda *_: None)
    system = units or vehicle.display_units
    workers = default_workers() if workers is None else int(workers)
    output_directory(out)  # refuse a place the report may not go before any work
    report("analysing", 0, 1)
    a = analyze(vehicle)
    reqs = check_requirements(a, list(limits)) if limits else None
    mass = mass_result(vehicle, a.props)  # the analysis' mass properties, not again
    lay = vehicle_layout(a)
    report("flying the nonlinear model", 0, 1)
    cases, nonlinear_note = _nonlinear_cases(a, calibration_vehicle)
    ctx = _Context(a, lay, mode_shapes(a, amplitude=math.radians(10.0), layout=lay), system,
                   nonlinear=nonlinear_note == "",
                   calibration_vehicle=calibration_vehicle)  # fmt: skip
    controls, skipped = response_controls(a)
    specs = _specs(ctx, controls) + case_specs(cases, system)
    total = len(specs) + 2
    result = VehicleReport(out=Path(out), skipped=skipped, requirements=reqs,
                           warnings=a.warnings())  # fmt: skip
    html_figs: dict[str, str] = {}

    def fill(tmp: Path) -> None:
        figdir = tmp / "figures"
        figdir.mkdir()
        drawn = draw_figures(specs, ctx, figdir, workers, lambda m, k: report(m, 1 + k, total))
        for spec, (png, svg) in zip(specs, drawn, strict=True):
            result.figures.extend([png.name, svg.name])
            html_figs[spec.section] = html_figs.get(spec.section, "") + figure(
                png, spec.caption, svg.name)  # fmt: skip
        (tmp / "analysis.json").write_text(json.dumps(json_ready(a.to_dict()), indent=2) + "\n")
        (tmp / "mass.json").write_text(json.dumps(json_ready(mass.to_dict()), indent=2) + "\n")
        (tmp / "layout.json").write_text(json.dumps(json_ready(lay.to_dict()), indent=2) + "\n")
        if reqs is not None:
            (tmp / "requirements.json").write_text(
                json.dumps(json_ready(reqs.to_dict(system)), indent=2) + "\n")  # fmt: skip
        (tmp / "index.html").write_text(_page(ctx, mass, source, html_figs, skipped, reqs,
                                              cases, nonlinear_note), encoding="utf-8")  # fmt: skip
        report("writing the page", total, total)

    result.out = write_directory_atomically(out, fill, kind="vehicle report")
    result.seconds = time.perf_counter() - t0
    return result


def _nonlinear_cases(a: HoverAnalysis, calibration_vehicle: Vehicle | None = None
                     ) -> tuple[list, str]:  # fmt: skip
    """The large-input cases (built before the figures' workers fork), or why none; the
    hull drag calibrated at ``calibration_vehicle``'s payload (the file's) when given."""
    try:
        nonlinear_setup(a, calibration_vehicle)
        return large_input_cases(a, calibration_vehicle), ""
    except ValueError as exc:  # e.g. no rotor thrust to calibrate the hull drag with
        return [], f'<p class="note">Not flown: {esc(str(exc))}.</p>'


def _page(ctx: _Context, mass: MassResult, source: str, figs: dict[str, str],
          skipped: list[str], reqs: Requirements | None = None, cases=(),
          nonlinear_note: str = "") -> str:  # fmt: skip
    a, system = ctx.analysis, ctx.system
    v = a.vehicle
    stamp = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC")
    left_out = "".join(f'<p class="note">Not drawn: {esc(s)}.</p>' for s in skipped)
    body = [
        f"<h1>{esc(v.name)}: stability and control in hover</h1>",
        f"<p>hoverlta {esc(__version__)}, {esc(stamp)}; units: {esc(system)} (angles in "
        "degrees); analysis.json, mass.json and layout.json beside this page hold every number "
        "in SI units and radians.</p>",
        sec.summary(a, mass, system, source),
        "" if reqs is None else sec.requirements(reqs, system),
        "<h2>Configuration</h2>",
        figs.get("geometry", ""),
        sec.mass_properties(mass, system),
        sec.trim(a, system),
        sec.thrust_limits(a, system),
        sec.derivatives(a, system),
        sec.modes(a),
        figs.get("modes", ""),
        sec.control_power(a, system),
        station_keeping(a, system, ctx.calibration_vehicle),
        "<h2>Step responses</h2>",
        left_out,
        figs.get("responses", ""),
        nonlinear_section(cases, figs.get(NONLINEAR, ""), system, nonlinear_note),
    ]
    return page(f"hoverlta: {v.name}", "\n".join(body))
