"""The axisymmetric panel method for the added mass of a body of revolution (core/hull_panel)."""

import csv

import numpy as np
import pytest
from scipy.integrate import quad

from hoverlta.core.hull import lamb_coefficients
from hoverlta.core.hull_panel import (
    meridian_panels,
    panel_added_mass,
    profile_added_mass,
    profile_radius_at,
    profile_volume_centroid,
    unit_profile_added_mass,
)
from published import DATA

DOCS_PROFILE = ((0, 0), (0.05, 0.45), (0.2, 0.85), (0.4, 1.0), (0.7, 0.8), (0.95, 0.2), (1, 0))


def _spheroid(f: float, n: int, a_shift: float = 0.0):
    """Meridian nodes of the prolate spheroid L/D = f, D = 1, uniform in the polar angle."""
    t = np.linspace(0.0, np.pi, n + 1)
    x, r = a_shift - 0.5 * f * np.cos(t), 0.5 * np.sin(t)
    r[0] = r[-1] = 0.0
    return x, r


def _coefficients(f: float, n: int = 200):
    """k1, k2, k' of the spheroid f from the panel method, on the exact spheroid's V and I."""
    p = panel_added_mass(*_spheroid(f, n))
    a, b = f / 2, 0.5
    volume = 4 / 3 * np.pi * a * b * b
    return (p.axial / volume, p.lateral / volume,
            p.rotation_centroid / (volume * (a * a + b * b) / 5))  # fmt: skip


def test_sphere_is_half_the_displaced_mass():
    p = panel_added_mass(*_spheroid(1.0, 200))
    volume = 4 / 3 * np.pi * 0.5**3
    assert p.axial / volume == pytest.approx(0.5, rel=2e-4)
    assert p.lateral / volume == pytest.approx(0.5, rel=2e-4)
    # a sphere has no added inertia in rotation, and no coupling about its centre
    assert abs(p.rotation_centroid) < 1e-8 * volume * 0.25
    assert abs(p.coupling) < 1e-10 * volume * 0.5


@pytest.mark.parametrize("f", [1.5, 2.0, 3.0, 4.4, 6.0, 8.0, 10.0])
def test_spheroids_against_lamb_closed_form(f):
    k = lamb_coefficients(f)
    k1, k2, kp = _coefficients(f)
    for name, got, want in (("k1", k1, k.k1), ("k2", k2, k.k2), ("k'", kp, k.k_prime)):
        assert got == pytest.approx(float(want), rel=2e-3), f"f={f} {name} {got} vs {want}"
        # the method does much better than the 0.2 % asked: 200 panels give ~1e-4
        assert got == pytest.approx(float(want), rel=3e-4), f"f={f} {name} {got} vs {want}"


def _by_quadrature(f: float):
    """Lamb's alpha0, beta0 by numerical quadrature of their integrals (a = 1, b = 1/f)."""
    a, b = 1.0, 1.0 / f
    alpha0 = a * b * b * quad(lambda s: 1 / ((a * a + s) ** 1.5 * (b * b + s)), 0, np.inf)[0]
    beta0 = a * b * b * quad(lambda s: 1 / ((a * a + s) ** 0.5 * (b * b + s) ** 2), 0, np.inf)[0]
    e2 = 1 - b * b
    kp = e2**2 * (beta0 - alpha0) / ((2 - e2) * (2 * e2 - (2 - e2) * (beta0 - alpha0)))
    return alpha0 / (2 - alpha0), beta0 / (2 - beta0), kp


@pytest.mark.parametrize("f", [1.5, 2.5, 5.0, 10.0])
def test_spheroids_against_quadrature_of_lambs_integrals(f):
    for got, want in zip(_coefficients(f), _by_quadrature(f), strict=True):
        assert got == pytest.approx(want, rel=2e-3)


def test_spheroids_against_the_classical_table():
    with open(DATA / "lamb-coefficients.csv", newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if 1.5 <= float(r["fineness_ratio"]) <= 10.0]
    assert len(rows) >= 5
    for r in rows:
        got = _coefficients(float(r["fineness_ratio"]), 120)
        want = (float(r["k1_axial"]), float(r["k2_transverse"]), float(r["k_prime_rotational"]))
        # the table is printed to three decimals and about +-0.002 off (see test_hull.py)
        assert got == pytest.approx(want, abs=0.0025), r["fineness_ratio"]


def test_error_falls_as_panels_double():
    f = 4.0
    k = lamb_coefficients(f)
    exact = np.array([k.k1, k.k2, k.k_prime], dtype=float)
    panels = [25, 50, 100, 200]
    err = np.array([np.abs(np.array(_coefficients(f, n)) / exact - 1) for n in panels])
    order = np.log2(err[:-1] / err[1:])  # observed order per doubling, per coefficient
    msg = f"errors {err.tolist()}, observed order {order.round(2).tolist()}"
    assert np.all(err[1:] < err[:-1]), msg
    assert np.all(order > 1.7), msg  # second order (straight panels on a curved meridian)


def test_matrix_symmetric_and_coupling_zero_for_a_fore_aft_symmetric_body():
    # a symmetric non-spheroidal outline, off the origin: the centre is the centroid
    profile = ((0, 0), (0.1, 0.6), (0.3, 0.95), (0.5, 1.0), (0.7, 0.95), (0.9, 0.6), (1, 0))
    u = unit_profile_added_mass(profile, 5.0, 200)
    assert u.centroid == pytest.approx(0.5, abs=1e-15)
    assert abs(u.centre_aft) < 1e-9
    x, r = meridian_panels([p[0] + 3.0 for p in profile], [p[1] / 10 for p in profile], 200)
    p = panel_added_mass(x, r)
    assert abs(p.coupling) < 1e-9 * p.lateral
    assert p.centroid == pytest.approx(3.5, rel=1e-14)


def test_docs_profile_centre_off_the_centroid_and_symmetric_matrix():
    x, r = meridian_panels([p[0] * 120 for p in DOCS_PROFILE], [p[1] * 15 for p in DOCS_PROFILE])
    p = panel_added_mass(x, r)
    # m_26 from the sway potential and m_62 from the yaw potential: one symmetric matrix
    assert p.coupling == pytest.approx(p.coupling_transpose, rel=2e-3)
    aft = p.centre - p.centroid
    assert 0.5 < aft < 1.0, aft  # the full bow and thin stern put it aft of the centroid
    # the lateral added mass's own inertia about its centre is below that about the centroid
    assert p.rotation < p.rotation_centroid
    # reversed (tail first), the centre moves forward by the same amount
    xr, rr = meridian_panels([120 - p[0] * 120 for p in DOCS_PROFILE[::-1]],
                             [p[1] * 15 for p in DOCS_PROFILE[::-1]])  # fmt: skip
    q = panel_added_mass(xr, rr)
    assert q.centre - q.centroid == pytest.approx(-aft, rel=1e-3)
    assert q.axial == pytest.approx(p.axial, rel=1e-3)


def test_docs_profile_is_not_its_spheroid():
    u = unit_profile_added_mass(DOCS_PROFILE, 4.0)
    k = lamb_coefficients(4.0)
    # the fuller body: more axial added mass per volume than the spheroid of its L/D
    assert u.k1 / float(k.k1) - 1 > 0.05


def test_volume_and_centroid_of_the_profile():
    v, c = profile_volume_centroid([(0, 1), (1, 1)])
    assert v == pytest.approx(np.pi) and c == pytest.approx(0.5)
    v, c = profile_volume_centroid([(0, 0), (1, 1)])  # a cone, tip at the nose
    assert v == pytest.approx(np.pi / 3) and c == pytest.approx(0.75)
    # the panel method's own volume of the same outline
    x, r = meridian_panels([0.0, 1.0], [0.0, 1.0], 40)
    assert panel_added_mass(x, r).volume == pytest.approx(np.pi / 3, rel=1e-12)


def test_blunt_ends_are_closed_by_discs():
    x, r = meridian_panels([0.0, 1.0], [0.5, 0.5], 60)
    assert (x[0], r[0], x[-1], r[-1]) == (0.0, 0.0, 1.0, 0.0)
    p = panel_added_mass(x, r)
    assert p.volume == pytest.approx(np.pi * 0.25, rel=1e-12)
    # a cylinder of L/D = 1: between the sphere's and the disc's lateral coefficient
    assert 0.5 < p.lateral / p.volume < 1.0


def test_scaling_with_length_and_one_solution_per_shape():
    unit_profile_added_mass.cache_clear()
    s = np.array([1.0, 2.0, 0.5])
    p = profile_added_mass(DOCS_PROFILE, 120.0 * s, 30.0 * s)
    assert unit_profile_added_mass.cache_info().misses == 1  # geometrically similar: one solve
    np.testing.assert_allclose(p.axial / p.axial[0], s**3, rtol=1e-14)
    np.testing.assert_allclose(p.rotation / p.rotation[0], s**5, rtol=1e-14)
    np.testing.assert_allclose(p.centre_aft / p.centre_aft[0], s, rtol=1e-14)
    profile_added_mass(DOCS_PROFILE, 120.0, 30.0)
    assert unit_profile_added_mass.cache_info().misses == 1  # the same hull again: cached
    q = profile_added_mass(DOCS_PROFILE, np.array([120.0, 150.0]), 30.0)
    assert unit_profile_added_mass.cache_info().misses == 2  # one new fineness ratio
    assert q.axial[1] != pytest.approx(p.axial[0] * 1.25**3, rel=1e-3)  # not similar


def test_radius_at_stations():
    assert profile_radius_at(DOCS_PROFILE, 0.3) == pytest.approx(0.925)
    assert profile_radius_at(DOCS_PROFILE, [1.2, -0.1]).tolist() == [0.0, 0.0]


def test_bad_meridians_refused():
    with pytest.raises(ValueError, match="on the axis"):
        panel_added_mass([0.0, 0.5, 1.0], [0.1, 0.2, 0.0])
    with pytest.raises(ValueError, match="zero-length"):
        panel_added_mass([0.0, 0.5, 0.5, 1.0], [0.0, 0.2, 0.2, 0.0])


def test_invalid_variants_of_a_batch_get_nan_not_an_error():
    p = profile_added_mass(DOCS_PROFILE, np.array([120.0, -1.0, np.nan, 120.0]),
                           np.array([30.0, 30.0, 30.0, 0.0]))  # fmt: skip
    assert np.isfinite(p.axial[0]) and np.all(np.isnan(p.axial[1:]))
    assert np.all(np.isnan(p.centre_aft[1:]))

