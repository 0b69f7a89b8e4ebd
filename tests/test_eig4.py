"""Closed-form batched eigenvalues (core.eig4) against LAPACK and python-control."""

import itertools

import control
import numpy as np
import pytest

from hoverlta.core import jit
from hoverlta.core.eig4 import (
    charpoly_coefficients,
    eigenvalue_order,
    eigvals3,
    eigvals4,
    eigvals4_bound,
    eigvals_batched,
    sort_eigenvalues,
)


def matched_error(z, ref):
    """Per matrix: max_k |z_k - ref_pi(k)| / (1 + |z_k|), minimised over permutations pi."""
    n = z.shape[-1]
    perms = np.array(list(itertools.permutations(range(n))))
    zr = ref[..., perms]  # (N, n!, n)
    err = np.abs(zr - z[..., None, :]) / (1.0 + np.abs(z[..., None, :]))
    return err.max(axis=-1).min(axis=-1)


def lon_matrices(n, rng):
    """Hover longitudinal A, states [u_DC, w_DC, q, theta] (paper Eq. 8)."""
    u = lambda lo, hi: rng.uniform(lo, hi, n)  # noqa: E731
    A = np.zeros((n, 4, 4))
    A[:, 0, 3] = u(-1.0, 1.0)  # g_eff = Z_A / M'_x [m/s^2]
    A[:, 1, 1] = -u(0.005, 0.05)  # Z_w [1/s]
    A[:, 1, 2] = u(-0.5, 0.5)  # Z_q [m/s]
    A[:, 2, 1] = u(-1e-3, 1e-3)  # M_w [1/(m s)]
    A[:, 2, 2] = -u(0.005, 0.05)  # M_q [1/s]
    A[:, 2, 3] = -u(0.02, 0.2)  # -omega_theta^2 [1/s^2]
    A[:, 3, 2] = 1.0
    return A


def lat_matrices(n, rng):
    """Hover lateral A, states [v_DC, p, r, phi] (paper Eq. 9)."""
    u = lambda lo, hi: rng.uniform(lo, hi, n)  # noqa: E731
    A = np.zeros((n, 4, 4))
    A[:, 0, 3] = u(-1.0, 1.0)  # -z_A [m/s^2]
    A[:, 1, 1] = -u(0.001, 0.05)  # L_p
    A[:, 1, 2] = u(-1e-3, 1e-3)  # L_r
    A[:, 1, 3] = -u(0.5, 2.0)  # -omega_phi^2
    A[:, 2, 1] = u(-1e-3, 1e-3)  # N_p
    A[:, 2, 2] = -u(1e-5, 1e-3)  # N_r: a second root near the origin
    A[:, 3, 1] = 1.0
    return A


def test_random_matrices_agree_with_numpy(rng):
    A = rng.standard_normal((20000, 4, 4))
    err = matched_error(eigvals4(A), np.linalg.eigvals(A))
    assert err.max() < 1e-9
    assert np.median(err) < 1e-14
    assert np.quantile(err, 0.999) < 1e-12


@pytest.mark.parametrize("make", [lon_matrices, lat_matrices], ids=["lon", "lat"])
def test_hover_matrices_agree_with_numpy_and_have_exact_zero(make, rng):
    A = make(20000, rng)
    z = eigvals4(A)
    err = matched_error(z, np.linalg.eigvals(A))
    assert err.max() < 1e-12
    # the zero column of u_DC (v_DC) gives exactly one eigenvalue exactly at 0
    assert np.all(np.sum(z == 0.0, axis=-1) == 1)


def test_lateral_paper_values():
    A = np.array([[0, 0, 0, 0.5], [0, -0.01, 1e-4, -1.2], [0, 1e-4, -1e-4, 0], [0, 1, 0, 0.0]])
    z = eigvals4(A)
    ref = sort_eigenvalues(np.linalg.eigvals(A))
    np.testing.assert_allclose(z, ref, rtol=0, atol=1e-14)
    # order: oscillation (+), near-zero yaw root, zero, oscillation (-)
    assert z[0].imag > 0 and z[3] == np.conj(z[0])
    assert z[2] == 0.0 and -2e-4 < z[1].real < -5e-5 and z[1].imag == 0.0


def test_double_zero_is_exact(rng):
    # N_p = N_r = 0: the yaw row is empty, so c1 = c0 = 0 exactly
    A = lat_matrices(500, rng)
    A[:, 2, :] = 0.0
    z = eigvals4(A)
    assert np.all(np.sum(z == 0.0, axis=-1) == 2)
    err = matched_error(z, np.linalg.eigvals(A))
    assert err.max() < 1e-12


def test_zero_plus_complex_pair(rng):
    sigma, omega, d = -0.3, 1.7, -2.5
    B = np.array([[0, 0, 0, 0], [0, sigma, omega, 0], [0, -omega, sigma, 0], [0, 0, 0, d]])
    Q, _ = np.linalg.qr(rng.standard_normal((4, 4)))
    z = eigvals4(Q @ B @ Q.T)
    ref = np.array([sigma + 1j * omega, d, 0.0, sigma - 1j * omega])
    np.testing.assert_allclose(z, ref, rtol=0, atol=1e-12)
    assert z[0] == np.conj(z[3]) and z[1].imag == 0.0 and z[2].imag == 0.0


def test_defective_double_root_is_sqrt_eps_accurate(rng):
    # Jordan block at -1 in a random similarity: the eigenvalue has condition
    # ~1/sqrt(eps); closed form and LAPACK both err by ~sqrt(eps) times the scale
    J = np.array([[-1, 1, 0, 0], [0, -1, 0, 0], [0, 0, -3, 0], [0, 0, 0, 0.5]])
    V = rng.standard_normal((200, 4, 4))
    A = V @ J @ np.linalg.inv(V)
    exact = np.array([-1.0, -1.0, -3.0, 0.5], dtype=complex)
    scale = np.abs(A).max(axis=(-1, -2))
    exact = np.broadcast_to(exact, (200, 4))
    e_closed = matched_error(eigvals4(A, fallback=False), exact)
    e_lapack = matched_error(np.linalg.eigvals(A), exact)
    sq = np.sqrt(np.finfo(float).eps)
    assert np.all(e_closed < 100 * sq * scale)  # measured max ~6 sqrt(eps) scale
    assert np.all(e_lapack < 100 * sq * scale)
    assert np.median(e_closed) > 1e-10  # it really is a sqrt(eps) problem
    # with the fallback the result is LAPACK's
    np.testing.assert_allclose(eigvals4(A), sort_eigenvalues(np.linalg.eigvals(A)), atol=0)
    # the bound flags these as unreliable closed-form roots
    z, bound = eigvals4_bound(A)
    assert np.all((bound > 1e-10 * (1 + np.abs(z))).any(axis=-1))


def test_nondefective_double_root_falls_back_to_lapack_accuracy(rng):
    D = np.diag([-1.0, -1.0, 2.0, 0.25])
    Q, _ = np.linalg.qr(rng.standard_normal((50, 4, 4)))
    A = Q @ D @ np.swapaxes(Q, -1, -2)
    err = matched_error(eigvals4(A), np.broadcast_to(np.diag(D) + 0j, (50, 4)))
    assert err.max() < 1e-13  # via the numpy fallback
    e_cf = matched_error(eigvals4(A, fallback=False), np.broadcast_to(np.diag(D) + 0j, (50, 4)))
    assert e_cf.max() < 1e-6  # closed form alone: ~sqrt(eps)


def test_near_degenerate_separated_by_1e6(rng):
    # two real roots 1e-6 apart
    D = np.diag([-0.5, -0.5 + 1e-6, 0.3, 1.2])
    V = rng.standard_normal((200, 4, 4))
    A = V @ D @ np.linalg.inv(V)
    err = matched_error(eigvals4(A), np.linalg.eigvals(A))
    cond = np.linalg.cond(V)
    assert np.all(err[cond < 100] < 1e-8)


def test_bound_is_conservative_on_ill_conditioned_matrices(rng):
    lam = 10 ** rng.uniform(-4, 1, (5000, 4)) * rng.choice([-1, 1], (5000, 4))
    V = rng.standard_normal((5000, 4, 4))
    A = V @ (lam[..., None] * np.linalg.inv(V))
    z, bound = eigvals4_bound(A)
    order = np.argsort(np.abs(z[..., :, None] - lam[..., None, :]), axis=-1)[..., 0]
    err = np.abs(z - np.take_along_axis(lam, order, axis=-1))
    lapack_level = 1e-12 * (1 + np.abs(A).max(axis=(-1, -2)))[:, None]
    significant = err > lapack_level
    assert significant.sum() > 100  # the polynomial route really loses accuracy here
    assert np.all(err[significant] <= bound[significant])
    # and with the fallback the result agrees with LAPACK where LAPACK is accurate
    good = np.linalg.cond(V) < 30
    e = matched_error(eigvals4(A[good]), np.linalg.eigvals(A[good]))
    assert e.max() < 1e-9


@pytest.mark.parametrize("scale", [1e-200, 1e-8, 1e8, 1e200])
def test_scale_invariance(scale, rng):
    A = rng.standard_normal((300, 4, 4))
    z1 = eigvals4(A)
    np.testing.assert_allclose(eigvals4(A * scale) / scale, z1, rtol=0, atol=1e-12)


def test_sorted_order_and_exact_structure(rng):
    A = np.concatenate([rng.standard_normal((3000, 4, 4)), lon_matrices(1000, rng)])
    z = eigvals4(A)
    np.testing.assert_array_equal(z, sort_eigenvalues(z))
    # complex roots in exact conjugate pairs, real roots exactly real
    assert np.array_equal(np.sort_complex(z), np.sort_complex(np.conj(z)))
    ref = sort_eigenvalues(np.linalg.eigvals(A))
    # same structure as LAPACK wherever no near-double root makes it ambiguous
    same = (np.sum(z.imag == 0, axis=-1) == np.sum(ref.imag == 0, axis=-1)).mean()
    assert same > 0.999
    ok = np.sum(z.imag == 0, axis=-1) == np.sum(ref.imag == 0, axis=-1)
    assert np.abs(z[ok] - ref[ok]).max() < 1e-9


def test_sort_eigenvalues_documented_order():
    lam = np.array([-1.0, 0.5 - 2j, -3.0, 0.5 + 2j, 0.1 + 1j, 0.1 - 1j])
    expect = np.array([0.5 + 2j, 0.1 + 1j, -3.0, -1.0, 0.1 - 1j, 0.5 - 2j])
    np.testing.assert_array_equal(sort_eigenvalues(lam), expect)
    np.testing.assert_array_equal(lam[eigenvalue_order(lam)], expect)


def test_three_by_three_and_two_by_two(rng):
    A3 = rng.standard_normal((5000, 3, 3))
    assert matched_error(eigvals3(A3), np.linalg.eigvals(A3)).max() < 1e-9
    A2 = rng.standard_normal((5000, 2, 2))
    assert matched_error(eigvals_batched(A2), np.linalg.eigvals(A2)).max() < 1e-13
    # 3x3 with a zero column: exact zero
    A3[:, :, 0] = 0.0
    assert np.all(np.sum(eigvals3(A3) == 0.0, axis=-1) >= 1)


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6, 8])
def test_dispatcher_shapes_and_values(n, rng):
    A = rng.standard_normal((3, 5, n, n))
    z = eigvals_batched(A)
    assert z.shape == (3, 5, n)
    ref = sort_eigenvalues(np.linalg.eigvals(A))
    np.testing.assert_allclose(z, ref, rtol=0, atol=1e-9)


def test_results_do_not_depend_on_the_batch(rng, monkeypatch):
    # a big batch (compiled in "auto": jit.compiles), its last 17 matrices alone in Python
    A = lon_matrices(40_000, rng)
    z = eigvals4(A)
    monkeypatch.setenv("HOVERLTA_JIT", "never")
    np.testing.assert_array_equal(z[-17:], eigvals4(A[-17:]))
    assert matched_error(z, np.linalg.eigvals(A)).max() < 1e-12
    monkeypatch.setenv("HOVERLTA_JIT", "auto")

    def kernel():  # a kernel never compiled, at the default cost per element
        pass

    assert jit.compiles(kernel, 100_000) and not jit.compiles(kernel, 17)


def test_charpoly_matches_numpy_poly(rng):
    A = rng.standard_normal((50, 4, 4))
    c = charpoly_coefficients(A)
    ref = np.array([np.poly(a) for a in A])
    np.testing.assert_allclose(c, ref, rtol=0, atol=1e-12)
    assert charpoly_coefficients(A[0]).shape == (5,)


def test_against_python_control_poles(rng):
    for A in [*lon_matrices(3, rng), *lat_matrices(3, rng), rng.standard_normal((4, 4))]:
        sys = control.ss(A, np.zeros((4, 1)), np.eye(4), np.zeros((4, 1)))
        ref = sort_eigenvalues(sys.poles())
        np.testing.assert_allclose(eigvals4(A), ref, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    "bad",
    [np.ones((4, 3)), np.ones(4), np.full((4, 4), np.nan), np.full((4, 4), np.inf), np.eye(4) * 1j],
)
def test_rejects_bad_input(bad):
    with pytest.raises(ValueError):
        eigvals4(bad)


def test_rejects_wrong_size():
    with pytest.raises(ValueError):
        eigvals4(np.eye(3))
    with pytest.raises(ValueError):
        eigvals3(np.eye(4))
