"""Momentum power with figure of merit, and trimmed maximum thrust (both power models)."""

import numpy as np
import pytest
from scipy.optimize import linprog, minimize

from hoverlta.core.rotor import (
    installed_power_required,
    max_thrust_from_power,
    max_thrust_trimmed,
    max_thrust_trimmed_independent,
    max_thrust_trimmed_shared,
    power_coefficient,
)

RNG = np.random.default_rng(7)


def test_max_thrust_inverts_installed_power():
    kw = dict(rho=1.225, disk_area=45.6, figure_of_merit=0.65, transmission_efficiency=0.92)
    T = np.array([0.0, 1e3, 3.3e4])
    P = installed_power_required(T, **kw)
    np.testing.assert_allclose(max_thrust_from_power(P, **kw), T, rtol=1e-14)
    assert P[1] == pytest.approx(1e3**1.5 / np.sqrt(2 * 1.225 * 45.6) / (0.65 * 0.92))
    assert installed_power_required(-1e3, **kw) == P[1]
    with pytest.raises(ValueError, match="figure_of_merit"):
        power_coefficient(rho=1.2, disk_area=1.0, figure_of_merit=1.2)


def _random_configs(batch, n):
    """Random hub positions [m] with the CG strictly inside their convex hull (n >= 3), or
    two rotors on a line through the CG (n = 2)."""
    if n == 2:
        r = RNG.uniform(10.0, 60.0, (batch, 2)) * [1.0, -1.0]
        angle = RNG.uniform(0.0, np.pi, (batch, 1))
        return r * np.cos(angle), r * np.sin(angle)
    angle = 2 * np.pi * np.arange(n) / n + RNG.uniform(-0.3, 0.3, (batch, n))
    r = RNG.uniform(10.0, 60.0, (batch, n))
    return r * np.cos(angle), 0.5 * r * np.sin(angle)


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_independent_model_equals_linprog(n):
    x, y = _random_configs(20, n)
    t_max = RNG.uniform(1e4, 4e4, (20, n))
    # moments of a random admissible thrust set, so that every case is feasible
    t_any = RNG.uniform(0.0, 1.0, (20, n)) * t_max * (n > 2)
    M, L = np.sum(x * t_any, -1), -np.sum(y * t_any, -1)
    res = max_thrust_trimmed_independent(x, y, t_max, pitching_moment=M, rolling_moment=L)
    for i in range(20):
        lp = linprog(
            -np.ones(n),
            A_eq=np.array([x[i], y[i]]),
            b_eq=[M[i], -L[i]],
            bounds=list(zip(np.zeros(n), t_max[i], strict=True)),
            method="highs",
        )
        assert lp.status == 0
        assert res.total[i] == pytest.approx(-lp.fun, rel=1e-9)
    np.testing.assert_allclose(np.sum(res.thrust * x, -1), M, atol=1e-6 * np.abs(M).max() + 1e-6)
    assert np.all(res.thrust <= t_max * (1 + 1e-12)) and np.all(res.thrust >= 0.0)


def test_independent_model_refuses_untrimmable_moments():
    with pytest.raises(ValueError, match="balance"):
        max_thrust_trimmed_independent([10.0, -10.0], [0.0, 0.0], [1.0, 1.0], pitching_moment=50.0)


@pytest.mark.parametrize("n", [2, 3, 4])
def test_shared_model_equals_slsqp(n):
    batch = 6
    x, y = _random_configs(batch, n)
    c = RNG.uniform(0.1, 0.2, (batch, n))
    P = RNG.uniform(1e6, 2e6, batch)
    # moments of a random thrust set using at most half the power: always feasible
    t_any = RNG.uniform(0.0, 1.0, (batch, n)) * (n > 2)
    t_any *= ((0.5 * P / np.sum(c * t_any**1.5, -1).clip(1e-300)) ** (2 / 3))[:, None]
    M, L = np.sum(x * t_any, -1), -np.sum(y * t_any, -1)
    res = max_thrust_trimmed_shared(x, y, c, P, pitching_moment=M, rolling_moment=L)
    rows = 1 if n == 2 else 2  # two rotors in line with the CG: the y row is redundant
    for i in range(batch):
        t0 = t_any[i] if n > 2 else np.full(n, 0.5 * (P[i] / c[i].sum()) ** (2 / 3))  # feasible
        opt = minimize(
            lambda t: -t.sum() / 1e4,
            t0,
            jac=lambda t: -np.ones(n) / 1e4,
            method="SLSQP",
            bounds=[(0.0, None)] * n,
            constraints=[
                {"type": "ineq", "fun": lambda t, i=i: (P[i] - np.sum(c[i] * t**1.5)) / P[i]},
                {
                    "type": "eq",
                    "fun": lambda t, i=i: ((np.array([x[i], y[i]]) @ t - [M[i], -L[i]]) / 1e5)[
                        :rows
                    ],
                },
            ],
            options={"ftol": 1e-14, "maxiter": 500},
        )
        assert opt.success
        assert res.total[i] == pytest.approx(-opt.fun * 1e4, rel=2e-6)
        assert res.total[i] >= -opt.fun * 1e4 * (1 - 1e-9)  # ours is the exact optimum
    assert np.sum(c * res.thrust**1.5, -1) == pytest.approx(P, rel=1e-12)
    np.testing.assert_allclose(np.sum(res.thrust * x, -1), M, atol=1e-6 * 1e5)
    np.testing.assert_allclose(-np.sum(res.thrust * y, -1), L, atol=1e-6 * 1e5)


def test_shared_model_with_the_cg_on_the_edge_of_the_rotor_hull():
    """Rotors 3 and 4 on one side of the line through rotors 1, 2 and the CG: they must
    stay unloaded, and the dual is flat in one direction (a general NLP solver stalls)."""
    x, y = np.array([40.0, -40.0, -34.9, 48.6]), np.array([25.0, -25.0, -22.3, 0.23])
    c = np.array([0.103, 0.101, 0.121, 0.164])
    res = max_thrust_trimmed_shared(x, y, c, 1e6)
    t = (1e6 / (c[0] + c[1])) ** (2 / 3)
    np.testing.assert_allclose(res.thrust, [t, t, 0.0, 0.0], atol=1e-6 * t)


def test_power_models_by_name_and_shared_at_least_independent():
    x = np.array([[20.0, 20.0, -60.0]])
    y = np.array([[-10.0, 10.0, 0.0]])
    kw = dict(installed_power=np.full((1, 3), 6e5), rho=1.225, disk_area=45.6)
    ind = max_thrust_trimmed(x, y, power_model="independent", **kw)
    sha = max_thrust_trimmed(x, y, power_model="shared", **kw)
    assert ind.thrust.shape == (1, 3) and sha.total.shape == (1,)
    assert sha.total[0] > ind.total[0]  # pooling power can only help
    with pytest.raises(ValueError, match="power model"):
        max_thrust_trimmed(x, y, power_model="pooled", **kw)
