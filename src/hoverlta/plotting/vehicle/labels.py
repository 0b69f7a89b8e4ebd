"""The named points of the vehicle drawings: markers and label placement.

One reason: mark the CG, CB, dynamic centers, instant centers and the tail's
added-mass centre of a :class:`~hoverlta.drawing.layout.VehicleLayout` and
place their labels so that none overlap: points whose projections coincide
share one label, labels of the points near the CG are stacked in a column
beside them with leader lines, points farther away get their own label.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes

from hoverlta.drawing.layout import CenterPoint, VehicleLayout
from hoverlta.plotting.vehicle.views import Scale, View

__all__ = ["POINT_STYLE", "draw_points", "label_text"]

_LABEL_FS = 7.5

# marker styles of the points (matplotlib Line2D keywords)
POINT_STYLE = {
    "CG": {"marker": "o", "ms": 8, "mfc": "black", "mec": "black", "mew": 1.0},
    "CB": {"marker": "o", "ms": 8, "mfc": "white", "mec": "#00838f", "mew": 2.0},
    "DC_longitudinal": {"marker": "D", "ms": 6.5, "mfc": "#d62728", "mec": "#7f1010", "mew": 0.8},
    "DC_lateral": {"marker": "s", "ms": 6.5, "mfc": "#1f77b4", "mec": "#0d3a5c", "mew": 0.8},
    "IC_longitudinal": {"marker": "^", "ms": 8, "mfc": "#ff9896", "mec": "#d62728", "mew": 1.4},
    "IC_lateral": {"marker": "v", "ms": 8, "mfc": "#aec7e8", "mec": "#1f77b4", "mew": 1.4},
    "tail": {"marker": "X", "ms": 8, "mfc": "#8c8c8c", "mec": "#333333", "mew": 0.8},
}
_POINT_ORDER = tuple(POINT_STYLE)
_BOX = {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "0.6", "lw": 0.4, "alpha": 0.92}
_LEADER = {"arrowstyle": "-", "lw": 0.5, "color": "0.35", "shrinkA": 0, "shrinkB": 3}


def label_text(p: CenterPoint) -> str:
    """The text that names a point in the drawings.

    Parameters
    ----------
    p : CenterPoint

    Returns
    -------
    str
    """
    return "tail l_T" if p.key == "tail" else p.label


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
    layout: VehicleLayout, view: View, f: float, tol: float, skip: Sequence[str] = ()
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


def _draw_markers(
    ax: Axes, layout: VehicleLayout, view: View, f: float, gid: str, marker_scale: float, skip
) -> None:
    for p in layout.points:
        if p.key in skip:
            continue
        u, v = view.project(p.position * f)
        style = dict(POINT_STYLE.get(p.key, {"marker": "o", "ms": 6}))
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


def draw_points(
    ax: Axes,
    layout: VehicleLayout,
    view: View,
    f: float,
    sc: Scale,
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

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    layout : VehicleLayout
        Geometry [m].
    view : View
    f : float
        Factor from metres to the display unit [display unit / m].
    sc : Scale
        The panel's scale.
    column_side : {1, -1}
        The label column to the page-right (+1) or page-left (-1) of the points.
    column_inch : float
        Distance of the column from the outermost near point [inch].
    gid : str
        Prefix of the artists' gid (``":point:<key>"``, ``":label:<keys>"``).
    near : float, optional
        Points within ``near`` of the CG [display unit] are labelled in the
        column; points farther away (the tail) get their own label.
    lift_inch : float, optional
        The column's labels raised by this much above their points [inch].
    marker_scale : float, optional
        Factor on the marker sizes.
    skip : sequence of str, optional
        Keys of the points not drawn.
    """
    _draw_markers(ax, layout, view, f, gid, marker_scale, skip)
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
            text = ", ".join(label_text(m) for m in members)
            ha = "left" if column_side > 0 else "right"
            t = ax.annotate(
                text,
                xy=(u, v),
                xytext=(x_col, view.sy * pv),
                fontsize=_LABEL_FS,
                ha=ha,
                va="center",
                zorder=11,
                bbox=dict(_BOX),
                arrowprops=dict(_LEADER),
            )
            t.set_gid(f"{gid}:label:" + "+".join(m.key for m in members))
    for (u, v), members in far:
        text = ", ".join(label_text(m) for m in members)
        t = ax.annotate(
            text,
            xy=(u, v),
            xytext=(12, 9),
            textcoords="offset points",
            fontsize=_LABEL_FS,
            ha="left",
            va="bottom",
            zorder=11,
            bbox=dict(_BOX),
            arrowprops=dict(_LEADER),
        )
        t.set_gid(f"{gid}:label:" + "+".join(m.key for m in members))
