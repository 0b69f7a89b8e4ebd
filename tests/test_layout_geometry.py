"""Layout geometry for the drawings: left/right rotor pairs and the strut ends on the hull."""

from __future__ import annotations

import json
import re
from dataclasses import replace

import numpy as np
import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.drawing.hull_outline import strut_end
from hoverlta.drawing.layout import VehicleLayout, vehicle_layout
from hoverlta.model.loader import bundled_text, load_vehicle, read_vehicle_text
from hoverlta.plotting.vehicle.dimensions import lateral_spacings
from published import FT

CONFIGS = ("birotor", "trirotor", "quadrotor")
PAIRS = {
    "birotor": [("left", "right")],
    "trirotor": [("front_left", "front_right")],
    "quadrotor": [("front_left", "front_right"), ("rear_left", "rear_right")],
}
SPACING_FT = {"birotor": 88.0, "trirotor": 70.0, "quadrotor": 85.0}  # the paper's Fig. 1
PROFILE = "[[0, 0], [0.05, 0.45], [0.2, 0.85], [0.4, 1.0], [0.7, 0.8], [0.95, 0.2], [1, 0]]"


@pytest.fixture(scope="module")
def layouts() -> dict[str, VehicleLayout]:
    out = {n: vehicle_layout(analyze(load_vehicle(n))) for n in CONFIGS}
    custom = f'shape = "custom"\nprofile = {PROFILE}'
    text = re.sub(r'^shape = "spheroid".*$', custom, bundled_text("quadrotor"), flags=re.M)
    out["custom"] = vehicle_layout(analyze(read_vehicle_text(text, "custom.toml")))
    assert out["custom"].hull.description == "the file's profile"
    return out


def _axis_distance(layout: VehicleLayout, p: np.ndarray) -> float:
    return float(np.hypot(p[1] - layout.hull.axis_y, p[2] - layout.hull.axis_z))


def _nearest_on_meridian(layout: VehicleLayout, x: float, rho: float) -> tuple[float, float]:
    """Brute force: the nearest of many points on the hull's meridian polyline to (x, rho)."""
    h = layout.hull
    t = np.linspace(0.0, 1.0, 2001)[:, None]
    ends = zip(h.x[:-1], h.x[1:], h.radius[:-1], h.radius[1:], strict=True)
    seg = [np.array([x0, r0]) + t * np.array([x1 - x0, r1 - r0]) for x0, x1, r0, r1 in ends]
    pts = np.concatenate(seg)
    i = int(np.argmin(np.hypot(pts[:, 0] - x, pts[:, 1] - rho)))
    return float(pts[i, 0]), float(pts[i, 1])


@pytest.mark.parametrize("name", CONFIGS)
def test_bundled_pairs_and_spacings(layouts, name) -> None:
    lay = layouts[name]
    pairs = lay.lateral_pairs()
    assert [(a, b) for a, b, _ in pairs] == PAIRS[name]
    for left, right, spacing in pairs:
        by_name = {r.name: r for r in lay.rotors}
        assert by_name[left].center[1] < 0 < by_name[right].center[1]
        assert spacing / FT == pytest.approx(SPACING_FT[name], abs=1e-9)
    assert lateral_spacings(lay) == list(pairs)  # the plotting name still answers
    paired = {n for a, b, _ in pairs for n in (a, b)}
    assert all(abs(r.center[1]) < 1e-9 for r in lay.rotors if r.name not in paired)


def test_unmatched_stations_are_not_paired(layouts) -> None:
    lay = layouts["quadrotor"]
    rotors = list(lay.rotors)
    i = next(i for i, r in enumerate(rotors) if r.name == "rear_right")
    r = rotors[i]
    rotors[i] = replace(r, center=r.center + [3.0 * r.radius, 0.0, 0.0])
    moved = replace(lay, rotors=tuple(rotors))
    assert [(a, b) for a, b, _ in moved.lateral_pairs()] == [("front_left", "front_right")]


@pytest.mark.parametrize("name", [*CONFIGS, "custom"])
def test_strut_ends_lie_on_the_hull_surface(layouts, name) -> None:
    lay = layouts[name]
    h = lay.hull
    for r in lay.rotors:
        end = r.strut_end
        assert end is not None and end.shape == (3,), r.name
        assert _axis_distance(lay, end) == pytest.approx(h.radius_at(end[0]), abs=1e-9)
        assert h.x[-1] <= end[0] <= h.x[0]
        assert _axis_distance(lay, r.center) > _axis_distance(lay, end)  # hub outside the hull
        if h.x[-1] < r.center[0] < h.x[0] and h.radius_at(r.center[0]) > 0.3 * h.radius.max():
            # in the hub's cross-section, on the ray from the hull axis through the hub
            assert end[0] == pytest.approx(r.center[0], abs=1e-12)
            axis = np.array([r.center[0], h.axis_y, h.axis_z])
            d_end, d_hub = end - axis, r.center - axis
            cross = np.cross(d_end, d_hub)
            assert np.linalg.norm(cross) == pytest.approx(0.0, abs=1e-9)
            assert np.dot(d_end, d_hub) > 0


def test_trirotor_tail_rotor_strut_goes_to_the_tail(layouts) -> None:
    lay = layouts["trirotor"]
    h = lay.hull
    tail = next(r for r in lay.rotors if r.name == "tail")
    assert tail.center[0] / FT == pytest.approx(-195.5)
    assert h.x[-1] / FT == pytest.approx(-162.0)  # the hub is beyond the hull's tail
    np.testing.assert_allclose(tail.strut_end, [h.x[-1], h.axis_y, h.axis_z], atol=1e-9)
    x, rho = _nearest_on_meridian(lay, tail.center[0], _axis_distance(lay, tail.center))
    assert tail.strut_end[0] == pytest.approx(x, abs=1e-6)
    assert _axis_distance(lay, tail.strut_end) == pytest.approx(rho, abs=1e-6)


@pytest.mark.parametrize(("dx", "rho_frac"), [(-0.02, 1.2), (-0.01, 0.5), (0.03, 0.5), (0.0, 0.1)])
def test_hubs_near_the_ends_go_to_the_nearest_hull_point(layouts, dx, rho_frac) -> None:
    lay = layouts["birotor"]
    h = lay.hull
    length, rmax = float(np.ptp(h.x)), float(h.radius.max())
    for x_end, sign in ((h.x[-1], -1.0), (h.x[0], 1.0)):  # beyond the tail, and the nose
        x = x_end + sign * dx * length
        hub = np.array([x, h.axis_y + 0.6 * rho_frac * rmax, h.axis_z + 0.8 * rho_frac * rmax])
        end = strut_end(h, hub)
        xn, rn = _nearest_on_meridian(lay, x, _axis_distance(lay, hub))
        assert end[0] == pytest.approx(xn, abs=1e-3)
        assert _axis_distance(lay, end) == pytest.approx(rn, abs=1e-3)
        assert _axis_distance(lay, end) == pytest.approx(h.radius_at(end[0]), abs=1e-9)


def test_hub_inside_the_hull_has_no_strut(layouts) -> None:
    h = layouts["birotor"].hull
    assert strut_end(h, np.array([0.0, h.axis_y + 1.0, h.axis_z])) is None


def test_to_dict_has_the_strut_ends_and_pairs(layouts) -> None:
    lay = layouts["quadrotor"]
    d = json.loads(json.dumps(lay.to_dict()))
    for r, dr in zip(lay.rotors, d["rotors"], strict=True):
        np.testing.assert_allclose(dr["strut_end"], r.strut_end)
    assert [(p["left"], p["right"]) for p in d["lateral_pairs"]] == PAIRS["quadrotor"]
    assert [p["spacing"] / FT for p in d["lateral_pairs"]] == pytest.approx([85.0, 85.0])
