"""Dimension lines of the vehicle drawings, in the display unit.

One reason: the measured lengths a reader takes off the three views: the
hull's length and maximum diameter (side view), the rotor x stations from
the CG and the lateral spacing of each left/right rotor pair (top view), and
the rotor hub heights relative to the CG (front view); plus the dimension
line itself (arrows, extension lines and text placed on or beside it), which
the centers figure uses too.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes

from hoverlta.drawing.layout import VehicleLayout
from hoverlta.plotting.vehicle.views import Scale

__all__ = [
    "DIM_FS",
    "dimension",
    "dims_front",
    "dims_side",
    "dims_top",
    "fmt_length",
    "lateral_spacings",
    "station_tolerance",
    "stations",
]

_DIM_COLOR = "#444444"
DIM_FS = 7.0

Box = tuple[float, float, float, float]


def fmt_length(value: float, unit: str) -> str:
    """``value`` with one decimal (no "-0.0") and its unit.

    Parameters
    ----------
    value : float
        A length [display unit].
    unit : str
        Its unit's symbol; ``""`` for the bare number.

    Returns
    -------
    str
    """
    value = 0.0 if abs(value) < 0.05 else value
    return f"{value:.1f} {unit}".strip()


STATION_FRACTION = 0.02
"""Rotor hubs within this fraction of the largest rotor radius share one dimensioned
station (x, or hub height z) [-]."""


def station_tolerance(rotors: Sequence) -> float:
    """How close two hub coordinates are to share one dimensioned station [m].

    Parameters
    ----------
    rotors : sequence of RotorDisk
        The layout's rotors (not empty).

    Returns
    -------
    float
        :data:`STATION_FRACTION` times the largest rotor radius [m].
    """
    return STATION_FRACTION * max(r.radius for r in rotors)


def stations(values: Sequence[float], tol: float) -> list[float]:
    """The distinct values, ascending; values within ``tol`` of the last kept are dropped.

    Parameters
    ----------
    values : sequence of float
        Coordinates [any unit].
    tol : float
        Tolerance [the same unit].

    Returns
    -------
    list of float
    """
    out: list[float] = []
    for v in sorted(values):
        if not out or abs(v - out[-1]) > tol:
            out.append(float(v))
    return out


def lateral_spacings(layout: VehicleLayout) -> list[tuple[str, str, float]]:
    """Lateral spacing of each left/right rotor pair (same x station).

    Parameters
    ----------
    layout : VehicleLayout

    Returns
    -------
    list of (str, str, float)
        Left rotor's name, right rotor's name and their y distance [m]
        (:meth:`~hoverlta.drawing.layout.VehicleLayout.lateral_pairs`).
    """
    return list(layout.lateral_pairs())


def _text(ax: Axes, x: float, y: float, text: str, fontsize: float, **kw):
    box = {"boxstyle": "square,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.9}
    return ax.text(x, y, text, fontsize=fontsize, zorder=7, bbox=box, **kw)


def dimension(
    ax: Axes,
    sc: Scale,
    a: tuple[float, float],
    b: tuple[float, float],
    text: str,
    *,
    gid: str,
    ext: Sequence[tuple[tuple[float, float], tuple[float, float]]] = (),
    fontsize: float = DIM_FS,
    text_at: float = 0.5,
    outside: str = "end",
) -> None:
    """A dimension line from ``a`` to ``b`` with its text and extension lines.

    The text sits on the line (along it) when it fits, else beyond ``b``
    (``outside="end"``) or to the page-right of ``b`` (``outside="side"``).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    sc : Scale
        The panel's scale.
    a, b : tuple of float
        Ends of the line, data coordinates [display unit].
    text : str
    gid : str
        gid of the text.
    ext : sequence of (point, point), optional
        Extension lines, data coordinates [display unit].
    fontsize : float, optional
        [pt].
    text_at : float, optional
        Position of the text along the line, 0 at ``a`` and 1 at ``b``.
    outside : {"end", "side"}, optional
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
    if text_in <= 0.85 * length_in:
        mid = (a[0] + text_at * (b[0] - a[0]), a[1] + text_at * (b[1] - a[1]))
        rotation = 90 if vertical else 0
        t = _text(ax, *mid, text, fontsize, ha="center", va="center", rotation=rotation)
    elif outside == "side":
        t = _text(ax, b[0] + sc.dx(0.05), b[1], text, fontsize, ha="left", va="center")
    elif vertical:  # beyond b, horizontal text
        up = (b[1] - a[1]) * sc.view.sy > 0
        y = b[1] + (sc.dy(0.04) if up else sc.dy(-0.04))
        t = _text(ax, b[0], y, text, fontsize, ha="center", va="bottom" if up else "top")
    else:
        right = (b[0] - a[0]) * sc.view.sx > 0
        x = b[0] + (sc.dx(0.05) if right else sc.dx(-0.05))
        t = _text(ax, x, b[1], text, fontsize, ha="left" if right else "right", va="center")
    t.set_gid(gid)


def dims_side(
    ax: Axes, layout: VehicleLayout, f: float, sc: Scale, unit: str, gid: str, box: Box
) -> None:
    """Side view: overall hull length (below) and maximum diameter (ahead of the nose).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    layout : VehicleLayout
        Geometry [m].
    f : float
        Factor from metres to the display unit [display unit / m].
    sc : Scale
    unit : str
        Display unit of the texts.
    gid : str
        Prefix of the texts' gid (``":dim:length"``, ``":dim:diameter"``).
    box : tuple of float
        Content box of the view: xmin, xmax, ymin, ymax [display unit].
    """
    h = layout.hull
    x, r = h.x * f, h.radius * f
    c = -h.axis_z * f
    bottom = box[2]
    y_dim = bottom - sc.pt(16)
    length = float(x.max() - x.min())
    dimension(
        ax,
        sc,
        (float(x.min()), y_dim),
        (float(x.max()), y_dim),
        f"hull length {fmt_length(length, unit)}",
        gid=f"{gid}:dim:length",
        ext=[
            ((float(x.min()), c), (float(x.min()), y_dim - sc.pt(3))),
            ((float(x.max()), c), (float(x.max()), y_dim - sc.pt(3))),
        ],
    )
    i = int(np.argmax(r))
    rmax = float(r[i])
    x_dim = float(x.max()) + sc.pt(14)  # ahead of the nose
    dimension(
        ax,
        sc,
        (x_dim, c - rmax),
        (x_dim, c + rmax),
        f"diameter {fmt_length(2 * rmax, unit)}",
        gid=f"{gid}:dim:diameter",
        ext=[
            ((float(x[i]), c + rmax), (x_dim + sc.pt(3), c + rmax)),
            ((float(x[i]), c - rmax), (x_dim + sc.pt(3), c - rmax)),
        ],
    )


def dims_top(
    ax: Axes, layout: VehicleLayout, f: float, sc: Scale, unit: str, gid: str, box: Box
) -> None:
    """Top view: rotor x stations from the CG (above) and lateral spacings of the pairs.

    Parameters
    ----------
    ax, layout, f, sc, unit, box
        As for :func:`dims_side`.
    gid : str
        Prefix of the texts' gid (``":dim:station:<x>"``,
        ``":dim:spacing:<left>:<right>"``).
    """
    rotors = layout.rotors
    if not rotors:
        return
    tol = station_tolerance(rotors)
    xs_all = stations([r.center[0] for r in rotors], tol)
    y_top = min(r.center[1] - r.radius for r in rotors) * f  # page top (y grows down)
    y_top = min(y_top, box[2])
    level0 = y_top - sc.pt(20)
    step = sc.pt(15)
    # stations forward and aft of the CG share the levels (nearest first)
    fwd = sorted(x for x in xs_all if x > tol)
    aft = sorted((x for x in xs_all if x < -tol), reverse=True)
    for k, xs in [*enumerate(fwd), *enumerate(aft)]:
        y = level0 - k * step
        xd = xs * f
        hub_y = min(r.center[1] for r in rotors if abs(r.center[0] - xs) <= tol) * f
        dimension(
            ax,
            sc,
            (0.0, y),
            (xd, y),
            fmt_length(abs(xd), unit) + (" fwd" if xd > 0 else " aft"),
            gid=f"{gid}:dim:station:{xs:.3f}",
            ext=[((xd, hub_y), (xd, y - sc.pt(3))), ((0.0, 0.0), (0.0, y - sc.pt(3)))],
        )
    if any(abs(x) <= tol for x in xs_all):
        y = level0 - max(len(fwd), len(aft)) * step
        t = ax.text(
            0.0,
            y,
            f"rotor station x = {fmt_length(0.0, unit)} (at the CG)",
            fontsize=DIM_FS,
            ha="center",
            va="center",
            zorder=7,
        )
        t.set_gid(f"{gid}:dim:station:0")
    by_name = {r.name: r for r in rotors}
    for left, right, _ in layout.lateral_pairs():
        a, b = by_name[left], by_name[right]
        xd = max(a.center[0] + a.radius, b.center[0] + b.radius) * f + sc.pt(8)
        ya, yb = a.center[1] * f, b.center[1] * f
        spacing = yb - ya
        dimension(
            ax,
            sc,
            (xd, ya),
            (xd, yb),
            fmt_length(spacing, unit),
            gid=f"{gid}:dim:spacing:{a.name}:{b.name}",
            ext=[
                ((a.center[0] * f, ya), (xd + sc.pt(3), ya)),
                ((b.center[0] * f, yb), (xd + sc.pt(3), yb)),
            ],
            text_at=0.3,
        )


def dims_front(
    ax: Axes, layout: VehicleLayout, f: float, sc: Scale, unit: str, gid: str, box: Box
) -> None:
    """Front view: rotor hub heights relative to the CG (beyond the outermost disks).

    Parameters
    ----------
    ax, layout, f, sc, unit, box
        As for :func:`dims_side`.
    gid : str
        Prefix of the texts' gid (``":dim:hub-height:<z>"``).
    """
    rotors = layout.rotors
    if not rotors:
        return
    tol = station_tolerance(rotors)
    # page-left edge of the content (the right side +y in this view)
    u_edge = max(r.center[1] + r.radius for r in rotors) * f
    u_edge = max(u_edge, box[1])
    for k, zs in enumerate(stations([r.center[2] for r in rotors], tol)):
        hub = -zs * f
        if abs(zs) <= tol:
            continue
        u = u_edge + sc.pt(12 + 13 * k)  # data y grows to the left of the page
        hub_u = max(r.center[1] for r in rotors if abs(r.center[2] - zs) <= tol) * f
        dimension(
            ax,
            sc,
            (u, 0.0),
            (u, hub),
            fmt_length(abs(hub), unit),
            gid=f"{gid}:dim:hub-height:{zs:.3f}",
            ext=[((hub_u + 0.0, hub), (u + sc.pt(3), hub)), ((0.0, 0.0), (u + sc.pt(3), 0.0))],
        )
