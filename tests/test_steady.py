"""Tests of hoverlta.core.steady: steady translation with hull drag (Fig. 4)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from hoverlta.core.steady import (
    balanced_gust_speed,
    cyclic_side_force,
    drag_area_from_gust,
    spheroid_frontal_area,
    spheroid_planform_area,
    steady_vertical_velocity,
)
from published import FT, KNOT, LBF

SLUG = LBF / FT  # [kg]
RHO = 0.0023769 * SLUG / FT**3  # paper's sea-level density [kg/m^3]


def _direct_solve(a: float, k: float, F: float) -> float:
    """Root of a w + k |w| w - F = 0 by bracketing."""
    if F == 0.0:
        return 0.0
    f = lambda w: a * w + k * abs(w) * w - F  # noqa: E731
    hi = abs(F) / a if a > 0 else np.sqrt(abs(F) / k)
    return brentq(f, -2.0 * hi - 1.0, 2.0 * hi + 1.0, xtol=1e-15, rtol=1e-15)


def test_vertical_velocity_matches_brentq_on_many_points() -> None:
    rng = np.random.default_rng(5)
    n = 400
    T_theta = rng.uniform(1e4, 3e5, n)  # [N/rad]
    T_w = rng.uniform(0.0, 3e3, n) * (rng.random(n) > 0.1)  # some without rotor damping
    delta = np.radians(rng.uniform(-10.0, 10.0, n))
    C_D = rng.uniform(0.0, 1.2, n) * (rng.random(n) > 0.1)  # some without drag
    S = rng.uniform(100.0, 3000.0, n)
    C_D = np.where((T_w == 0.0) & (C_D == 0.0), 0.5, C_D)
    w = steady_vertical_velocity(T_theta, T_w, delta, RHO, C_D, S)
    ref = [
        _direct_solve(T_w[i], 0.5 * RHO * C_D[i] * S[i], -T_theta[i] * delta[i]) for i in range(n)
    ]
    np.testing.assert_allclose(w, ref, rtol=1e-12, atol=1e-14)


def test_vertical_velocity_without_drag_is_linear_and_climbs() -> None:
    T_theta = 2 * 440.9 * LBF / np.radians(1.0)
    T_w = 2 * 31.58 * LBF / FT
    delta = np.radians([-2.0, 0.0, 1.0, 3.0])
    w = steady_vertical_velocity(T_theta, T_w, delta, RHO, 0.0, 1000.0)
    np.testing.assert_allclose(w, -T_theta * delta / T_w, rtol=1e-15)
    assert w[2] / FT == pytest.approx(-14.0, rel=5e-3)  # text: about 14 ft/s per deg


def test_drag_reduces_climb_and_limits_to_pure_drag() -> None:
    T_theta, delta, k = 2e5, np.radians(1.0), 700.0
    S = 2 * k / RHO  # C_D = 1
    with_drag = steady_vertical_velocity(T_theta, 900.0, delta, RHO, 1.0, S)
    without = steady_vertical_velocity(T_theta, 900.0, delta, RHO, 0.0, S)
    assert without < with_drag < 0.0
    pure = steady_vertical_velocity(T_theta, 0.0, delta, RHO, 1.0, S)
    assert pure == pytest.approx(-np.sqrt(T_theta * delta / k), rel=1e-14)


def test_vertical_velocity_broadcasts() -> None:
    w = steady_vertical_velocity(
        1e5, np.array([[500.0], [900.0]]), np.radians([1, 2, 3]), RHO, 0.6, 1e3
    )
    assert w.shape == (2, 3) and np.all(w < 0.0)


def test_gust_balance_round_trip() -> None:
    Y = np.array([-3e4, -10.0, 0.0, 5.0, 4.4e4])
    C_D, S = 0.65, 1700.0
    V = balanced_gust_speed(Y, RHO, C_D, S)
    assert np.all(np.sign(V) == np.sign(Y))
    np.testing.assert_allclose(0.5 * RHO * C_D * S * V * np.abs(V), Y, rtol=1e-14)
    nonzero = Y != 0.0
    np.testing.assert_allclose(
        drag_area_from_gust(Y[nonzero], V[nonzero], RHO), C_D * S, rtol=1e-14
    )


def test_paper_gust_calibration() -> None:
    # 10 deg of lateral cyclic on 10,000 lb of total thrust holds a 6.5-knot gust.
    T, delta, V = 10_000.0 * LBF, np.radians(10.0), 6.5 * KNOT
    forms = ("small_angle", "sin", "tan")
    Y = {f: cyclic_side_force(T, delta, f) for f in forms}
    assert Y["sin"] < Y["small_angle"] < Y["tan"]
    assert Y["sin"] / Y["small_angle"] == pytest.approx(np.sin(delta) / delta, rel=1e-15)
    CDS = drag_area_from_gust(Y["small_angle"], V, RHO)
    assert CDS == pytest.approx(2 * T * delta / (RHO * V**2), rel=1e-14)
    assert CDS / FT**2 == pytest.approx(1.22e4, rel=2e-3)
    C_D = CDS / spheroid_planform_area(324.0 * FT, 73.6 * FT)
    assert C_D == pytest.approx(0.651, abs=1e-3)
    assert balanced_gust_speed(
        Y["small_angle"], RHO, C_D, spheroid_planform_area(324.0 * FT, 73.6 * FT)
    ) == pytest.approx(V, rel=1e-13)


def test_cyclic_side_force_per_rotor() -> None:
    T = np.array([[3e4, 1.5e4, 1.5e4]])  # (batch, rotor)
    Y = cyclic_side_force(T, np.radians(5.0)).sum(axis=-1)
    assert Y[0] == pytest.approx(6e4 * np.radians(5.0))


def test_spheroid_areas() -> None:
    assert spheroid_planform_area(10.0, 2.0) == pytest.approx(np.pi * 5.0)
    assert spheroid_frontal_area(2.0) == pytest.approx(np.pi)
    np.testing.assert_allclose(spheroid_planform_area(3.0, 3.0), spheroid_frontal_area(3.0))
    assert spheroid_planform_area(np.array([1.0, 2.0]), 1.0).shape == (2,)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: steady_vertical_velocity(1e5, 900.0, 0.01, RHO, -0.1, 1e3), "drag_coefficient"),
        (lambda: steady_vertical_velocity(1e5, 900.0, 0.01, RHO, 0.5, -1.0), "reference_area"),
        (lambda: steady_vertical_velocity(1e5, -9.0, 0.01, RHO, 0.5, 1e3), "T_w_total"),
        (lambda: steady_vertical_velocity(1e5, 900.0, 0.01, 0.0, 0.5, 1e3), "rho"),
        (lambda: steady_vertical_velocity(1e5, 0.0, 0.01, RHO, 0.0, 1e3), "no steady"),
        (lambda: steady_vertical_velocity(np.nan, 900.0, 0.01, RHO, 0.5, 1e3), "finite"),
        (lambda: balanced_gust_speed(1e4, RHO, -0.5, 1e3), "drag_coefficient"),
        (lambda: balanced_gust_speed(1e4, RHO, 0.5, -1e3), "reference_area"),
        (lambda: balanced_gust_speed(1e4, RHO, 0.0, 1e3), "zero drag area"),
        (lambda: drag_area_from_gust(1e4, 0.0, RHO), "nonzero"),
        (lambda: cyclic_side_force(1e4, 0.1, "cos"), "form"),
        (lambda: cyclic_side_force(1e4, 2.0, "tan"), "90 deg"),
        (lambda: spheroid_planform_area(-1.0, 2.0), "length"),
        (lambda: spheroid_frontal_area(-2.0), "diameter"),
    ],
)
def test_invalid_inputs_raise(call, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        call()
