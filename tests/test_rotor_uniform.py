"""Uniform-inflow rotor (paper Eq. 10): thrust, inflow, derivatives, torque."""

import numpy as np
import pytest

from hoverlta.core.rotor.uniform import (
    eq10_derivatives,
    uniform_induced_inflow,
    uniform_rotor,
    uniform_rotor_trimmed,
)

SIGMA, A = 0.089, 5.73  # Appendix rotor: solidity [-], lift slope [1/rad]
BLADE = dict(solidity=SIGMA, lift_slope=A)
THETA0 = np.linspace(-0.3, 0.3, 41)


def eq10_as_printed(C_T):
    """Eq. 10 as printed: (2/(a sigma)) dC_T/dtheta0 = (1/3)/(1 + (a sigma/16) sqrt(2/C_T))."""
    return 0.5 * A * SIGMA * (1.0 / 3.0) / (1.0 + A * SIGMA / 16.0 * np.sqrt(2.0 / C_T))


def test_eq10_closed_form_matches_printed_form():
    C_T = np.linspace(1e-4, 0.02, 50)
    d_theta, d_w = eq10_derivatives(C_T, **BLADE)
    np.testing.assert_allclose(d_theta, eq10_as_printed(C_T), rtol=1e-14)
    np.testing.assert_allclose(d_w, 0.75 * d_theta, rtol=1e-15)


def test_eq10_is_zero_at_zero_thrust_and_even_in_thrust():
    d_theta, d_w = eq10_derivatives(np.array([0.0, -0.004, 0.004]), **BLADE)
    assert d_theta[0] == 0.0 and d_w[0] == 0.0
    assert d_theta[1] == d_theta[2] > 0.0
    assert np.all(np.isfinite(d_theta))


@pytest.mark.parametrize(
    ("law", "twist"), [("linear", 0.0), ("linear", -0.2), ("hyperbolic", 0.11)]
)
def test_implicit_derivatives_reduce_to_eq10_in_hover(law, twist):
    r = uniform_rotor(THETA0, twist_law=law, twist=twist, **BLADE)
    d_theta, d_w = eq10_derivatives(r.C_T, **BLADE)
    np.testing.assert_allclose(r.C_T_theta0, d_theta, rtol=1e-12, atol=1e-16)
    np.testing.assert_allclose(r.C_T_wbar, d_w, rtol=1e-12, atol=1e-16)


def test_thrust_is_blade_element_with_sqrt_ct_over_2_inflow():
    """C_T = (sigma a / 2)(theta0/3 + theta_tw/4 - lambda/2), lambda = sign(C_T) sqrt(|C_T|/2)."""
    theta_tw = -0.15
    r = uniform_rotor(THETA0, twist_law="linear", twist=theta_tw, **BLADE)
    lam = uniform_induced_inflow(r.C_T)
    np.testing.assert_allclose(r.lambda_mean, lam, rtol=1e-12, atol=1e-16)
    be = 0.5 * SIGMA * A * (THETA0 / 3.0 + theta_tw / 4.0 - lam / 2.0)
    np.testing.assert_allclose(r.C_T, be, rtol=1e-12, atol=1e-16)
    assert np.any(r.C_T < 0.0) and np.any(r.C_T > 0.0)


def test_torque_is_induced_plus_profile():
    cd0 = 0.012
    r = uniform_rotor(THETA0, profile_drag_coefficient=cd0, **BLADE)
    induced = np.abs(r.C_T) ** 1.5 / np.sqrt(2.0)  # lambda C_T in hover
    np.testing.assert_allclose(r.C_Q, induced + SIGMA * cd0 / 8.0, rtol=1e-12)


@pytest.mark.parametrize(("wbar", "x0"), [(0.0, 0.0), (0.015, 0.0), (-0.02, 0.15)])
@pytest.mark.parametrize("theta0", [-0.2, 0.02, 0.15])
def test_derivatives_match_central_differences(theta0, wbar, x0):
    kw = dict(BLADE, twist_law="hyperbolic", twist=0.1, root_cutout=x0)
    h = 1e-6
    r = uniform_rotor(theta0, wbar=wbar, **kw)
    up, dn = uniform_rotor(theta0 + h, wbar=wbar, **kw), uniform_rotor(theta0 - h, wbar=wbar, **kw)
    wu, wd = uniform_rotor(theta0, wbar=wbar + h, **kw), uniform_rotor(theta0, wbar=wbar - h, **kw)
    for name, hi, lo in (("theta0", up, dn), ("wbar", wu, wd)):
        for c in ("C_T", "C_Q"):
            fd = (getattr(hi, c) - getattr(lo, c)) / (2.0 * h)
            np.testing.assert_allclose(getattr(r, f"{c}_{name}"), fd, rtol=1e-6, atol=1e-10)


def test_trimmed_variant_gives_exact_zero_at_zero_thrust():
    # zero thrust at theta0 = -1.5 theta_h; trim leaves theta0 within 1e-12 rad of it
    kw = dict(BLADE, twist_law="hyperbolic", twist=0.1)
    r = uniform_rotor_trimmed(0.0, -0.15 + 1e-12, **kw)
    assert r.C_T == 0.0 and r.C_T_theta0 == 0.0 and r.C_T_wbar == 0.0
    assert r.C_Q_theta0 == 0.0 and r.C_Q_wbar == 0.0
    off = uniform_rotor(-0.15 + 1e-12, **kw)
    assert 0.0 < off.C_T_theta0 < 1e-11  # evaluated at theta0: tiny but not exactly zero


def test_climb_inflow_beyond_momentum_validity_is_refused():
    with pytest.raises(ValueError, match="sigma a / 8"):
        uniform_rotor(0.1, wbar=0.07, **BLADE)


def test_negative_thrust_has_upward_inflow():
    assert uniform_induced_inflow(-0.002) == pytest.approx(-np.sqrt(0.001))
    r = uniform_rotor(-0.2, **BLADE)
    assert r.C_T < 0.0 and r.lambda_mean < 0.0 and r.C_T_theta0 > 0.0
