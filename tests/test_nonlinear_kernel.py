"""The compiled kernel of the nonlinear model: a batch split over threads, and the
table lookup against the cells' polynomials written out."""

import numpy as np

from hoverlta.analysis.nonlinear import build_nonlinear
from hoverlta.core.nonlinear.simulate import MIN_PER_THREAD, simulate
from hoverlta.model.loader import load_vehicle


def test_a_batch_split_over_threads_flies_as_one():
    s = build_nonlinear(load_vehicle("trirotor"), drag_coefficient=0.3)
    nb, nt = 2 * MIN_PER_THREAD + 3, 40
    veh = s.vehicle.take(np.zeros(nb, int))
    rng = np.random.default_rng(5)
    x0 = np.repeat(s.x0, nb, axis=0)
    u = np.repeat(s.u0[:, None, :], nt, axis=1).repeat(nb, axis=0)
    u = u + rng.normal(0.0, 0.02, u.shape)
    wind = rng.normal(0.0, 1.0, (nb, nt, 3)).cumsum(axis=1) * 0.1
    fail = np.full((nb, veh.n_rotors), np.inf)
    fail[nb - 1, 0] = 0.3  # a failure in the last thread's part only
    one = simulate(veh, x0, u, wind, 0.02, rotor_failure_time=fail, threads=1)
    three = simulate(veh, x0, u, wind, 0.02, rotor_failure_time=fail, threads=3)
    for field in ("state", "controls", "thrust", "torque", "power", "saturated", "tension"):
        np.testing.assert_array_equal(getattr(three, field), getattr(one, field), err_msg=field)
    assert one.thrust[nb - 1, -1, 0] == 0.0 and one.thrust[0, -1, 0] != 0.0


def test_table_lookup_is_the_cells_polynomial():
    s = build_nonlinear(load_vehicle("quadrotor"))
    tab = s.vehicle.rotors.table
    rng = np.random.default_rng(2)
    _, nt, ns = tab.shape
    theta = tab.theta_start + rng.uniform(0.0, nt, 50) * tab.theta_step
    sv = tab.s_start + rng.uniform(0.0, ns, 50) * tab.s_step
    blade = np.full(50, tab.blade[0])
    ct, cq = type(tab)(**{**tab.__dict__, "blade": blade}).coefficients(theta, sv)
    ft, fs = (theta - tab.theta_start) / tab.theta_step, (sv - tab.s_start) / tab.s_step
    i, j = np.floor(ft).astype(int), np.floor(fs).astype(int)
    t, w = ft - i, fs - j
    cell = (blade * nt + i) * ns + j
    powers = np.array([t**k * w**m for k in range(4) for m in range(4)])  # row 4 k + m
    want = np.einsum("qkc,kc->qc", tab.cells[:, :, cell], powers)
    np.testing.assert_allclose(ct, want[0], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(cq, want[1], rtol=1e-12, atol=1e-15)
