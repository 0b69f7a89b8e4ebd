"""The page arrangement of the three-view figure (hoverlta's Fig. 1).

One reason: size the panels so that every view of every vehicle is to one
scale [inch per metre]. Each view's content box (hull, fins, rotor disks,
points) gets page pads for its dimensions and labels; with several vehicles
the rows share one box per view so that the columns line up, and the scale
is the largest that fits the widest row into the row width.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hoverlta.drawing.layout import VehicleLayout
from hoverlta.plotting.vehicle.dimensions import station_tolerance, stations
from hoverlta.plotting.vehicle.parts import fin_corners
from hoverlta.plotting.vehicle.views import GAP, LEFT, RIGHT, View, views

__all__ = ["Sheet", "arrange", "as_list", "panel_limits"]

_ROW_WIDTH = 15.0  # panels of the widest row [inch]
# page pads around the content of each view [inch]: left, right, bottom, top
_PADS = {
    "side": (0.15, 0.5, 0.5, 0.25),
    "top": (0.45, 0.3, 0.3, 0.3),
    "front": (0.35, 0.95, 0.3, 0.25),
}

Box = tuple[float, float, float, float]


@dataclass(frozen=True)
class Sheet:
    """Panel sizes of a three-view figure.

    Attributes
    ----------
    rows : list of (dict, dict)
        Per vehicle: the content box of each view (xmin, xmax, ymin, ymax)
        [m] and its page pads (left, right, bottom, top) [inch], by view name.
    k_m : float
        The figure's scale [inch / m].
    row_heights : list of float
        Height of each row's panels [inch].
    width : float
        Figure width [inch].
    """

    rows: list[tuple[dict[str, Box], dict[str, Box]]]
    k_m: float
    row_heights: list[float]
    width: float


def as_list(layouts: VehicleLayout | Sequence[VehicleLayout]) -> list[VehicleLayout]:
    """One layout or several as a non-empty list.

    Parameters
    ----------
    layouts : VehicleLayout or sequence of VehicleLayout

    Returns
    -------
    list of VehicleLayout

    Raises
    ------
    ValueError
        For an empty sequence.
    """
    out = [layouts] if isinstance(layouts, VehicleLayout) else list(layouts)
    if not out:
        raise ValueError("no vehicle layout to draw")
    return out


def _content_box(layout: VehicleLayout, view: View) -> Box:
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
        pts += [view.project(c) for c in fin_corners(f, h.axis_y, h.axis_z)]
    for r in layout.rotors:
        u, v = view.project(r.center)
        if view.name == "top":
            pts += [(u - r.radius, v - r.radius), (u + r.radius, v + r.radius)]
        else:
            pts += [(u - r.radius, v), (u + r.radius, v)]
    pts += [view.project(p.position) for p in layout.points]
    a = np.array(pts)
    return float(a[:, 0].min()), float(a[:, 0].max()), float(a[:, 1].min()), float(a[:, 1].max())


def _pads(layout: VehicleLayout, name: str) -> Box:
    """Page pads of a view [inch]: room for the station and hub-height dimensions."""
    left, right, bottom, top = _PADS[name]
    if name == "top" and layout.rotors:
        tol = station_tolerance(layout.rotors)
        xs = stations([r.center[0] for r in layout.rotors], tol)
        n_fwd, n_aft = sum(x > tol for x in xs), sum(x < -tol for x in xs)
        top += 0.21 * (max(n_fwd, n_aft) + any(abs(x) <= tol for x in xs))
    if name == "front" and layout.rotors:
        tol = station_tolerance(layout.rotors)
        left += 0.18 * len(stations([r.center[2] for r in layout.rotors], tol))
    return left, right, bottom, top


def arrange(lays: Sequence[VehicleLayout]) -> Sheet:
    """The panels of a three-view figure of ``lays``, one row each, to one scale.

    Parameters
    ----------
    lays : sequence of VehicleLayout
        Geometry [m].

    Returns
    -------
    Sheet
    """
    rows = []
    for lay in lays:
        boxes = {
            n: _content_box(lay, v)
            for n, v in zip(("side", "top", "front"), views("m"), strict=True)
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
        (_ROW_WIDTH - 2 * GAP - sum(p[0] + p[1] for p in pads.values()))
        / sum(b[1] - b[0] for b in boxes.values())
        for boxes, pads in rows
    )
    row_heights = [
        max(
            (b[3] - b[2]) * k_m + p[2] + p[3]
            for b, p in zip(boxes.values(), pads.values(), strict=True)
        )
        for boxes, pads in rows
    ]
    width = (
        LEFT
        + RIGHT
        + max(
            sum(
                (b[1] - b[0]) * k_m + p[0] + p[1]
                for b, p in zip(bx.values(), pd.values(), strict=True)
            )
            + 2 * GAP
            for bx, pd in rows
        )
    )
    return Sheet(rows, k_m, row_heights, width)


def panel_limits(
    view: View, box: Box, pad: Box, k_m: float, f: float
) -> tuple[float, float, tuple[float, float], tuple[float, float]]:
    """A panel's page size and data limits: its content box plus the pads.

    Parameters
    ----------
    view : View
    box : tuple of float
        Content box (xmin, xmax, ymin, ymax) [m].
    pad : tuple of float
        Page pads (left, right, bottom, top) [inch].
    k_m : float
        Scale [inch / m].
    f : float
        Factor from metres to the display unit [display unit / m].

    Returns
    -------
    w_in, h_in : float
        Panel width and height [inch].
    xlim, ylim : tuple of float
        Data limits [display unit], reversed where the view's axis runs
        against the page.
    """
    b, p = box, pad
    k = k_m / f  # inch per display unit
    w_in = (b[1] - b[0]) * k_m + p[0] + p[1]
    # page extents -> data limits (pads on the page sides, the rest vertical slack)
    h_in = (b[3] - b[2]) * k_m + p[2] + p[3]
    page_l = b[0] * f - p[0] / k if view.sx > 0 else -b[1] * f - p[0] / k
    page_r = page_l + w_in / k
    lo_v = (b[2] if view.sy > 0 else -b[3]) * f - p[2] / k
    hi_v = lo_v + h_in / k
    xlim = (page_l, page_r) if view.sx > 0 else (-page_l, -page_r)
    ylim = (lo_v, hi_v) if view.sy > 0 else (-lo_v, -hi_v)
    return w_in, h_in, xlim, ylim
