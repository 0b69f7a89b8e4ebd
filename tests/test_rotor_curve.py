"""Fig. 3 data (hoverlta.analysis.rotor_curve) and its figure (hoverlta.plotting.rotor).

Reference numbers: docs/rotor.md section 8 (Appendix rotor, sigma 0.089, a 5.73);
the paper's text: "the control derivatives decrease by about a factor of 2 as the
thrust is reduced from the full payload value to zero thrust" (6.5 deg twist).
"""

import json

import numpy as np
import pytest
from matplotlib.image import imread

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.rotor_curve import (
    CurveTrimError,
    rotor_curve,
    rotor_curve_for_vehicle,
    thrust_coefficient_grid,
)
from hoverlta.analysis.rotor_report import rotor_report
from hoverlta.core.rotor import (
    annular_rotor,
    collective_for_thrust_coefficient,
    eq10_derivatives,
    trimmed_coefficients,
)
from hoverlta.model.errors import VehicleError
from hoverlta.model.loader import load_vehicle
from hoverlta.plotting.rotor import fig3_figure, save_figure, write_fig3

SIGMA, A = 0.089, 5.73
DEG = np.pi / 180.0


@pytest.fixture(scope="module")
def curve():
    return rotor_curve_for_vehicle()


def _twist_row(curve, deg):
    return int(np.flatnonzero(np.isclose(curve.twists, deg * DEG))[0])


def test_default_blade_twists_and_grid(curve):
    assert (curve.solidity, curve.lift_slope) == (SIGMA, A)
    assert curve.rotor == "birotor: rotor left"
    np.testing.assert_allclose(np.rad2deg(curve.twists), [0.0, 3.0, 6.5, 10.0])
    assert curve.C_T[0] == pytest.approx(-0.004) and curve.C_T[-1] == pytest.approx(0.014)
    assert np.all(np.diff(curve.C_T) > 0.0) and 0.0 in curve.C_T
    m = curve.C_T.size
    for name in ("theta0", "C_T_theta0", "C_T_wbar", "normalised_theta0", "normalised_wbar"):
        assert getattr(curve, name).shape == (4, m), name
    assert curve.eq10_C_T_theta0.shape == (m,)
    assert curve.normalisation == pytest.approx(2.0 / (SIGMA * A))


def test_grid_has_exact_zero_and_points_near_it():
    g = thrust_coefficient_grid(-0.004, 0.014, 181)
    assert np.count_nonzero(g == 0.0) == 1
    assert np.min(np.abs(g[g != 0.0])) < 1e-7  # the cusp of Eq. 10 is drawn
    assert np.all(np.isin(np.round(np.linspace(-0.004, 0.014, 181), 12), np.round(g, 12)))
    with pytest.raises(ValueError):
        thrust_coefficient_grid(0.01, 0.0)


def test_trim_reproduces_each_grid_point(curve):
    c = annular_rotor(
        curve.theta0,
        solidity=SIGMA,
        lift_slope=A,
        twist_law="hyperbolic",
        twist=curve.twists[:, None],
    )
    np.testing.assert_allclose(c.C_T, np.broadcast_to(curve.C_T, c.C_T.shape), rtol=0, atol=1e-12)


def test_zero_twist_has_zero_derivatives_at_zero_thrust(curve):
    i = curve.index(0.0)
    assert curve.C_T[i] == 0.0
    assert abs(curve.C_T_theta0[0, i]) < 1e-12
    assert abs(curve.C_T_wbar[0, i]) < 1e-12
    assert abs(curve.zero_C_T_theta0[0]) < 1e-12
    # while every twisted rotor keeps a finite derivative there (the paper's point)
    assert np.all(curve.normalised_theta0[1:, i] > 0.08)
    assert np.all(np.diff(curve.normalised_theta0[:, i]) > 0.0)  # more twist, more derivative
    assert np.rad2deg(curve.theta0[_twist_row(curve, 6.5), i]) == pytest.approx(-9.949, abs=1e-3)


def test_65_deg_twist_halves_the_full_payload_derivative(curve):
    j = _twist_row(curve, 6.5)
    assert curve.reference_C_T == pytest.approx(0.011904, abs=2e-6)  # birotor full payload
    ratio = curve.zero_thrust_ratio[j]
    assert 0.45 < ratio < 0.6  # "about a factor of 2"
    assert ratio == pytest.approx(0.5436, abs=5e-4)
    np.testing.assert_allclose(curve.zero_thrust_ratio, [0.0, 0.3670, 0.5436, 0.6501], atol=5e-4)
    assert curve.reference_C_T_theta0[j] == pytest.approx(0.0605, abs=1e-4)
    # the same from the grid (nearest point 0.0119) and the w derivative (docs: 0.556)
    k, z = curve.index(0.0119), curve.index(0.0)
    assert curve.C_T_theta0[j, z] / curve.C_T_theta0[j, k] == pytest.approx(ratio, abs=3e-3)
    assert curve.C_T_wbar[j, z] / curve.C_T_wbar[j, k] == pytest.approx(0.556, abs=3e-3)


def test_annular_close_to_eq10_at_moderate_thrust(curve):
    high = curve.C_T >= 0.008
    rel_theta = np.abs(curve.C_T_theta0[:, high] / curve.eq10_C_T_theta0[high] - 1.0)
    rel_wbar = np.abs(curve.C_T_wbar[:, high] / curve.eq10_C_T_wbar[high] - 1.0)
    assert rel_theta.max() < 0.02  # docs: 1.4 %
    assert rel_wbar.max() < 0.04  # docs: 3.3 %
    assert rel_theta.max() > 1e-3  # but not the same model
    # and far apart near zero thrust for twisted blades
    i = curve.index(0.0)
    assert curve.eq10_C_T_theta0[i] == 0.0 and curve.C_T_theta0[2, i] > 0.03


def test_eq10_curve(curve):
    ct = curve.C_T
    theta, wbar = eq10_derivatives(ct, solidity=SIGMA, lift_slope=A)
    np.testing.assert_array_equal(curve.eq10_C_T_theta0, theta)
    np.testing.assert_array_equal(curve.eq10_C_T_wbar, wbar)
    # the printed form of Eq. 10, positive C_T
    pos = ct > 0.0
    printed = (1.0 / 3.0) / (1.0 + (A * SIGMA / 16.0) * np.sqrt(2.0 / ct[pos]))
    np.testing.assert_allclose(curve.eq10_normalised_theta0[pos], printed, rtol=1e-13)
    np.testing.assert_allclose(curve.eq10_C_T_wbar, 0.75 * curve.eq10_C_T_theta0, rtol=1e-15)
    # and the uniform-inflow model trimmed at the same C_T (twist does not matter)
    blade = dict(solidity=SIGMA, lift_slope=A, twist_law="hyperbolic", twist=6.5 * DEG)
    t0 = collective_for_thrust_coefficient(ct, model="uniform", **blade)
    u = trimmed_coefficients(ct, t0, model="uniform", **blade)
    np.testing.assert_allclose(u.C_T_theta0, theta, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(u.C_T_wbar, wbar, rtol=1e-12, atol=1e-15)


def test_derivative_is_the_slope_of_the_thrust(curve):
    j, k = _twist_row(curve, 6.5), curve.index(0.0)
    h = 1e-6
    t0 = curve.theta0[j, k]
    blade = dict(solidity=SIGMA, lift_slope=A, twist_law="hyperbolic", twist=curve.twists[j])
    up, dn = (annular_rotor(t0 + s, **blade).C_T for s in (h, -h))
    assert (up - dn) / (2 * h) == pytest.approx(curve.C_T_theta0[j, k], rel=1e-7)
    up, dn = (annular_rotor(t0, wbar=s, **blade).C_T for s in (h, -h))
    assert (up - dn) / (2 * h) == pytest.approx(curve.C_T_wbar[j, k], rel=1e-7)


def test_mirror_symmetry_of_opposite_twist():
    """C_T(theta0, theta_h) = -C_T(-theta0, -theta_h): the curve of -theta_h is mirrored."""
    ct = np.array([-0.004, -0.002, -0.0005, 0.0, 0.0005, 0.002, 0.004])  # symmetric
    c = rotor_curve(twists=[6.5 * DEG, -6.5 * DEG], C_T=ct, trim_points=())
    np.testing.assert_allclose(c.C_T_theta0[1], c.C_T_theta0[0][::-1], rtol=1e-12)
    np.testing.assert_allclose(c.theta0[1], -c.theta0[0][::-1], atol=1e-11)


def test_trim_points_of_the_bundled_configurations(curve):
    pts = {(p.configuration, p.rotors): p for p in curve.trim_points}
    assert set(pts) == {
        ("birotor", ("left", "right")),
        ("trirotor", ("front_left", "front_right")),
        ("trirotor", ("tail",)),
        ("quadrotor", ("front_left", "front_right")),
        ("quadrotor", ("rear_left", "rear_right")),
    }
    expected = {
        "birotor": (0.0119,),
        "trirotor": (0.00899, 0.00584),
        "quadrotor": (0.00461, 0.0073),
    }
    for name, cts in expected.items():
        got = sorted(p.C_T for p in curve.trim_points if p.configuration == name)
        np.testing.assert_allclose(got, sorted(cts), atol=1e-5)
    # same numbers as hoverlta analyze, normalised by rho A (Omega R)^2
    v = load_vehicle("trirotor")
    d = analyze(v).rotor_derivatives()[2]
    r = v.rotors[2]
    scale = v.rho * np.pi * r.radius**2 * (r.rotor_speed * r.radius) ** 2
    tail = pts[("trirotor", ("tail",))]
    assert tail.C_T == d["C_T"] and tail.theta0 == d["theta0"]
    assert tail.C_T_theta0 == pytest.approx(d["T_theta0"] / scale, rel=1e-14)
    # each point lies on the 6.5 deg curve of the same blade
    j = _twist_row(curve, 6.5)
    for p in curve.trim_points:
        on_curve = np.interp(p.C_T, curve.C_T, curve.normalised_theta0[j])
        assert p.normalised_theta0 == pytest.approx(on_curve, abs=2e-5)


def test_vehicle_with_other_payload_adds_its_points():
    v = load_vehicle("birotor", "0 lbf")
    c = rotor_curve_for_vehicle(v, twists=[6.5 * DEG], C_T=[0.0, 0.01])
    own = [p for p in c.trim_points if p.configuration == "birotor" and p.payload_mass == 0.0]
    assert len(own) == 1 and abs(own[0].C_T) < 1e-15
    assert own[0].C_T_theta0 == pytest.approx(c.zero_C_T_theta0[0], rel=1e-9)
    assert len(c.trim_points) == 6


def test_given_blade_and_dimensional_derivatives(curve):
    c = rotor_curve(solidity=0.1, lift_slope=6.0, twists=[0.1], C_T=[0.0, 0.005], trim_points=())
    assert c.reference_C_T is None and np.isnan(c.zero_thrust_ratio[0])
    assert c.normalisation == pytest.approx(2.0 / 0.6)
    d = c.to_dict()
    json.dumps(d, allow_nan=False)
    assert d["curves"][0]["zero_to_reference_ratio"] is None and "T_theta0" not in d["curves"][0]
    # the vehicle curve carries rho A (Omega R)^2: T_theta0 of the birotor at full payload
    j, k = _twist_row(curve, 6.5), curve.index(0.0119)
    t_theta0 = curve.to_dict()["curves"][j]["T_theta0"][k]
    exact = analyze(load_vehicle("birotor")).rotor_derivatives()[0]["T_theta0"]
    assert t_theta0 == pytest.approx(exact, rel=2e-3)  # grid point 0.0119 vs trim 0.011904


def test_to_dict_is_json_with_lists(curve):
    d = json.loads(json.dumps(curve.to_dict(), allow_nan=False))
    m = len(d["C_T"])
    assert len(d["curves"]) == 4 and [c["twist_deg"] for c in d["curves"]] == pytest.approx(
        [0, 3, 6.5, 10]
    )
    for c in d["curves"]:
        for key in ("theta0", "C_T_theta0", "C_T_wbar", "normalised_theta0", "normalised_wbar"):
            assert isinstance(c[key], list) and len(c[key]) == m
    assert len(d["eq10"]["normalised_theta0"]) == m and len(d["trim_points"]) == 5
    assert d["curves"][2]["zero_to_reference_ratio"] == pytest.approx(0.5436, abs=5e-4)


def test_bad_parameters():
    with pytest.raises(VehicleError, match="twist"):
        rotor_curve(twists=[], trim_points=())
    with pytest.raises(VehicleError, match="solidity"):
        rotor_curve(solidity=-0.1, trim_points=())
    with pytest.raises(CurveTrimError, match="twist 25 deg") as info:
        rotor_curve(twists=[25 * DEG], trim_points=())
    assert info.value.C_T == pytest.approx(-0.004)
    with pytest.raises(VehicleError, match="--rotor"):
        rotor_curve_for_vehicle(rotor="nose")


def test_rotor_report_equals_analyze():
    a = analyze(load_vehicle("quadrotor"))
    rep = rotor_report(a)
    ref = a.rotor_derivatives()
    assert [r["rotor"] for r in rep.rotors] == [r["rotor"] for r in ref]
    for got, want, rotor in zip(rep.rotors, ref, a.vehicle.rotors, strict=True):
        assert {k: got[k] for k in want} == want
        assert got["torque_power"] == pytest.approx(want["torque"] * rotor.rotor_speed, rel=1e-15)
        assert got["figure_of_merit"] == 0.65 and got["transmission_efficiency"] == 0.92


# ------------------------------------------------------------------ the figure


def test_figure_content(curve):
    fig = fig3_figure(curve)
    axes = [ax for ax in fig.axes if ax.get_legend() is not None]
    assert len(axes) == 2
    labels = [t.get_text() for t in axes[0].get_legend().get_texts()]
    for deg in ("0", "3", "6.5", "10"):
        assert any(rf"$\theta_h$ = {deg}$^\circ$" in s for s in labels), labels
    assert "Eq. 10 (uniform inflow)" in labels
    assert any(s.startswith("birotor trim: 0.0119") for s in labels)
    assert any("zero thrust" in s for s in labels)
    assert "Fig. 3" in axes[0].get_title() and "thrust coefficient" in axes[0].get_xlabel()
    assert r"\partial\theta_0" in axes[0].get_ylabel()
    one = fig3_figure(curve, panels=("theta0",))
    assert sum(ax.get_legend() is not None for ax in one.axes) == 1
    with pytest.raises(ValueError):
        fig3_figure(curve, panels=("lift",))


def test_png_and_svg_written_atomically(curve, tmp_path):
    files = write_fig3(curve, tmp_path / "fig3.png", svg=True)
    assert files == [tmp_path / "fig3.png", tmp_path / "fig3.svg"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig3.png", "fig3.svg"]  # no temp
    png = tmp_path / "fig3.png"
    assert png.stat().st_size > 10_000
    img = imread(png)
    h, w = img.shape[:2]
    assert 600 <= h <= 1200 and 1500 <= w <= 2500 and w > h
    assert img[..., :3].std() > 0.05  # not blank
    svg = (tmp_path / "fig3.svg").read_text()
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg and len(svg) > 10_000


def test_save_figure_refuses_bad_targets(curve, tmp_path):
    fig = fig3_figure(curve, panels=("theta0",))
    with pytest.raises(ValueError, match="png"):
        save_figure(fig, tmp_path / "f.pdf")
    with pytest.raises(ValueError, match="does not exist"):
        save_figure(fig, tmp_path / "missing" / "f.png")
    assert list(tmp_path.iterdir()) == []
