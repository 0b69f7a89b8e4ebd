"""Mode-shape drawings: the oscillatory modes as strips of snapshots over one period.

One reason: draw the :class:`hoverlta.drawing.mode_shapes.ModeShape` of each
oscillatory mode so that a reader sees where the vehicle pivots. Each mode is
one block of the figure: a strip of snapshot panels at the snapshot times
(the trim outline grey and dashed, the displaced hull, fins, struts and rotors
solid, the dynamic center moving with the hull, the instant center as a fixed
marker with the "rod" from it to the DC), below it one panel overlaying all
snapshots with the paths of the hull's extreme points and the rotor hubs over
the period, and beside that the eigenvector table (amplitude in display units
and phase relative to the reference angle).

Views (body axes from the CG, x forward, y right, z down): side (horizontal
x, nose to the right; vertical height -z), front (looking aft: horizontal y on
an inverted axis, so the right side +y is on the viewer's left and the tick
labels read body y; vertical -z) and top (horizontal x; vertical y on an
inverted axis, the right side down). Lengths in the display unit of the
vehicle (ft or m) or of ``units``.

This module lays the blocks out on the page; the parts, one reason each:

- :mod:`hoverlta.drawing.mode_shape_geometry`: body points of hull, fins,
  struts and rotors per view, hidden rotors, projection, motion, limits;
- :mod:`hoverlta.plotting.mode_shape_strip`: the snapshot panels and the overlay;
- :mod:`hoverlta.plotting.mode_shape_table`: the eigenvector table, the block
  headers and the snapshot titles.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from matplotlib.figure import Figure

from hoverlta.drawing.mode_shape_geometry import limits
from hoverlta.drawing.mode_shapes import ModeShape
from hoverlta.plotting.mode_shape_strip import draw_overlay, draw_snapshot, style_axes
from hoverlta.plotting.mode_shape_table import draw_table, header, snapshot_title, table_rows
from hoverlta.plotting.style import (
    display_factor,
    new_figure,
    plain_text,
    series_style,
    write_figure,
)

__all__ = ["mode_shape_figure", "write_mode_shape_figure"]

_UNITS = ("si", "us")

# layout of one mode block [in]
_WIDTH = 15.0
_LEFT, _RIGHT, _GAP = 0.75, 0.25, 0.4
_HEADER = 0.8  # the block's label
_TITLE = 0.45  # two-line panel title
_TICKS = 0.5  # tick labels and axis label below a panel
_BLOCK_GAP = 0.45
_MAX_PANEL_H = 2.6
_MAX_OVERLAY_H = 3.6
_LEGEND_H = 0.85
_MAX_TABLE_W = 6.0  # the overlay's legend, under the table
_OVERLAY_FRACTION = 0.6


def mode_shape_figure(
    shapes: Sequence[ModeShape], units: str | None = None, title: str | None = None
) -> Figure:
    """Draw the mode shapes: per mode a strip of snapshots, an overlay and the eigenvector table.

    Parameters
    ----------
    shapes : sequence of ModeShape
        From :func:`hoverlta.drawing.mode_shapes.mode_shapes`; one block per
        shape, in order.
    units : {"si", "us"}, optional
        Display units of lengths [m or ft] and speeds [m/s or ft/s]; angles in
        [deg] and rates in [deg/s]. Default: the first vehicle's
        ``display_units``.
    title : str, optional
        Figure title; default names the vehicles.

    Returns
    -------
    matplotlib.figure.Figure
        Snapshot axes carry the gid ``"snapshot-<mode>-<k>"``, the overlay
        ``"overlay-<mode>"`` and the table's axes ``"table-<mode>"``; in the
        snapshots the instant center marker has the gid ``"ic"``, the DC
        ``"dc"``, the displaced hull ``"hull"`` and the trim hull
        ``"trim-hull"`` (side and top views: point 0 is the nose station,
        point ``len(hull.x) - 1`` the tail station).

    Raises
    ------
    ValueError
        No shape, or unknown ``units``.
    """
    shapes = list(shapes)
    if not shapes:
        raise ValueError("no mode shape to draw (no oscillatory mode)")
    sys_ = units if units is not None else shapes[0].layout.vehicle.display_units
    if sys_ not in _UNITS:
        raise ValueError(f"units must be 'si' or 'us', got {sys_!r}")
    factor, _ = display_factor("length", sys_)

    usable = _WIDTH - _LEFT - _RIGHT
    plans = []
    height = 0.7  # figure title and legend
    for s in shapes:
        lims = limits(s, factor)
        aspect = (lims[1][1] - lims[1][0]) / (lims[0][1] - lims[0][0])
        n = len(s.times)
        pw = (usable - (n - 1) * _GAP) / n
        ph = min(pw * aspect, _MAX_PANEL_H)
        ow = _OVERLAY_FRACTION * usable
        oh = min(ow * aspect, _MAX_OVERLAY_H)
        ow = min(ow, oh / aspect)
        table_h = 0.25 * (len(table_rows(s, sys_)) + 1) + 0.6
        lower = max(oh, table_h + _LEGEND_H)
        block = _HEADER + _TITLE + ph + _TICKS + _TITLE + lower + _TICKS + _BLOCK_GAP
        plans.append((s, lims, n, pw, ph, ow, oh, lower, block))
        height += block

    fig = new_figure(_WIDTH, height)
    names = list(dict.fromkeys(plain_text(s.layout.vehicle.name) for s in shapes))
    fig.suptitle(plain_text(title) if title is not None else f"Mode shapes: {', '.join(names)}",
                 x=_LEFT / _WIDTH, y=1.0 - 0.12 / height, ha="left", va="top",
                 fontsize=13, fontweight="bold")  # fmt: skip

    def box(x: float, top: float, w: float, h: float) -> list[float]:
        return [x / _WIDTH, (height - top - h) / height, w / _WIDTH, h / height]

    top = 0.7
    first_axes = None
    for i, (s, lims, n, pw, ph, ow, oh, lower, block) in enumerate(plans):
        color = series_style(s.layout.vehicle.name, i)["color"]
        bold, rest = header(s, sys_)
        fig.text(_LEFT / _WIDTH, 1.0 - top / height, bold, ha="left", va="top", fontsize=10.5,
                 fontweight="bold")  # fmt: skip
        fig.text(_LEFT / _WIDTH, 1.0 - (top + 0.24) / height, rest, ha="left", va="top",
                 fontsize=8.5, linespacing=1.35)  # fmt: skip
        y = top + _HEADER + _TITLE
        for k in range(n):
            ax = fig.add_axes(box(_LEFT + k * (pw + _GAP), y, pw, ph))
            ax.set_gid(f"snapshot-{i}-{k}")
            draw_snapshot(ax, s, k, factor, color, first=(i == 0 and k == 0))
            style_axes(ax, s, lims, sys_, ylabel=(k == 0))
            ax.set_title(snapshot_title(s, k), fontsize=7.5, pad=3)
            if first_axes is None:
                first_axes = ax
        y += ph + _TICKS + _TITLE
        ax = fig.add_axes(box(_LEFT, y, ow, oh))
        ax.set_gid(f"overlay-{i}")
        draw_overlay(ax, s, factor, color)
        style_axes(ax, s, lims, sys_, ylabel=True)
        ax.set_title("all snapshots overlaid (darker: earlier); paths over the period of the "
                     "hull's extreme points\nand the rotor hubs (grey) and of the DC (orange)",
                     fontsize=7.5, loc="left", pad=3)  # fmt: skip
        handles, labels = ax.get_legend_handles_labels()
        tx = _LEFT + ow + 0.7
        tax = fig.add_axes(box(tx, y, min(_WIDTH - _RIGHT - tx, _MAX_TABLE_W), lower))
        tax.set_gid(f"table-{i}")
        draw_table(tax, s, sys_)
        tax.legend(handles, labels, loc="lower left", ncol=3, fontsize=7, frameon=False,
                   title="overlay", title_fontsize=7.5, alignment="left")  # fmt: skip
        top += block

    if first_axes is not None:
        handles, labels = first_axes.get_legend_handles_labels()
        fig.legend(handles, labels, loc="upper right", ncol=2, fontsize=7.5, frameon=False,
                   bbox_to_anchor=(1.0 - _RIGHT / _WIDTH, 1.0 - 0.05 / height))  # fmt: skip
    return fig


def write_mode_shape_figure(
    shapes: Sequence[ModeShape],
    path: str | os.PathLike,
    units: str | None = None,
    formats: Sequence[str] | None = None,
    title: str | None = None,
) -> list[Path]:
    """Draw :func:`mode_shape_figure` and write it atomically.

    Parameters
    ----------
    shapes : sequence of ModeShape
    path : path-like
        Target file; its suffix chooses the format unless ``formats`` is given.
    units : {"si", "us"}, optional
        Display units; default the vehicle's.
    formats : sequence of {"png", "svg"}, optional
    title : str, optional

    Returns
    -------
    list of pathlib.Path
        The written files.

    Raises
    ------
    ValueError
        No shape, unknown units or format, or a missing directory.
    """
    fig = mode_shape_figure(shapes, units=units, title=title)
    return write_figure(fig, path, formats)
