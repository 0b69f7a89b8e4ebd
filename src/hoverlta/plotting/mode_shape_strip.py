"""Panels of the mode-shape figure: the strip of snapshots and the overlay of them all.

One reason: draw a mode's motion in panels — each snapshot with the trim
outline (grey, dashed), the displaced hull, fins, struts and rotors (solid),
the dynamic center moving with the hull and the instant center as a fixed
marker with the "rod" from it to the DC; and one panel overlaying all
snapshots with the paths of the hull's extreme points, the rotor hubs and
the DC over the period. Points come from
:mod:`hoverlta.drawing.mode_shape_geometry`; lengths in the display unit.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hoverlta.drawing.mode_shape_geometry import PATH_SAMPLES, moved_at, pieces, project, tracked
from hoverlta.drawing.mode_shapes import ModeShape
from hoverlta.plotting.mode_shape_table import time_label
from hoverlta.plotting.style import display_factor

__all__ = ["draw_overlay", "draw_snapshot", "style_axes"]

_TRIM = {"color": "0.55", "linestyle": "--", "linewidth": 0.8}
_IC_COLOR = "#000000"
_DC_COLOR = "#ff7f0e"
_PATH_COLOR = "0.35"


def style_axes(ax, shape: ModeShape, lims, units: str, ylabel: bool) -> None:
    """Limits, equal aspect, labels, ticks and grid of a mode-shape panel.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    shape : ModeShape
        Its view sets the axes' orientation (front: inverted horizontal axis;
        top: inverted vertical axis).
    lims : tuple
        ``((h0, h1), (v0, v1))`` from
        :func:`~hoverlta.drawing.mode_shape_geometry.limits` [display unit].
    units : {"si", "us"}
        Length unit of the axis labels [m or ft].
    ylabel : bool
        Label the vertical axis.
    """
    _, lu = display_factor("length", units)
    (h0, h1), (v0, v1) = lims
    ax.set_aspect("equal", adjustable="box")
    if shape.view == "front":
        ax.set_xlim(h1, h0)  # looking aft: +y on the viewer's left
        ax.set_ylim(v0, v1)
        xl, yl = f"y [{lu}]", f"height -z [{lu}]"
    elif shape.view == "top":
        ax.set_xlim(h0, h1)
        ax.set_ylim(v1, v0)  # right side down
        xl, yl = f"x [{lu}]", f"y [{lu}]"
    else:
        ax.set_xlim(h0, h1)
        ax.set_ylim(v0, v1)
        xl, yl = f"x [{lu}]", f"height -z [{lu}]"
    ax.set_xlabel(xl, fontsize=7, labelpad=1)
    if ylabel:
        ax.set_ylabel(yl, fontsize=7, labelpad=1)
    ax.tick_params(labelsize=6.5, length=2.5, pad=1.5)
    ax.grid(True, color="0.93", linewidth=0.6)
    ax.set_axisbelow(True)


def _draw_vehicle(ax, parts, view: str, factor: float, style: dict, gid_prefix: str,
                  label: str | None = None) -> None:  # fmt: skip
    first = True
    for kind, pts in parts:
        h, v = project(pts, view, factor)
        kw = dict(style)
        if kind == "axis":
            kw.update(linestyle="-." if style.get("linestyle") != "--" else ":",
                      linewidth=0.6)  # fmt: skip
        elif kind == "rotor":
            kw.update(linewidth=kw.get("linewidth", 1.0) + 1.0 if view != "top" else
                      kw.get("linewidth", 1.0))  # fmt: skip
        elif kind == "hidden-rotor":
            kw.update(linestyle=":", linewidth=kw.get("linewidth", 1.0) + 0.3)
        elif kind in ("strut", "fin"):
            kw.update(linewidth=0.8 * kw.get("linewidth", 1.0))
        (line,) = ax.plot(h, v, **kw)
        line.set_gid(f"{gid_prefix}{kind}")
        if first and label is not None:
            line.set_label(label)
            first = False


def _draw_ic(ax, shape: ModeShape, factor: float, label: bool) -> None:
    if shape.instant_center is None:
        return
    h, v = project(shape.instant_center, shape.view, factor)
    (m,) = ax.plot([h], [v], marker="X", ms=7, color=_IC_COLOR, mfc="white", mew=1.4,
                   ls="none", zorder=6)  # fmt: skip
    m.set_gid("ic")
    if label:
        m.set_label("IC: instant center (fixed in space)")
    ax.annotate("IC", xy=(float(h), float(v)), xytext=(5, 3), textcoords="offset points",
                fontsize=7, fontweight="bold", color=_IC_COLOR, zorder=7)  # fmt: skip


def _draw_dc(ax, shape: ModeShape, moved_dc: NDArray, factor: float, label: bool,
             text: bool = True) -> None:  # fmt: skip
    h, v = project(moved_dc, shape.view, factor)
    (m,) = ax.plot([h], [v], marker="o", ms=4.5, color=_DC_COLOR, mec="black", mew=0.5,
                   ls="none", zorder=5)  # fmt: skip
    m.set_gid("dc")
    if label:
        m.set_label("DC: dynamic center (moves with the hull)")
    if text:
        ax.annotate("DC", xy=(float(h), float(v)), xytext=(-5, 1), textcoords="offset points",
                    ha="right", fontsize=6.5, color="#a04000", zorder=7)  # fmt: skip
    if shape.instant_center is not None:
        hi, vi = project(shape.instant_center, shape.view, factor)
        (rod,) = ax.plot([hi, h], [vi, v], color=_IC_COLOR, lw=0.7, ls=":", zorder=4)
        rod.set_gid("rod")
        if label:
            rod.set_label("IC to DC")


def draw_snapshot(ax, shape: ModeShape, k: int, factor: float, color: str, first: bool) -> None:
    """Draw snapshot ``k``: trim outline, displaced vehicle, DC, IC and the rod between.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    shape : ModeShape
    k : int
        Snapshot index, ``0 <= k < len(shape.times)`` [-].
    factor : float
        Display length per metre [display unit/m].
    color : str
        Colour of the displaced vehicle (``"#rrggbb"``).
    first : bool
        Label the artists (for the figure legend).
    """
    parts = pieces(shape.layout, shape.view)
    _draw_vehicle(ax, parts, shape.view, factor, _TRIM, "trim-",
                  "trim (neutral) outline" if first else None)  # fmt: skip
    moved = [(kind, shape.moved(p, k)) for kind, p in parts]
    _draw_vehicle(ax, moved, shape.view, factor, {"color": color, "linewidth": 1.3}, "",
                  "displaced hull, fins and rotors" if first else None)  # fmt: skip
    _draw_dc(ax, shape, shape.moved(shape.pivot, k), factor, first)
    _draw_ic(ax, shape, factor, first)


def _tint(color: str, weight: float) -> tuple[float, float, float]:
    """``color`` mixed with white: weight 1 the colour, 0 white."""
    c = color.lstrip("#")
    rgb = [int(c[i : i + 2], 16) / 255.0 for i in (0, 2, 4)]
    return tuple(1.0 - weight * (1.0 - x) for x in rgb)  # type: ignore[return-value]


def draw_overlay(ax, shape: ModeShape, factor: float, color: str) -> None:
    """Draw all snapshots overlaid (darker: earlier) and the paths over one period.

    The paths are those of the hull's extreme points and the rotor hubs (grey)
    and of the DC (orange); the snapshots are labelled with their times (for
    the overlay's legend).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    shape : ModeShape
    factor : float
        Display length per metre [display unit/m].
    color : str
        Colour of the first snapshot (``"#rrggbb"``); later ones are paler.
    """
    parts = pieces(shape.layout, shape.view)
    _draw_vehicle(ax, parts, shape.view, factor, _TRIM, "trim-")
    n = len(shape.times)
    for k in range(n):
        w = 1.0 - 0.7 * k / max(n - 1, 1)
        moved = [(kind, shape.moved(p, k)) for kind, p in parts if kind != "axis"]
        _draw_vehicle(ax, moved, shape.view, factor,
                      {"color": _tint(color, w), "linewidth": 1.0}, "overlay-",
                      time_label(k, n, shape.period))  # fmt: skip
        _draw_dc(ax, shape, shape.moved(shape.pivot, k), factor, False, text=False)
    t = np.linspace(0.0, shape.period, PATH_SAMPLES)
    paths = moved_at(shape, tracked(shape.layout, shape.view), t)
    for j in range(paths.shape[1]):
        h, v = project(paths[:, j, :], shape.view, factor)
        (line,) = ax.plot(h, v, color=_PATH_COLOR, lw=0.9, zorder=3)
        line.set_gid("path")
        if j == 0:
            line.set_label("paths over one period")
    dc_path = moved_at(shape, shape.pivot[None, :], t)[:, 0, :]
    h, v = project(dc_path, shape.view, factor)
    (line,) = ax.plot(h, v, color=_DC_COLOR, lw=1.2, zorder=4)
    line.set_gid("dc-path")
    _draw_ic(ax, shape, factor, False)
