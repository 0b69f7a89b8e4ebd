"""Small steps of the nonlinear model against the linear responses of `hoverlta response`
(analysis/responses.py, exact zero-order-hold solution of the coupled model), and a
large input that departs from them (issue 14)."""

import numpy as np
import pytest

from hoverlta.analysis.nonlinear import LINEAR_MODEL_OPTIONS, build_nonlinear
from hoverlta.analysis.responses import step_responses
from hoverlta.core.nonlinear.rigid_body import euler_from_quaternion
from hoverlta.core.nonlinear.simulate import simulate
from hoverlta.model.loader import load_vehicle

OUTPUTS = ("u_DC", "v_DC", "w_DC", "p", "q", "r", "phi", "theta", "psi")


def _nonlinear_outputs(setup, history):
    """The linear model's outputs from the nonlinear states: DC velocities, Euler angles."""
    t = setup.analysis.props.dc_transform[0]
    nu = history.state[..., 7:13]
    v_dc = nu[..., :3] + np.einsum("ij,...j->...i", t, nu[..., 3:])
    euler = euler_from_quaternion(history.state[..., 3:7])
    cols = np.concatenate([v_dc, nu[..., 3:], euler], axis=-1)
    return dict(zip(OUTPUTS, np.moveaxis(cols, -1, 0), strict=True))


def _run(setup, controls, amplitude, duration, dt):
    a = setup.analysis
    n_in = len(controls)
    veh = setup.vehicle.take(np.zeros(n_in, int))
    nt = int(round(duration / dt)) + 1
    u = np.repeat(np.repeat(setup.u0, n_in, axis=0)[:, None, :], nt, axis=1)
    for k, c in enumerate(controls):
        u[k] += amplitude * np.asarray(a.mixing_weights()[c]).reshape(-1)
    h = simulate(veh, np.repeat(setup.x0, n_in, axis=0), u, None, dt)
    return h, _nonlinear_outputs(setup, h)


KIND = {"u_DC": 0, "v_DC": 0, "w_DC": 0, "p": 1, "q": 1, "r": 1, "phi": 2, "theta": 2, "psi": 2}
CONTROLS = ("collective", "lateral_cyclic", "longitudinal_cyclic")


def _errors(setup, amplitude, duration=60.0, dt=0.1):
    """Largest |nonlinear - linear| of each output over the peak of its kind (speeds, rates,
    angles), per control."""
    _, out = _run(setup, CONTROLS, amplitude, duration, dt)
    errors = []
    for k, c in enumerate(CONTROLS):
        ref = step_responses(setup.analysis, c, amplitude, duration, dt,
                             model="coupled").responses[0].outputs  # fmt: skip
        peak = [max(np.abs(ref[o]).max() for o in OUTPUTS if KIND[o] == kind) for kind in range(3)]
        errors.append({o: np.abs(out[o][k] - ref[o]).max() / peak[KIND[o]] for o in OUTPUTS})
    return errors


@pytest.mark.parametrize("name", ["birotor", "trirotor", "quadrotor"])
def test_small_steps_agree_with_the_linear_response(name):
    s = build_nonlinear(load_vehicle(name), **LINEAR_MODEL_OPTIONS)
    small, smaller = _errors(s, np.radians(0.01)), _errors(s, np.radians(0.001))
    for c, e1, e2 in zip(CONTROLS, small, smaller, strict=True):
        assert max(e2.values()) <= 0.01, (c, e2)
        # what is left is of second order: a tenth of the step leaves a tenth of the
        # relative difference (the Coriolis and Munk terms, the rotors' curvature)
        worst = max(e1, key=e1.get)
        if e1[worst] > 1e-3:  # above the integration error
            assert 0.07 < e2[worst] / e1[worst] < 0.13, (c, worst, e1[worst], e2[worst])


def test_a_large_lateral_cyclic_departs_from_the_linear_response():
    # 10 deg of lateral cyclic with the physics on (thrust tilt, drag): the hull drag
    # limits the sway speed that the linear model lets grow without bound
    s = build_nonlinear(load_vehicle("quadrotor"))
    amplitude, duration, dt = np.radians(10.0), 120.0, 0.2
    h, out = _run(s, ("lateral_cyclic",), amplitude, duration, dt)
    lin = step_responses(s.analysis, "lateral_cyclic", amplitude, duration, dt, model="coupled")
    v_lin, v_nl = lin.responses[0].outputs["v_DC"], out["v_DC"][0]
    assert v_nl[-1] < 0.5 * v_lin[-1]
    assert v_nl[-1] > 0.0
    np.testing.assert_allclose(np.linalg.norm(h.state[0, :, 3:7], axis=1), 1.0, atol=1e-14)
