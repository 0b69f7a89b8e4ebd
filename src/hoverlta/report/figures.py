"""The paper's figures as the report draws them (PNG and SVG).

Each spec draws one figure from the shared analyses of the report's
:class:`~hoverlta.paper.reproduction.Context`; the paper's claims that act as
inputs (the 6.5-knot gust that calibrates the hull's cross-flow drag) are taken
from the published values and named in the caption.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

from hoverlta.analysis.rotor_curve import rotor_curve_for_vehicle
from hoverlta.analysis.steady_states import figure4_steady_states
from hoverlta.core.constants import KNOT
from hoverlta.drawing.layout import vehicle_layout
from hoverlta.drawing.mode_shapes import mode_shapes
from hoverlta.model.files import safe_file_name
from hoverlta.paper.figures import paper_figure_nonlinear, paper_figure_responses
from hoverlta.paper.reproduction import CONFIGS, Context
from hoverlta.plotting.mode_shapes import write_mode_shape_figure
from hoverlta.plotting.responses import write_response_figure
from hoverlta.plotting.rotor import write_fig3
from hoverlta.plotting.s_plane import write_mode_figure
from hoverlta.plotting.steady import write_steady_figure
from hoverlta.plotting.vehicle.centers import write_centers_figure
from hoverlta.plotting.vehicle.three_views import write_layout_figure
from hoverlta.report.parallel import FigureSpec, png_svg

FORMATS = ("png", "svg")

__all__ = ["FIGURES", "FORMATS"]


def _analyses(ctx: Context) -> dict:
    return {name: ctx.hover(cfg) for cfg, name in CONFIGS.items()}


def _fig1(ctx: Context, stem: Path) -> tuple[Path, Path]:
    layouts = [vehicle_layout(ctx.hover(cfg)) for cfg in CONFIGS]
    return png_svg(write_layout_figure(layouts, stem, units="us", formats=FORMATS))


def _fig2(ctx: Context, stem: Path) -> tuple[Path, Path]:
    return png_svg(write_centers_figure(vehicle_layout(ctx.hover("bi")), stem, units="us",
                                      formats=FORMATS))  # fmt: skip


def _mode_shapes(cfg: str) -> Callable[[Context, Path], tuple[Path, Path]]:
    def draw(ctx: Context, stem: Path) -> tuple[Path, Path]:
        shapes = mode_shapes(ctx.hover(cfg))
        return png_svg(write_mode_shape_figure(shapes, stem, units="us", formats=FORMATS))

    return draw


def _fig3(ctx: Context, stem: Path) -> tuple[Path, Path]:
    curve = rotor_curve_for_vehicle(ctx.hover("bi").vehicle)
    return png_svg(write_fig3(curve, stem.with_suffix(".png"), svg=True))


def _fig4(ctx: Context, stem: Path) -> tuple[Path, Path]:
    curves = figure4_steady_states(
        ctx.hover("quad"),
        calibration_gust_speed=ctx.value("txt_gust_balance") * KNOT,
        calibration_cyclic=math.radians(10.0),
    )
    return png_svg(write_steady_figure(curves, stem, FORMATS))


def _fig5(ctx: Context, stem: Path) -> tuple[Path, Path]:
    return png_svg(write_mode_figure(_analyses(ctx), stem, FORMATS))


def _response(number: int) -> Callable[[Context, Path], tuple[Path, Path]]:
    def draw(ctx: Context, stem: Path) -> tuple[Path, Path]:
        analyses = _analyses(ctx)
        rs = paper_figure_responses(number, analyses)
        nl = paper_figure_nonlinear(rs, analyses)
        return png_svg(write_response_figure(rs, stem, FORMATS, overlay=nl,
                                             labels=NONLINEAR_LABELS))  # fmt: skip

    return draw


#: Legend of Figs. 6-9: which line is which model.
NONLINEAR_LABELS = ("linear, the paper's model (solid)", "nonlinear 6-DOF (dashed)")
#: Added to the captions of Figs. 6-9.
_NONLINEAR = (" Dashed: the same steps flown in the nonlinear 6-DOF model (hoverlta simulate: "
              "hull drag, thrust limits, the thrust tilting with the cyclic).")  # fmt: skip


FIGURES: list[FigureSpec] = [
    FigureSpec("fig1", "Fig. 1", "Fig. 1: configuration geometry of the birotor, trirotor and "
               "quadrotor to scale (side, top and front views; rotor disks with their spin "
               "sense seen from above). Lateral rotor spacing as printed: 88, 70 and 85 ft; the "
               "rotor x and z positions are inferred (the paper's Fig. 1 is missing).",
               "geometry", _fig1),
    FigureSpec("fig2", "Fig. 2", "Fig. 2: CG, CB and dynamic center (DC) locations, with the "
               "instant centers (IC) of the pitch and roll oscillations, birotor with payload "
               "(default setting: DC of the loaded vehicle). The three configurations share the "
               "inertial properties, so their DCs coincide; their ICs differ by < 2 ft.",
               "geometry", _fig2),
    FigureSpec("fig3", "Fig. 3", "Fig. 3: influence of blade twist on dC_T/dtheta0 (left) and "
               "dC_T/dwbar (right) vs trim C_T, annular momentum theory vs Eq. 10; markers: the "
               "bundled rotors' trim points.", "rotor", _fig3),
    FigureSpec("fig4", "Fig. 4", "Fig. 4: quadrotor steady vertical velocity vs collective with "
               "and without hull cross-flow drag, and the steady lateral gust that lateral cyclic "
               "balances. The drag area is calibrated from the paper's claim that 10 deg of "
               "lateral cyclic balances a 6.5-knot gust at full payload.", "steady", _fig4),
    FigureSpec("fig5", "Fig. 5", "Fig. 5: characteristic roots of the three configurations "
               "with payload (beta = 0.85), longitudinal and lateral-directional.", "modes",
               _fig5),
    FigureSpec("fig6", "Fig. 6", "Fig. 6: longitudinal response to a 1-deg collective step on "
               "all rotors (beta = 0.85)." + _NONLINEAR, "responses", _response(6)),
    FigureSpec("fig7", "Fig. 7", "Fig. 7: longitudinal response to a 1-deg longitudinal cyclic "
               "step on all rotors (beta = 0.85)." + _NONLINEAR, "responses", _response(7)),
    FigureSpec("fig8", "Fig. 8", "Fig. 8: lateral response to a 1-deg lateral cyclic step on "
               "all rotors (beta = 0.85)." + _NONLINEAR, "responses", _response(8)),
    FigureSpec("fig9", "Fig. 9", "Fig. 9: directional response to 1 deg of each "
               "configuration's yaw control (differential cyclic; trirotor with tail-rotor "
               "lateral cyclic; purple: quadrotor equal lateral cyclic)." + _NONLINEAR, "responses",
               _response(9)),
    *(
        FigureSpec(safe_file_name(f"modeshapes_{name}"), f"mode shapes, {name}",
                   f"Mode shapes of the {name}: the free response in each oscillatory mode "
                   "over one period (decay included), exaggerated to 10 deg at t = 0, about "
                   "the instant center (IC) marked; the eigenvector table beside each strip.",
                   "mode_shapes",
                   _mode_shapes(cfg))
        for cfg, name in CONFIGS.items()
    ),
]  # fmt: skip
