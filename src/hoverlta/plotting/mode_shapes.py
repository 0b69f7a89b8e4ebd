"""The mode-shape figure: the oscillatory modes as strips of snapshots over one period.

One reason: draw the :class:`hoverlta.drawing.mode_shapes.ModeShape` of each
oscillatory mode so that a reader sees where the vehicle pivots. Each mode is
one block of the figure: a strip of snapshot panels at the snapshot times
(the trim outline grey and dashed, the displaced hull, fins, struts and rotors
solid, the dynamic center moving with the hull, the instant center as a fixed
marker with the "rod" from it to the DC), below it one panel overlaying all
snapshots with the paths of the hull's extreme points, the rotor hubs and the
DC over the period, and beside that the eigenvector table (amplitude in
display units and phase relative to the reference angle [deg]) under the
block's header (mode, view, period, damping, exaggeration, where the instant
center is).

Views (body axes from the CG, x forward, y right, z down): side (horizontal
x, nose to the right; vertical height -z), front (looking aft: horizontal y on
an inverted axis, so the right side +y is on the viewer's left and the tick
labels read body y; vertical -z) and top (horizontal x; vertical y on an
inverted axis, the right side down). Lengths in the display unit of the
vehicle (ft or m) or of ``units``. The points drawn (body points of hull,
fins, struts and rotors per view, hidden rotors, projection, motion, limits)
come from :mod:`hoverlta.drawing.mode_shape_geometry`.

In this module: the page layout of the blocks, then the panels (snapshots and
overlay), then the texts (headers, snapshot titles, the eigenvector table).
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from fractions import Fraction
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import NDArray

from hoverlta.drawing.mode_shape_geometry import (
    PATH_SAMPLES,
    hidden,
    limits,
    moved_at,
    pieces,
    project,
    tracked,
)
from hoverlta.drawing.mode_shapes import ModeShape, ModeShapeRow
from hoverlta.plotting.style import (
    display_factor,
    new_figure,
    plain_text,
    series_style,
    write_figure,
)

__all__ = ["mode_shape_figure", "write_mode_shape_figure"]

# --- the page: blocks of panels, the table and the legend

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


# --- the panels: snapshots and the overlay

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


# --- the texts: block headers, snapshot titles and the eigenvector table

SYMBOL = {"theta": "theta", "phi": "phi", "psi": "psi"}
ANGLE_INDEX = {"phi": 0, "theta": 1, "psi": 2}  # in ModalMotion.attitude
_STATE_TEXT = {
    "u_DC": "surge velocity of the DC",
    "v_DC": "sway velocity of the DC",
    "w_DC": "heave velocity of the DC",
    "p": "roll rate",
    "q": "pitch rate",
    "r": "yaw rate",
    "phi": "roll angle",
    "theta": "pitch angle",
}
_DC_KEY = {"longitudinal": "DC_longitudinal", "lateral": "DC_lateral"}


def time_label(k: int, n: int, period: float) -> str:
    """The time of snapshot ``k`` of ``n`` over one period, as a fraction of T and in seconds.

    ``t = 0``, ``t = T/4 = 5.9 s``, ``t = 3T/4 = 17.8 s``, ``t = T = 23.7 s``.

    Parameters
    ----------
    k : int
        Snapshot index, ``0 <= k < n`` [-].
    n : int
        Number of snapshots over the period, at least 2 [-].
    period : float
        The period T [s].

    Returns
    -------
    str
    """
    frac = Fraction(k, n - 1)
    if frac == 0:
        return "t = 0"
    num = "" if frac.numerator == 1 else str(frac.numerator)
    sym = f"{num}T" if frac.denominator == 1 else f"{num}T/{frac.denominator}"
    return f"t = {sym} = {float(frac) * period:.1f} s"


def snapshot_title(shape: ModeShape, k: int) -> str:
    """Two-line title of snapshot ``k``: its time and the reference angle then.

    Parameters
    ----------
    shape : ModeShape
    k : int
        Snapshot index, ``0 <= k < len(shape.times)`` [-].

    Returns
    -------
    str
        ``"t = T/4 = 5.9 s\ntheta = +7.1 deg"``: time [s] and angle [deg].
    """
    n = len(shape.times)
    ang = round(math.degrees(shape.motion.attitude[k][ANGLE_INDEX[shape.reference]]), 1) + 0.0
    return f"{time_label(k, n, shape.period)}\n{SYMBOL[shape.reference]} = {ang:+.1f} deg"


def _fmt(value: float) -> str:
    if value == 0.0 or not math.isfinite(value):
        return f"{value:g}"
    return f"{value:.3g}" if 1e-3 <= abs(value) < 1e4 else f"{value:.2e}"


def table_rows(shape: ModeShape, units: str) -> list[list[str]]:
    """Eigenvector table: state, what it is, amplitude, unit, phase.

    Parameters
    ----------
    shape : ModeShape
    units : {"si", "us"}
        Display units of the amplitudes (lengths [m or ft], speeds [m/s or
        ft/s], angles [deg], rates [deg/s]).

    Returns
    -------
    list of list of str
        One row per state (an angle state repeated among the displacements
        once only): name, meaning, amplitude [display unit], unit, phase
        relative to the reference angle [deg].
    """
    seen: set[str] = set()
    out = []
    for row in shape.rows:
        if row.name in seen:  # the angle state again among the displacements
            continue
        seen.add(row.name)
        out.append(_table_row(row, units))
    return out


def _table_row(row: ModeShapeRow, units: str) -> list[str]:
    factor, unit = display_factor(row.kind, units)
    what = _STATE_TEXT.get(row.name, row.description)
    phase = round(math.degrees(row.phase), 1) + 0.0  # no "-0.0"
    return [row.name, what, _fmt(row.amplitude * factor), unit, f"{phase:+.1f}"]


def _ic_drift(shape: ModeShape, view: str, factor: float) -> float:
    """Largest horizontal excursion of the body point at the IC over one period [display]."""
    if shape.instant_center is None:
        return float("nan")
    t = np.linspace(0.0, shape.period, PATH_SAMPLES)
    moved = moved_at(shape, shape.instant_center[None, :], t)[:, 0, :]
    h, _ = project(moved, view, factor)
    h0, _ = project(shape.instant_center, view, factor)
    return float(np.max(np.abs(h - h0)))


def header(shape: ModeShape, units: str) -> tuple[str, str]:
    """Bold first line and the lines under it of a mode block.

    Parameters
    ----------
    shape : ModeShape
    units : {"si", "us"}
        Display units of lengths [m or ft].

    Returns
    -------
    first, rest : str
        The vehicle, mode, axis and view (with the rotors behind the hull);
        then the period [s], damping and decay, the exaggeration [deg], and
        where the instant center is [display length] and how far the body
        point at it moves over the period [display length].
    """
    f, lu = display_factor("length", units)
    sym = SYMBOL[shape.reference]
    amp = math.degrees(shape.amplitude)
    view = {"side": "side view", "front": "front view, looking aft (right side +y on the left)",
            "top": "top view (right side +y down)"}[shape.view]  # fmt: skip
    behind = [plain_text(r.name) for r in shape.layout.rotors
              if hidden(shape.layout, r, shape.view)]  # fmt: skip
    if behind:
        word = "rotor" if len(behind) == 1 else "rotors"
        view += f"; dotted: behind the hull ({', '.join(behind)} {word})"
    first = f"{plain_text(shape.layout.vehicle.name)}: {shape.name} ({shape.axis}), {view}"
    decay = f"decay per period {shape.decay_per_period:.3g}, " + (
        "included in the snapshots" if shape.decayed else "not included (undamped shape)"
    )
    lines = [
        f"period T = {shape.period:.1f} s, damping ratio zeta = {shape.damping_ratio:.3g}; {decay}",
        f"exaggerated: reference angle {sym} {amp:.3g} deg at t = 0 (linear model, any "
        f"amplitude scales the picture)",
    ]
    ic = shape.instant_center
    if ic is None:
        lines.append("no instant center (no point without horizontal motion)")
    else:
        dc = shape.layout.point(_DC_KEY.get(shape.axis, ""))
        base = shape.pivot if dc is None else dc.position
        height = float(base[2] - ic[2]) * f
        where = "above" if height >= 0 else "below"
        drift = _ic_drift(shape, shape.view, f)
        lines.append(
            f"pivots about the instant center IC, {abs(height):.3g} {lu} {where} the DC "
            f"(fixed marker); the body point at the IC moves at most {drift:.2g} {lu} "
            f"horizontally over the period"
        )
    return first, "\n".join(lines)


def draw_table(ax, shape: ModeShape, units: str) -> None:
    """Draw the eigenvector table (:func:`table_rows`) and its title on ``ax``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Turned off; the table has the gid ``"eigenvector-table"``.
    shape : ModeShape
    units : {"si", "us"}
        Display units of the amplitudes.
    """
    ax.axis("off")
    rows = table_rows(shape, units)
    sym = SYMBOL[shape.reference]
    tab = ax.table(
        cellText=rows,
        colLabels=["state", "meaning", "amplitude", "unit", "phase [deg]"],
        colWidths=[0.13, 0.45, 0.16, 0.11, 0.17],
        cellLoc="left",
        loc="upper center",
    )
    tab.auto_set_font_size(False)
    tab.set_fontsize(7.5)
    tab.scale(1.0, 1.35)
    for (r, c), cell in tab.get_celld().items():
        cell.set_linewidth(0.4)
        if r == 0:
            cell.set_facecolor("0.9")
            cell.set_text_props(fontweight="bold")
        if c in (2, 4):
            cell.set_text_props(ha="right")
            cell._loc = "right"  # noqa: SLF001 - matplotlib has no public setter
    tab.set_gid("eigenvector-table")
    ax.set_title(
        f"eigenvector, scaled to {sym} = {math.degrees(shape.amplitude):.3g} deg;\n"
        f"phase relative to {sym} (states, then the DC displacements)",
        fontsize=7.5,
        loc="left",
    )
