"""The three-view drawing of one or more vehicles to scale (hoverlta's Fig. 1).

One reason: assemble the figure: a row per vehicle with its side, top and
front panels (sized by :mod:`.sheet`), each with the parts, dimensions and
points drawn by the sibling modules, then the legend and the notes.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from hoverlta.drawing.layout import VehicleLayout
from hoverlta.plotting.style import display_factor, new_figure, plain_text, write_figure
from hoverlta.plotting.vehicle.dimensions import dims_front, dims_side, dims_top
from hoverlta.plotting.vehicle.labels import draw_points
from hoverlta.plotting.vehicle.legend import legend_handles, notes_text
from hoverlta.plotting.vehicle.parts import draw_fins, draw_hull, draw_rotors
from hoverlta.plotting.vehicle.sheet import arrange, as_list, panel_limits
from hoverlta.plotting.vehicle.views import GAP, LEFT, Scale, View, resolve_units, side_marks, views

__all__ = ["layout_figure", "write_layout_figure"]

# label columns of the points per view: column_side, column_inch, lift_inch
_COLUMNS = {"side": (-1, 0.25, 0.0), "top": (-1, 0.5, -0.22), "front": (1, 0.3, 0.0)}
_DIMS = {"side": dims_side, "top": dims_top, "front": dims_front}


def _draw_view(
    ax: Axes, lay: VehicleLayout, view: View, f: float, sc: Scale, unit: str, box_d
) -> None:
    """One panel: hull, fins, rotors, the view's dimensions, the points and the frame."""
    gid = f"{lay.vehicle.name}:{view.name}"
    draw_hull(ax, lay, view, f, gid)
    draw_fins(ax, lay, view, f, gid)
    draw_rotors(ax, lay, view, f, sc, gid)
    _DIMS[view.name](ax, lay, f, sc, unit, gid, box_d)
    side, column_inch, lift = _COLUMNS[view.name]
    # the front view labels every point in the column (the tail is behind the CG)
    near = np.inf if view.name == "front" else 0.2 * float(np.ptp(lay.hull.x)) * f
    draw_points(
        ax,
        lay,
        view,
        f,
        sc,
        column_side=side,
        column_inch=column_inch,
        gid=gid,
        near=near,
        lift_inch=lift,
        marker_scale=0.8,
    )
    ax.set_title(view.title, fontsize=9, loc="left")
    side_marks(ax, view)
    ax.set_xlabel(view.xlabel, fontsize=8)
    ax.set_ylabel(view.ylabel, fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, color="0.93", lw=0.5, zorder=0)
    ax.set_axisbelow(True)


def layout_figure(
    layouts: VehicleLayout | Sequence[VehicleLayout],
    units: str | None = None,
    title: str | None = None,
) -> Figure:
    """Side, top and front views of one or more vehicles to scale (hoverlta's Fig. 1).

    One row per vehicle: the hull outline, the fins (trapezoids where seen
    flat, lines edge-on) or the tail's added-mass centre, every rotor disk
    with its spin sense and name (top view), schematic struts, the points CG,
    CB, DC lon, DC lat, IC lon and IC lat, and dimension lines (hull length,
    maximum diameter, the lateral spacing of each left/right rotor pair, the
    rotor x stations from the CG and the hub heights). The notes of the
    layouts are printed under the figure.

    Parameters
    ----------
    layouts : VehicleLayout or sequence of VehicleLayout
        Geometry in body axes from the CG [m].
    units : {"us", "si"}, optional
        Display unit of lengths (ft or m); None: each vehicle's display units.
    title : str, optional
        Figure title; the rows are titled with the vehicle names.

    Returns
    -------
    matplotlib.figure.Figure
        Its view axes carry ``gid`` ``"<vehicle>:<view>"`` (view in side,
        top, front).
    """
    lays = as_list(layouts)
    systems = [resolve_units(lay, units) for lay in lays]
    sheet = arrange(lays)  # one scale for the whole figure [inch per metre]
    k_m, width = sheet.k_m, sheet.width
    title_h, head_h, foot_h = (0.45 if title else 0.0), 0.5, 0.5
    notes = notes_text(lays, int(width * 15.5))
    legend_h = 0.17 * 3 + 0.15
    notes_h = 0.16 * (notes.count("\n") + 1) + 0.2
    height = title_h + sum(head_h + rh + foot_h for rh in sheet.row_heights) + legend_h + notes_h
    fig = new_figure(width, height)
    if title:
        fig.suptitle(title, y=1.0 - 0.12 / height, va="top", fontsize=13, fontweight="bold")
    top = height - title_h
    rows = zip(lays, systems, sheet.rows, sheet.row_heights, strict=True)
    for lay, system, (boxes, pads), rh in rows:
        f, unit = display_factor("length", system)
        k = k_m / f  # inch per display unit
        n_rot = len(lay.rotors)
        fig.text(
            LEFT / width,
            (top - 0.08) / height,
            f"{plain_text(lay.vehicle.name)}: {n_rot} rotor{'s' if n_rot != 1 else ''}; hull: "
            f"{plain_text(lay.hull.description)}; lengths in {unit}",
            fontsize=11.5,
            fontweight="bold",
            va="top",
            ha="left",
        )
        x0 = LEFT
        for view in views(unit):
            b = boxes[view.name]
            w_in, h_in, xlim, ylim = panel_limits(view, b, pads[view.name], k_m, f)
            ax = fig.add_axes(
                (x0 / width, (top - head_h - h_in) / height, w_in / width, h_in / height)
            )
            ax.set_gid(f"{lay.vehicle.name}:{view.name}")
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
            ax.set_aspect("equal", adjustable="box")
            _draw_view(ax, lay, view, f, Scale(k, view), unit, tuple(v * f for v in b))
            x0 += w_in + GAP
        top -= head_h + rh + foot_h
    has_fins = any(lay.fins for lay in lays)
    handles = legend_handles(has_fins, {p.key for lay in lays for p in lay.points})
    fig.legend(
        [h for h, _ in handles],
        [t for _, t in handles],
        loc="upper left",
        bbox_to_anchor=(LEFT / width, (top + 0.05) / height),
        ncol=4,
        fontsize=8,
        frameon=False,
        handlelength=2.0,
        columnspacing=1.5,
    )
    fig.text(
        LEFT / width,
        (top - legend_h) / height,
        notes,
        fontsize=8,
        va="top",
        ha="left",
        linespacing=1.25,
    )
    return fig


def write_layout_figure(
    layouts: VehicleLayout | Sequence[VehicleLayout],
    path: str | os.PathLike,
    units: str | None = None,
    formats: Sequence[str] | None = None,
    title: str | None = None,
) -> list[Path]:
    """Write :func:`layout_figure` atomically; return the written paths.

    Parameters
    ----------
    layouts : VehicleLayout or sequence of VehicleLayout
        Geometry in body axes from the CG [m].
    path : path-like
        Target file (``.png`` / ``.svg``), or a stem with ``formats``.
    units : {"us", "si"}, optional
        Display unit of lengths; None: each vehicle's display units.
    formats : sequence of {"png", "svg"}, optional
    title : str, optional

    Returns
    -------
    list of pathlib.Path
    """
    return write_figure(layout_figure(layouts, units=units, title=title), path, formats)
