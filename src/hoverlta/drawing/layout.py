"""The geometry of a vehicle for its drawings: hull, fins, rotors and centers.

One reason: everything a three-view drawing shows, in body axes from the CG
(x forward, y right, z down) [m], computed from the vehicle file and its hover
analysis (docs/drawings.md). The hull's axis passes through the CB and the
hull is placed with its volume centroid at the CB (a spheroid: its middle).
Fins are trapezoids with their mid-chord line unswept, the root chord centred
on the tail's added-mass centre ``l_T`` aft of the CB on the hull surface.
Each rotor hub gets a schematic strut end on the hull surface, and rotors at
the same x station on opposite sides are paired for their lateral spacing.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.analysis.mass import spring_cause
from hoverlta.drawing.hull_outline import HullOutline, hull_outline, strut_end
from hoverlta.model.display import to_display
from hoverlta.model.vehicle import Vehicle

__all__ = [
    "CenterPoint",
    "FinShape",
    "RotorDisk",
    "VehicleLayout",
    "vehicle_layout",
]

IC_MAX_IMAGINARY_RATIO = 1.0
"""An instant center is drawn only while ``|Im/Re|`` of ``u_DC/q`` (``v_DC/p``) is at
most this: the DC's translation within 45 deg of the rotation's phase. Damping
makes the ratio about ``-2 zeta`` (docs/modes.md), so this keeps every mode with
``zeta`` up to about 0.45; beyond, the motion is no rotation about a point."""

IC_REACH = 3.0
"""... and only within this many hull lengths of its dynamic center [-]."""
_SAME_X = 0.05  # a left/right pair: hubs' x within _SAME_X * the larger rotor radius


@dataclass(frozen=True)
class FinShape:
    """One trapezoidal fin; ``direction`` is its outward unit vector in the y-z plane.

    Attributes
    ----------
    root_x : float
        Body x of the root mid-chord [m].
    root_chord, tip_chord, span : float
        Planform [m].
    root_radius : float
        Distance of the root from the hull axis [m].
    direction : tuple of float
        ``(dy, dz)``, e.g. ``(0, -1)`` for the upper vertical fin.
    """

    root_x: float
    root_chord: float
    tip_chord: float
    span: float
    root_radius: float
    direction: tuple[float, float]


@dataclass(frozen=True)
class RotorDisk:
    """A rotor disk in hover (disk plane parallel to the body x-y plane).

    Attributes
    ----------
    name : str
    center : numpy.ndarray, shape (3,)
        Hub position from the CG [m].
    radius : float
        Rotor radius [m].
    spin : int
        +1 counter-clockwise seen from above, -1 clockwise.
    strut_end : numpy.ndarray, shape (3,), or None
        Where the schematic strut from the hub meets the hull surface, from
        the CG [m] (see :func:`strut_end`); None for a hub inside the hull's
        outline (no strut).
    """

    name: str
    center: NDArray[np.float64]
    radius: float
    spin: int
    strut_end: NDArray[np.float64] | None = None


@dataclass(frozen=True)
class CenterPoint:
    """A named point of the drawing.

    Attributes
    ----------
    key : str
        ``"CG"``, ``"CB"``, ``"DC_longitudinal"``, ``"DC_lateral"``,
        ``"IC_longitudinal"``, ``"IC_lateral"`` or ``"tail"``.
    label : str
        Short label drawn beside the point.
    description : str
        What the point is.
    position : numpy.ndarray, shape (3,)
        Body axes from the CG [m].
    """

    key: str
    label: str
    description: str
    position: NDArray[np.float64]


@dataclass(frozen=True)
class VehicleLayout:
    """What the drawings of one vehicle show (SI, body axes from the CG).

    Attributes
    ----------
    vehicle : Vehicle
    hull : HullOutline
    fins : tuple of FinShape
        Empty when the file gives the tail's added mass without fin geometry.
    rotors : tuple of RotorDisk
    points : tuple of CenterPoint
    notes : tuple of str
        The vehicle file's notes and the layout's own remarks.
    """

    vehicle: Vehicle
    hull: HullOutline
    fins: tuple[FinShape, ...]
    rotors: tuple[RotorDisk, ...]
    points: tuple[CenterPoint, ...]
    notes: tuple[str, ...]

    def point(self, key: str) -> CenterPoint | None:
        """The point named ``key``, or None when the vehicle has none (e.g. no IC)."""
        return next((p for p in self.points if p.key == key), None)

    def lateral_pairs(self) -> tuple[tuple[str, str, float], ...]:
        """The left/right rotor pairs at the same x station and their lateral spacing.

        A rotor on the left (y < 0) is paired with the unpaired rotor on the
        right (y > 0) whose hub x is within 5 % of the larger rotor radius
        and whose y mirrors its own most closely; rotors on the centreline
        are never paired.

        Returns
        -------
        tuple of (str, str, float)
            Left rotor's name, right rotor's name and their y distance [m],
            in the order of the left rotors.
        """
        return tuple(
            (a.name, b.name, float(b.center[1] - a.center[1]))
            for a, b in _paired_disks(self.rotors)
        )

    def to_dict(self) -> dict:
        """JSON-ready geometry (SI, body axes from the CG)."""
        h = self.hull
        return {
            "vehicle": self.vehicle.name,
            "frame": "body axes from the CG, x fwd, y right, z down [m]",
            "hull": {
                "description": h.description,
                "axis": [0.0, h.axis_y, h.axis_z],
                "nose_x": float(h.x[0]),
                "tail_x": float(h.x[-1]),
                "max_radius": float(h.radius.max()),
                "profile_volume": h.profile_volume,
            },
            "fins": [
                {
                    "root_x": f.root_x,
                    "root_chord": f.root_chord,
                    "tip_chord": f.tip_chord,
                    "span": f.span,
                    "root_radius": f.root_radius,
                    "direction": list(f.direction),
                }
                for f in self.fins
            ],
            "rotors": [
                {
                    "name": r.name,
                    "center": r.center.tolist(),
                    "radius": r.radius,
                    "spin": "ccw" if r.spin > 0 else "cw",
                    "strut_end": None if r.strut_end is None else r.strut_end.tolist(),
                }
                for r in self.rotors
            ],  # fmt: skip
            "lateral_pairs": [
                {"left": a, "right": b, "spacing": d} for a, b, d in self.lateral_pairs()
            ],
            "points": {p.key: p.position.tolist() for p in self.points},
            "notes": list(self.notes),
        }


def _paired_disks(rotors: tuple[RotorDisk, ...]) -> list[tuple[RotorDisk, RotorDisk]]:
    """Left/right rotor pairs: the same x station, opposite sides."""
    pairs, used = [], set()
    for i, a in enumerate(rotors):
        if i in used or a.center[1] >= 0:
            continue
        best = None
        for j, b in enumerate(rotors):
            if j in used or j == i or b.center[1] <= 0:
                continue
            if abs(a.center[0] - b.center[0]) <= _SAME_X * max(a.radius, b.radius):
                if best is None or abs(b.center[1] + a.center[1]) < abs(
                    rotors[best].center[1] + a.center[1]
                ):
                    best = j
        if best is not None:
            used |= {i, best}
            pairs.append((a, rotors[best]))
    return pairs


_FIN_DIRECTIONS = {
    "vertical": ((0.0, -1.0), (0.0, 1.0)),  # up, down
    "horizontal": ((1.0, 0.0), (-1.0, 0.0)),  # right, left
}


def _fins(vehicle: Vehicle, hull: HullOutline) -> tuple[tuple[FinShape, ...], list[str]]:
    f = vehicle.tail.fins
    if f is None:
        return (), ["No fin geometry in the file (tail added mass given): the tail is drawn as "
                    "its added-mass centre only."]  # fmt: skip
    x_t = float(vehicle.r_T[0])
    r0 = hull.radius_at(x_t)
    out, notes = [], []
    for kind, count in (("vertical", f.vertical), ("horizontal", f.horizontal)):
        dirs = _FIN_DIRECTIONS[kind]
        if count > len(dirs):
            notes.append(f"{count} {kind} fins: only {len(dirs)} are drawn.")
        for d in dirs[: min(count, len(dirs))]:
            out.append(FinShape(x_t, f.root_chord, f.tip_chord, f.span, r0, d))
    notes.append("Fins drawn with an unswept mid-chord line centred on the tail arm l_T.")
    return tuple(out), notes


def _length(x: float, v: Vehicle) -> str:
    value, unit = to_display(x, "length", v.display_units)
    return f"{value:.3g} {unit}"


def _center_points(analysis: HoverAnalysis) -> tuple[tuple[CenterPoint, ...], list[str]]:
    v = analysis.vehicle
    dc = analysis.batch.props
    lon = np.asarray(dc.longitudinal_position[0], dtype=float)
    lat = np.asarray(dc.lateral_position[0], dtype=float)
    pts = [
        CenterPoint("CG", "CG", "center of gravity (origin)", np.zeros(3)),
        CenterPoint("CB", "CB", "center of buoyancy", np.asarray(v.r_B, dtype=float)),
        CenterPoint("DC_longitudinal", "DC lon", "dynamic center, longitudinal", lon),
        CenterPoint("DC_lateral", "DC lat", "dynamic center, lateral-directional", lat),
    ]
    notes = []
    pivots = analysis.oscillation_pivots()
    props = analysis.batch.props
    springs = {"pitch": float(props.pitch_stiffness[0]), "roll": float(props.roll_stiffness[0])}
    for axis, base, what in (("longitudinal", lon, "pitch"), ("lateral", lat, "roll")):
        if pivots[axis] is None:
            cause = spring_cause(what, springs[what], v)
            notes.append(f"{what.capitalize()} instant center undefined: no oscillatory {axis} "
                         f"mode{'' if cause is None else f' ({cause})'}.")  # fmt: skip
            continue
        mode, ic = pivots[axis]
        h, ratio = float(ic.height), float(ic.imaginary_ratio)
        reach = IC_REACH * analysis.vehicle.hull.length
        if not (np.isfinite(h) and abs(ratio) <= IC_MAX_IMAGINARY_RATIO and abs(h) <= reach):
            notes.append(
                f"The {mode.name} (zeta = {mode.damping_ratio:.2f}) has no well-defined pivot: "
                f"the DC's translation is {abs(np.degrees(np.arctan(ratio))):.0f} deg out of "
                f"phase with the rotation (Re(u/q) would put it {_length(abs(h), v)} "
                f"{'above' if h > 0 else 'below'} the DC); its instant center is not drawn."
            )
            continue
        pos = base + np.array([0.0, 0.0, -h])
        pts.append(CenterPoint(f"IC_{axis}", f"IC {axis[:3]}",
                               f"instant center, {axis} oscillation", pos))  # fmt: skip
    pts.append(CenterPoint("tail", "tail l_T", "tail added-mass centre (l_T aft of the CB)",
                           np.asarray(v.r_T, dtype=float)))  # fmt: skip
    return tuple(pts), notes


def vehicle_layout(analysis: HoverAnalysis) -> VehicleLayout:
    """The drawing geometry of an analysed vehicle.

    Parameters
    ----------
    analysis : HoverAnalysis
        Its dynamic centers (loaded vehicle, the analysis' convention) and
        the instant centers of its oscillatory modes (from the eigenvectors of
        the paper's models, Eqs. 8-9) are drawn.

    Returns
    -------
    VehicleLayout
    """
    v = analysis.vehicle
    hull = hull_outline(v)
    fins, fin_notes = _fins(v, hull)
    hubs = [np.array([r.x, r.y, r.z], dtype=float) for r in v.rotors]
    rotors = tuple(
        RotorDisk(r.name, c, 0.5 * r.diameter, int(r.spin), strut_end(hull, c))
        for r, c in zip(v.rotors, hubs, strict=True)
    )
    points, point_notes = _center_points(analysis)
    notes = list(v.notes) + fin_notes + point_notes
    if abs(hull.profile_volume - v.hull.volume) > 0.05 * v.hull.volume:
        drawn, unit = to_display(hull.profile_volume, "volume", v.display_units)
        given = to_display(v.hull.volume, "volume", v.display_units)[0]
        notes.append(f"The drawn hull's volume ({drawn:.4g} {unit}) differs from the "
                     f"file's ({given:.4g} {unit}) by more than 5 %.")  # fmt: skip
    return VehicleLayout(v, hull, fins, rotors, points, tuple(notes))
