"""The centers close-up (hoverlta's Fig. 2): CG, CB, dynamic and instant centers.

One reason: a zoomed side and front view of the points near the CG, with a
ladder of height dimensions and the x offsets from the CG in the side view,
the hull outline cut by the zoom for context, and a table of the values.
"""

from __future__ import annotations

import os
import re
import textwrap
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from hoverlta.drawing.layout import CenterPoint, VehicleLayout
from hoverlta.plotting.style import display_factor, new_figure, plain_text, write_figure
from hoverlta.plotting.vehicle.dimensions import DIM_FS, dimension, fmt_length, stations
from hoverlta.plotting.vehicle.labels import draw_points, label_text
from hoverlta.plotting.vehicle.parts import draw_hull
from hoverlta.plotting.vehicle.views import GAP, LEFT, RIGHT, Scale, resolve_units, views

__all__ = ["CENTERS_TITLE", "centers_figure", "write_centers_figure"]

CENTERS_TITLE = "CG, CB, dynamic center (DC) and instant center (IC) locations"
_PANEL_H = 6.0  # height of the zoomed views [inch]
_TABLE_W = 3.6  # width of the table [inch]


def _height_ladder(
    ax: Axes,
    sc: Scale,
    pts: list[CenterPoint],
    f: float,
    unit: str,
    *,
    x_start: float,
    span_h: float,
    gid: str,
) -> None:
    """Height dimensions from the CG datum, the tallest next to the points."""
    k = sc.k
    # the tallest next to the points, so that short ones have room for their text
    order = sorted(
        (p for p in pts if abs(p.position[2]) * f > 1e-6 * span_h),
        key=lambda p: -abs(p.position[2]),
    )
    for i, p in enumerate(order):
        u, h = p.position[0] * f, -p.position[2] * f
        xd = x_start + i * 0.34 / k
        dimension(
            ax,
            sc,
            (xd, 0.0),
            (xd, h),
            fmt_length(h, unit),
            gid=f"{gid}:dim:height:{p.key}",
            ext=[((u + sc.pt(4), h), (xd + sc.pt(3), h))],
            outside="side",
        )


def _x_offsets(
    ax: Axes,
    sc: Scale,
    pts: list[CenterPoint],
    f: float,
    unit: str,
    *,
    y_dim: float,
    span_h: float,
    gid: str,
) -> None:
    """The x offset from the CG of each station of the points, stacked below them."""
    x_stations = stations([p.position[0] * f for p in pts], 1e-3 * span_h)
    for j, xd in enumerate(x for x in x_stations if abs(x) > 1e-3 * span_h):
        who = [p for p in pts if abs(p.position[0] * f - xd) <= 1e-3 * span_h]
        names = ", ".join(label_text(p) for p in who)
        y = y_dim - j * sc.pt(14)
        dimension(
            ax,
            sc,
            (0.0, y),
            (xd, y),
            f"{fmt_length(abs(xd), unit)} {'fwd' if xd > 0 else 'aft'}",
            gid=f"{gid}:dim:x:{j}",
            ext=[
                ((xd, min(-p.position[2] * f for p in who)), (xd, y - sc.pt(3))),
                ((0.0, 0.0), (0.0, y - sc.pt(3))),
            ],
        )
        ax.text(
            max(0.0, xd) + sc.pt(5),
            y,
            f"\u2190 x of {names}" if xd < 0 else f"\u2192 x of {names}",
            fontsize=DIM_FS,
            ha="left",
            va="center",
        )


def _values_table(tax: Axes, layout: VehicleLayout, f: float, unit: str) -> None:
    """The points' coordinates in the display unit and what each point is."""
    tax.set_axis_off()
    tax.set_gid(f"{layout.vehicle.name}:centers-table")
    rows = [
        [
            label_text(p),
            fmt_length(p.position[0] * f, ""),
            fmt_length(p.position[1] * f, ""),
            fmt_length(-p.position[2] * f, ""),
        ]
        for p in layout.points
    ]
    table = tax.table(
        cellText=rows,
        colLabels=["point", f"x [{unit}]", f"y [{unit}]", f"height [{unit}]"],
        loc="upper center",
        cellLoc="right",
        colLoc="center",
        colWidths=[0.34, 0.22, 0.2, 0.24],
    )
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    table.scale(1.0, 1.35)
    tax.text(
        0.0,
        0.6,
        textwrap.fill(
            "x forward, y right, height above the CG (-z); body axes from the CG. "
            + " ".join(f"{p.label}: {p.description}." for p in layout.points),
            62,
        ),
        fontsize=7.5,
        va="top",
        ha="left",
        transform=tax.transAxes,
    )


def centers_figure(layout: VehicleLayout, units: str | None = None) -> Figure:
    """Zoomed side and front views of the CG, CB, DCs and ICs (hoverlta's Fig. 2).

    Dimension lines give each point's height above the CG and its x offset
    from the CG; the hull outline cut by the zoom gives the context, and a
    table lists the values.

    Parameters
    ----------
    layout : VehicleLayout
        Geometry in body axes from the CG [m].
    units : {"us", "si"}, optional
        Display unit of lengths (ft or m); None: the vehicle's display units.

    Returns
    -------
    matplotlib.figure.Figure
        The zoomed views carry ``gid`` ``"<vehicle>:centers-side"`` and
        ``"<vehicle>:centers-front"``.
    """
    system = resolve_units(layout, units)
    f, unit = display_factor("length", system)
    pts = [p for p in layout.points if p.key != "tail"]
    xs = np.array([p.position[0] for p in pts]) * f
    hs = np.array([-p.position[2] for p in pts]) * f
    h_lo, h_hi = min(0.0, float(hs.min())), max(0.0, float(hs.max()))
    # show the hull's top and bottom too when that does not shrink the points too much
    c, rmax = -layout.hull.axis_z * f, float(layout.hull.radius.max()) * f
    lo2, hi2 = min(h_lo, c - rmax), max(h_hi, c + rmax)
    if hi2 - lo2 <= 2.0 * (h_hi - h_lo):
        h_lo, h_hi = lo2, hi2
    # points at one height (the CB at the CG) or spread far along x: a floor on the
    # height shown keeps the zoom finite and the page no wider than about 3 panel heights
    floor = max(0.1 * 2.0 * rmax, (float(xs.max()) - float(xs.min())) / 3.0)
    if h_hi - h_lo < floor:
        grow = 0.5 * (floor - (h_hi - h_lo))
        h_lo, h_hi = h_lo - grow, h_hi + grow
    span_h = h_hi - h_lo
    margin = 0.12 * span_h
    n_ladder = int(np.sum(np.abs(hs) > 1e-6 * span_h))
    k = _PANEL_H / (span_h + 2.6 * margin)  # inch per display unit
    ladder_w = (0.34 * n_ladder + 0.35) / k
    label_w = 1.0 / k
    side_x = (float(xs.min()) - label_w - 0.4 * margin, float(xs.max()) + 0.4 * margin + ladder_w)
    side_y = (h_lo - 1.6 * margin, h_hi + margin)
    half = 0.5 * (_PANEL_H * 0.55) / k
    front_x = (half, -half)  # +y on the page's left
    width_side = (side_x[1] - side_x[0]) * k
    width_front = 2 * half * k
    width = LEFT + width_side + GAP + width_front + 0.5 + _TABLE_W + RIGHT
    # the fin notes belong to the three views (no fins here); "well-defined" is not a fin
    notes = [n for n in layout.notes if not re.search(r"\bfins?\b", n, re.IGNORECASE)]
    notes_text = plain_text("\n".join(textwrap.fill("\u2022 " + n, 150) for n in notes))
    bottom = 0.7 + (0.16 * (notes_text.count("\n") + 1) + 0.1 if notes else 0.0)
    height = _PANEL_H + 0.6 + bottom
    fig = new_figure(width, height)
    fig.suptitle(
        f"{CENTERS_TITLE}: {plain_text(layout.vehicle.name)}",
        y=1.0 - 0.1 / height,
        va="top",
        fontsize=12,
        fontweight="bold",
    )
    side, _, front = views(unit)
    axes = {}
    for view, x0, w, xlim in (
        (side, LEFT, width_side, side_x),
        (front, LEFT + width_side + GAP, width_front, front_x),
    ):
        ax = fig.add_axes((x0 / width, bottom / height, w / width, _PANEL_H / height))
        ax.set_xlim(*xlim)
        ax.set_ylim(*side_y)
        ax.set_aspect("equal", adjustable="box")
        ax.set_gid(f"{layout.vehicle.name}:centers-{view.name}")
        gid = f"{layout.vehicle.name}:centers-{view.name}"
        sc = Scale(k, view)
        draw_hull(ax, layout, view, f, gid)
        ax.axhline(0.0, color="0.3", lw=0.6, ls=(0, (6, 3)), zorder=3)
        ax.text(
            xlim[1] - view.sx * sc.pt(3),
            -sc.pt(2),
            "CG datum",
            fontsize=7,
            color="0.3",
            ha="right",
            va="top",
            zorder=3,
        )
        draw_points(
            ax,
            layout,
            view,
            f,
            sc,
            column_side=-1 if view.name == "side" else 1,
            column_inch=0.45,
            gid=gid,
            skip=("tail",),
        )
        ax.set_title(f"{view.title}, zoomed", fontsize=9, loc="left")
        ax.set_xlabel(view.xlabel, fontsize=8)
        ax.set_ylabel(view.ylabel, fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, color="0.93", lw=0.5)
        ax.set_axisbelow(True)
        axes[view.name] = (ax, sc)
    # the height ladder and x offsets in the side view
    ax, sc = axes["side"]
    gid = f"{layout.vehicle.name}:centers-side"
    x_start = float(xs.max()) + 0.4 * margin + 0.3 / k
    _height_ladder(ax, sc, pts, f, unit, x_start=x_start, span_h=span_h, gid=gid)
    _x_offsets(ax, sc, pts, f, unit, y_dim=h_lo - 0.8 * margin, span_h=span_h, gid=gid)
    x_table = LEFT + width_side + GAP + width_front + 0.5
    tax = fig.add_axes((x_table / width, bottom / height, _TABLE_W / width, _PANEL_H / height))
    _values_table(tax, layout, f, unit)
    if notes:
        fig.text(LEFT / width, 0.08 / height, notes_text, fontsize=7.5, va="bottom", ha="left")
    return fig


def write_centers_figure(
    layout: VehicleLayout,
    path: str | os.PathLike,
    units: str | None = None,
    formats: Sequence[str] | None = None,
) -> list[Path]:
    """Write :func:`centers_figure` atomically; return the written paths.

    Parameters
    ----------
    layout : VehicleLayout
        Geometry in body axes from the CG [m].
    path : path-like
        Target file (``.png`` / ``.svg``), or a stem with ``formats``.
    units : {"us", "si"}, optional
        Display unit of lengths; None: the vehicle's display units.
    formats : sequence of {"png", "svg"}, optional

    Returns
    -------
    list of pathlib.Path
    """
    return write_figure(centers_figure(layout, units=units), path, formats)
