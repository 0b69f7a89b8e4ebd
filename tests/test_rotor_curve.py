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
    blade_curve,
    rotor_curve,
    rotor_curve_for_vehicle,
    thrust_coefficient_grid,
)
from hoverlta.analysis.rotor_report import rotor_report
from hoverlta.core.rotor.bemt import annular_rotor
from hoverlta.core.rotor.models import trimmed_coefficients
from hoverlta.core.rotor.trim import collective_for_thrust_coefficient
from hoverlta.core.rotor.uniform import eq10_derivatives
from hoverlta.model.errors import VehicleError
from hoverlta.model.loader import bundled_text, load_vehicle, read_vehicle_text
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


def _legend_labels(fig):
    (legend,) = fig.legends
    return [t.get_text() for t in legend.get_texts()]


def test_figure_content(curve):
    fig = fig3_figure(curve)
    assert all(ax.get_legend() is None for ax in fig.axes)  # one figure legend for both panels
    labels = _legend_labels(fig)
    for deg in ("0", "3", "6.5", "10"):
        assert any(rf"$\theta_h$ = {deg}$^\circ$" in s for s in labels), labels
    assert "Eq. 10 (uniform inflow)" in labels
    assert any(s.startswith("birotor trim (file's blade): 0.0119") for s in labels), labels
    assert any(s.startswith("file's blade, birotor left/right: hyperbolic") for s in labels)
    assert any("zero thrust" in s for s in labels)
    axes = [ax for ax in fig.axes if ax.get_title()]
    assert len(axes) == 2
    assert "Fig. 3" in axes[0].get_title() and "thrust coefficient" in axes[0].get_xlabel()
    assert r"\partial\theta_0" in axes[0].get_ylabel()
    one = fig3_figure(curve, panels=("theta0",))
    assert len(one.legends) == 1 and sum(bool(ax.get_title()) for ax in one.axes) == 1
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


# ------------------------------------------------- the file's own blade (its twist law)


def _birotor_with(twist_lines: str, name: str):
    """The bundled birotor file with its [rotor_defaults] twist replaced."""
    text = bundled_text("birotor")
    old = 'twist_law = "hyperbolic"\ntwist = "6.5 deg"'
    head, sep, tail = text.partition(old)
    assert sep, "the bundled birotor's twist lines changed"
    text = head + twist_lines + tail.split("\n", 1)[1]
    return read_vehicle_text(text.replace('name = "birotor"', f'name = "{name}"', 1), "x.toml")


LINEAR = 'twist_law = "linear"\ntwist = "-10 deg"\n'
TABLE = 'twist_law = "tabulated"\ntwist_table = [[0.0, "6 deg"], [0.3, "3 deg"], [1.0, "-6 deg"]]\n'
STEEP = 'twist_law = "tabulated"\ntwist_table = [[0.0, "10 deg"], [1.0, "-21 deg"]]\n'


@pytest.fixture(scope="module")
def linear_curve():
    return rotor_curve_for_vehicle(_birotor_with(LINEAR, "linear-birotor"))


@pytest.mark.parametrize(
    "lines, law, blade_kw",
    [
        (LINEAR, "linear", dict(twist_law="linear", twist=-10 * DEG)),
        (
            TABLE,
            "tabulated",
            dict(
                twist_law="tabulated",
                twist=None,
                twist_table_x=[0.0, 0.3, 1.0],
                twist_table=np.deg2rad([6.0, 3.0, -6.0]),
            ),
        ),
    ],
)
def test_file_blade_curve_uses_the_file_twist(lines, law, blade_kw):
    v = _birotor_with(lines, f"{law}-birotor")
    c = rotor_curve_for_vehicle(v)
    b = c.blade
    assert (b.configuration, b.rotors, b.twist_law) == (f"{law}-birotor", ("left", "right"), law)
    assert np.array_equal(b.C_T, c.C_T) and np.all(b.reachable)
    # the trim reproduces every grid C_T with the file's twist law (direct evaluation)
    blade = dict(solidity=SIGMA, lift_slope=A, **blade_kw)
    direct = annular_rotor(b.theta0, **blade)
    np.testing.assert_allclose(direct.C_T, b.C_T, rtol=0, atol=1e-12)
    np.testing.assert_allclose(direct.C_T_theta0, b.C_T_theta0, rtol=1e-13)
    # the analytic derivative is the slope of the thrust (finite differences)
    k, h = b.C_T.size // 2, 1e-6
    up, dn = (annular_rotor(b.theta0[k] + s, **blade).C_T for s in (h, -h))
    assert (up - dn) / (2 * h) == pytest.approx(b.C_T_theta0[k], rel=1e-7)
    # the file's trim point (hoverlta analyze's numbers) is on this curve ...
    (p,) = b.trim_points
    assert p in c.trim_points and p.configuration == f"{law}-birotor"
    d = analyze(v, rotor_model="annular").rotor_derivatives()[0]
    r = v.rotors[0]
    scale = v.rho * np.pi * r.radius**2 * (r.rotor_speed * r.radius) ** 2
    assert p.C_T == d["C_T"] and p.C_T_theta0 == pytest.approx(d["T_theta0"] / scale, rel=1e-14)
    exact = blade_curve(r, [p.C_T])
    assert exact.C_T_theta0[0] == pytest.approx(p.C_T_theta0, rel=1e-10)
    assert exact.C_T_wbar[0] == pytest.approx(p.C_T_wbar, rel=1e-10)
    assert exact.theta0[0] == pytest.approx(p.theta0, abs=1e-10)
    on_grid = np.interp(p.C_T, b.C_T, b.normalised_theta0)
    assert p.normalised_theta0 == pytest.approx(on_grid, abs=2e-5)
    # ... and the curve is not one of the hyperbolic reference curves
    for j in range(c.twists.size):
        assert np.max(np.abs(b.normalised_theta0 - c.normalised_theta0[j])) > 0.02
    d = json.loads(json.dumps(c.to_dict(), allow_nan=False))["blade_curve"]
    assert d["twist_law"] == law and d["C_T_theta0"] == pytest.approx(b.C_T_theta0.tolist())


def test_bundled_blade_is_the_65_deg_reference(curve):
    b = curve.blade
    assert (b.twist_law, b.twist, b.rotors) == (
        "hyperbolic",
        pytest.approx(6.5 * DEG),
        ("left", "right"),
    )
    j = _twist_row(curve, 6.5)
    np.testing.assert_allclose(b.C_T_theta0, curve.C_T_theta0[j], rtol=1e-12)
    np.testing.assert_allclose(b.C_T_wbar, curve.C_T_wbar[j], rtol=1e-12, atol=1e-15)
    assert [p.configuration for p in b.trim_points] == ["birotor"]


def test_blade_outside_its_reach_is_nan_not_an_error():
    v = _birotor_with(STEEP, "steep")
    c = rotor_curve_for_vehicle(v)
    b = c.blade
    lo, hi = b.reachable_C_T
    blade = dict(
        solidity=SIGMA, lift_slope=A, twist_law="tabulated", twist=None,
        twist_table_x=[0.0, 1.0], twist_table=np.deg2rad([10.0, -21.0]),
    )  # fmt: skip
    assert annular_rotor(0.5, **blade).C_T == pytest.approx(hi, rel=1e-12)
    assert annular_rotor(-0.5, **blade).C_T == pytest.approx(lo, rel=1e-12)
    assert 0.0119 < hi < 0.014  # trims at full payload, not over the whole grid
    assert np.array_equal(np.isnan(b.C_T_theta0), b.C_T > hi)
    assert np.all(np.isfinite(b.C_T_theta0[b.C_T <= hi]))
    d = json.loads(json.dumps(c.to_dict(), allow_nan=False))["blade_curve"]
    assert d["C_T_theta0"][-1] is None and d["reachable_C_T"] == pytest.approx([lo, hi])
    labels = _legend_labels(fig3_figure(c))
    assert any("trimmable" in s and f"{hi:.4f}" in s for s in labels), labels


def test_grid_widened_to_show_a_heavy_vehicle():
    v = load_vehicle("birotor", "14000 lbf")
    c = rotor_curve_for_vehicle(v)
    (p,) = c.blade.trim_points
    assert p.C_T > 0.014 and c.C_T.max() == pytest.approx(1.1 * p.C_T)
    assert c.C_T.min() == pytest.approx(-0.004) and 0.0 in c.C_T


def _data_boxes(fig):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    (legend,) = fig.legends
    panels = [ax for ax in fig.axes if ax.get_title()]
    return (
        renderer,
        legend.get_window_extent(renderer),
        [ax.get_window_extent(renderer) for ax in panels],
    )


@pytest.mark.parametrize("panels", [("theta0", "wbar"), ("theta0",), ("wbar",)])
def test_legend_covers_no_data_area(linear_curve, panels):
    fig = fig3_figure(linear_curve, panels=panels)
    renderer, legend, boxes = _data_boxes(fig)
    assert len(boxes) == len(panels) and len(fig.legends[0].get_texts()) >= 10
    for box in boxes:  # the axes' data area (the axes patch) and the legend are disjoint
        overlap_w = min(box.x1, legend.x1) - max(box.x0, legend.x0)
        overlap_h = min(box.y1, legend.y1) - max(box.y0, legend.y0)
        assert overlap_w <= 0 or overlap_h <= 0, (box, legend)
    page = fig.bbox
    assert page.x0 <= legend.x0 and legend.x1 <= page.x1 and page.y0 <= legend.y0  # not cut off
    # the legend's entries (the file's marker set included) are all inside it
    for text in fig.legends[0].get_texts():
        bb = text.get_window_extent(renderer)
        assert legend.x0 <= bb.x0 and bb.x1 <= legend.x1 + 1 and legend.y0 <= bb.y0


def test_figure_draws_the_file_blade_and_its_markers(linear_curve):
    fig = fig3_figure(linear_curve)
    b = linear_curve.blade
    panels = [ax for ax in fig.axes if ax.get_title()]
    for ax, ys in zip(panels, (b.normalised_theta0, b.normalised_wbar), strict=True):
        (line,) = [ln for ln in ax.get_lines() if ln.get_label().startswith("file's blade")]
        assert r"linear twist $\theta_{tw}$ = -10$^\circ$" in line.get_label()
        np.testing.assert_array_equal(line.get_xdata(), b.C_T)
        np.testing.assert_array_equal(line.get_ydata(), ys)
        (marks,) = [ln for ln in ax.get_lines() if ln.get_label().startswith("linear-birotor trim")]
        assert "(file's blade)" in marks.get_label() and marks.get_markerfacecolor() != "white"
        (p,) = b.trim_points
        assert marks.get_xdata()[0] == p.C_T
        lo, hi = ax.get_xlim()
        assert lo <= p.C_T <= hi
    others = [ln for ln in panels[0].get_lines() if ln.get_label().startswith("birotor trim")]
    assert len(others) == 1 and others[0].get_markerfacecolor() == "white"


def test_file_text_is_not_mathtext():
    v = _birotor_with(LINEAR, "cost $5 to $9")
    labels = _legend_labels(fig3_figure(rotor_curve_for_vehicle(v)))
    assert any(s.startswith(r"cost \$5 to \$9 trim (file's blade)") for s in labels), labels


def test_cli_prints_the_file_blade_column(tmp_path, monkeypatch):
    from typer.testing import CliRunner

    from hoverlta.cli.main import app

    monkeypatch.chdir(tmp_path)
    text = bundled_text("birotor").replace('twist_law = "hyperbolic"\ntwist = "6.5 deg"', LINEAR)
    (tmp_path / "lin.toml").write_text(text.replace('name = "birotor"', 'name = "lin"', 1))
    result = CliRunner().invoke(app, ["rotor-curve", "--vehicle", "lin.toml", "--out", "rc.png"])
    assert result.exit_code == 0, result.output
    assert "linear twist theta_tw = -10 deg" in result.output
    c = rotor_curve_for_vehicle(load_vehicle(tmp_path / "lin.toml"))
    header = next(line for line in result.output.splitlines() if line.startswith("C_T "))
    assert "file's blade" in header
    row = next(line for line in result.output.splitlines() if line.startswith("0.0000"))
    cells = [cell.strip() for cell in row.split("│")]
    assert cells[-2] == f"{c.blade.normalised_theta0[c.index(0.0)]:.4f}"  # before Eq. 10
    assert "lin *" in result.output and "lin -10" in result.output
    assert (tmp_path / "rc.png").stat().st_size > 10_000
