"""The vehicle's parts in a view: hull, fins, rotor disks with spin arrows, struts.

One reason: draw the physical parts of a
:class:`~hoverlta.drawing.layout.VehicleLayout` (the geometry, including
the strut ends, comes from :mod:`hoverlta.drawing.layout`). Fins are
trapezoids where seen flat and thick lines edge-on; rotors are disks with a
spin arrow and their name from above and thick lines edge-on (dashed where
the hull hides them in the front view).
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Circle, Polygon

from hoverlta.drawing.layout import FinShape, RotorDisk, VehicleLayout
from hoverlta.plotting.style import plain_text
from hoverlta.plotting.vehicle.views import Scale, View

__all__ = [
    "FIN_FACE",
    "HULL_EDGE",
    "ROTOR_COLOR",
    "ROTOR_FACE",
    "STRUT_COLOR",
    "draw_fins",
    "draw_hull",
    "draw_rotors",
    "fin_corners",
]

HULL_FACE, HULL_EDGE = "#e8eef4", "#33475b"
FIN_FACE = "#c9d6e3"
ROTOR_COLOR, ROTOR_FACE = "#7a3e9d", "#f3e8fa"
STRUT_COLOR = "0.35"
_NAME_FS = 7.0


def fin_corners(fin: FinShape, axis_y: float, axis_z: float) -> np.ndarray:
    """The four body-axis corners of a fin: root LE, tip LE, tip TE, root TE.

    Parameters
    ----------
    fin : FinShape
    axis_y, axis_z : float
        Body y and z of the hull axis [m].

    Returns
    -------
    numpy.ndarray, shape (4, 3)
        Body axes from the CG [m].
    """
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


def draw_hull(ax: Axes, layout: VehicleLayout, view: View, f: float, gid: str) -> None:
    """The hull's outline (a circle from ahead) and its axis as a dash-dotted line.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    layout : VehicleLayout
        Geometry [m].
    view : View
    f : float
        Factor from metres to the display unit [display unit / m].
    gid : str
        Prefix of the artists' gid (the patch gets ``"<gid>:hull"``).
    """
    h = layout.hull
    x, r = h.x * f, h.radius * f
    ay, az = h.axis_y * f, h.axis_z * f
    if view.name == "front":
        rmax = float(r.max())
        patch = Circle((ay, -az), rmax, fc=HULL_FACE, ec=HULL_EDGE, lw=1.2, zorder=2)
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
            np.column_stack([xs, ys]), closed=True, fc=HULL_FACE, ec=HULL_EDGE, lw=1.2, zorder=2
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


def draw_fins(ax: Axes, layout: VehicleLayout, view: View, f: float, gid: str) -> None:
    """The fins: trapezoids where seen flat, lines where seen edge-on.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    layout : VehicleLayout
        Geometry [m].
    view : View
    f : float
        Factor from metres to the display unit [display unit / m].
    gid : str
        Prefix of the artists' gid (``":fin:<i>"`` or ``":fin-edge:<i>"``).
    """
    h = layout.hull
    for i, fin in enumerate(layout.fins):
        uv = np.array([view.project(c) for c in fin_corners(fin, h.axis_y, h.axis_z) * f])
        u, v = uv[:, 0], uv[:, 1]
        area = 0.5 * abs(np.dot(u, np.roll(v, 1)) - np.dot(v, np.roll(u, 1)))
        extent = max(np.ptp(u), np.ptp(v), 1e-12)
        if area > 0.02 * extent**2:  # seen flat: a trapezoid behind the hull's edge
            patch = Polygon(uv, closed=True, fc=FIN_FACE, ec=HULL_EDGE, lw=0.9, zorder=1.5)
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
            [a[0], b[0]], [a[1], b[1]], color=HULL_EDGE, lw=2.2, solid_capstyle="butt", zorder=z
        )
        line.set_gid(f"{gid}:fin-edge:{i}")


def _spin_arrow(ax: Axes, rotor: RotorDisk, f: float, sc: Scale, gid: str) -> None:
    """A curved arrow in a top-view disk: counter-clockwise on the page when spin = +1."""
    cx, cy = float(rotor.center[0] * f), float(rotor.center[1] * f)
    rho = 0.62 * rotor.radius * f
    th0 = np.deg2rad(110.0)
    th = th0 + rotor.spin * np.linspace(0.0, np.deg2rad(250.0), 40)
    # page direction (cos, sin) -> data offsets (the top view's y grows down the page)
    xs = cx + sc.view.sx * rho * np.cos(th)
    ys = cy + sc.view.sy * rho * np.sin(th)
    (line,) = ax.plot(xs[:-2], ys[:-2], color=ROTOR_COLOR, lw=1.2, zorder=8)
    line.set_gid(f"{gid}:spin:{rotor.name}:{'ccw' if rotor.spin > 0 else 'cw'}")
    ax.annotate(
        "",
        xy=(xs[-1], ys[-1]),
        xytext=(xs[-4], ys[-4]),
        zorder=8,
        arrowprops={
            "arrowstyle": "-|>",
            "color": ROTOR_COLOR,
            "lw": 1.2,
            "mutation_scale": 10,
            "shrinkA": 0,
            "shrinkB": 0,
        },
    )


def _rotor_name(ax: Axes, rotor: RotorDisk, u: float, v: float, r: float, sc: Scale, gid: str):
    """A top-view rotor's name and spin outboard of its disk (aft of it on the centreline)."""
    view = sc.view
    page_side = np.sign(view.sy * rotor.center[1]) if abs(rotor.center[1]) > 1e-6 else 0
    spin = "ccw" if rotor.spin > 0 else "cw"
    if page_side == 0:  # on the centreline: aft of the disk
        t = ax.text(
            u - sc.view.sx * (r + sc.pt(3)),
            v,
            f"{plain_text(rotor.name)}\n({spin})",
            fontsize=_NAME_FS,
            ha="right",
            va="center",
            color=ROTOR_COLOR,
            zorder=9,
        )
    else:  # above the page for the left side
        t = ax.text(
            u,
            v + page_side * view.sy * (r + sc.pt(2)),
            f"{plain_text(rotor.name)} ({spin})",
            fontsize=_NAME_FS,
            ha="center",
            va="bottom" if page_side > 0 else "top",
            color=ROTOR_COLOR,
            zorder=9,
        )
    t.set_gid(f"{gid}:rotor-name:{rotor.name}")


def draw_rotors(ax: Axes, layout: VehicleLayout, view: View, f: float, sc: Scale, gid: str) -> None:
    """The rotors with their schematic struts to the hull.

    From above: a disk with a spin arrow, the hub and the name; edge-on: a
    thick line (dashed, with its strut, when the hull hides it in the front
    view) and the hub.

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
    gid : str
        Prefix of the artists' gid (``":rotor:<name>"``, ``":strut:<name>"``,
        ``":spin:<name>:<ccw|cw>"``, ``":rotor-name:<name>"``).
    """
    h = layout.hull
    rmax = float(h.radius.max())
    x_max_section = float(h.x[int(np.argmax(h.radius))])
    for rotor in layout.rotors:
        u, v = view.project(rotor.center * f)
        r = rotor.radius * f
        end = rotor.strut_end
        hidden = False
        if view.name == "front":  # behind the largest section and inside it: hidden, dashed
            ly, lz = rotor.center[1] - h.axis_y, rotor.center[2] - h.axis_z
            hidden = rotor.center[0] < x_max_section and (abs(ly) + rotor.radius) ** 2 + lz**2 < (
                rmax**2
            )
        ls = "--" if hidden else "-"
        if end is not None:
            eu, ev = view.project(end * f)
            (s,) = ax.plot([u, eu], [v, ev], color=STRUT_COLOR, lw=1.0, ls=ls, zorder=5)
            s.set_gid(f"{gid}:strut:{rotor.name}")
        if view.name == "top":
            disk = Circle((u, v), r, fc=ROTOR_FACE, ec=ROTOR_COLOR, lw=1.3, alpha=0.95, zorder=7)
            disk.set_gid(f"{gid}:rotor:{rotor.name}")
            ax.add_patch(disk)
            _spin_arrow(ax, rotor, f, sc, gid)
            ax.plot([u], [v], marker="o", ms=2.5, color=ROTOR_COLOR, zorder=8)
            _rotor_name(ax, rotor, u, v, r, sc, gid)
        else:
            (line,) = ax.plot(
                [u - r, u + r],
                [v, v],
                color=ROTOR_COLOR,
                lw=2.4,
                ls=ls,
                solid_capstyle="butt",
                zorder=7,
            )
            line.set_gid(f"{gid}:rotor:{rotor.name}")
            ax.plot([u], [v], marker="o", ms=3, color=ROTOR_COLOR, zorder=8)
