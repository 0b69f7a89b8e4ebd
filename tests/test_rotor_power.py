"""Momentum power with figure of merit, and trimmed maximum thrust (both power models)."""

import numpy as np
import pytest
from scipy.optimize import linprog, minimize

from hoverlta.core.rotor.power import (
    installed_power_required,
    max_thrust_from_power,
    power_coefficient,
)
from hoverlta.core.rotor.trimmed_thrust import (
    max_thrust_trimmed,
    max_thrust_trimmed_independent,
    max_thrust_trimmed_shared,
)


def test_max_thrust_inverts_installed_power():
    kw = dict(rho=1.225, disk_area=45.6, figure_of_merit=0.65, transmission_efficiency=0.92)
    T = np.array([0.0, 1e3, 3.3e4])
    P = installed_power_required(T, **kw)
    np.testing.assert_allclose(max_thrust_from_power(P, **kw), T, rtol=1e-14)
    assert P[1] == pytest.approx(1e3**1.5 / np.sqrt(2 * 1.225 * 45.6) / (0.65 * 0.92))
    assert installed_power_required(-1e3, **kw) == P[1]
    with pytest.raises(ValueError, match="figure_of_merit"):
        power_coefficient(rho=1.2, disk_area=1.0, figure_of_merit=1.2)


def _random_configs(rng, batch, n):
    """Random hub positions [m] with the CG strictly inside their convex hull (n >= 3), or
    two rotors on a line through the CG (n = 2)."""
    if n == 2:
        r = rng.uniform(10.0, 60.0, (batch, 2)) * [1.0, -1.0]
        angle = rng.uniform(0.0, np.pi, (batch, 1))
        return r * np.cos(angle), r * np.sin(angle)
    angle = 2 * np.pi * np.arange(n) / n + rng.uniform(-0.3, 0.3, (batch, n))
    r = rng.uniform(10.0, 60.0, (batch, n))
    return r * np.cos(angle), 0.5 * r * np.sin(angle)


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_independent_model_equals_linprog(n, rng):
    x, y = _random_configs(rng, 20, n)
    t_max = rng.uniform(1e4, 4e4, (20, n))
    # moments of a random admissible thrust set, so that every case is feasible
    t_any = rng.uniform(0.0, 1.0, (20, n)) * t_max * (n > 2)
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


def _dual_minimum(x, y, lo, hi, M, L):
    """The LP's optimum by its dual, independently of any solver: the minimum of the convex
    piecewise-linear g(lam) = b.lam + sum max(c_i hi_i, c_i lo_i), c_i = 1 - a_i.lam,
    over the vertices of the lines c_i = 0 (with the CG inside the hubs' hull the
    minimum is attained at one of them; strong duality for a feasible LP)."""
    a, b = np.column_stack([x, y]), np.array([M, -L])
    best = np.inf
    for i in range(len(x)):
        for j in range(i + 1, len(x)):
            pair = a[[i, j]]
            if abs(np.linalg.det(pair)) < 1e-9 * np.abs(pair).max() ** 2:
                continue
            lam = np.linalg.solve(pair, [1.0, 1.0])
            c = 1.0 - a @ lam
            best = min(best, b @ lam + np.sum(np.maximum(c * hi, c * lo)))
    return best


@pytest.mark.parametrize("n", [13, 20, 40])
def test_independent_model_beyond_the_enumeration_is_the_dual_optimum(n, rng):
    """More than 12 rotors (HiGHS instead of the 2^n vertices): the thrusts balance the
    moments within their bounds, and their sum equals the dual minimum found without a
    solver; a grid of rotors in rows (many ties in the dual) included."""
    x, y = _random_configs(rng, 4, n)
    grid_x, grid_y = np.meshgrid(np.linspace(-60, 60, n // 2), [-20.0, 20.0])
    x = np.vstack([x, grid_x.ravel()[: n - 1].tolist() + [0.0]])
    y = np.vstack([y, grid_y.ravel()[: n - 1].tolist() + [-5.0]])
    t_max = rng.uniform(1e4, 4e4, (5, n))
    t_any = rng.uniform(0.0, 1.0, (5, n)) * t_max
    M, L = np.sum(x * t_any, -1), -np.sum(y * t_any, -1)
    M[-1] = L[-1] = 0.0
    res = max_thrust_trimmed_independent(x, y, t_max, pitching_moment=M, rolling_moment=L)
    assert np.all(res.thrust <= t_max) and np.all(res.thrust >= 0.0)
    np.testing.assert_allclose(np.sum(res.thrust * x, -1), M, atol=1e-6 * np.abs(M).max() + 1e-3)
    np.testing.assert_allclose(-np.sum(res.thrust * y, -1), L, atol=1e-6 * np.abs(L).max() + 1e-3)
    for i in range(5):
        dual = _dual_minimum(x[i], y[i], 0.0, t_max[i], M[i], L[i])
        assert res.total[i] == pytest.approx(dual, rel=1e-9)
        assert res.total[i] >= t_any[i].sum() * (1 - 1e-12)  # never below a feasible set


def test_independent_model_simplex_equals_the_enumeration(rng):
    """Both methods of the independent model on the same 4- to 12-rotor problems."""
    from hoverlta.core.rotor.trimmed_thrust import _independent_by_simplex, _moment_rows

    for n in (4, 8, 12):
        x, y = _random_configs(rng, 6, n)
        t_max = rng.uniform(1e4, 4e4, (6, n))
        t_any = rng.uniform(0.0, 1.0, (6, n)) * t_max
        M, L = np.sum(x * t_any, -1), -np.sum(y * t_any, -1)
        enum = max_thrust_trimmed_independent(x, y, t_max, pitching_moment=M, rolling_moment=L)
        A, b = _moment_rows(x, y, M, L)
        lp = _independent_by_simplex(A, b, np.zeros_like(t_max), t_max)
        np.testing.assert_allclose(lp.total, enum.total, rtol=1e-9)


def test_independent_model_beyond_the_enumeration_refuses_untrimmable_moments():
    x, y = np.linspace(10.0, 40.0, 13), np.zeros(13)  # every hub ahead of the CG
    assert max_thrust_trimmed_independent(x, y, np.ones(13)).total == 0.0  # all off
    with pytest.raises(ValueError, match="balance"):  # no upward thrust gives nose down
        max_thrust_trimmed_independent(x, y, np.ones(13), pitching_moment=-5.0)


def test_independent_model_refuses_untrimmable_moments():
    with pytest.raises(ValueError, match="balance"):
        max_thrust_trimmed_independent([10.0, -10.0], [0.0, 0.0], [1.0, 1.0], pitching_moment=50.0)


def _shared_case(rng, batch, n):
    """Random shared-power problems that are always feasible: the moments are those of a
    random thrust set using half the power (zero moments for two rotors in line)."""
    x, y = _random_configs(rng, batch, n)
    c = rng.uniform(0.1, 0.2, (batch, n))
    P = rng.uniform(1e6, 2e6, batch)
    if n == 2:  # a thrust ratio that balances the two arms: t1 x1 + t2 x2 = 0
        t_any = np.abs(x[:, ::-1])
    else:
        t_any = rng.uniform(0.0, 1.0, (batch, n))
    t_any = t_any * ((0.5 * P / np.sum(c * t_any**1.5, -1)) ** (2 / 3))[:, None]
    M, L = np.sum(x * t_any, -1), -np.sum(y * t_any, -1)
    return x, y, c, P, M, L, t_any


def _kkt_residual(t, x, y, c, *, active_tol=1e-9):
    """Optimality certificate of max sum t s.t. sum c t^1.5 <= P, [x; y] t = b, t >= 0.

    The problem is convex, so the KKT conditions are sufficient for the global optimum:
    1 - (A^T nu)_i = 1.5 lam c_i sqrt(t_i) with lam >= 0 where t_i > 0, and
    1 - (A^T nu)_i <= 0 where t_i = 0. Solves for (lam, nu) by least squares on the
    loaded rotors and returns (stationarity residual, lam, largest violation on the
    unloaded ones), all dimensionless.
    """
    loaded = t > active_tol * t.max()
    A = np.array([x, y])  # (2, n)
    # unknowns (lam, nu_x, nu_y): 1.5 c_i sqrt(t_i) lam + A_i . nu = 1 on the loaded rotors
    G = np.column_stack([1.5 * c * np.sqrt(t), A.T])[loaded]
    sol, *_ = np.linalg.lstsq(G, np.ones(loaded.sum()), rcond=None)
    stationarity = np.abs(G @ sol - 1.0).max()
    unloaded = 1.0 - A.T[~loaded] @ sol[1:]
    violation = float(unloaded.max()) if unloaded.size else 0.0
    return stationarity, sol[0], violation


@pytest.mark.parametrize("n", [2, 3, 4])
def test_shared_model_is_the_optimum(n, rng):
    """Properties, not another solver's digits: the answer uses exactly the available power,
    balances the moments, and satisfies the KKT conditions of the convex program."""
    x, y, c, P, M, L, _ = _shared_case(rng, 8, n)
    res = max_thrust_trimmed_shared(x, y, c, P, pitching_moment=M, rolling_moment=L)
    np.testing.assert_allclose(np.sum(c * res.thrust**1.5, -1), P, rtol=1e-12)
    np.testing.assert_allclose(np.sum(res.thrust * x, -1), M, atol=1e-6 * 1e5)
    np.testing.assert_allclose(-np.sum(res.thrust * y, -1), L, atol=1e-6 * 1e5)
    assert np.all(res.thrust >= 0.0)
    for i in range(len(P)):
        if n == 2:  # one moment row (the y row is a multiple of the x row)
            xi, yi = x[i], np.zeros(n)
        else:
            xi, yi = x[i], y[i]
        stationarity, lam, violation = _kkt_residual(res.thrust[i], xi, yi, c[i])
        assert stationarity < 1e-8
        assert lam > 0.0
        assert violation <= 1e-8


@pytest.mark.parametrize("n", [2, 3, 4])
def test_shared_model_no_worse_than_slsqp(n, rng):
    """SLSQP from a feasible start, as an independent check: hoverlta's answer is never below
    a feasible SLSQP point, and SLSQP's converged value is within a loose 1e-3 of it."""
    x, y, c, P, M, L, t_any = _shared_case(rng, 6, n)
    res = max_thrust_trimmed_shared(x, y, c, P, pitching_moment=M, rolling_moment=L)
    rows = 1 if n == 2 else 2  # two rotors in line with the CG: the y row is redundant
    for i in range(len(P)):
        opt = minimize(
            lambda t: -t.sum() / 1e4,
            t_any[i],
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
            options={"ftol": 1e-12, "maxiter": 500},
        )
        t = np.clip(opt.x, 0.0, None)
        feasible = (np.sum(c[i] * t**1.5) <= P[i] * (1 + 1e-9)) and np.allclose(
            (np.array([x[i], y[i]]) @ t)[:rows], [M[i], -L[i]][:rows], atol=1.0
        )
        if feasible:
            assert res.total[i] >= t.sum() * (1 - 1e-9)  # ours is the exact optimum
        if opt.success and feasible:
            assert res.total[i] == pytest.approx(t.sum(), rel=1e-3)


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
