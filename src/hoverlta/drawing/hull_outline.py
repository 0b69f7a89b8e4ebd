"""The outline of a hull of revolution for drawings, and where struts meet it.

One reason: the hull's meridian (a prolate spheroid of the file's length and
diameter, or the file's piecewise-linear ``profile``) placed with its volume
centroid at the CB, its volume (exact for a piecewise-linear radius,
docs/drawings.md section 3) and the point of its surface a schematic strut
from a rotor hub meets. Body axes from the CG, x forward, z down [m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.hull_panel import polyline_volume_centroid
from hoverlta.model.vehicle import Vehicle

__all__ = ["HullOutline", "hull_outline", "strut_end"]

_STATIONS = 161
_THICK = 0.3  # a strut stays in the hub's cross-section where r >= _THICK * max. radius


@dataclass(frozen=True)
class HullOutline:
    """Hull of revolution about an axis parallel to x through the CB.

    Attributes
    ----------
    x : numpy.ndarray, shape (n,)
        Body x of the stations, nose first [m].
    radius : numpy.ndarray, shape (n,)
        Hull radius at each station [m].
    axis_y, axis_z : float
        Body y and z of the hull axis [m] (the CB's).
    description : str
        How the outline was obtained (spheroid, the file's profile, or a
        spheroid standing in for a custom hull without profile).
    profile_volume : float
        Volume of the drawn body of revolution [m^3] (compare with the file's).
    """

    x: NDArray[np.float64]
    radius: NDArray[np.float64]
    axis_y: float
    axis_z: float
    description: str
    profile_volume: float

    def radius_at(self, x: float) -> float:
        """Hull radius at body x [m] (0 outside the hull)."""
        return float(np.interp(x, self.x[::-1], self.radius[::-1], left=0.0, right=0.0))


def strut_end(hull: HullOutline, hub: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """Where a schematic strut from a rotor hub meets the hull surface.

    Where the hull is thick at the hub's station (radius at least 30 % of
    its maximum) the strut lies in the hub's cross-section, pointing at the
    hull axis; otherwise (a hub near or beyond the hull's ends) it goes to
    the nearest point of the hull's meridian, in the hub's meridian plane.

    Parameters
    ----------
    hull : HullOutline
    hub : numpy.ndarray, shape (3,)
        Hub position from the CG [m].

    Returns
    -------
    numpy.ndarray, shape (3,), or None
        The point on the hull surface from the CG [m]; None when the hub is
        inside the hull's outline.
    """
    h, c = hull, hub
    off = np.array([c[1] - h.axis_y, c[2] - h.axis_z])
    rho = float(np.hypot(*off))
    unit = off / rho if rho > 1e-9 else np.array([0.0, 1.0])
    r_here = h.radius_at(float(c[0]))
    if r_here >= _THICK * float(h.radius.max()):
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


def hull_outline(vehicle: Vehicle) -> HullOutline:
    """The hull's outline for drawing, volume centroid at the CB.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    HullOutline
    """
    h = vehicle.hull
    length, radius = h.length, 0.5 * h.max_diameter
    x_cb, z_cb = float(vehicle.r_B[0]), float(vehicle.r_B[2])
    if h.profile is not None:
        s = np.array([p[0] for p in h.profile])  # from the nose, / L
        rr = np.array([p[1] for p in h.profile]) * radius
        dist = s * length
        vol, centroid = polyline_volume_centroid(dist, rr)
        x = x_cb + centroid - dist  # nose first, centroid at the CB
        return HullOutline(x, rr, 0.0, z_cb, "the file's profile", vol)
    s = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, _STATIONS)))  # denser at the ends
    xr = length * (0.5 - s)
    rr = radius * np.sqrt(np.clip(1.0 - (2.0 * xr / length) ** 2, 0.0, None))
    vol = 4.0 / 3.0 * np.pi * radius**2 * 0.5 * length
    desc = "prolate spheroid" if h.shape == "spheroid" else (
        "custom hull without profile: drawn as a spheroid of its length and diameter")  # fmt: skip
    return HullOutline(x_cb + xr, rr, 0.0, z_cb, desc, float(vol))
