"""Modal properties, mode names (core.modes) and instant centers (core.mode_motion)."""

import control
import numpy as np
import pytest
from scipy.linalg import block_diag

from hoverlta.core.eig4 import eigvals4, sort_eigenvalues
from hoverlta.core.mode_motion import instant_center_height
from hoverlta.core.modes import (
    classify_modes,
    eigen_decomposition,
    modal_properties,
    mode_mask,
    mode_names,
    participation_factors,
)
from test_eig4 import lat_matrices, lon_matrices

G_EFF = 0.5  # A_lon[0, 3] [m/s^2]


def a_lon(Z_w=-0.015, Z_q=0.1, M_w=1e-4, M_q=-0.02, w2=0.07, g=G_EFF):
    return np.array([[0, 0, 0, g], [0, Z_w, Z_q, 0], [0, M_w, M_q, -w2], [0, 0, 1, 0.0]])


def a_lat(L_p=-0.01, L_r=1e-4, N_p=1e-4, N_r=-1e-4, w2=1.2, mz=0.5):
    return np.array([[0, 0, 0, mz], [0, L_p, L_r, -w2], [0, N_p, N_r, 0], [0, 1, 0, 0.0]])


def a_coupled(lon, lat):
    """8 states [u, v, w, p, q, r, phi, theta] from lon [u, w, q, theta], lat [v, p, r, phi]."""
    idx = [0, 4, 1, 5, 2, 6, 7, 3]
    return block_diag(lon, lat)[np.ix_(idx, idx)]


def test_second_order_system():
    wn, zeta = 2.0, 0.3
    A = np.array([[0, 1], [-(wn**2), -2 * zeta * wn]])
    lam = sort_eigenvalues(np.linalg.eigvals(A))
    mp = modal_properties(lam)
    np.testing.assert_allclose(mp.natural_frequency, [wn, wn], rtol=1e-14)
    np.testing.assert_allclose(mp.damping_ratio, [zeta, zeta], rtol=1e-14)
    np.testing.assert_allclose(mp.period, 2 * np.pi / (wn * np.sqrt(1 - zeta**2)), rtol=1e-14)
    assert np.all(np.isnan(mp.time_constant))
    assert mp.is_oscillatory.all() and not mp.at_origin.any()
    np.testing.assert_array_equal(mode_mask(lam), [True, False])


def test_real_poles_and_origin():
    lam = np.array([-0.5, 0.25, 0.0, 1e-12, -2.0 + 0j])
    mp = modal_properties(lam)
    np.testing.assert_allclose(mp.time_constant[[0, 1, 4]], [2.0, -4.0, 0.5], rtol=1e-15)
    np.testing.assert_array_equal(mp.damping_ratio[[0, 1, 4]], [1.0, -1.0, 1.0])
    np.testing.assert_array_equal(mp.at_origin, [False, False, True, True, False])
    assert np.all(np.isnan(mp.damping_ratio[2:4]))
    assert np.all(np.isnan(mp.time_constant[2:4]))
    assert np.all(np.isnan(mp.period))
    assert not mp.is_oscillatory.any()
    # a tighter tolerance makes 1e-12 an (unstable) real pole
    mp0 = modal_properties(lam, origin_tol=0.0)
    assert not mp0.at_origin[3] and mp0.time_constant[3] == pytest.approx(-1e12)


def test_batched_shapes(rng):
    lam = eigvals4(lon_matrices(60, rng).reshape(3, 20, 4, 4))
    mp = modal_properties(lam)
    assert mp.damping_ratio.shape == (3, 20, 4) and mp.at_origin.shape == (3, 20, 4)
    assert np.all(mp.at_origin.sum(axis=-1) == 1)
    assert np.all(mode_mask(lam).sum(axis=-1) == 3)


@pytest.mark.parametrize(
    "A",
    [
        a_lon(),
        a_lat(),
        *lon_matrices(3, np.random.default_rng(3)),
        *lat_matrices(3, np.random.default_rng(4)),
    ],
)
def test_damp_agrees_with_python_control(A):
    sys = control.ss(A, np.zeros((4, 1)), np.eye(4), np.zeros((4, 1)))
    with np.errstate(invalid="ignore", divide="ignore"):  # its zeta at the origin is NaN
        wn, zeta, poles = control.damp(sys, doprint=False)
    mp = modal_properties(eigvals4(A))
    for w, z, p in zip(wn, zeta, poles, strict=True):
        k = np.argmin(np.abs(mp.eigenvalue - p))
        assert mp.natural_frequency[k] == pytest.approx(w, rel=1e-9, abs=1e-15)
        if np.isnan(z):
            assert mp.at_origin[k] and np.isnan(mp.damping_ratio[k])
        else:
            assert mp.damping_ratio[k] == pytest.approx(z, rel=1e-9)
    assert np.isnan(zeta).sum() == mp.at_origin.sum() == 1


def test_eigen_decomposition(rng):
    A = np.concatenate(
        [
            lon_matrices(200, rng),
            lat_matrices(200, rng),
            rng.standard_normal((200, 4, 4)),
        ]
    )
    lam, V = eigen_decomposition(A)
    np.testing.assert_array_equal(lam, sort_eigenvalues(lam))
    res = np.abs(A @ V - V * lam[:, None, :]).max()
    assert res < 1e-12
    np.testing.assert_allclose(np.linalg.norm(V, axis=-2), 1.0, rtol=1e-14)
    big = np.take_along_axis(V, np.argmax(np.abs(V), axis=-2)[:, None, :], axis=-2)
    assert np.abs(big.imag).max() == 0.0 and big.real.min() > 0
    # conjugate eigenvalues have exactly conjugate eigenvectors
    pairs = lam[:, 0].imag > 0
    np.testing.assert_array_equal(V[pairs, :, 0], np.conj(V[pairs, :, 3]))


def test_participation_sums_to_one_and_ignores_units():
    A = a_lon()
    lam, V = eigen_decomposition(A)
    P, ok = participation_factors(lam, V)
    assert ok and np.allclose(P.sum(axis=0), 1.0)
    # u_DC in ft/s, theta in deg: x' = D x, A' = D A D^-1
    D = np.diag([1 / 0.3048, 1.0, 1.0, 180 / np.pi])
    lam2, V2 = eigen_decomposition(D @ A @ np.linalg.inv(D))
    P2, _ = participation_factors(lam2, V2)
    np.testing.assert_allclose(P2, P, atol=1e-12)


def _names(A, axis):
    lam, V = eigen_decomposition(A)
    return [m.name for m in classify_modes(lam, V, axis=axis, A=A)]


def test_classify_hover_longitudinal():
    lam, V = eigen_decomposition(a_lon())
    modes = classify_modes(lam, V, axis="longitudinal", A=a_lon())
    assert [m.name for m in modes] == ["pitch oscillation", "heave", "surge"]
    pitch, heave, surge = modes
    assert pitch.eigenvalue.imag > 0 and pitch.period == pytest.approx(
        2 * np.pi / 0.26437, rel=1e-4
    )
    assert 0 < pitch.damping_ratio < 0.1
    assert heave.time_constant == pytest.approx(66.66, rel=1e-3)  # ~ -1/Z_w
    assert heave.dominant_state == "w_DC" and heave.participation["w_DC"] > 0.99
    assert surge.at_origin and np.isnan(surge.damping_ratio) and np.isnan(surge.time_constant)
    np.testing.assert_array_equal(surge.eigenvector, [1, 0, 0, 0])


def test_classify_hover_lateral():
    modes = classify_modes(*eigen_decomposition(a_lat()), axis="lateral", A=a_lat())
    assert [m.name for m in modes] == ["roll-sway oscillation", "yaw", "sway"]
    roll, yaw, sway = modes
    assert roll.period == pytest.approx(2 * np.pi / np.sqrt(1.2), rel=1e-4)
    assert yaw.eigenvalue.real == pytest.approx(-1e-4, rel=1e-3) and not yaw.at_origin
    assert yaw.time_constant == pytest.approx(1e4, rel=1e-3)
    assert yaw.participation["r"] > 0.99 and sway.at_origin


def test_mode_names_batched(rng):
    for make, axis, expect in (
        (lon_matrices, "longitudinal", {"pitch oscillation", "heave", "surge"}),
        (lat_matrices, "lateral", {"roll-sway oscillation", "yaw", "sway"}),
    ):
        A = make(2000, rng)
        lam, V = eigen_decomposition(A)
        names = mode_names(lam, V, axis=axis, A=A)
        assert names.shape == (2000, 4)
        assert all(set(row) == expect for row in names.tolist())
        # without A (no integrator rule) the simple origin still gets its name
        assert np.array_equal(mode_names(lam, V, axis=axis), names)


def test_classify_coupled_eight_states():
    A = a_coupled(a_lon(), a_lat())
    names = _names(A, "coupled")
    assert sorted(names) == sorted(
        ["roll-sway oscillation", "pitch oscillation", "heave", "yaw", "surge", "sway"]
    )
    # weak coupling does not change the names
    A2 = A + 1e-5 * np.random.default_rng(3).standard_normal((8, 8)) * (A != 0)
    assert sorted(_names(A2, "coupled")) == sorted(names)


def test_repeated_origin_eigenvalues():
    # v_DC and r both pure integrators (L_r = N_p = N_r = 0): two exact zeros
    A = a_lat(L_r=0.0, N_p=0.0, N_r=0.0)
    assert np.sum(eigvals4(A) == 0.0) == 2
    assert _names(A, "lateral") == ["roll-sway oscillation", "sway", "yaw"]
    # defective double zero (N_r = 0, N_p != 0): numpy's two eigenvectors are parallel
    A = a_lat(N_r=0.0)
    lam, V = eigen_decomposition(A)
    assert np.linalg.matrix_rank(V[:, 1:3], tol=1e-8) == 1
    assert _names(A, "lateral") == ["roll-sway oscillation", "sway", "yaw"]
    P, ok = participation_factors(lam, V, A=A)
    assert ok
    assert P[1, 0] + P[3, 0] > 0.99  # the oscillation still belongs to p, phi
    # longitudinal without heave damping (Z_w = 0): surge and heave at the origin
    assert _names(a_lon(Z_w=0.0), "longitudinal") == ["pitch oscillation", "surge", "heave"]
    # coupled with three integrators (u, v, r)
    A = a_coupled(a_lon(), a_lat(L_r=0.0, N_p=0.0, N_r=0.0))
    assert sorted(_names(A, "coupled")[-3:]) == ["surge", "sway", "yaw"]


def test_classify_rejects_bad_input():
    lam, V = eigen_decomposition(a_lon())
    with pytest.raises(ValueError):
        classify_modes(lam[None], V[None])
    with pytest.raises(ValueError):
        classify_modes(lam, V, state_names=["u", "w", "q", "kappa"])
    with pytest.raises(ValueError):
        classify_modes(lam, V, axis="vertical")
    with pytest.raises(ValueError):
        classify_modes(lam, V, state_names=["u", "w", "q"])


# ---- instant centers ------------------------------------------------------------

# Closed form: theta' = q and u_DC' = g_eff theta give u_DC / q = g_eff / lambda^2 for
# any mode, so h = Re(u_DC / q) = Re(g_eff / lambda^2). Undamped (lambda = i omega):
# h = -g_eff / omega^2, i.e. Z_IC = -Z_A / (M'_x omega_theta^2) with g_eff = Z_A / M'_x.


@pytest.mark.parametrize("g", [0.5, -1.33])
def test_instant_center_undamped_is_exact(g):
    w2 = 0.0685
    A = a_lon(Z_w=0.0, Z_q=0.0, M_w=0.0, M_q=0.0, w2=w2, g=g)
    lam, V = eigen_decomposition(A)
    ic = instant_center_height(V[:, 0], 0, 2, 1.0)
    assert float(ic.height) == pytest.approx(-g / w2, rel=1e-13)
    assert abs(float(ic.imaginary_ratio)) < 1e-13
    if g < 0:  # payload: rotors carry Z_A < 0, IC above the DC
        assert ic.height > 0


def test_instant_center_paper_magnitude():
    # Z_A = -10,000 lb, M'_x = (68,700 lb)/g + 152 slug, period ~24 s  ->  ~62.7 ft
    ft, lbf, slug = 0.3048, 4.4482216152605, 14.593902937206
    Z_A, Mx = -10_000 * lbf, (68_700 / 32.174 + 152) * slug
    w2 = (-Z_A / Mx) / (62.7 * ft)  # the stiffness that puts the IC at 62.7 ft
    lam, V = eigen_decomposition(a_lon(Z_w=0, Z_q=0, M_w=0, M_q=0, w2=w2, g=Z_A / Mx))
    assert 2 * np.pi / lam[0].imag == pytest.approx(23.8, abs=0.1)
    h = float(instant_center_height(V[:, 0], 0, 2, 1.0).height)
    assert h / ft == pytest.approx(62.7, rel=1e-12)


def test_instant_center_damped_close_to_closed_form():
    A = a_lon()
    lam, V = eigen_decomposition(A)
    ic = instant_center_height(V[:, 0], 0, 2, 1.0)
    assert float(ic.height) == pytest.approx((G_EFF / lam[0] ** 2).real, rel=1e-12)
    zeta = -lam[0].real / abs(lam[0])
    closed = -G_EFF / abs(lam[0]) ** 2
    # Re(1/lambda^2) = -(1 - 2 zeta^2) / omega_n^2
    assert float(ic.height) == pytest.approx(closed * (1 - 2 * zeta**2), rel=1e-12)
    assert float(ic.height) == pytest.approx(-G_EFF / 0.07, rel=0.01)
    assert float(ic.imaginary_ratio) == pytest.approx(-2 * zeta, rel=0.01)


def test_instant_center_lateral_and_batched(rng):
    # v_DC' = -z_A phi, p = lambda phi: h = -Re(v_DC / p) = -Re(-z_A / lambda^2)
    mz, w2 = 0.5, 1.2
    A = a_lat(L_p=0, L_r=0, N_p=0, N_r=-1e-4, w2=w2, mz=mz)
    lam, V = eigen_decomposition(A)
    assert float(instant_center_height(V[:, 0], 0, 1, -1.0).height) == pytest.approx(
        mz / w2, rel=1e-13
    )
    A = lat_matrices(500, rng)
    lam, V = eigen_decomposition(A)
    ic = instant_center_height(V[..., 0], 0, 1, -1.0)
    np.testing.assert_allclose(ic.height, -(A[:, 0, 3] / lam[:, 0] ** 2).real, rtol=1e-9)
