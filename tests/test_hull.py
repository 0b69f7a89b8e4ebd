"""Lamb's inertia coefficients of prolate spheroids and the hull's added masses."""

import csv

import numpy as np
import pytest
from scipy.integrate import quad

from hoverlta.core.hull import _closed, _series, lamb_coefficients, spheroid_added_mass
from published import DATA, FT, SLUG, published


def _table():
    with open(DATA / "lamb-coefficients.csv", newline="") as fh:
        return [
            {k: float(v) if k != "note" else v for k, v in r.items()} for r in csv.DictReader(fh)
        ]


@pytest.mark.parametrize("row", _table(), ids=lambda r: f"f={r['fineness_ratio']}")
def test_lamb_against_classical_table(row):
    # The classical table is printed to three decimals and is known to be about
    # +-0.002 off the exact values (shared/spec/README.md); f = 2.00 k2 is the
    # worst entry (0.702 printed, 0.7042 exact). 0.0025 bounds that.
    k = lamb_coefficients(row["fineness_ratio"])
    assert float(k.k1) == pytest.approx(row["k1_axial"], abs=0.0025)
    assert float(k.k2) == pytest.approx(row["k2_transverse"], abs=0.0025)
    assert float(k.k_prime) == pytest.approx(row["k_prime_rotational"], abs=0.0025)


def test_sphere_exact():
    k = lamb_coefficients(1.0)
    assert float(k.k1) == pytest.approx(0.5, abs=1e-15)
    assert float(k.k2) == pytest.approx(0.5, abs=1e-15)
    assert float(k.k_prime) == 0.0


def _by_quadrature(f):
    """alpha0, beta0 from Lamb's integrals (a = 1, b = 1/f), independent of the closed form."""
    a, b = 1.0, 1.0 / f
    alpha0 = a * b * b * quad(lambda s: 1 / ((a * a + s) ** 1.5 * (b * b + s)), 0, np.inf)[0]
    beta0 = a * b * b * quad(lambda s: 1 / ((a * a + s) ** 0.5 * (b * b + s) ** 2), 0, np.inf)[0]
    e2 = 1 - b * b
    k1 = alpha0 / (2 - alpha0)
    k2 = beta0 / (2 - beta0)
    kp = e2**2 * (beta0 - alpha0) / ((2 - e2) * (2 * e2 - (2 - e2) * (beta0 - alpha0)))
    return k1, k2, kp


@pytest.mark.parametrize("f", [1.2, 1.9, 3.0, 4.4, 7.0, 12.0, 25.0])
def test_closed_form_against_quadrature(f):
    k = lamb_coefficients(f)
    k1, k2, kp = _by_quadrature(f)
    assert float(k.k1) == pytest.approx(k1, rel=1e-8)
    assert float(k.k2) == pytest.approx(k2, rel=1e-8)
    assert float(k.k_prime) == pytest.approx(kp, rel=1e-7)


@pytest.mark.parametrize("e", [0.25, 0.3, 0.35])
def test_series_equals_closed_form_where_they_join(e):
    # the series (used below e = 0.3) and the closed forms (above) at the same e
    e = np.array(e)
    for s, c in zip(_series(e * e), _closed(e), strict=True):
        assert float(s) == pytest.approx(float(c), rel=1e-11)


def test_near_sphere_is_smooth():
    f = np.linspace(1.0, 1.2, 201)
    kp = lamb_coefficients(f).k_prime
    assert np.all(np.diff(kp) > 0)
    assert np.all(np.diff(lamb_coefficients(f).k1) < 0)


def test_fineness_below_one_refused():
    with pytest.raises(ValueError, match="fineness"):
        lamb_coefficients(0.9)


def test_appendix_added_masses_from_geometry():
    # Appendix: M_Ax 152, M_Ay 1889 slug, I_A 7.55e6 slug ft^2 (ids app_MAx, app_MAy,
    # app_IA). Lamb with rho*V gives them within about 2 % (model-notes); the
    # paper's own values are given inputs of the bundled vehicles.
    rho = 0.0023769 * SLUG / FT**3
    h = spheroid_added_mass(324 * FT, 73.6 * FT, 0.89e6 * FT**3, rho)
    assert float(h.M_Ax) / SLUG == pytest.approx(published("app_MAx"), rel=0.02)
    assert float(h.M_Ay) / SLUG == pytest.approx(published("app_MAy"), rel=0.02)
    assert float(h.I_A) / (SLUG * FT**2) == pytest.approx(published("app_IA"), rel=0.02)
    # the computed values themselves, to the precision of this implementation
    assert float(h.M_Ax) / SLUG == pytest.approx(150.42, abs=0.01)
    assert float(h.M_Ay) / SLUG == pytest.approx(1852.05, abs=0.01)
