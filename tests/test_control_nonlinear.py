"""The station-keeping controller on the nonlinear model (issue 15 with issue 14's model).

For a small initial offset the nonlinear closed loop follows the linear closed loop
(the design model integrated exactly); the controller is sampled at a step well below
the fastest closed-loop time constant.
"""

import numpy as np
import pytest

from hoverlta.analysis.control import STATES, design_station_keeping
from hoverlta.analysis.control_simulation import nonlinear_closed_loop
from hoverlta.analysis.hover import analyze
from hoverlta.core.control_design import simulate
from hoverlta.model.control_spec import DEFAULTS
from hoverlta.model.loader import load_vehicle


@pytest.mark.parametrize("name", ["trirotor"])
def test_small_offset_nonlinear_closed_loop_follows_the_linear_one(name):
    design = design_station_keeping(analyze(load_vehicle(name)), DEFAULTS)
    dt, n_t = 0.02, 501  # 10 s; fastest closed-loop pole ~2.4 rad/s
    offset = np.array([0.5, 1.0, 0.5, np.radians(0.5)])  # north, east, up [m], heading
    run = nonlinear_closed_loop(design, None, dt, n_t, offset=offset[None, :], rotor_nodes=8)
    z0 = np.zeros(len(STATES))
    z0[[STATES.index(s) for s in ("x", "y", "h", "psi")]] = offset
    linear = simulate(design.A_cl, design.E, np.zeros((n_t, 9)), dt, z0=z0)
    nonlinear = run.design_states[0]
    for s, scale in (("x", 0.5), ("y", 1.0), ("h", 0.5), ("psi", offset[3])):
        i = STATES.index(s)
        assert np.max(np.abs(nonlinear[:, i] - linear[:, i])) <= 0.02 * scale, s
    # it moved: the states are not still at their offsets
    assert abs(linear[-1, STATES.index("y")] - 1.0) > 0.05
    assert not run.saturated.any()


def test_small_turbulence_nonlinear_rms_equals_the_linear_wind_model():
    """The wind columns of the design model (relative velocity, added mass and
    Froude-Krylov force of the accelerating air, the hull's quadratic drag) against the
    nonlinear model in a weak Dryden wind (W20 = 1 knot, no clipping): the RMS position
    errors agree."""
    from hoverlta.core.wind import dryden_low_altitude, dryden_turbulence

    design = design_station_keeping(analyze(load_vehicle("trirotor")), DEFAULTS)
    dt, n_t = 0.05, 1201  # 60 s
    params = dryden_low_altitude(30.48, 1.0 * 1852.0 / 3600.0)
    wind = dryden_turbulence(params, 1.0, 1.5 * np.pi, dt, n_t, np.array([3]))
    run = nonlinear_closed_loop(design, wind, dt, n_t, rotor_nodes=8)
    assert not run.saturated.any()
    linear = design.wind_response(wind[0], dt)
    for s in ("x", "y", "h"):
        i = STATES.index(s)
        rms_nl = np.sqrt(np.mean(run.design_states[0, :, i] ** 2))
        rms_lin = np.sqrt(np.mean(linear[:, i] ** 2))
        assert rms_nl == pytest.approx(rms_lin, rel=0.03), s
        assert rms_lin > 0.01  # it was moved [m]
