"""Modal motion: displacements from eigenvectors against a time-domain solution."""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.linalg import expm

from hoverlta.analysis.hover import analyze
from hoverlta.core.mode_motion import modal_motion, move_points, rotation_matrix
from hoverlta.drawing.mode_shapes import mode_shapes
from hoverlta.model.loader import load_vehicle

LON = ({0: 0, 2: 1}, {4: 3}, {})


@pytest.fixture(scope="module")
def trirotor():
    return analyze(load_vehicle("trirotor"))


def _pitch(a):
    return next(m.mode for m in a.modes if m.axis == "longitudinal" and m.mode.is_oscillatory)


def test_motion_is_the_free_response_of_the_linear_model(trirotor):
    """The displacement phasors integrate the states that expm(A t) propagates."""
    A, _ = trirotor.state_space("longitudinal")
    m = _pitch(trirotor)
    t = np.linspace(0.0, 30.0, 7)
    mo = modal_motion(m.eigenvalue, m.eigenvector, *LON, 4, math.radians(5.0), t)
    # the initial state that starts this mode with this scaling
    s = mo.phasor[4] / m.eigenvector[3]
    x0 = np.real(s * m.eigenvector)
    for k, tk in enumerate(t):
        xk = expm(A * tk) @ x0
        assert mo.attitude[k, 1] == pytest.approx(xk[3], abs=1e-12)
        # x displacement: initial value plus the integral of u_DC
        du = quad(lambda tau: (expm(A * tau) @ x0)[0], 0.0, tk)[0] if tk > 0 else 0.0
        assert mo.displacement[k, 0] == pytest.approx(mo.displacement[0, 0] + du, abs=1e-9)
        dw = quad(lambda tau: (expm(A * tau) @ x0)[1], 0.0, tk)[0] if tk > 0 else 0.0
        assert mo.displacement[k, 2] == pytest.approx(mo.displacement[0, 2] + dw, abs=1e-9)
    assert np.all(mo.displacement[:, 1] == 0.0)
    assert mo.attitude[0, 1] == pytest.approx(math.radians(5.0))


def test_undamped_shape_repeats_after_one_period(trirotor):
    m = _pitch(trirotor)
    T = 2 * math.pi / m.eigenvalue.imag
    mo = modal_motion(m.eigenvalue, m.eigenvector, *LON, 4, 0.1, [0.0, T], decay=False)
    np.testing.assert_allclose(mo.attitude[1], mo.attitude[0], atol=1e-12)
    damped = modal_motion(m.eigenvalue, m.eigenvector, *LON, 4, 0.1, [0.0, T])
    assert damped.attitude[1, 1] / damped.attitude[0, 1] == pytest.approx(
        math.exp(m.eigenvalue.real * T), rel=1e-9
    )


def test_errors():
    with pytest.raises(ValueError, match="origin"):
        modal_motion(0.0, [1, 0, 0, 0], *LON, 4, 0.1, [0.0])
    with pytest.raises(ValueError, match="reference"):
        modal_motion(1j, [1, 0, 0, 0], *LON, 4, 0.1, [0.0])
    a = analyze(load_vehicle("birotor"))
    with pytest.raises(ValueError, match="amplitude"):
        mode_shapes(a, amplitude=math.radians(95.0))
    with pytest.raises(ValueError, match="snapshots"):
        mode_shapes(a, snapshots=1)


def test_rotation_matrix_conventions():
    rng = np.random.default_rng(1)
    att = rng.uniform(-1.0, 1.0, (20, 3))
    r = rotation_matrix(att)
    np.testing.assert_allclose(r @ np.swapaxes(r, -1, -2), np.broadcast_to(np.eye(3), r.shape),
                               atol=1e-14)  # fmt: skip
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-14)
    nose = rotation_matrix([0.0, 0.1, 0.0]) @ [1.0, 0.0, 0.0]
    assert nose[2] < 0  # pitch up lifts the nose (z down)
    right = rotation_matrix([0.1, 0.0, 0.0]) @ [0.0, 1.0, 0.0]
    assert right[2] > 0  # roll right lowers the right side
    ahead = rotation_matrix([0.0, 0.0, 0.1]) @ [1.0, 0.0, 0.0]
    assert ahead[1] > 0  # yaw right turns the nose right
    # move_points: the pivot only translates
    c = np.array([1.0, 2.0, 3.0])
    np.testing.assert_allclose(move_points(c, c, [0.5, 0, 0], [0.2, 0.3, 0.1]), c + [0.5, 0, 0])


@pytest.mark.parametrize("name", ["birotor", "trirotor", "quadrotor"])
def test_the_instant_center_stays_put(name):
    """At small amplitude the IC moves horizontally only by the out-of-phase part.

    ``h = Re(u/q)``; the residual ``Im(u/q)`` is about ``2 zeta`` of the motion
    (docs/modes.md), so the IC's horizontal motion is below ``2.5 zeta`` of the
    CG's, and vanishes with the damping.
    """
    a = analyze(load_vehicle(name))
    for ms in mode_shapes(a, amplitude=math.radians(0.01), snapshots=9, decay=False):
        ic = ms.instant_center
        cg = np.zeros(3)
        h = 0 if ms.axis == "longitudinal" else 1
        ic_motion = max(abs(ms.moved(ic, k)[h] - ic[h]) for k in range(9))
        cg_motion = max(abs(ms.moved(cg, k)[h]) for k in range(9))
        assert cg_motion > 0
        assert ic_motion < 2.5 * ms.damping_ratio * cg_motion + 1e-12, ms.name


def test_table_rows_are_scaled_to_the_reference(trirotor):
    for ms in mode_shapes(trirotor, amplitude=math.radians(7.0)):
        rows = {r.name: r for r in ms.rows}
        ref = rows[ms.reference]
        assert ref.amplitude == pytest.approx(math.radians(7.0))
        assert ref.phase == pytest.approx(0.0, abs=1e-12)
        lam = abs(ms.eigenvalue)
        rate = "q" if ms.axis == "longitudinal" else "p"
        assert rows[rate].amplitude == pytest.approx(lam * ref.amplitude, rel=1e-9)
        vel, disp = ("u_DC", "x") if ms.axis == "longitudinal" else ("v_DC", "y")
        assert rows[vel].amplitude == pytest.approx(lam * rows[disp].amplitude, rel=1e-9)
        assert ms.motion.attitude[0, {"phi": 0, "theta": 1, "psi": 2}[ms.reference]] == (
            pytest.approx(math.radians(7.0)))  # fmt: skip
        assert ms.view == {"theta": "side", "phi": "front"}[ms.reference]
        assert ms.decay_per_period == pytest.approx(
            math.exp(-2 * math.pi * ms.damping_ratio / math.sqrt(1 - ms.damping_ratio**2)),
            rel=1e-9)  # fmt: skip
