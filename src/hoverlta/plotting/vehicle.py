"""Drawings of vehicles to scale: the three views (Fig. 1) and the centers (Fig. 2).

One reason: draw a :class:`~hoverlta.analysis.layout.VehicleLayout` (the
geometry is computed in :mod:`hoverlta.analysis.layout`, never here). The
side view looks at the vehicle's right side (nose to the right, height -z
up), the top view looks down on it (nose to the right, its right side +y at
the bottom) and the front view looks aft at the nose (its right side +y on
the viewer's left). Every panel has equal aspect and all panels of a figure
share one scale [inch per metre]; ticks and dimensions are in the display
unit (ft or m).
"""

from __future__ import annotations

import os
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch, Polygon

from hoverlta.analysis.layout import CenterPoint, FinShape, RotorDisk, VehicleLayout
from hoverlta.plotting.style import display_factor, new_figure, write_figure

__all__ = [
    "centers_figure",
    "lateral_spacings",
    "layout_figure",
    "write_centers_figure",
    "write_layout_figure",
]

CENTERS_TITLE = "CG, CB, dynamic center (DC) and instant center (IC) locations"

_HULL_FACE, _HULL_EDGE = "#e8eef4", "#33475b"
_FIN_FACE = "#c9d6e3"
_ROTOR_COLOR = "#7a3e9d"
_DIM_COLOR = "#444444"
_LABEL_FS, _DIM_FS, _NAME_FS = 7.5, 7.0, 7.0
_ROW_WIDTH = 15.0  # panels of the widest row [inch]
_GAP = 0.75  # between the panels of a row [inch]
_LEFT, _RIGHT = 0.75, 0.25  # figure margins [inch]

# marker styles of the points (matplotlib Line2D keywords)
_POINT_STYLE = {
    "CG": {"marker": "o", "ms": 8, "mfc": "black", "mec": "black", "mew": 1.0},
    "CB": {"marker": "o", "ms": 8, "mfc": "white", "mec": "#00838f", "mew": 2.0},
    "DC_longitudinal": {"marker": "D", "ms": 6.5, "mfc": "#d62728", "mec": "#7f1010", "mew": 0.8},
    "DC_lateral": {"marker": "s", "ms": 6.5, "mfc": "#1f77b4", "mec": "#0d3a5c", "mew": 0.8},
    "IC_longitudinal": {"marker": "^", "ms": 8, "mfc": "#ff9896", "mec": "#d62728", "mew": 1.4},
    "IC_lateral": {"marker": "v", "ms": 8, "mfc": "#aec7e8", "mec": "#1f77b4", "mew": 1.4},
    "tail": {"marker": "X", "ms": 8, "mfc": "#8c8c8c", "mec": "#333333", "mew": 0.8},
}
_POINT_ORDER = tuple(_POINT_STYLE)


# --------------------------------------------------------------------------- views


@dataclass(frozen=True)
class _View:
    """One projection: data axes and their direction on the page (+1 / -1)."""

    name: str
    title: str
    xlabel: str
    ylabel: str
    sx: int  # +1: data x grows to the right of the page
    sy: int  # +1: data y grows up the page

    def project(self, p: Sequence[float]) -> tuple[float, float]:
        """Body point (x, y, z) -> the view's data coordinates (same unit)."""
        x, y, z = float(p[0]), float(p[1]), float(p[2])
        if self.name == "side":
            return x, -z
        if self.name == "top":
            return x, y
        return y, -z


def _views(unit: str) -> tuple[_View, _View, _View]:
    return (
        _View(
            "side",
            "side view (from the right side)",
            f"x [{unit}]  (forward \u2192)",
            f"height above CG, \u2212z [{unit}]",
            1,
            1,
        ),
        _View(
            "top",
            "top view (from above)",
            f"x [{unit}]  (forward \u2192)",
            f"y [{unit}]  (right side +y down)",
            1,
            -1,
        ),
        _View(
            "front",
            "front view (looking aft at the nose)",
            f"y [{unit}]  (right side +y on the left)",
            f"height above CG, \u2212z [{unit}]",
            -1,
            1,
        ),
    )


def _resolve_units(layout: VehicleLayout, units: str | None) -> str:
    system = units or layout.vehicle.display_units or "us"
    if system not in ("us", "si"):
        raise ValueError(f"units must be 'us' or 'si', got {units!r}")
    return system


def _fmt(value: float, unit: str) -> str:
    """``value`` with one decimal (no "-0.0") and its unit."""
    value = 0.0 if abs(value) < 0.05 else value
    return f"{value:.1f} {unit}".strip()


def _fin_corners(fin: FinShape, axis_y: float, axis_z: float) -> np.ndarray:
    """The four body-axis corners of a fin [m]: root LE, tip LE, tip TE, root TE."""
    dy, dz = fin.direction
    r0, r1 = fin.root_radius, fin.root_radius + fin.span
    rows = []
    for x, r in (
        (fin.root_x + 0.5 * fin.root_chord, r0),
        (fin.root_x + 0.5 * fin.tip_chord, r1),
        (fin.root_x - 0.5 * fin.tip_chord, r1),
        (fin.root_x - 0.5 * fin.root_chord, r0),
    ):
        rows.append((x, axis_y + dy * r, axis_z + dz * r))
    return np.array(rows)


def _strut_end(layout: VehicleLayout, rotor: RotorDisk) -> np.ndarray | None:
    """Schematic strut attachment on the hull surface for a rotor hub [m], or None.

    The strut lies in the hub's cross-section when the hull is thick there;
    otherwise (a hub beyond the hull's ends) it goes to the nearest point of
    the hull's meridian.
    """
    h = layout.hull
    c = rotor.center
    off = np.array([c[1] - h.axis_y, c[2] - h.axis_z])
    rho = float(np.hypot(*off))
    unit = off / rho if rho > 1e-9 else np.array([0.0, 1.0])
    r_here = h.radius_at(float(c[0]))
    if r_here >= 0.3 * float(h.radius.max()):
        if rho <= r_here:
            return None  # the hub is inside the hull's outline
        return np.array([c[0], h.axis_y + unit[0] * r_here, h.axis_z + unit[1] * r_here])
    # nearest point of the meridian polyline (x_i, r_i) to (x_hub, rho)
    best, best_d = None, np.inf
    for x0, x1, r0, r1 in zip(h.x[:-1], h.x[1:], h.radius[:-1], h.radius[1:], strict=True):
        a, b = np.array([x0, r0]), np.array([x1, r1])
        ab = b - a
        t = float(np.clip(np.dot(np.array([c[0], rho]) - a, ab) / max(np.dot(ab, ab), 1e-12), 0, 1))
        q = a + t * ab
        d = float(np.hypot(c[0] - q[0], rho - q[1]))
        if d < best_d:
            best, best_d = q, d
    return np.array([best[0], h.axis_y + unit[0] * best[1], h.axis_z + unit[1] * best[1]])


def _content_box(layout: VehicleLayout, view: _View) -> tuple[float, float, float, float]:
    """Data bounding box of what a view shows [m]: xmin, xmax, ymin, ymax."""
    h = layout.hull
    rmax = float(h.radius.max())
    pts: list[tuple[float, float]] = []
    if view.name == "side":
        pts += [(float(h.x.min()), -h.axis_z - rmax), (float(h.x.max()), -h.axis_z + rmax)]
    elif view.name == "top":
        pts += [(float(h.x.min()), h.axis_y - rmax), (float(h.x.max()), h.axis_y + rmax)]
    else:
        pts += [(h.axis_y - rmax, -h.axis_z - rmax), (h.axis_y + rmax, -h.axis_z + rmax)]
    for f in layout.fins:
        pts += [view.project(c) for c in _fin_corners(f, h.axis_y, h.axis_z)]
    for r in layout.rotors:
        u, v = view.project(r.center)
        if view.name == "top":
            pts += [(u - r.radius, v - r.radius), (u + r.radius, v + r.radius)]
        else:
            pts += [(u - r.radius, v), (u + r.radius, v)]
    pts += [view.project(p.position) for p in layout.points]
    a = np.array(pts)
    return float(a[:, 0].min()), float(a[:, 0].max()), float(a[:, 1].min()), float(a[:, 1].max())


# ------------------------------------------------------------------ drawing helpers


class _Scale:
    """Inches per data unit of a panel and page-direction helpers."""

    def __init__(self, inch_per_unit: float, view: _View):
        self.k = inch_per_unit
        self.view = view

    def dx(self, inch: float) -> float:
        """Data x offset of ``inch`` to the right on the page."""
        return self.view.sx * inch / self.k

    def dy(self, inch: float) -> float:
        """Data y offset of ``inch`` up the page."""
        return self.view.sy * inch / self.k

    def pt(self, points: float) -> float:
        """A length of ``points`` on the page in data units (unsigned)."""
        return points / 72.0 / self.k


def _dimension(
    ax: Axes,
    sc: _Scale,
    a: tuple[float, float],
    b: tuple[float, float],
    text: str,
    *,
    gid: str,
    ext: Sequence[tuple[tuple[float, float], tuple[float, float]]] = (),
    fontsize: float = _DIM_FS,
    text_at: float = 0.5,
    outside: str = "end",
) -> None:
    """A dimension line from ``a`` to ``b`` with its text and extension lines.

    The text sits on the line (along it) when it fits, else beyond ``b``
    (``outside="end"``) or to the page-right of ``b`` (``outside="side"``).
    """
    for p, q in ext:
        ax.plot([p[0], q[0]], [p[1], q[1]], color=_DIM_COLOR, lw=0.5, zorder=6)
    ax.annotate(
        "",
        xy=b,
        xytext=a,
        zorder=6,
        arrowprops={
            "arrowstyle": "<|-|>",
            "lw": 0.7,
            "color": _DIM_COLOR,
            "shrinkA": 0,
            "shrinkB": 0,
            "mutation_scale": 6,
        },
    )
    vertical = abs(b[0] - a[0]) < abs(b[1] - a[1])
    length_in = float(np.hypot(b[0] - a[0], b[1] - a[1])) * sc.k
    text_in = 0.55 * fontsize * len(text) / 72.0
    box = {"boxstyle": "square,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.9}
    if text_in <= 0.85 * length_in:
        mid = (a[0] + text_at * (b[0] - a[0]), a[1] + text_at * (b[1] - a[1]))
        t = ax.text(
            mid[0],
            mid[1],
            text,
            fontsize=fontsize,
            ha="center",
            va="center",
            rotation=90 if vertical else 0,
            zorder=7,
            bbox=box,
        )
    elif outside == "side":
        t = ax.text(
            b[0] + sc.dx(0.05),
            b[1],
            text,
            fontsize=fontsize,
            ha="left",
            va="center",
            zorder=7,
            bbox=box,
        )
    elif vertical:  # beyond b, horizontal text
        up = (b[1] - a[1]) * sc.view.sy > 0
        t = ax.text(
            b[0],
            b[1] + (sc.dy(0.04) if up else sc.dy(-0.04)),
            text,
            fontsize=fontsize,
            ha="center",
            va="bottom" if up else "top",
            zorder=7,
            bbox=box,
        )
    else:
        right = (b[0] - a[0]) * sc.view.sx > 0
        t = ax.text(
            b[0] + (sc.dx(0.05) if right else sc.dx(-0.05)),
            b[1],
            text,
            fontsize=fontsize,
            ha="left" if right else "right",
            va="center",
            zorder=7,
            bbox=box,
        )
    t.set_gid(gid)


def _spread(values: Sequence[float], sep: float) -> list[float]:
    """Positions near ``values`` at least ``sep`` apart, in the same order."""
    order = np.argsort(values, kind="stable")
    blocks: list[list] = []  # [start, [desired values]]
    for i in order:
        blocks.append([float(values[i]), [float(values[i])]])
        while len(blocks) > 1 and blocks[-2][0] + len(blocks[-2][1]) * sep > blocks[-1][0]:
            top = blocks.pop()
            blocks[-1][1] += top[1]
            n = len(blocks[-1][1])
            blocks[-1][0] = float(np.mean(blocks[-1][1])) - 0.5 * (n - 1) * sep
    placed = [start + k * sep for start, members in blocks for k in range(len(members))]
    out = [0.0] * len(values)
    for rank, i in enumerate(order):
        out[i] = placed[rank]
    return out


def _point_groups(
    layout: VehicleLayout, view: _View, f: float, tol: float, skip: Sequence[str] = ()
):
    """Points of a view grouped where their projections coincide (within ``tol``)."""
    groups: list[tuple[tuple[float, float], list[CenterPoint]]] = []
    pts = sorted(
        (p for p in layout.points if p.key not in skip),
        key=lambda p: _POINT_ORDER.index(p.key) if p.key in _POINT_ORDER else 99,
    )
    for p in pts:
        u, v = view.project(p.position * f)
        for (gu, gv), members in groups:
            if abs(gu - u) <= tol and abs(gv - v) <= tol:
                members.append(p)
                break
        else:
            groups.append(((u, v), [p]))
    return groups


def _label_text(p: CenterPoint) -> str:
    return "tail l_T" if p.key == "tail" else p.label


def _draw_points(
    ax: Axes,
    layout: VehicleLayout,
    view: _View,
    f: float,
    sc: _Scale,
    *,
    column_side: int,
    column_inch: float,
    gid: str,
    near: float = np.inf,
    lift_inch: float = 0.0,
    marker_scale: float = 1.0,
    skip: Sequence[str] = (),
) -> None:
    """Markers of the points and their labels, stacked in a column with leader lines.

    Points within ``near`` of the CG (data units, on the page) are labelled
    in a column ``column_inch`` beside them (``column_side`` +1: right, -1:
    left) and ``lift_inch`` above them; points farther away (the tail) get
    their own label.
    """
    for p in layout.points:
        if p.key in skip:
            continue
        u, v = view.project(p.position * f)
        style = dict(_POINT_STYLE.get(p.key, {"marker": "o", "ms": 6}))
        style["ms"] = style["ms"] * marker_scale
        z = 9.5 if p.key == "CG" else 9  # the origin on top
        (line,) = ax.plot([u], [v], ls="none", zorder=z, **style)
        line.set_gid(f"{gid}:point:{p.key}")
        if p.key == "CG":
            ax.plot(
                [u],
                [v],
                ls="none",
                marker="+",
                ms=5 * marker_scale,
                mew=1.2,
                color="white",
                zorder=10,
            )
    groups = _point_groups(layout, view, f, sc.pt(2.5), skip)
    near = [g for g in groups if np.hypot(g[0][0], g[0][1]) <= near]
    far = [g for g in groups if g not in near]
    if near:
        page_u = [view.sx * g[0][0] for g in near]
        edge = max(page_u) if column_side > 0 else min(page_u)
        x_col = view.sx * (edge + column_side * column_inch / sc.k)
        # page heights of the labels, spread, back to data
        page_v = [view.sy * g[0][1] for g in near]
        placed = _spread([v + lift_inch / sc.k for v in page_v], sc.pt(_LABEL_FS * 1.45))
        for ((u, v), members), pv in zip(near, placed, strict=True):
            text = ", ".join(_label_text(m) for m in members)
            ha = "left" if column_side > 0 else "right"
            t = ax.annotate(
                text,
                xy=(u, v),
                xytext=(x_col, view.sy * pv),
                fontsize=_LABEL_FS,
                ha=ha,
                va="center",
                zorder=11,
                bbox={
                    "boxstyle": "round,pad=0.15",
                    "fc": "white",
                    "ec": "0.6",
                    "lw": 0.4,
                    "alpha": 0.92,
                },
                arrowprops={
                    "arrowstyle": "-",
                    "lw": 0.5,
                    "color": "0.35",
                    "shrinkA": 0,
                    "shrinkB": 3,
                },
            )
            t.set_gid(f"{gid}:label:" + "+".join(m.key for m in members))
    for (u, v), members in far:
        text = ", ".join(_label_text(m) for m in members)
        t = ax.annotate(
            text,
            xy=(u, v),
            xytext=(12, 9),
            textcoords="offset points",
            fontsize=_LABEL_FS,
            ha="left",
            va="bottom",
            zorder=11,
            bbox={
                "boxstyle": "round,pad=0.15",
                "fc": "white",
                "ec": "0.6",
                "lw": 0.4,
                "alpha": 0.92,
            },
            arrowprops={"arrowstyle": "-", "lw": 0.5, "color": "0.35", "shrinkA": 0, "shrinkB": 3},
        )
        t.set_gid(f"{gid}:label:" + "+".join(m.key for m in members))


def _draw_hull(ax: Axes, layout: VehicleLayout, view: _View, f: float, gid: str) -> None:
    h = layout.hull
    x, r = h.x * f, h.radius * f
    ay, az = h.axis_y * f, h.axis_z * f
    if view.name == "front":
        rmax = float(r.max())
        patch = Circle((ay, -az), rmax, fc=_HULL_FACE, ec=_HULL_EDGE, lw=1.2, zorder=2)
        ax.plot(
            [ay - 1.08 * rmax, ay + 1.08 * rmax],
            [-az, -az],
            color="0.45",
            lw=0.5,
            ls="-.",
            zorder=3,
        )
        ax.plot(
            [ay, ay],
            [-az - 1.08 * rmax, -az + 1.08 * rmax],
            color="0.45",
            lw=0.5,
            ls="-.",
            zorder=3,
        )
    else:
        c = -az if view.name == "side" else ay
        xs = np.concatenate([x, x[::-1]])
        ys = np.concatenate([c + r, (c - r)[::-1]])
        patch = Polygon(
            np.column_stack([xs, ys]), closed=True, fc=_HULL_FACE, ec=_HULL_EDGE, lw=1.2, zorder=2
        )
        span = float(x.max() - x.min())
        ax.plot(
            [x.min() - 0.03 * span, x.max() + 0.03 * span],
            [c, c],
            color="0.45",
            lw=0.5,
            ls="-.",
            zorder=3,
        )
    patch.set_gid(f"{gid}:hull")
    ax.add_patch(patch)


def _draw_fins(
    ax: Axes, layout: VehicleLayout, view: _View, f: float, sc: _Scale, gid: str
) -> None:
    h = layout.hull
    for i, fin in enumerate(layout.fins):
        uv = np.array([view.project(c) for c in _fin_corners(fin, h.axis_y, h.axis_z) * f])
        u, v = uv[:, 0], uv[:, 1]
        area = 0.5 * abs(np.dot(u, np.roll(v, 1)) - np.dot(v, np.roll(u, 1)))
        extent = max(np.ptp(u), np.ptp(v), 1e-12)
        if area > 0.02 * extent**2:  # seen flat: a trapezoid behind the hull's edge
            patch = Polygon(uv, closed=True, fc=_FIN_FACE, ec=_HULL_EDGE, lw=0.9, zorder=1.5)
            patch.set_gid(f"{gid}:fin:{i}")
            ax.add_patch(patch)
            continue
        # edge-on: the segment spanned by the corners
        d = np.array([np.ptp(u), np.ptp(v)])
        axis = d / max(np.hypot(*d), 1e-12)
        s = u * axis[0] + v * axis[1]
        a, b = uv[int(np.argmin(s))], uv[int(np.argmax(s))]
        z = 1.5 if view.name == "front" else 4  # the hull hides the tail seen from ahead
        (line,) = ax.plot(
            [a[0], b[0]], [a[1], b[1]], color=_HULL_EDGE, lw=2.2, solid_capstyle="butt", zorder=z
        )
        line.set_gid(f"{gid}:fin-edge:{i}")


def _spin_arrow(ax: Axes, rotor: RotorDisk, f: float, sc: _Scale, gid: str) -> None:
    """A curved arrow in a top-view disk: counter-clockwise on the page when spin = +1."""
    cx, cy = float(rotor.center[0] * f), float(rotor.center[1] * f)
    rho = 0.62 * rotor.radius * f
    th0 = np.deg2rad(110.0)
    th = th0 + rotor.spin * np.linspace(0.0, np.deg2rad(250.0), 40)
    # page direction (cos, sin) -> data offsets (the top view's y grows down the page)
    xs = cx + sc.view.sx * rho * np.cos(th)
    ys = cy + sc.view.sy * rho * np.sin(th)
    (line,) = ax.plot(xs[:-2], ys[:-2], color=_ROTOR_COLOR, lw=1.2, zorder=8)
    line.set_gid(f"{gid}:spin:{rotor.name}:{'ccw' if rotor.spin > 0 else 'cw'}")
    ax.annotate(
        "",
        xy=(xs[-1], ys[-1]),
        xytext=(xs[-4], ys[-4]),
        zorder=8,
        arrowprops={
            "arrowstyle": "-|>",
            "color": _ROTOR_COLOR,
            "lw": 1.2,
            "mutation_scale": 10,
            "shrinkA": 0,
            "shrinkB": 0,
        },
    )


def _draw_rotors(
    ax: Axes, layout: VehicleLayout, view: _View, f: float, sc: _Scale, gid: str
) -> None:
    h = layout.hull
    rmax = float(h.radius.max())
    x_max_section = float(h.x[int(np.argmax(h.radius))])
    for rotor in layout.rotors:
        u, v = view.project(rotor.center * f)
        r = rotor.radius * f
        end = _strut_end(layout, rotor)
        hidden = False
        if view.name == "front":  # behind the largest section and inside it: hidden, dashed
            ly, lz = rotor.center[1] - h.axis_y, rotor.center[2] - h.axis_z
            hidden = rotor.center[0] < x_max_section and (abs(ly) + rotor.radius) ** 2 + lz**2 < (
                rmax**2
            )
        ls = "--" if hidden else "-"
        if end is not None:
            eu, ev = view.project(end * f)
            (s,) = ax.plot([u, eu], [v, ev], color="0.35", lw=1.0, ls=ls, zorder=5)
            s.set_gid(f"{gid}:strut:{rotor.name}")
        if view.name == "top":
            disk = Circle((u, v), r, fc="#f3e8fa", ec=_ROTOR_COLOR, lw=1.3, alpha=0.95, zorder=7)
            disk.set_gid(f"{gid}:rotor:{rotor.name}")
            ax.add_patch(disk)
            _spin_arrow(ax, rotor, f, sc, gid)
            ax.plot([u], [v], marker="o", ms=2.5, color=_ROTOR_COLOR, zorder=8)
            # the name outboard of the disk (above the page for the left side)
            page_side = np.sign(view.sy * rotor.center[1]) if abs(rotor.center[1]) > 1e-6 else 0
            spin = "ccw" if rotor.spin > 0 else "cw"
            if page_side == 0:  # on the centreline: aft of the disk
                t = ax.text(
                    u - sc.view.sx * (r + sc.pt(3)),
                    v,
                    f"{rotor.name}\n({spin})",
                    fontsize=_NAME_FS,
                    ha="right",
                    va="center",
                    color=_ROTOR_COLOR,
                    zorder=9,
                )
            else:
                t = ax.text(
                    u,
                    v + page_side * view.sy * (r + sc.pt(2)),
                    f"{rotor.name} ({spin})",
                    fontsize=_NAME_FS,
                    ha="center",
                    va="bottom" if page_side > 0 else "top",
                    color=_ROTOR_COLOR,
                    zorder=9,
                )
            t.set_gid(f"{gid}:rotor-name:{rotor.name}")
        else:
            (line,) = ax.plot(
                [u - r, u + r],
                [v, v],
                color=_ROTOR_COLOR,
                lw=2.4,
                ls=ls,
                solid_capstyle="butt",
                zorder=7,
            )
            line.set_gid(f"{gid}:rotor:{rotor.name}")
            ax.plot([u], [v], marker="o", ms=3, color=_ROTOR_COLOR, zorder=8)


def _side_marks(ax: Axes, view: _View) -> None:
    """Name the vehicle's left and right sides at the panel edges (top and front views)."""
    style = {
        "fontsize": 7,
        "color": "0.4",
        "style": "italic",
        "transform": ax.transAxes,
        "zorder": 12,
    }
    if view.name == "top":
        ax.text(0.01, 0.985, "left side (\u2212y)", ha="left", va="top", **style)
        ax.text(0.01, 0.015, "right side (+y)", ha="left", va="bottom", **style)
    elif view.name == "front":
        ax.text(0.015, 0.985, "right side (+y)", ha="left", va="top", **style)
        ax.text(0.985, 0.985, "left side (\u2212y)", ha="right", va="top", **style)


def _lateral_pairs(rotors: Sequence[RotorDisk]) -> list[tuple[RotorDisk, RotorDisk]]:
    """Left/right rotor pairs: the same x station, opposite sides [m]."""
    pairs, used = [], set()
    for i, a in enumerate(rotors):
        if i in used or a.center[1] >= 0:
            continue
        best = None
        for j, b in enumerate(rotors):
            if j in used or j == i or b.center[1] <= 0:
                continue
            if abs(a.center[0] - b.center[0]) <= 0.05 * max(a.radius, b.radius):
                if best is None or abs(b.center[1] + a.center[1]) < abs(
                    rotors[best].center[1] + a.center[1]
                ):
                    best = j
        if best is not None:
            used |= {i, best}
            pairs.append((a, rotors[best]))
    return pairs


def lateral_spacings(layout: VehicleLayout) -> list[tuple[str, str, float]]:
    """Lateral spacing of each left/right rotor pair (same x station).

    Parameters
    ----------
    layout : VehicleLayout

    Returns
    -------
    list of (str, str, float)
        Left rotor's name, right rotor's name and their y distance [m].
    """
    return [
        (a.name, b.name, float(b.center[1] - a.center[1])) for a, b in _lateral_pairs(layout.rotors)
    ]


def _stations(values: Sequence[float], tol: float) -> list[float]:
    out: list[float] = []
    for v in sorted(values):
        if not out or abs(v - out[-1]) > tol:
            out.append(float(v))
    return out


def _dims_side(ax, layout, view, f, sc, unit, gid, box) -> None:
    """Side view: overall hull length (below) and maximum diameter (ahead of the nose)."""
    h = layout.hull
    x, r = h.x * f, h.radius * f
    c = -h.axis_z * f
    bottom = box[2]
    y_dim = bottom - sc.pt(16)
    length = float(x.max() - x.min())
    _dimension(
        ax,
        sc,
        (float(x.min()), y_dim),
        (float(x.max()), y_dim),
        f"hull length {_fmt(length, unit)}",
        gid=f"{gid}:dim:length",
        ext=[
            ((float(x.min()), c), (float(x.min()), y_dim - sc.pt(3))),
            ((float(x.max()), c), (float(x.max()), y_dim - sc.pt(3))),
        ],
    )
    i = int(np.argmax(r))
    rmax = float(r[i])
    x_dim = float(x.max()) + sc.pt(14)  # ahead of the nose
    _dimension(
        ax,
        sc,
        (x_dim, c - rmax),
        (x_dim, c + rmax),
        f"diameter {_fmt(2 * rmax, unit)}",
        gid=f"{gid}:dim:diameter",
        ext=[
            ((float(x[i]), c + rmax), (x_dim + sc.pt(3), c + rmax)),
            ((float(x[i]), c - rmax), (x_dim + sc.pt(3), c - rmax)),
        ],
    )


def _dims_top(ax, layout, view, f, sc, unit, gid, box) -> None:
    """Top view: rotor x stations from the CG (above) and lateral spacings of the pairs."""
    rotors = layout.rotors
    if not rotors:
        return
    tol = 0.02 * max(r.radius for r in rotors)
    stations = _stations([r.center[0] for r in rotors], tol)
    y_top = min(r.center[1] - r.radius for r in rotors) * f  # page top (y grows down)
    y_top = min(y_top, box[2])
    level0 = y_top - sc.pt(20)
    step = sc.pt(15)
    # stations forward and aft of the CG share the levels (nearest first)
    fwd = sorted(x for x in stations if x > tol)
    aft = sorted((x for x in stations if x < -tol), reverse=True)
    for k, xs in [*enumerate(fwd), *enumerate(aft)]:
        y = level0 - k * step
        xd = xs * f
        hub_y = min(r.center[1] for r in rotors if abs(r.center[0] - xs) <= tol) * f
        _dimension(
            ax,
            sc,
            (0.0, y),
            (xd, y),
            _fmt(abs(xd), unit) + (" fwd" if xd > 0 else " aft"),
            gid=f"{gid}:dim:station:{xs:.3f}",
            ext=[((xd, hub_y), (xd, y - sc.pt(3))), ((0.0, 0.0), (0.0, y - sc.pt(3)))],
        )
    if any(abs(x) <= tol for x in stations):
        y = level0 - max(len(fwd), len(aft)) * step
        t = ax.text(
            0.0,
            y,
            f"rotor station x = {_fmt(0.0, unit)} (at the CG)",
            fontsize=_DIM_FS,
            ha="center",
            va="center",
            zorder=7,
        )
        t.set_gid(f"{gid}:dim:station:0")
    for a, b in _lateral_pairs(rotors):
        xd = max(a.center[0] + a.radius, b.center[0] + b.radius) * f + sc.pt(8)
        ya, yb = a.center[1] * f, b.center[1] * f
        spacing = yb - ya
        _dimension(
            ax,
            sc,
            (xd, ya),
            (xd, yb),
            _fmt(spacing, unit),
            gid=f"{gid}:dim:spacing:{a.name}:{b.name}",
            ext=[
                ((a.center[0] * f, ya), (xd + sc.pt(3), ya)),
                ((b.center[0] * f, yb), (xd + sc.pt(3), yb)),
            ],
            text_at=0.3,
        )


def _dims_front(ax, layout, view, f, sc, unit, gid, box) -> None:
    """Front view: rotor hub heights relative to the CG (beyond the outermost disks)."""
    rotors = layout.rotors
    if not rotors:
        return
    tol = 0.02 * max(r.radius for r in rotors)
    # page-left edge of the content (the right side +y in this view)
    u_edge = max(r.center[1] + r.radius for r in rotors) * f
    u_edge = max(u_edge, box[1])
    for k, zs in enumerate(_stations([r.center[2] for r in rotors], tol)):
        hub = -zs * f
        if abs(zs) <= tol:
            continue
        u = u_edge + sc.pt(12 + 13 * k)  # data y grows to the left of the page
        hub_u = max(r.center[1] for r in rotors if abs(r.center[2] - zs) <= tol) * f
        _dimension(
            ax,
            sc,
            (u, 0.0),
            (u, hub),
            _fmt(abs(hub), unit),
            gid=f"{gid}:dim:hub-height:{zs:.3f}",
            ext=[((hub_u + 0.0, hub), (u + sc.pt(3), hub)), ((0.0, 0.0), (u + sc.pt(3), 0.0))],
        )


# ---------------------------------------------------------------------- layout figure

# page pads around the content of each view [inch]: left, right, bottom, top
_PADS = {
    "side": (0.15, 0.5, 0.5, 0.25),
    "top": (0.45, 0.3, 0.3, 0.3),
    "front": (0.35, 0.95, 0.3, 0.25),
}


def _as_list(layouts: VehicleLayout | Sequence[VehicleLayout]) -> list[VehicleLayout]:
    out = [layouts] if isinstance(layouts, VehicleLayout) else list(layouts)
    if not out:
        raise ValueError("no vehicle layout to draw")
    return out


def _pads(layout: VehicleLayout, name: str) -> tuple[float, float, float, float]:
    left, right, bottom, top = _PADS[name]
    if name == "top" and layout.rotors:
        tol = 0.02 * max(r.radius for r in layout.rotors)
        xs = _stations([r.center[0] for r in layout.rotors], tol)
        n_fwd, n_aft = sum(x > tol for x in xs), sum(x < -tol for x in xs)
        top += 0.21 * (max(n_fwd, n_aft) + any(abs(x) <= tol for x in xs))
    if name == "front" and layout.rotors:
        tol = 0.02 * max(r.radius for r in layout.rotors)
        left += 0.18 * len(_stations([r.center[2] for r in layout.rotors], tol))
    return left, right, bottom, top


def _legend_handles(has_fins: bool, keys: set[str]) -> list:
    names = {
        "CG": "CG (center of gravity, origin)",
        "CB": "CB (center of buoyancy)",
        "DC_longitudinal": "DC lon (dynamic center, longitudinal)",
        "DC_lateral": "DC lat (dynamic center, lateral)",
        "IC_longitudinal": "IC lon (instant center, longitudinal oscillation)",
        "IC_lateral": "IC lat (instant center, lateral oscillation)",
        "tail": "tail l_T (tail added-mass centre)",
    }
    handles = []
    for key, label in names.items():
        if key not in keys:
            continue
        h = Line2D([], [], ls="none", **_POINT_STYLE[key])
        if key == "CG":
            h = (h, Line2D([], [], ls="none", marker="+", ms=5, mew=1.2, color="white"))
        handles.append((h, label))
    handles.append((Line2D([], [], color=_ROTOR_COLOR, lw=2.4), "rotor disk (edge-on)"))
    handles.append((Patch(fc="#f3e8fa", ec=_ROTOR_COLOR), "rotor disk from above, spin arrow"))
    handles.append((Line2D([], [], color="0.35", lw=1.0), "strut (schematic)"))
    if has_fins:
        handles.append((Patch(fc=_FIN_FACE, ec=_HULL_EDGE), "fin"))
    return handles


def _notes_text(layouts: Sequence[VehicleLayout], width: int) -> str:
    notes: dict[str, list[str]] = {}
    for lay in layouts:
        for n in (f"Hull: {lay.hull.description}.", *lay.notes):
            notes.setdefault(n, []).append(lay.vehicle.name)
    lines = []
    for n, who in notes.items():
        prefix = "" if len(layouts) == 1 or len(who) == len(layouts) else ", ".join(who) + ": "
        lines.append(
            textwrap.fill(prefix + n, width, initial_indent="\u2022 ", subsequent_indent="  ")
        )
    lines.append(
        textwrap.fill(
            "Body axes from the CG: x forward, y right, z down. Side and front views: height above "
            "the CG (-z) up; top view: the right side (+y) down; front view: the right side on the "
            "viewer's left. All panels are to one scale. Rotor struts are schematic.",
            width,
            initial_indent="\u2022 ",
            subsequent_indent="  ",
        )
    )
    return "\n".join(lines)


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
    lays = _as_list(layouts)
    systems = [_resolve_units(lay, units) for lay in lays]
    # one scale for the whole figure [inch per metre]
    rows = []
    for lay in lays:
        boxes = {
            n: _content_box(lay, v)
            for n, v in zip(("side", "top", "front"), _views("m"), strict=True)
        }
        side, front = boxes["side"], boxes["front"]
        lo, hi = min(side[2], front[2]), max(side[3], front[3])  # side and front share heights
        boxes["side"] = (side[0], side[1], lo, hi)
        boxes["front"] = (front[0], front[1], lo, hi)
        pads = {n: _pads(lay, n) for n in boxes}
        rows.append((boxes, pads))
    if len(rows) > 1:  # one box per view for all rows: the columns line up
        names = tuple(rows[0][0])
        union = {
            n: (
                min(b[n][0] for b, _ in rows),
                max(b[n][1] for b, _ in rows),
                min(b[n][2] for b, _ in rows),
                max(b[n][3] for b, _ in rows),
            )
            for n in names
        }
        pad_u = {n: tuple(max(p[n][i] for _, p in rows) for i in range(4)) for n in names}
        rows = [(union, pad_u) for _ in rows]
    k_m = min(
        (_ROW_WIDTH - 2 * _GAP - sum(p[0] + p[1] for p in pads.values()))
        / sum(b[1] - b[0] for b in boxes.values())
        for boxes, pads in rows
    )
    title_h, head_h, foot_h = (0.45 if title else 0.0), 0.5, 0.5
    row_heights = [
        max(
            (b[3] - b[2]) * k_m + p[2] + p[3]
            for b, p in zip(boxes.values(), pads.values(), strict=True)
        )
        for boxes, pads in rows
    ]
    width = (
        _LEFT
        + _RIGHT
        + max(
            sum(
                (b[1] - b[0]) * k_m + p[0] + p[1]
                for b, p in zip(bx.values(), pd.values(), strict=True)
            )
            + 2 * _GAP
            for bx, pd in rows
        )
    )
    wrap = int(width * 15.5)
    notes = _notes_text(lays, wrap)
    legend_h = 0.17 * 3 + 0.15
    notes_h = 0.16 * (notes.count("\n") + 1) + 0.2
    height = title_h + sum(head_h + rh + foot_h for rh in row_heights) + legend_h + notes_h
    fig = new_figure(width, height)
    if title:
        fig.suptitle(title, y=1.0 - 0.12 / height, va="top", fontsize=13, fontweight="bold")
    top = height - title_h
    for lay, system, (boxes, pads), rh in zip(lays, systems, rows, row_heights, strict=True):
        f, unit = display_factor("length", system)
        k = k_m / f  # inch per display unit
        n_rot = len(lay.rotors)
        fig.text(
            _LEFT / width,
            (top - 0.08) / height,
            f"{lay.vehicle.name}: {n_rot} rotor{'s' if n_rot != 1 else ''}; hull: "
            f"{lay.hull.description}; lengths in {unit}",
            fontsize=11.5,
            fontweight="bold",
            va="top",
            ha="left",
        )
        x0 = _LEFT
        for view in _views(unit):
            b, p = boxes[view.name], pads[view.name]
            w_in = (b[1] - b[0]) * k_m + p[0] + p[1]
            # page extents -> data limits (pads on the page sides, the rest vertical slack)
            h_in = (b[3] - b[2]) * k_m + p[2] + p[3]
            page_l = b[0] * f - p[0] / k if view.sx > 0 else -b[1] * f - p[0] / k
            page_r = page_l + w_in / k
            lo_v = (b[2] if view.sy > 0 else -b[3]) * f - p[2] / k
            hi_v = lo_v + h_in / k
            ax = fig.add_axes(
                (x0 / width, (top - head_h - h_in) / height, w_in / width, h_in / height)
            )
            ax.set_gid(f"{lay.vehicle.name}:{view.name}")
            if view.sx > 0:
                ax.set_xlim(page_l, page_r)
            else:
                ax.set_xlim(-page_l, -page_r)
            if view.sy > 0:
                ax.set_ylim(lo_v, hi_v)
            else:
                ax.set_ylim(-lo_v, -hi_v)
            ax.set_aspect("equal", adjustable="box")
            sc = _Scale(k, view)
            gid = f"{lay.vehicle.name}:{view.name}"
            box_d = tuple(v * f for v in b)
            _draw_hull(ax, lay, view, f, gid)
            _draw_fins(ax, lay, view, f, sc, gid)
            _draw_rotors(ax, lay, view, f, sc, gid)
            near = 0.2 * float(np.ptp(lay.hull.x)) * f
            if view.name == "side":
                _dims_side(ax, lay, view, f, sc, unit, gid, box_d)
                _draw_points(
                    ax,
                    lay,
                    view,
                    f,
                    sc,
                    column_side=-1,
                    column_inch=0.25,
                    gid=gid,
                    near=near,
                    marker_scale=0.8,
                )
            elif view.name == "top":
                _dims_top(ax, lay, view, f, sc, unit, gid, box_d)
                _draw_points(
                    ax,
                    lay,
                    view,
                    f,
                    sc,
                    column_side=-1,
                    column_inch=0.5,
                    gid=gid,
                    near=near,
                    lift_inch=-0.22,
                    marker_scale=0.8,
                )
            else:
                _dims_front(ax, lay, view, f, sc, unit, gid, box_d)
                _draw_points(
                    ax, lay, view, f, sc, column_side=1, column_inch=0.3, gid=gid, marker_scale=0.8
                )
            ax.set_title(view.title, fontsize=9, loc="left")
            _side_marks(ax, view)
            ax.set_xlabel(view.xlabel, fontsize=8)
            ax.set_ylabel(view.ylabel, fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(True, color="0.93", lw=0.5, zorder=0)
            ax.set_axisbelow(True)
            x0 += w_in + _GAP
        top -= head_h + rh + foot_h
    has_fins = any(lay.fins for lay in lays)
    handles = _legend_handles(has_fins, {p.key for lay in lays for p in lay.points})
    fig.legend(
        [h for h, _ in handles],
        [t for _, t in handles],
        loc="upper left",
        bbox_to_anchor=(_LEFT / width, (top + 0.05) / height),
        ncol=4,
        fontsize=8,
        frameon=False,
        handlelength=2.0,
        columnspacing=1.5,
    )
    fig.text(
        _LEFT / width,
        (top - legend_h) / height,
        notes,
        fontsize=8,
        va="top",
        ha="left",
        linespacing=1.25,
    )
    return fig


# --------------------------------------------------------------------- centers figure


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
    system = _resolve_units(layout, units)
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
    span_h = max(h_hi - h_lo, 1e-6)
    margin = 0.12 * span_h
    n_ladder = int(np.sum(np.abs(hs) > 1e-6 * span_h))
    panel_h = 6.0
    k = panel_h / (span_h + 2.6 * margin)  # inch per display unit
    ladder_w = (0.34 * n_ladder + 0.35) / k
    label_w = 1.0 / k
    side_x = (float(xs.min()) - label_w - 0.4 * margin, float(xs.max()) + 0.4 * margin + ladder_w)
    side_y = (h_lo - 1.6 * margin, h_hi + margin)
    half = 0.5 * (panel_h * 0.55) / k
    front_x = (half, -half)  # +y on the page's left
    width_side = (side_x[1] - side_x[0]) * k
    width_front = 2 * half * k
    table_w = 3.6
    width = _LEFT + width_side + _GAP + width_front + 0.5 + table_w + _RIGHT
    notes = [n for n in layout.notes if "fin" not in n.lower()]
    notes_text = "\n".join(textwrap.fill("\u2022 " + n, 150) for n in notes)
    bottom = 0.7 + (0.16 * (notes_text.count("\n") + 1) + 0.1 if notes else 0.0)
    height = panel_h + 0.6 + bottom
    fig = new_figure(width, height)
    fig.suptitle(
        f"{CENTERS_TITLE}: {layout.vehicle.name}",
        y=1.0 - 0.1 / height,
        va="top",
        fontsize=12,
        fontweight="bold",
    )
    views = _views(unit)
    axes = {}
    for view, x0, w, xlim in (
        (views[0], _LEFT, width_side, side_x),
        (views[2], _LEFT + width_side + _GAP, width_front, front_x),
    ):
        ax = fig.add_axes((x0 / width, bottom / height, w / width, panel_h / height))
        ax.set_xlim(*xlim)
        ax.set_ylim(*side_y)
        ax.set_aspect("equal", adjustable="box")
        ax.set_gid(f"{layout.vehicle.name}:centers-{view.name}")
        gid = f"{layout.vehicle.name}:centers-{view.name}"
        sc = _Scale(k, view)
        _draw_hull(ax, layout, view, f, gid)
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
        _draw_points(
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
    # the tallest next to the points, so that short ones have room for their text
    order = sorted(
        (p for p in pts if abs(p.position[2]) * f > 1e-6 * span_h),
        key=lambda p: -abs(p.position[2]),
    )
    x_start = float(xs.max()) + 0.4 * margin + 0.3 / k
    for i, p in enumerate(order):
        u, h = p.position[0] * f, -p.position[2] * f
        xd = x_start + i * 0.34 / k
        _dimension(
            ax,
            sc,
            (xd, 0.0),
            (xd, h),
            _fmt(h, unit),
            gid=f"{gid}:dim:height:{p.key}",
            ext=[((u + sc.pt(4), h), (xd + sc.pt(3), h))],
            outside="side",
        )
    x_stations = _stations([p.position[0] * f for p in pts], 1e-3 * span_h)
    y_dim = h_lo - 0.8 * margin
    for j, xd in enumerate(x for x in x_stations if abs(x) > 1e-3 * span_h):
        who = [p for p in pts if abs(p.position[0] * f - xd) <= 1e-3 * span_h]
        names = ", ".join(_label_text(p) for p in who)
        y = y_dim - j * sc.pt(14)
        _dimension(
            ax,
            sc,
            (0.0, y),
            (xd, y),
            f"{_fmt(abs(xd), unit)} {'fwd' if xd > 0 else 'aft'}",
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
            fontsize=_DIM_FS,
            ha="left",
            va="center",
        )
    # the table of values
    tax = fig.add_axes(
        (
            (_LEFT + width_side + _GAP + width_front + 0.5) / width,
            bottom / height,
            table_w / width,
            panel_h / height,
        )
    )
    tax.set_axis_off()
    tax.set_gid(f"{layout.vehicle.name}:centers-table")
    rows = [
        [
            _label_text(p),
            _fmt(p.position[0] * f, ""),
            _fmt(p.position[1] * f, ""),
            _fmt(-p.position[2] * f, ""),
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
    if notes:
        fig.text(_LEFT / width, 0.08 / height, notes_text, fontsize=7.5, va="bottom", ha="left")
    return fig


# ----------------------------------------------------------------------------- files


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
