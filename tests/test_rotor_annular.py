"""Closed-form annular-momentum thrust, hyperbolic twist (paper Eq. 11, corrected and general)."""

import numpy as np
import pytest

from hoverlta.core.rotor.annular import (
    annular_hyperbolic_thrust_coefficient,
    eq11_thrust_coefficient,
)
from hoverlta.core.rotor.bemt import annular_rotor
from hoverlta.core.rotor.trim import collective_for_thrust_coefficient

SIGMA, A = 0.089, 5.73  # Appendix rotor
BLADE = dict(solidity=SIGMA, lift_slope=A)
THETA_H = np.radians(6.5)  # XV-15 equivalent hyperbolic twist (wash-out positive)


def eq11_as_ocr_printed(theta0, theta_h):
    """Eq. 11 with the OCR's exponent 3/2 in the second term of I (a misprint)."""
    th, xc = 32.0 * theta0 / (A * SIGMA), -theta_h / theta0
    outer = 1.0 + th * (xc - 1.0)
    inner = (
        -4 / 15 + 2 / 15 * (1 - th * xc) ** 1.5 - outer**2.5 / 5 + (1 + th * xc) * outer**1.5 / 3
    )
    ct_star = th / 6 * (1 - 1.5 * xc) + (xc**2 - 0.5) - 2 / th**2 * inner
    return ct_star * (A * SIGMA) ** 2 / 32


def quadrature(theta0, theta_h, **kw):
    return annular_rotor(theta0, twist_law="hyperbolic", twist=theta_h, **BLADE, **kw).C_T


def test_eq11_matches_quadrature_in_its_regime():
    theta0 = np.linspace(-0.45, -THETA_H * 1.02, 40)  # theta0 < 0 < theta_h, 0 < X_c < 1
    closed = eq11_thrust_coefficient(theta0, THETA_H, **BLADE)
    np.testing.assert_allclose(closed, quadrature(theta0, THETA_H), rtol=0, atol=1e-14)


def test_eq11_gives_zero_thrust_at_the_zero_thrust_collective():
    theta_zero = collective_for_thrust_coefficient(
        0.0, twist_law="hyperbolic", twist=THETA_H, **BLADE
    )
    assert -0.5 < theta_zero < -THETA_H  # inside Eq. 11's regime
    assert abs(eq11_thrust_coefficient(theta_zero, THETA_H, **BLADE)) < 1e-15
    # the OCR's printed exponent does not give zero thrust there (model-notes)
    assert abs(eq11_as_ocr_printed(theta_zero, THETA_H)) > 1e-4


def test_eq11_refuses_values_outside_its_regime():
    with pytest.raises(ValueError, match="Eq. 11"):
        eq11_thrust_coefficient(0.05, THETA_H, **BLADE)


@pytest.mark.parametrize("theta_h", [-0.2, -THETA_H, 0.0, THETA_H, 0.2])
@pytest.mark.parametrize(("wbar", "x0"), [(0.0, 0.0), (0.02, 0.0), (-0.025, 0.2), (0.0, 0.3)])
def test_general_closed_form_matches_quadrature_for_all_signs(theta_h, wbar, x0):
    """Loading positive everywhere, negative everywhere, or changing sign at X_c."""
    theta0 = np.concatenate([np.linspace(-0.4, 0.4, 33), [1e-9, -1e-7, 1e-4]])
    kw = dict(wbar=wbar, root_cutout=x0)
    closed = annular_hyperbolic_thrust_coefficient(theta0, theta_h, **BLADE, **kw)
    np.testing.assert_allclose(closed, quadrature(theta0, theta_h, **kw), rtol=0, atol=1e-14)


def test_general_closed_form_reduces_to_eq11():
    theta0 = np.linspace(-0.4, -0.15, 11)
    np.testing.assert_allclose(
        annular_hyperbolic_thrust_coefficient(theta0, THETA_H, **BLADE),
        eq11_thrust_coefficient(theta0, THETA_H, **BLADE),
        rtol=1e-13,
    )


def test_thrust_is_exactly_antisymmetric_in_collective_and_twist():
    """C_T(theta0, theta_h) = -C_T(-theta0, -theta_h): the printed twist sign is immaterial."""
    theta0 = np.linspace(-0.3, 0.3, 25)
    for f in (annular_hyperbolic_thrust_coefficient, lambda t, h, **k: quadrature(t, h)):
        plus = f(theta0, THETA_H, **BLADE)
        minus = f(-theta0, -THETA_H, **BLADE)
        assert np.array_equal(plus, -minus)
    # with a shaft velocity, it holds with wbar reversed as well
    a = annular_hyperbolic_thrust_coefficient(theta0, THETA_H, wbar=0.01, **BLADE)
    b = annular_hyperbolic_thrust_coefficient(-theta0, -THETA_H, wbar=-0.01, **BLADE)
    assert np.array_equal(a, -b)


def test_uniform_inflow_point_of_ideal_twist():
    """theta0 = 0 with hyperbolic twist: uniform inflow, C_T = 2 lambda^2 exactly."""
    k = SIGMA * A / 8.0
    lam = (np.sqrt(k * k + 4.0 * k * THETA_H) - k) / 2.0
    ct = annular_hyperbolic_thrust_coefficient(0.0, THETA_H, **BLADE)
    assert ct == pytest.approx(2.0 * lam**2, rel=1e-14)
