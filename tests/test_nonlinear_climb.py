"""The nonlinear model's pitch divergence in a steady vertical climb (docs/nonlinear.md,
"Climb: pitch divergence"; the Fig. 6 overlay of docs/reproduction.md).

About the steady climb of a 1-deg collective step the linearization has one real
unstable root. Two independent measures of it agree: the eigenvalue of the
linearization about the climb state and the growth rate of the nonlinear model flown
from that state. The mechanism is the added masses' Munk moment: its slope in surge,
``M_u = -(M_Az - M_Ax) V``, removed from the linearization leaves no unstable root,
and in a descent (V < 0 along body z) the same term leaves none either.
"""

import numpy as np
import pytest

from hoverlta.analysis.nonlinear import build_nonlinear
from hoverlta.core.nonlinear.equations import evaluate
from hoverlta.core.nonlinear.linearize import force_jacobians, linearize
from hoverlta.core.nonlinear.rigid_body import euler_from_quaternion
from hoverlta.core.nonlinear.simulate import simulate
from hoverlta.model.loader import load_vehicle


def _pitched(x, theta):
    """``x`` (1, n_x) level, pitched by ``theta`` [rad]."""
    out = x.copy()
    out[0, 3:7] = (np.cos(theta / 2.0), 0.0, np.sin(theta / 2.0), 0.0)
    return out


def _steady(setup, command):
    """The steady vertical flight at ``command``: Newton on ``u, w, theta`` for zero
    ``u', w', q'`` (the lateral states stay zero by symmetry)."""
    veh = setup.vehicle

    def state(z):
        x = _pitched(setup.x0, z[2])
        x[0, 7], x[0, 9] = z[0], z[1]
        return x

    def residual(z):
        return evaluate(veh, state(z), command).derivative[0, [7, 9, 11]]

    z = np.array([0.0, -np.sign(command[0, 0] - setup.u0[0, 0]), 0.0])  # at rest M_u = 0
    for _ in range(30):
        r = residual(z)
        if np.max(np.abs(r)) < 1e-12:
            break
        jac = np.empty((3, 3))
        for j in range(3):
            dz = np.zeros(3)
            dz[j] = 1e-6
            jac[:, j] = (residual(z + dz) - residual(z - dz)) / 2e-6
        z = z - np.linalg.solve(jac, r)
    x = state(z)
    assert np.max(np.abs(evaluate(veh, x, command).derivative[0, 7:13])) < 1e-10
    return x


@pytest.fixture(scope="module")
def quadrotor():
    return build_nonlinear(load_vehicle("quadrotor"))


def _collective(setup, deg):
    u = setup.u0.copy()
    u[:, 0::3] += np.radians(deg)
    return u


def test_climb_root_is_the_divergence_rate_of_the_nonlinear_model(quadrotor):
    s = quadrotor
    command = _collective(s, 1.0)
    xc = _steady(s, command)
    assert xc[0, 9] < -1.0  # climbing (body z down)
    lin = linearize(s.vehicle, xc, command)
    ev, vec = np.linalg.eig(lin.A[0])
    k = np.argmax(ev.real)
    sigma = ev[k].real
    assert abs(ev[k].imag) < 1e-12 and sigma > 0.01
    # the hover linearization (the linear model) has no unstable root
    assert np.linalg.eigvals(s.linearize().A[0]).real.max() < 1e-6
    # fly the nonlinear model from the climb, pitched 0.1 deg along the unstable mode
    mode = vec[:, k].real / vec[4, k].real * np.radians(0.1)
    x0 = _pitched(xc, mode[4])
    x0[0, 7:13] += mode[6:12]
    dt, duration = 0.1, 120.0
    nt = int(round(duration / dt)) + 1
    h = simulate(s.vehicle, x0, np.repeat(command[:, None], nt, axis=1), None, dt)
    theta = euler_from_quaternion(h.state[0, :, 3:7])[:, 1]
    k1, k2 = int(round(40.0 / dt)), nt - 1
    rate = np.log(theta[k2] / theta[k1]) / (duration - 40.0)
    assert theta[k2] > 10.0 * theta[0]  # it grows: a divergence, not the trim's transient
    assert rate == pytest.approx(sigma, rel=0.01)


def test_the_munk_moment_in_surge_drives_the_divergence(quadrotor):
    s = quadrotor
    veh = s.vehicle
    command = _collective(s, 1.0)
    xc = _steady(s, command)
    lin = linearize(veh, xc, command)
    d, _, _ = force_jacobians(veh, xc, command)
    m_u = d[0, 4, 0]  # pitch moment per body surge speed
    ma = veh.added_mass[0]
    speed = -xc[0, 9]
    assert m_u == pytest.approx(-(ma[2, 2] - ma[0, 0]) * speed, rel=2e-3)
    assert np.linalg.eigvals(lin.A[0]).real.max() > 0.01
    # without that slope (its column through M^-1 taken out) no root is unstable
    a = lin.A[0].copy()
    a[6:12, 6] -= veh.mass_inverse[0][:, 4] * m_u
    assert np.linalg.eigvals(a).real.max() < 1e-6
    # a descent reverses its sign: no unstable root
    down = _collective(s, -1.0)
    xd = _steady(s, down)
    assert xd[0, 9] > 1.0
    assert np.linalg.eigvals(linearize(veh, xd, down).A[0]).real.max() < 1e-6
