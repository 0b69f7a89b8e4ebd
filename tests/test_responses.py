"""Tests of hoverlta.core.responses (ZOH responses) and hoverlta.core.steady_state."""

from __future__ import annotations

import control
import numpy as np
import pytest

from hoverlta.core.responses import (
    forced_response,
    step_response,
    zoh_discretize,
)
from hoverlta.core.steady_state import steady_state
from published import FT, LBF

SLUG = LBF / FT  # [kg]


def hover_longitudinal(
    Z_w: float = -0.015,
    Z_q: float = 0.1,
    M_w: float = 1e-4,
    M_q: float = -0.02,
    w_th2: float = 0.07,
    g_eff: float = 0.5,
) -> np.ndarray:
    """Hover-like longitudinal A for states [u_DC, w_DC, q, theta] (Eq. 8 form)."""
    return np.array(
        [
            [0.0, 0.0, 0.0, g_eff],
            [0.0, Z_w, Z_q, 0.0],
            [0.0, M_w, M_q, -w_th2],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )


#: Three inputs: collective (heave and a moment), longitudinal cyclic, differential collective.
B_HOVER = np.array(
    [
        [0.0, 0.024, 0.0],
        [-0.30, 0.0, -0.05],
        [0.002, 0.0006, 0.004],
        [0.0, 0.0, 0.0],
    ]
)


# --- analytic references -----------------------------------------------------


def test_first_order_lag_batched() -> None:
    tau = np.array([0.5, 3.0, 40.0])
    A = (-1.0 / tau)[:, None, None]
    B = (1.0 / tau)[:, None, None]
    t = np.linspace(0.0, 100.0, 2001)
    x = step_response(A, B, t, [1.0]).states[..., 0]
    exact = 1.0 - np.exp(-t[None, :] / tau[:, None])
    assert x.shape == (3, t.size)
    np.testing.assert_allclose(x, exact, rtol=0, atol=1e-12)


def test_undamped_and_damped_oscillators() -> None:
    omega = 0.8
    zeta = np.array([0.0, 0.05, 0.3, 0.9])
    A = np.zeros((zeta.size, 2, 2))
    A[:, 0, 1] = 1.0
    A[:, 1, 0] = -(omega**2)
    A[:, 1, 1] = -2.0 * zeta * omega
    B = np.array([[0.0], [omega**2]])
    t = np.arange(0.0, 300.0 + 0.25, 0.25)
    x = step_response(A, B, t, [1.0]).states
    wd = omega * np.sqrt(1.0 - zeta**2)[:, None]
    decay = np.exp(-zeta[:, None] * omega * t)
    ratio = (zeta / np.sqrt(1.0 - zeta**2))[:, None]
    pos = 1.0 - decay * (np.cos(wd * t) + ratio * np.sin(wd * t))
    vel = decay * (omega**2 / wd) * np.sin(wd * t)
    np.testing.assert_allclose(x[..., 0], pos, rtol=0, atol=1e-10)
    np.testing.assert_allclose(x[..., 1], vel, rtol=0, atol=1e-10)


def test_double_integrator_repeated_pole_at_origin() -> None:
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    t = np.arange(0.0, 300.5, 0.5)
    x = step_response(A, B, t, [1.0]).states
    np.testing.assert_allclose(x[:, 0], t**2 / 2.0, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(x[:, 1], t, rtol=1e-12, atol=1e-12)


def test_zoh_matches_closed_form_for_jordan_block() -> None:
    # exp([[0, 1], [0, 0]] dt) = [[1, dt], [0, 1]]; Bd = [dt^2/2, dt].
    dt = np.array([0.1, 0.5, 2.0])
    Ad, Bd = zoh_discretize(np.array([[0.0, 1.0], [0.0, 0.0]]), np.array([[0.0], [1.0]]), dt)
    assert Ad.shape == (3, 2, 2) and Bd.shape == (3, 2, 1)
    np.testing.assert_allclose(Ad[:, 0, 1], dt, rtol=1e-14)
    np.testing.assert_allclose(Bd[:, :, 0], np.stack([dt**2 / 2, dt], axis=-1), rtol=1e-14)


def test_initial_condition_and_outputs() -> None:
    A = np.array([[-0.2]])
    B = np.array([[0.0]])
    t = np.linspace(0.0, 10.0, 101)
    C = np.array([[2.0], [1.0]])
    D = np.array([[0.0], [3.0]])
    res = forced_response(A, B, t, np.ones((t.size, 1)), x0=[5.0], C=C, D=D)
    np.testing.assert_allclose(res.states[:, 0], 5.0 * np.exp(-0.2 * t), rtol=1e-13)
    np.testing.assert_allclose(res.outputs[:, 0], 10.0 * np.exp(-0.2 * t), rtol=1e-13)
    np.testing.assert_allclose(res.outputs[:, 1], 5.0 * np.exp(-0.2 * t) + 3.0, rtol=1e-13)
    assert forced_response(A, B, t, np.zeros(t.size)).outputs is None


# --- against python-control --------------------------------------------------


def _relative_error(ours: np.ndarray, ref: np.ndarray) -> float:
    return float(np.max(np.abs(ours - ref)) / np.max(np.abs(ref)))


@pytest.mark.parametrize("mix", [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1, -0.5, 2]])
def test_step_matches_python_control(mix: list[float]) -> None:
    A = hover_longitudinal()
    t = np.arange(0.0, 300.0 + 0.5, 0.5)
    ours = step_response(A, B_HOVER, t, mix, amplitude=np.radians(1.0)).states
    sys = control.ss(A, B_HOVER, np.eye(4), np.zeros((4, 3)))
    U = np.radians(1.0) * np.outer(mix, np.ones(t.size))
    ref = control.forced_response(sys, T=t, U=U).outputs.T
    assert _relative_error(ours, ref) < 1e-9


def test_batched_systems_match_python_control_loop() -> None:
    rng = np.random.default_rng(7)
    n_sys = 12
    params = {
        "Z_w": -0.015 * rng.uniform(0.5, 2.0, n_sys),
        "Z_q": 0.1 * rng.uniform(-1.0, 1.0, n_sys),
        "M_w": 1e-4 * rng.uniform(-1.0, 1.0, n_sys),
        "M_q": -0.02 * rng.uniform(0.2, 3.0, n_sys),
        "w_th2": 0.07 * rng.uniform(0.5, 1.5, n_sys),
    }
    A = np.stack([hover_longitudinal(**{k: v[i] for k, v in params.items()}) for i in range(n_sys)])
    B = B_HOVER * rng.uniform(0.5, 1.5, (n_sys, 1, 3))
    t = np.arange(0.0, 300.0 + 0.5, 0.5)
    ours = step_response(A, B, t, [1.0, 1.0, 0.0]).states
    for i in range(n_sys):
        sys = control.ss(A[i], B[i], np.eye(4), np.zeros((4, 3)))
        U = np.outer([1.0, 1.0, 0.0], np.ones(t.size))
        ref = control.forced_response(sys, T=t, U=U).outputs.T
        assert _relative_error(ours[i], ref) < 1e-9


def test_staircase_input_matches_python_control_zoh() -> None:
    # python-control interpolates continuous-time inputs linearly (FOH), so the
    # ZOH reference for a general input is its discrete-time zoh simulation.
    A = hover_longitudinal()
    dt = 0.5
    t = np.arange(0.0, 300.0 + dt, dt)
    rng = np.random.default_rng(3)
    u = rng.normal(size=(t.size, 3)) * np.radians(1.0)
    ours = forced_response(A, B_HOVER, t, u, x0=[0.1, -0.2, 0.01, 0.02]).states
    sysd = control.c2d(control.ss(A, B_HOVER, np.eye(4), np.zeros((4, 3))), dt, method="zoh")
    ref = control.forced_response(sysd, T=t, U=u.T, X0=[0.1, -0.2, 0.01, 0.02]).outputs.T
    assert _relative_error(ours, ref) < 1e-9


# --- the paper's steady climb (Fig. 6, text: about 14 ft/s per deg) -----------


def test_steady_climb_and_heave_time_constant() -> None:
    T_theta = 440.9 * LBF / np.radians(1.0)  # per rotor [N/rad]
    T_w = 31.58 * LBF / FT  # per rotor [N s/m]
    M_z = 4204.0 * SLUG  # M'_z [kg]
    # Two rotors at the DC: heave decoupled from pitch (Z_q = M_w = 0).
    A = hover_longitudinal(Z_w=-2 * T_w / M_z, Z_q=0.0, M_w=0.0)
    B = np.zeros((4, 2))
    B[1, :] = -T_theta / M_z  # thrust up is -z
    tau = M_z / (2 * T_w)
    t = np.linspace(0.0, 10.0 * tau, 1001)
    w = step_response(A, B, t, [1.0, 1.0], amplitude=np.radians(1.0)).states[:, 1]
    w_ss = -2 * T_theta * np.radians(1.0) / (2 * T_w)
    assert w_ss / FT == pytest.approx(-14.0, rel=5e-3)
    assert tau == pytest.approx(66.6, abs=0.1)  # model-notes: "about 67 s" (birotor)
    assert w[100] / w_ss == pytest.approx(1.0 - np.exp(-1.0), rel=1e-10)
    assert w[-1] / w_ss == pytest.approx(1.0 - np.exp(-10.0), rel=1e-10)
    ss = steady_state(A, B, np.radians([1.0, 1.0]))
    assert ss.reaches_steady_state[1] and ss.x[1] == pytest.approx(w_ss, rel=1e-10)


# --- steady states -------------------------------------------------------------


def test_steady_state_nonsingular() -> None:
    A = np.array([[-1.0, 0.3], [-0.2, -0.5]])
    B = np.eye(2)
    u = np.array([0.7, -1.1])
    ss = steady_state(A, B, u)
    np.testing.assert_allclose(ss.x, -np.linalg.solve(A, u), rtol=1e-13)
    assert ss.reaches_steady_state.all() and ss.unique.all() and ss.rank == 2
    assert ss.time_constant == pytest.approx(1.0 / 0.7, rel=1e-12)  # poles -0.7, -0.8


def test_steady_state_flags_driven_integrator_and_matches_simulation() -> None:
    A = hover_longitudinal()
    u = np.array([0.0, np.radians(1.0), 0.0])  # cyclic: steady force on u_DC
    ss = steady_state(A, B_HOVER, u)
    assert ss.rank == 3 and ss.stable
    assert list(ss.reaches_steady_state) == [False, True, True, True]
    assert list(ss.growth_order) == [1, 0, 0, 0]
    assert not ss.unique[0] and ss.unique[1:].all()
    assert np.isnan(ss.x[0])
    dt = 0.5
    t = np.arange(0.0, 60.0 * ss.time_constant, dt)
    x = forced_response(A, B_HOVER, t, np.broadcast_to(u, (t.size, 3))).states
    np.testing.assert_allclose(ss.x[1:], x[-1, 1:], rtol=1e-8, atol=1e-15)
    slope = (x[-1, 0] - x[-2, 0]) / dt
    assert ss.rate[0] == pytest.approx(slope, rel=1e-8)
    # The steady acceleration of u_DC is g_eff * theta_ss + X_delta.
    assert ss.rate[0] == pytest.approx(0.5 * ss.x[3] + B_HOVER[0] @ u, rel=1e-10)


def test_steady_state_undriven_integrator_keeps_transient_value() -> None:
    A = hover_longitudinal()
    # Left null vector y of A: an input with y.b = 0 leaves u_DC unforced in the
    # long run, but the pitch transient moves it to a definite final value.
    y = np.linalg.svd(A.T)[2][-1]
    b = np.array([0.0, 1.0, 0.0, 0.0])
    b = b - (y @ b) / (y @ y) * y
    ss = steady_state(A, b[:, None], [1e-3])
    assert ss.reaches_steady_state.all() and not ss.unique[0]
    t = np.arange(0.0, 60.0 * ss.time_constant, 0.5)
    x = step_response(A, b[:, None], t, [1e-3]).states
    np.testing.assert_allclose(ss.x, x[-1], rtol=1e-8, atol=1e-14)


def test_steady_state_jordan_chain_orders() -> None:
    A = np.zeros((4, 4))
    A[0, 1] = A[1, 2] = 1.0  # triple integrator chain x0 <- x1 <- x2
    A[3, 3] = -0.5
    ss = steady_state(A, np.eye(4), np.array([0.0, 0.0, 1.0, 1.0]))
    assert list(ss.growth_order) == [3, 2, 1, 0]
    assert list(ss.reaches_steady_state) == [False, False, False, True]
    assert ss.x[3] == pytest.approx(2.0) and ss.rate[2] == pytest.approx(1.0)
    assert ss.time_constant == pytest.approx(2.0)


def test_near_integrator_depends_on_rtol() -> None:
    A = np.diag([-1e-4, -1.0])  # e.g. r with very weak yaw damping
    ss = steady_state(A, np.eye(2), [1.0, 1.0])
    assert ss.reaches_steady_state.all() and ss.x[0] == pytest.approx(1e4)
    assert ss.time_constant == pytest.approx(1e4)
    coarse = steady_state(A, np.eye(2), [1.0, 1.0], rtol=1e-3)
    assert list(coarse.reaches_steady_state) == [False, True]
    assert coarse.rate[0] == pytest.approx(1.0)


def test_undamped_oscillation_claims_nothing() -> None:
    ss = steady_state(np.array([[0.0, 1.0], [-1.0, 0.0]]), np.eye(2), [1.0, 0.0])
    assert not ss.stable and not ss.reaches_steady_state.any()
    assert np.isnan(ss.x).all() and (ss.growth_order == -1).all()


def test_steady_state_batched_equals_loop() -> None:
    rng = np.random.default_rng(11)
    A = np.stack([hover_longitudinal(M_q=-m) for m in rng.uniform(0.005, 0.05, 5)])
    A = np.concatenate([A, -np.eye(4)[None]])  # one nonsingular member
    u = np.radians([1.0, 0.5, -1.0])
    batch = steady_state(A, B_HOVER, u)
    for i in range(A.shape[0]):
        single = steady_state(A[i], B_HOVER, u)
        np.testing.assert_array_equal(batch.reaches_steady_state[i], single.reaches_steady_state)
        np.testing.assert_allclose(batch.x[i], single.x, rtol=1e-12, atol=1e-18)
    assert list(batch.rank) == [3] * 5 + [4]


# --- validation ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("t", "message"),
    [
        (np.array([0.0, 0.5, 1.2, 1.5]), "uniformly spaced"),
        (np.array([3.0, 2.0, 1.0]), "strictly increasing"),
        (np.array([0.0, 0.0, 1.0]), "strictly increasing"),
        (np.array([0.0, np.nan, 1.0]), "NaN"),
        (np.zeros((2, 3)), "1-D"),
        (np.array([0.0]), "two samples"),
    ],
)
def test_bad_time_vectors_raise(t: np.ndarray, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        forced_response(np.eye(1) * -1, np.eye(1), t, np.zeros((t.size, 1)))


def test_nearly_uniform_time_vector_is_accepted() -> None:
    t = np.arange(0.0, 300.0 + 0.1, 0.1)  # arange rounding stays far below 1e-9 relative
    assert forced_response(-np.eye(1), np.eye(1), t, np.ones(t.size)).states.shape == (t.size, 1)


@pytest.mark.parametrize(
    ("A", "B", "message"),
    [
        (np.array([[np.nan, 0.0], [0.0, -1.0]]), np.eye(2), "A contains NaN"),
        (np.array([[np.inf]]), np.eye(1), "A contains NaN"),
        (np.ones((2, 3)), np.eye(2), "square"),
        (np.eye(2), np.ones((3, 1)), "2 rows"),
        (np.eye(2) * 1j, np.eye(2), "real"),
        (np.ones(3), np.eye(3), "shape"),
    ],
)
def test_bad_matrices_raise(A: np.ndarray, B: np.ndarray, message: str) -> None:
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match=message):
        step_response(A, B, t, np.ones(B.shape[-1]))


def test_bad_inputs_raise() -> None:
    A, B, t = -np.eye(2), np.eye(2), np.linspace(0.0, 1.0, 5)
    with pytest.raises(ValueError, match="u must have shape"):
        forced_response(A, B, t, np.zeros((4, 2)))
    with pytest.raises(ValueError, match="u contains NaN"):
        forced_response(A, B, t, np.full((5, 2), np.nan))
    with pytest.raises(ValueError, match="x0"):
        forced_response(A, B, t, np.zeros((5, 2)), x0=[1.0])
    with pytest.raises(ValueError, match="D was given without C"):
        forced_response(A, B, t, np.zeros((5, 2)), D=np.zeros((1, 2)))
    with pytest.raises(ValueError, match="dt must be finite and positive"):
        zoh_discretize(A, B, 0.0)
    with pytest.raises(ValueError, match="u must be finite"):
        steady_state(A, B, [1.0])


def test_broadcasting_inputs_and_initial_states_over_one_system() -> None:
    A = hover_longitudinal()
    t = np.arange(0.0, 50.0 + 0.5, 0.5)
    rng = np.random.default_rng(2)
    u = rng.normal(size=(2, 3, t.size, 3))  # (batch..., N, m) on one system
    x0 = rng.normal(size=(3, 4))  # broadcasts against the last batch axis
    res = forced_response(A, B_HOVER, t, u, x0=x0, C=np.eye(4)[:2])
    assert res.states.shape == (2, 3, t.size, 4) and res.outputs.shape == (2, 3, t.size, 2)
    for i in range(2):
        for j in range(3):
            single = forced_response(A, B_HOVER, t, u[i, j], x0=x0[j]).states
            np.testing.assert_allclose(res.states[i, j], single, rtol=1e-13, atol=1e-13)
