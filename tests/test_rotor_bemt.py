"""Numerical annular blade-element/momentum rotor: convergence, analytic derivatives, limits."""

import numpy as np
import pytest
from scipy.integrate import quad

from hoverlta.core.rotor.bemt import annular_rotor
from hoverlta.core.rotor.paper_method import paper_method_derivatives
from hoverlta.core.rotor.trim import collective_for_thrust_coefficient
from hoverlta.core.rotor.uniform import eq10_derivatives, uniform_rotor

SIGMA, A = 0.089, 5.73  # Appendix rotor
BLADE = dict(solidity=SIGMA, lift_slope=A)
K = SIGMA * A / 8.0
TABLE_X = np.array([0.0, 0.3, 0.75, 1.0])
TABLE = np.radians([12.0, 4.0, -2.0, -5.0])
LAWS = [
    dict(twist_law="linear", twist=0.0),
    dict(twist_law="linear", twist=-0.2),
    dict(twist_law="hyperbolic", twist=np.radians(6.5)),
    dict(twist_law="hyperbolic", twist=-np.radians(6.5)),
    dict(twist_law="tabulated", twist=0.0, twist_table_x=TABLE_X, twist_table=TABLE),
]
FIELDS = ("C_T", "C_Q", "C_T_theta0", "C_T_wbar", "C_Q_theta0", "C_Q_wbar")


@pytest.mark.parametrize("law", LAWS, ids=lambda d: f"{d['twist_law']}{d['twist']:.2f}")
@pytest.mark.parametrize("wbar", [0.0, 0.5 * K, -0.5 * K])
def test_quadrature_is_converged(law, wbar):
    theta0 = np.linspace(-0.35, 0.35, 29)
    r = annular_rotor(theta0, wbar=wbar, **BLADE, **law)
    ref = annular_rotor(theta0, wbar=wbar, nodes=300, **BLADE, **law)
    for f in FIELDS:
        np.testing.assert_allclose(getattr(r, f), getattr(ref, f), rtol=0, atol=1e-13)


def _reference_thrust(theta0, law, wbar=0.0, x0=0.0):
    """Adaptive quadrature of the same per-annulus model, written independently."""
    lc = -wbar

    def theta(x):
        if law["twist_law"] == "linear":
            return theta0 + law["twist"] * x
        if law["twist_law"] == "hyperbolic":
            return theta0 + law["twist"] / x
        return theta0 + np.interp(x, TABLE_X, TABLE)

    def dct(x):  # solve k (theta x - lam) = |lam| (lam - lc) by bisection on the monotone residual
        lo, hi = -1.0, 1.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if K * (theta(x) * x - mid) - abs(mid) * (mid - lc) > 0:
                lo = mid
            else:
                hi = mid
        lam = 0.5 * (lo + hi)
        return 0.5 * SIGMA * A * (theta(x) * x * x - lam * x)

    pts = [0.3, 0.75] if law["twist_law"] == "tabulated" else None
    return quad(dct, x0, 1.0, points=pts, epsabs=1e-14, epsrel=1e-12, limit=200)[0]


@pytest.mark.parametrize("law", LAWS, ids=lambda d: f"{d['twist_law']}{d['twist']:.2f}")
@pytest.mark.parametrize(("theta0", "wbar", "x0"), [(-0.1, 0.0, 0.0), (0.12, 0.01, 0.2)])
def test_thrust_matches_an_independent_adaptive_quadrature(law, theta0, wbar, x0):
    r = annular_rotor(theta0, wbar=wbar, root_cutout=x0, **BLADE, **law)
    assert r.C_T == pytest.approx(_reference_thrust(theta0, law, wbar, x0), abs=1e-10)


@pytest.mark.parametrize("law", LAWS, ids=lambda d: f"{d['twist_law']}{d['twist']:.2f}")
@pytest.mark.parametrize(("wbar", "x0"), [(0.0, 0.0), (0.012, 0.1), (-0.02, 0.0)])
def test_analytic_derivatives_match_central_differences(law, wbar, x0):
    # theta0 = 0.2 with linear twist -0.2 would put the zero-loading point exactly at the
    # tip, where C_T has a jump in its second derivative and central differences are O(h)
    theta0 = np.array([-0.3, -0.12, -0.02, 0.05, 0.17])
    h = 1e-6
    kw = dict(BLADE, root_cutout=x0, **law)
    r = annular_rotor(theta0, wbar=wbar, **kw)
    steps = {
        "theta0": (
            annular_rotor(theta0 + h, wbar=wbar, **kw),
            annular_rotor(theta0 - h, wbar=wbar, **kw),
        ),
        "wbar": (
            annular_rotor(theta0, wbar=wbar + h, **kw),
            annular_rotor(theta0, wbar=wbar - h, **kw),
        ),
    }
    for var, (up, dn) in steps.items():
        for c in ("C_T", "C_Q"):
            fd = (getattr(up, c) - getattr(dn, c)) / (2.0 * h)
            analytic = getattr(r, f"{c}_{var}")
            np.testing.assert_allclose(analytic, fd, rtol=1e-6, atol=1e-9 * np.abs(analytic).max())


def test_tabulated_linear_table_reproduces_the_linear_law():
    x = np.linspace(0.0, 1.0, 7)
    theta0 = np.linspace(-0.3, 0.3, 13)
    tab = annular_rotor(
        theta0, twist_law="tabulated", twist_table_x=x, twist_table=-0.2 * x, **BLADE
    )
    lin = annular_rotor(theta0, twist_law="linear", twist=-0.2, **BLADE)
    for f in FIELDS:
        np.testing.assert_allclose(getattr(tab, f), getattr(lin, f), rtol=0, atol=1e-14)


def test_uniform_inflow_limit_reduces_to_eq10():
    """theta = theta_h / x (theta0 = 0) makes the annular inflow uniform: all of Eq. 10 holds."""
    for theta_h in (0.03, 0.1, -0.08):
        kw = dict(BLADE, twist_law="hyperbolic", twist=theta_h)
        ann, uni = annular_rotor(0.0, **kw), uniform_rotor(0.0, **kw)
        for f in FIELDS:
            assert getattr(ann, f) == pytest.approx(getattr(uni, f), rel=1e-13, abs=1e-17)
        d_theta, d_w = eq10_derivatives(ann.C_T, **BLADE)
        assert ann.C_T_theta0 == pytest.approx(d_theta, rel=1e-13)
        assert ann.C_T_wbar == pytest.approx(d_w, rel=1e-13)


@pytest.mark.parametrize("law", ["linear", "hyperbolic"])
def test_zero_twist_has_zero_derivatives_at_zero_thrust(law):
    theta0 = collective_for_thrust_coefficient(0.0, twist_law=law, twist=0.0, **BLADE)
    r = annular_rotor(theta0, twist_law=law, twist=0.0, **BLADE)
    assert abs(theta0) < 1e-12
    assert abs(r.C_T_theta0) < 1e-12 and abs(r.C_T_wbar) < 1e-12
    twisted = annular_rotor(
        collective_for_thrust_coefficient(0.0, twist_law=law, twist=0.1, **BLADE),
        twist_law=law,
        twist=0.1,
        **BLADE,
    )
    assert twisted.C_T_theta0 > 0.01  # twist restores the zero-thrust derivative


@pytest.mark.parametrize("twist_deg", [0.0, 3.0, 6.5, 10.0])
def test_annular_agrees_with_eq10_at_moderate_thrust(twist_deg):
    """At C_T >= 0.008 the twist hardly matters. Measured maximum deviation over
    C_T = 0.008..0.014 and these twists: 1.4 % in dC_T/dtheta0, 3.3 % in dC_T/dwbar
    (zero twist), so the tolerances are 2 % and 4 %."""
    C_T = np.array([0.008, 0.01, 0.0119, 0.014])
    kw = dict(BLADE, twist_law="hyperbolic", twist=np.radians(twist_deg))
    r = annular_rotor(collective_for_thrust_coefficient(C_T, **kw), **kw)
    d_theta, d_w = eq10_derivatives(C_T, **BLADE)
    np.testing.assert_allclose(r.C_T_theta0, d_theta, rtol=0.02)
    np.testing.assert_allclose(r.C_T_wbar, d_w, rtol=0.04)


@pytest.mark.parametrize("C_T", [0.0, 0.004, 0.0119, -0.003])
@pytest.mark.parametrize("model", ["annular", "uniform"])
def test_paper_method_agrees_with_analytic_derivatives(C_T, model):
    kw = dict(BLADE, twist_law="hyperbolic", twist=np.radians(6.5))
    theta0, fd_theta, fd_w = paper_method_derivatives(C_T, model=model, scheme="central", **kw)
    ref = (annular_rotor if model == "annular" else uniform_rotor)(theta0, **kw)
    # uniform inflow at C_T = 0: C_T ~ dtheta |dtheta|, so any difference quotient is O(step)
    # (about 0.9 * 1e-6) while the derivative is 0: hence the absolute tolerance
    tol = dict(abs=2e-6) if model == "uniform" and C_T == 0.0 else {}
    assert fd_theta == pytest.approx(ref.C_T_theta0, rel=1e-7, **tol)
    assert fd_w == pytest.approx(ref.C_T_wbar, rel=1e-7, **tol)
    _, fw_theta, fw_w = paper_method_derivatives(C_T, model=model, **kw)  # forward, as the paper
    assert fw_theta == pytest.approx(ref.C_T_theta0, rel=1e-4, **tol)
    assert fw_w == pytest.approx(ref.C_T_wbar, rel=1e-4, **tol)


def test_batches_broadcast_without_loops():
    theta0 = np.linspace(-0.2, 0.2, 6)[:, None, None]
    twist = np.radians([0.0, 6.5, 10.0])[None, :, None]
    wbar = np.array([0.0, 0.01])
    r = annular_rotor(theta0, twist_law="hyperbolic", twist=twist, wbar=wbar, **BLADE)
    assert r.C_T.shape == (6, 3, 2)
    one = annular_rotor(
        theta0[4, 0, 0], twist_law="hyperbolic", twist=twist[0, 2, 0], wbar=0.01, **BLADE
    )
    assert r.C_T_wbar[4, 2, 1] == pytest.approx(one.C_T_wbar, rel=1e-14)
