"""Body points of the mode-shape drawings: the vehicle's parts per view, projected and moved.

One reason: the geometry of a mode-shape panel — the hull outline, hull
axis, fins, struts and rotor disks of a
:class:`~hoverlta.drawing.layout.VehicleLayout` as body points per view,
which rotors the hull hides, their projection to plot coordinates, the
points carried by the mode's motion over time and the panels' common
limits. Views (body axes from the CG, x forward, y right, z down): side
(x, -z), front (y, -z; drawn on an inverted horizontal axis) and top (x, y;
drawn on an inverted vertical axis). Nothing is drawn here.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.mode_motion import move_points
from hoverlta.drawing.layout import VehicleLayout
from hoverlta.drawing.mode_shapes import ModeShape

__all__ = ["PATH_SAMPLES", "hidden", "limits", "moved_at", "pieces", "project", "tracked"]

_CIRCLE = 73  # points of a drawn circle
PATH_SAMPLES = 121  # samples of the point paths over one period


def project(points: NDArray, view: str, factor: float) -> tuple[NDArray, NDArray]:
    """Body or earth points -> horizontal and vertical plot data of a view.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Points in body or earth axes (x forward, y right, z down) [m].
    view : {"side", "front", "top"}
        Side: (x, -z); front: (y, -z), drawn on an inverted horizontal axis;
        top: (x, y), drawn on an inverted vertical axis.
    factor : float
        Display length per metre [display unit/m].

    Returns
    -------
    h, v : numpy.ndarray, shape (...)
        Horizontal and vertical coordinates [display unit].

    Raises
    ------
    ValueError
        Unknown ``view``.
    """
    p = np.asarray(points, dtype=float) * factor
    if view == "side":
        return p[..., 0], -p[..., 2]
    if view == "front":
        return p[..., 1], -p[..., 2]  # drawn on an inverted horizontal axis
    if view == "top":
        return p[..., 0], p[..., 1]  # drawn on an inverted vertical axis
    raise ValueError(f"unknown view {view!r}")


def _hull_points(layout: VehicleLayout, view: str) -> NDArray:
    """Closed outline of the hull as body points (n, 3) [m].

    Side and top views: the upper (left) line nose to tail, then the lower
    (right) line back to the nose, so point 0 is the nose station and point
    ``len(x) - 1`` the tail station. Front view: the circle of the largest
    radius about the hull axis.
    """
    h = layout.hull
    x, r = np.asarray(h.x, dtype=float), np.asarray(h.radius, dtype=float)
    if view == "front":
        i = int(np.argmax(r))
        a = np.linspace(0.0, 2.0 * math.pi, _CIRCLE)
        return np.column_stack([np.full_like(a, x[i]), h.axis_y + r[i] * np.cos(a),
                                h.axis_z + r[i] * np.sin(a)])  # fmt: skip
    ay, az = np.full_like(x, h.axis_y), np.full_like(x, h.axis_z)
    if view == "side":
        one, other = np.column_stack([x, ay, az - r]), np.column_stack([x, ay, az + r])
    else:
        one, other = np.column_stack([x, ay - r, az]), np.column_stack([x, ay + r, az])
    return np.vstack([one, other[::-1], one[:1]])


def _hull_axis(layout: VehicleLayout, view: str) -> NDArray:
    """The hull's axis (side/top: nose to tail) or its centre (front), body points [m]."""
    h = layout.hull
    if view == "front":
        i = int(np.argmax(h.radius))
        return np.array([[h.x[i], h.axis_y, h.axis_z]])
    return np.array([[h.x[0], h.axis_y, h.axis_z], [h.x[-1], h.axis_y, h.axis_z]])


def _rotor_points(rotor, view: str) -> NDArray:
    """A rotor disk (plane parallel to body x-y) as body points [m]."""
    c, rad = np.asarray(rotor.center, dtype=float), float(rotor.radius)
    if view == "side":
        return np.array([c - [rad, 0.0, 0.0], c + [rad, 0.0, 0.0]])
    if view == "front":
        return np.array([c - [0.0, rad, 0.0], c + [0.0, rad, 0.0]])
    a = np.linspace(0.0, 2.0 * math.pi, _CIRCLE)
    return np.column_stack([c[0] + rad * np.cos(a), c[1] + rad * np.sin(a), np.full_like(a, c[2])])


def _strut_points(layout: VehicleLayout, rotor) -> NDArray | None:
    """Strut from the hull surface to a rotor hub, body points (2, 3) [m], or None.

    The layout's strut end (:func:`hoverlta.drawing.layout.strut_end`, the
    same as in the three views); a hub inside the hull has none.
    """
    if rotor.strut_end is None:
        return None
    return np.array([np.asarray(rotor.strut_end, dtype=float), np.asarray(rotor.center, float)])


def _fin_points(layout: VehicleLayout, fin) -> NDArray:
    """A trapezoidal fin as a closed polygon of body points (5, 3) [m]."""
    h = layout.hull
    dy, dz = fin.direction
    root, tip = fin.root_radius, fin.root_radius + fin.span
    pts = [
        (fin.root_x + 0.5 * fin.root_chord, root),
        (fin.root_x + 0.5 * fin.tip_chord, tip),
        (fin.root_x - 0.5 * fin.tip_chord, tip),
        (fin.root_x - 0.5 * fin.root_chord, root),
        (fin.root_x + 0.5 * fin.root_chord, root),
    ]
    return np.array([[x, h.axis_y + dy * s, h.axis_z + dz * s] for x, s in pts])


def hidden(layout: VehicleLayout, rotor, view: str) -> bool:
    """Whether the hull hides a rotor's hub in ``view`` (hub inside the silhouette, behind).

    Parameters
    ----------
    layout : VehicleLayout
    rotor : RotorDisk
        One of ``layout.rotors``.
    view : {"side", "front", "top"}
        The viewer is on the right side (+y), ahead of the nose, or above.

    Returns
    -------
    bool
    """
    h = layout.hull
    x, y, z = (float(c) for c in rotor.center)
    if view == "front":  # the viewer is ahead of the nose: behind = aft of the largest section
        i = int(np.argmax(h.radius))
        return x < float(h.x[i]) and math.hypot(y - h.axis_y, z - h.axis_z) < float(h.radius[i])
    if view == "side":  # the viewer is on the right side (+y)
        return y < h.axis_y and abs(z - h.axis_z) < h.radius_at(x)
    return z > h.axis_z and abs(y - h.axis_y) < h.radius_at(x)  # top: the viewer is above


def pieces(layout: VehicleLayout, view: str) -> list[tuple[str, NDArray]]:
    """Everything drawn of the vehicle in a view: (kind, body points).

    Parameters
    ----------
    layout : VehicleLayout
    view : {"side", "front", "top"}

    Returns
    -------
    list of (str, numpy.ndarray)
        Kinds: hull, axis (not in the front view), fin, strut, rotor, and
        hidden-rotor for a rotor behind the hull in this view; points
        shape (n, 3) in body axes from the CG [m]. The side and top hull
        outline starts at the nose station (point 0) and reaches the tail
        station at point ``len(hull.x) - 1``.
    """
    out: list[tuple[str, NDArray]] = [("hull", _hull_points(layout, view))]
    if view != "front":
        out.append(("axis", _hull_axis(layout, view)))
    out += [("fin", _fin_points(layout, f)) for f in layout.fins]
    for rotor in layout.rotors:
        strut = _strut_points(layout, rotor)
        if strut is not None:
            out.append(("strut", strut))
        kind = "hidden-rotor" if hidden(layout, rotor, view) else "rotor"
        out.append((kind, _rotor_points(rotor, view)))
    return out


def tracked(layout: VehicleLayout, view: str) -> NDArray:
    """Body points whose paths the overlay shows: hull extremes in the view, rotor hubs.

    Parameters
    ----------
    layout : VehicleLayout
    view : {"side", "front", "top"}

    Returns
    -------
    numpy.ndarray, shape (m, 3)
        The hull outline's extreme points in the view (leftmost, rightmost,
        lowest, highest; in outline order), then every rotor hub; body axes [m].
    """
    hull = _hull_points(layout, view)
    h, v = project(hull, view, 1.0)
    idx = {int(np.argmin(h)), int(np.argmax(h)), int(np.argmin(v)), int(np.argmax(v))}
    pts = [hull[i] for i in sorted(idx)]
    pts += [np.asarray(r.center, dtype=float) for r in layout.rotors]
    return np.array(pts)


def _pose(shape: ModeShape, times: NDArray) -> tuple[NDArray, NDArray]:
    """Displacement (n, 3) [m] and attitude (n, 3) [rad] at any times, from the phasors."""
    lam = complex(shape.eigenvalue)
    rate = lam if shape.decayed else complex(0.0, lam.imag)
    series = np.real(shape.motion.phasor[None, :] * np.exp(rate * np.asarray(times))[:, None])
    return series[:, :3], series[:, 3:]


def moved_at(shape: ModeShape, points: NDArray, times: NDArray) -> NDArray:
    """Body points carried by the mode's motion to each of ``times``.

    Parameters
    ----------
    shape : ModeShape
        Its phasors (with the decay if ``shape.decayed``) and pivot.
    points : array_like, shape (m, 3)
        Body axes from the CG [m].
    times : array_like, shape (n,)
        Times from the start of the period [s].

    Returns
    -------
    numpy.ndarray, shape (n, m, 3)
        Earth points [m].
    """
    disp, att = _pose(shape, times)
    return np.stack(
        [move_points(points, shape.pivot, d, a) for d, a in zip(disp, att, strict=True)]
    )


def limits(shape: ModeShape, factor: float) -> tuple[tuple[float, float], tuple[float, float]]:
    """Common plot limits of a mode's panels.

    Parameters
    ----------
    shape : ModeShape
    factor : float
        Display length per metre [display unit/m].

    Returns
    -------
    (h0, h1), (v0, v1) : tuple of float
        Horizontal and vertical limits covering the trim and displaced
        vehicle, the tracked paths and the instant center, padded by 3.5 %
        of the larger span [display unit].
    """
    pts = [p for _, p in pieces(shape.layout, shape.view)]
    allp = np.vstack(pts)
    t = np.linspace(0.0, shape.period, PATH_SAMPLES)
    clouds = [allp, moved_at(shape, allp, np.asarray(shape.times)).reshape(-1, 3),
              moved_at(shape, tracked(shape.layout, shape.view), t).reshape(-1, 3)]  # fmt: skip
    if shape.instant_center is not None:
        clouds.append(shape.instant_center[None, :])
    h, v = project(np.vstack(clouds), shape.view, factor)
    span = max(float(h.max() - h.min()), float(v.max() - v.min()), 1e-9)
    pad_h = pad_v = 0.035 * span
    return (float(h.min()) - pad_h, float(h.max()) + pad_h), (
        float(v.min()) - pad_v,
        float(v.max()) + pad_v,
    )
