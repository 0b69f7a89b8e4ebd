"""Drawing geometry: hull outline, custom profiles, fins, rotor disks and centers."""

import math
import re

import numpy as np
import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.core.hull_panel import polyline_volume_centroid as _piecewise_volume
from hoverlta.drawing.hull_outline import hull_outline
from hoverlta.drawing.layout import vehicle_layout
from hoverlta.model.errors import VehicleError
from hoverlta.model.loader import bundled_text, load_vehicle, read_vehicle_text
from published import FT

QUAD = bundled_text("quadrotor")
PROFILE = "[[0, 0], [0.05, 0.45], [0.2, 0.85], [0.4, 1.0], [0.7, 0.8], [0.95, 0.2], [1, 0]]"


def _custom(text: str = QUAD, profile: str = PROFILE) -> str:
    t = re.sub(r'^shape = "spheroid".*$', f'shape = "custom"\nprofile = {profile}', text,
               flags=re.M)  # fmt: skip
    assert "profile" in t
    return t


def test_spheroid_outline_volume_and_centroid_at_the_cb():
    v = load_vehicle("birotor")
    h = hull_outline(v)
    vol, cx = _piecewise_volume(h.x[::-1], h.radius[::-1])
    exact = 4.0 / 3.0 * math.pi * (0.5 * v.hull.max_diameter) ** 2 * 0.5 * v.hull.length
    assert vol == pytest.approx(exact, rel=2e-4)  # chords under the arc: slightly less
    assert vol < exact
    assert cx == pytest.approx(v.r_B[0], abs=1e-9)
    assert h.x[0] - h.x[-1] == pytest.approx(v.hull.length)
    assert h.radius.max() == pytest.approx(0.5 * v.hull.max_diameter)
    assert h.axis_z == pytest.approx(-24.0 * FT)
    assert h.radius_at(h.x[0] + 1.0) == 0.0


def test_piecewise_volume_against_dense_quadrature():
    rng = np.random.default_rng(3)
    x = np.sort(rng.uniform(0.0, 10.0, 9))
    r = rng.uniform(0.0, 2.0, 9)
    xs = np.linspace(x[0], x[-1], 400_001)
    rs = np.interp(xs, x, r)
    vol_q = math.pi * np.trapezoid(rs**2, xs)
    cx_q = np.trapezoid(xs * rs**2, xs) / np.trapezoid(rs**2, xs)
    vol, cx = _piecewise_volume(x, r)
    assert vol == pytest.approx(vol_q, rel=1e-8)
    assert cx == pytest.approx(cx_q, rel=1e-8)


def test_custom_profile_placed_with_its_centroid_at_the_cb():
    v = read_vehicle_text(_custom(), "custom.toml")
    h = hull_outline(v)
    assert h.description == "the file's profile"
    vol, cx = _piecewise_volume(h.x[::-1], h.radius[::-1])
    assert cx == pytest.approx(v.r_B[0], abs=1e-9)
    assert vol == pytest.approx(h.profile_volume)
    # the profile's fullest part is ahead of its middle: the nose is nearer the CB
    assert 0.0 < h.x[0] - v.r_B[0] < v.r_B[0] - h.x[-1]
    assert h.x[0] - h.x[-1] == pytest.approx(v.hull.length)


@pytest.mark.parametrize(
    "profile, words",
    [
        ("[[0, 0], [1, 0]]", "at least 3"),
        ("[[0, 0], [0.5, 1.0], [0.4, 0.5], [1, 0]]", "increase strictly"),
        ("[[0.1, 0], [0.5, 1.0], [1, 0]]", "from 0 (nose) to 1"),
        ("[[0, 0], [0.5, 0.9], [1, 0]]", "largest value 1"),
        ("[[0, 0], [0.5, 1.0], [1, -0.1]]", "largest value 1"),
    ],
)
def test_bad_profiles_are_refused_with_the_field_path(profile, words):
    with pytest.raises(VehicleError) as info:
        read_vehicle_text(_custom(profile=profile), "bad.toml")
    assert "hull" in info.value.message
    assert words in info.value.message


def test_profile_needs_a_custom_hull():
    text = QUAD.replace('shape = "spheroid"', f'shape = "spheroid"\nprofile = {PROFILE}')
    with pytest.raises(VehicleError) as info:
        read_vehicle_text(text, "bad.toml")
    assert "only used with shape = 'custom'" in info.value.message


def test_volume_mismatch_of_the_profile_is_noted():
    # a slender profile has far less volume than the file's hull volume
    slim = "[[0, 0], [0.1, 0.3], [0.5, 1.0], [0.9, 0.3], [1, 0]]"
    v = read_vehicle_text(_custom(profile=slim), "slim.toml")
    lay = vehicle_layout(analyze(v))
    assert any("differs from the file's" in n for n in lay.notes)
    lay_ok = vehicle_layout(analyze(load_vehicle("quadrotor")))
    assert not any("differs from the file's" in n for n in lay_ok.notes)


@pytest.mark.parametrize("name", ["birotor", "trirotor", "quadrotor"])
def test_points_are_the_analysis_centers(name):
    a = analyze(load_vehicle(name))
    lay = vehicle_layout(a)
    d = a.to_dict()
    np.testing.assert_allclose(lay.point("DC_longitudinal").position,
                               d["dynamic_center"]["longitudinal"], atol=1e-12)  # fmt: skip
    np.testing.assert_allclose(lay.point("DC_lateral").position,
                               d["dynamic_center"]["lateral"], atol=1e-12)  # fmt: skip
    ic = d["instant_center"]["from_eigenvectors"]
    np.testing.assert_allclose(lay.point("IC_longitudinal").position, ic["longitudinal"],
                               atol=1e-12)  # fmt: skip
    np.testing.assert_allclose(lay.point("IC_lateral").position, ic["lateral"], atol=1e-12)
    np.testing.assert_allclose(lay.point("CB").position, [0.0, 0.0, -24.0 * FT], atol=1e-12)
    np.testing.assert_allclose(lay.point("tail").position, [-136.0 * FT, 0.0, -24.0 * FT],
                               atol=1e-9)  # fmt: skip
    assert any("inferred" in n for n in lay.notes)
    assert any("No fin geometry" in n for n in lay.notes)
    assert [r.name for r in lay.rotors] == list(a.vehicle.rotor_names)
    for disk, rotor in zip(lay.rotors, a.vehicle.rotors, strict=True):
        assert disk.radius == pytest.approx(0.5 * rotor.diameter)
        assert disk.spin == rotor.spin
        np.testing.assert_allclose(disk.center, [rotor.x, rotor.y, rotor.z])


def test_bundled_lateral_spacings_are_the_papers():
    for name, spacing_ft in (("birotor", 88.0), ("trirotor", 70.0), ("quadrotor", 85.0)):
        lay = vehicle_layout(analyze(load_vehicle(name)))
        ys = sorted(r.center[1] for r in lay.rotors if abs(r.center[1]) > 0)
        assert (ys[-1] - ys[0]) / FT == pytest.approx(spacing_ft, abs=1e-9)


def test_fins_sit_on_the_hull_at_the_tail_arm():
    text = _custom().replace(
        'added_inertia_axes = ["roll"]     # must act in roll to reproduce Table 2 (model notes)',
        'added_inertia_axes = ["roll"]\n\n[tail.fins]\nroot_chord = "40 ft"\n'
        'tip_chord = "20 ft"\nspan = "25 ft"',
    )
    v = read_vehicle_text(text, "fins.toml")
    lay = vehicle_layout(analyze(v))
    assert len(lay.fins) == 4
    h = lay.hull
    for f in lay.fins:
        assert f.root_x == pytest.approx(v.r_T[0])
        assert f.root_radius == pytest.approx(h.radius_at(v.r_T[0]))
        assert f.root_radius > 0
        assert math.hypot(*f.direction) == pytest.approx(1.0)
    assert {f.direction for f in lay.fins} == {(0.0, -1.0), (0.0, 1.0), (1.0, 0.0), (-1.0, 0.0)}
    assert not any("No fin geometry" in n for n in lay.notes)
    d = lay.to_dict()
    assert len(d["fins"]) == 4 and d["hull"]["description"] == "the file's profile"


def test_a_heavily_damped_mode_has_no_pivot_drawn():
    """Z_B = 0.5 ft: pitch zeta = 0.84, the DC's translation far out of phase with the
    rotation; Re(u/q) would put the 'IC' 1290 ft below the DC, so none is drawn."""
    text = re.sub(r'^Z_B = "24.0 ft"', 'Z_B = "0.5 ft"', bundled_text("trirotor"), flags=re.M)
    a = analyze(read_vehicle_text(text, "weak.toml"))
    lay = vehicle_layout(a)
    assert lay.point("IC_longitudinal") is None
    assert lay.point("IC_lateral") is not None  # the roll-sway mode still pivots (zeta 0.25)
    note = next(n for n in lay.notes if "no well-defined pivot" in n)
    assert "pitch oscillation" in note and "ft below the DC" in note
    # the bundled vehicles keep both (zeta <= 0.12)
    for name in ("birotor", "trirotor", "quadrotor"):
        lay = vehicle_layout(analyze(load_vehicle(name)))
        assert lay.point("IC_longitudinal") is not None and lay.point("IC_lateral") is not None
