"""Invariants and closed forms of the nonlinear model (issue 14): energy, free rise,
quaternion norm, wind as a Galilean change of frame, Munk moment, rotor table, trim."""

import numpy as np
import pytest

from hoverlta.analysis.nonlinear import build_nonlinear
from hoverlta.core.mass_matrix import mass_matrix
from hoverlta.core.nonlinear.equations import evaluate, mechanical_energy
from hoverlta.core.nonlinear.rigid_body import (
    euler_from_quaternion,
    kirchhoff_forces,
    quaternion_from_euler,
)
from hoverlta.core.nonlinear.simulate import simulate
from hoverlta.core.nonlinear.trim import rest_state
from hoverlta.core.rotor.models import rotor_coefficients
from hoverlta.model.loader import load_vehicle


@pytest.fixture(scope="module")
def neutral():
    """The quadrotor at zero payload (buoyancy = weight), drag off."""
    return build_nonlinear(load_vehicle("quadrotor", "0 lbf"), drag=False)


def _rotors_off(veh):
    return np.zeros((veh.size, veh.n_rotors))


def _hold(u, nt):
    return np.repeat(u[:, None, :], nt, axis=1)


def test_buoyancy_pendulum_conserves_energy(neutral):
    veh = neutral.vehicle
    x0 = neutral.x0.copy()
    x0[:, 3:7] = quaternion_from_euler(np.radians(10.0), np.radians(8.0), 0.3)
    x0[:, 7:13] = [0.5, -0.2, 0.1, 0.0, 0.0, 0.01]  # translation: Munk moments act
    rest = mechanical_energy(veh, neutral.x0)
    dt, period = 0.02, 24.0  # the pitch period
    nt = int(period / dt) + 1
    h = simulate(veh, x0, _hold(neutral.u0, nt), None, dt, rotor_failure_time=_rotors_off(veh))
    e = mechanical_energy(veh, h.state[0])
    scale = e[0] - rest[0]  # energy of the motion
    assert np.max(np.abs(e - e[0])) / scale <= 1e-8  # measured 8.6e-10
    # it does oscillate: the attitude swings back through level
    phi = euler_from_quaternion(h.state[0, :, 3:7])[:, 0]
    assert phi.min() < 0.0 < phi.max()
    # and the quaternion stays a unit quaternion
    norm = np.linalg.norm(h.state[0, :, 3:7], axis=1)
    assert np.max(np.abs(norm - 1.0)) <= 1e-14


def _symmetric(setup, buoyancy_factor):
    """The vehicle without tail added mass (no heave-pitch coupling), made lighter than air."""
    veh = setup.vehicle
    b = setup.analysis.batch.block
    args = {k: np.broadcast_to(b.s(k), (1,)) for k in ("I_xx", "I_yy", "I_zz", "I_xz")}
    full = mass_matrix(mass=veh.mass, r_A=veh.cb, hull_added_mass=b.v3("hull_added_mass").T,
                       hull_added_inertia=b.v3("hull_added_inertia").T, r_T=veh.cb,
                       tail_added_mass=np.zeros((1, 3)), tail_added_inertia=np.zeros((1, 3)),
                       **args)  # fmt: skip
    added = full - veh.rigid_mass
    return veh.with_options(added_mass=added, mass_matrix=full, mass_inverse=np.linalg.inv(full),
                            buoyancy=veh.buoyancy * buoyancy_factor), added  # fmt: skip


def test_free_rise_matches_the_closed_form_with_added_mass():
    v = load_vehicle("quadrotor", "0 lbf")
    s = build_nonlinear(v, drag_coefficient=0.2, calibration_vehicle=load_vehicle("quadrotor"),
                        axial_drag_coefficient=0.0, tabulate_rotors=False)  # fmt: skip
    veh, added = _symmetric(s, 1.02)
    assert veh.cb[0, 0] == 0.0  # the CB on the CG's vertical: pure heave
    m_z = veh.mass[0] + added[0, 2, 2]  # M'_z with the hull's added mass only
    lift = veh.buoyancy[0] - veh.mass[0] * veh.g
    k = 0.5 * veh.rho[0] * s.drag.drag_area  # drag on the planform in vertical flow
    accel, v_t = lift / m_z, np.sqrt(lift / k)
    dt, nt = 0.2, 301
    h = simulate(veh, s.x0, _hold(s.u0, nt), None, dt, rotor_failure_time=_rotors_off(veh))
    t = h.time
    w = -v_t * np.tanh(accel * t / v_t)  # up is -z
    z = -(v_t**2 / accel) * np.log(np.cosh(accel * t / v_t))
    np.testing.assert_allclose(h.series("w")[0], w, rtol=1e-7, atol=1e-9 * v_t)
    np.testing.assert_allclose(h.series("z")[0], z, rtol=1e-7, atol=1e-9 * abs(z[-1]))
    assert h.series("w")[0, -1] < -0.8 * v_t  # on the way to the terminal speed
    # the added mass matters: with M alone the rise would be faster by M'_z / M
    assert m_z / veh.mass[0] > 1.1


def test_steady_wind_is_a_change_of_frame():
    # hovering in a steady wind W == flying at -W through calm air (rotors, drag, added mass)
    s = build_nonlinear(load_vehicle("birotor"))
    veh = s.vehicle.take([0, 0])
    wind = np.array([3.0, -2.0, 0.5])
    x0 = np.repeat(s.x0, 2, axis=0)
    x0[1, 7:10] -= wind  # level, heading 0: body = earth axes
    nt, dt = 201, 0.1
    u = _hold(np.repeat(s.u0, 2, axis=0), nt)
    u[:, 50:, 2::3] += np.radians(2.0)
    winds = np.zeros((2, nt, 3))
    winds[0] = wind
    h = simulate(veh, x0, u, winds, dt)
    rel = h.state[0, :, 7:13] - h.state[1, :, 7:13]
    # the body-axis wind of vehicle 0 is the velocity offset between the two
    from hoverlta.core.nonlinear.rigid_body import rotation_matrix

    w_b = np.einsum("tji,j->ti", rotation_matrix(h.state[0, :, 3:7]), wind)
    np.testing.assert_allclose(rel[:, :3], w_b, atol=1e-9)
    np.testing.assert_allclose(rel[:, 3:], 0.0, atol=1e-10)
    np.testing.assert_allclose(h.thrust[0], h.thrust[1], rtol=1e-10)


def test_munk_moment_of_translation():
    # pure translation through the air: moment -(v x M_A v) = (M_z - M_x) u w in pitch
    m_a = np.diag([100.0, 500.0, 700.0, 10.0, 20.0, 30.0])[:, :, None]
    nu = np.array([[2.0, 0.0, 1.5, 0.0, 0.0, 0.0]]).T
    f = kirchhoff_forces(m_a, m_a, nu)
    np.testing.assert_allclose(f[:, 0], [0, 0, 0, 0, (700.0 - 100.0) * 2.0 * 1.5, 0], atol=1e-12)
    # the same motion as calm air blowing past a body at rest: the Munk moment is the
    # relative velocity's, the body's own momentum has none
    m_rb = np.diag([1000.0] * 3 + [50.0, 60.0, 70.0])[:, :, None]
    still = kirchhoff_forces(m_rb + m_a, m_a, np.zeros((6, 1)), -nu[:3])
    np.testing.assert_allclose(still, f, atol=1e-12)


def test_rotor_table_equals_the_rotor_model():
    s = build_nonlinear(load_vehicle("trirotor"))
    veh = s.vehicle
    rng = np.random.default_rng(3)
    x = np.repeat(s.x0, 200, axis=0)
    x[:, 7:13] += rng.normal(0.0, [1.0, 1.0, 1.0, 0.01, 0.01, 0.01], (200, 6))
    u = np.repeat(s.u0, 200, axis=0) + rng.normal(0.0, 0.03, (200, veh.n_inputs))
    many = veh.take(np.zeros(200, int))
    table = evaluate(many, x, u).rotors
    direct = evaluate(many.with_options(rotors=_no_table(many.rotors)), x, u).rotors
    np.testing.assert_allclose(table.thrust, direct.thrust, rtol=0, atol=1e-7 * 1e5)
    np.testing.assert_allclose(table.C_T, direct.C_T, rtol=0, atol=1e-9)
    # at the nodes the table is the model itself
    tab = veh.rotors.table
    r = veh.rotors
    k = r.solidity[0, 0] * r.lift_slope[0, 0] / 8.0
    theta = tab.theta_start + tab.theta_step * np.array([120.0, 130.0, 131.0])
    s_node = tab.s_start + tab.s_step * np.array([20.0, 25.0, 3.0])
    from dataclasses import replace

    ct, cq = replace(tab, blade=np.full(3, tab.blade[0])).coefficients(theta, s_node)
    c = rotor_coefficients(theta, model="annular", solidity=r.solidity[0, 0],
                           lift_slope=r.lift_slope[0, 0], twist_law=r.twist_law,
                           twist=r.twist[0, 0], wbar=k * s_node,
                           profile_drag_coefficient=r.profile_drag_coefficient[0, 0])  # fmt: skip
    np.testing.assert_allclose(ct, c.C_T, rtol=1e-12, atol=1e-16)
    np.testing.assert_allclose(cq, c.C_Q, rtol=1e-12, atol=1e-16)


def _no_table(rotors):
    from dataclasses import replace

    return replace(rotors, table=None)


def test_payload_offset_trims_with_the_moment_of_the_payload():
    v = load_vehicle("quadrotor")
    dx = 3.0
    s = build_nonlinear(v, payload_offset=(dx, 0.0, 0.0), drag=False)
    assert s.trim.converged[0]
    pos = s.vehicle.rotors.position[0]
    thrust = s.trim.thrust[0]
    # pitching moment balance about the file's CG: rotors carry the payload's moment
    m_p = v.payload_mass
    moment = np.sum(thrust * pos[:, 0])
    assert moment == pytest.approx(m_p * v.g * dx, rel=1e-3)
    assert np.sum(thrust) == pytest.approx(v.mass * v.g - v.buoyancy, rel=1e-6)


def test_slung_load_hangs_at_the_weight_and_swings_as_a_pendulum():
    v = load_vehicle("quadrotor")
    length = 30.0
    s = build_nonlinear(v, drag=False, slung_load=dict(length=length, damping_ratio=0.0))
    veh = s.vehicle
    assert s.trim.converged[0]
    ev = evaluate(veh, s.x0, s.u0)
    assert ev.tension[0] == pytest.approx(v.payload_mass * v.g, rel=1e-9)
    # displace the load sideways: it swings with the period of a pendulum on a vehicle
    # much heavier than the load, 2 pi sqrt(L / g) within a few per cent
    x0 = s.x0.copy()
    ls = veh.load_slice
    angle = np.radians(3.0)
    stretched = length + v.payload_mass * v.g / veh.slung.stiffness[0]
    x0[0, ls.start + 1] = stretched * np.sin(angle)
    x0[0, ls.start + 2] = stretched * np.cos(angle)
    dt, nt = 0.02, 1251
    h = simulate(veh, x0, _hold(s.u0, nt), None, dt)
    y = h.state[0, :, ls.start + 1] - h.state[0, :, 1]
    crossings = np.flatnonzero((y[:-1] > 0) & (y[1:] <= 0))
    period = np.mean(np.diff(crossings)) * dt
    assert period == pytest.approx(2 * np.pi * np.sqrt(length / v.g), rel=0.05)


def test_rest_state_is_the_trim(neutral):
    x = rest_state(neutral.vehicle, neutral.trim.attitude, neutral.u0)
    np.testing.assert_array_equal(x, neutral.x0)


@pytest.mark.parametrize(
    ("options", "field"),
    [
        (dict(payload_offset=(1.0, 2.0)), "payload_offset"),
        (dict(payload_offset=(np.nan, 0.0, 0.0)), "payload_offset"),
        (dict(slung_load=dict(length=-1.0)), "slung_load.length"),
        (dict(slung_load=dict(lenght=3.0)), "slung_load.lenght"),
        (dict(slung_load=dict(length=10.0, damping_ratio=-1.0)), "slung_load.damping_ratio"),
        (dict(slung_load=dict(length=10.0, mass=1e9)), "slung_load.mass"),
        (dict(cyclic_limit=0.0), "cyclic_limit"),
        (dict(actuator_time_constant=-1.0), "actuator_time_constant"),
    ],
)
def test_unphysical_options_are_refused_by_name(options, field):
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        build_nonlinear(load_vehicle("birotor"), drag=False, tabulate_rotors=False, **options)


def test_energy_rate_is_the_power_of_rotors_and_drag():
    # at any state in calm air: dE/dt (differencing the energy along the state
    # derivative) equals the power of the non-conservative forces; Kirchhoff's terms
    # do no work, gravity and buoyancy are the potential
    from hoverlta.core.nonlinear.hull_drag import hull_drag

    s = build_nonlinear(load_vehicle("trirotor"), drag_coefficient=0.3)
    rng = np.random.default_rng(7)
    nb = 6
    veh = s.vehicle.take(np.zeros(nb, int))
    x = np.repeat(s.x0, nb, axis=0)
    x[:, 3:7] = quaternion_from_euler(*rng.uniform(-0.4, 0.4, (3, nb)))
    x[:, 7:13] = rng.normal(0.0, [2.0, 2.0, 1.0, 0.05, 0.05, 0.05], (nb, 6))
    u = np.repeat(s.u0, nb, axis=0) + rng.normal(0.0, 0.05, (nb, veh.n_inputs))
    ev = evaluate(veh, x, u)
    h = 1e-4
    rate = (mechanical_energy(veh, x + h * ev.derivative)
            - mechanical_energy(veh, x - h * ev.derivative)) / (2 * h)  # fmt: skip
    d = veh.drag
    drag = hull_drag(d.strip_x.T, d.axis_z, d.strip_area.T, d.axial_drag_area, veh.rho,
                     x[:, 7:13].T).T  # fmt: skip
    rotor = np.concatenate([ev.rotors.force, ev.rotors.moment], axis=1)
    power = np.sum(x[:, 7:13] * (rotor + drag), axis=1)
    scale = np.abs(power).max()
    np.testing.assert_allclose(rate, power, rtol=1e-6, atol=1e-8 * scale)
    assert np.all(np.sum(x[:, 7:13] * drag, axis=1) < 0.0)  # drag takes energy out


def test_a_neutral_body_moves_with_accelerating_air(neutral):
    # buoyancy = weight and the CB at the CG: the pressure gradient that accelerates the
    # air (Froude-Krylov on rho V = m) and the added mass of the air moving with it carry
    # the body along, whatever its added mass; without those terms it would lag
    veh = neutral.vehicle.with_options(cb=np.zeros((1, 3)))
    assert veh.buoyancy[0] == pytest.approx(veh.mass[0] * veh.g, rel=1e-12)
    dt, nt = 0.1, 101
    t = np.arange(nt) * dt
    wind = np.zeros((1, nt, 3))
    wind[0, :, 0] = 0.05 * t  # 0.05 m/s^2 northward, then east
    wind[0, :, 1] = 0.02 * t**2
    h = simulate(veh, neutral.x0, _hold(neutral.u0, nt), wind, dt,
                 rotor_failure_time=_rotors_off(veh))  # fmt: skip
    np.testing.assert_allclose(h.state[0, :, 7], wind[0, :, 0], atol=1e-9)
    np.testing.assert_allclose(h.state[0, :, 8], wind[0, :, 1], atol=1e-9)
    np.testing.assert_allclose(h.state[0, :, 10:13], 0.0, atol=1e-9)


def test_step_is_simulate_one_step_at_a_time():
    from hoverlta.core.nonlinear.simulate import step

    s = build_nonlinear(load_vehicle("trirotor"), inflow_dynamics=True)
    veh = s.vehicle.take([0, 0])
    nt, dt = 6, 0.2
    u = _hold(np.repeat(s.u0, 2, axis=0), nt)
    u[1, 2:, 2::3] += 0.1
    wind = np.zeros((2, nt, 3))
    wind[:, :, 1] = np.linspace(0.0, 3.0, nt)
    fail = np.full((2, 3), np.inf)
    fail[0, 2] = 0.5  # the tail rotor of the first fails within the third step
    h = simulate(veh, np.repeat(s.x0, 2, axis=0), u, wind, dt, rotor_failure_time=fail)
    x = np.repeat(s.x0, 2, axis=0)
    for k in range(nt - 1):
        x = step(veh, x, u[:, k], wind[:, k], dt, wind_next=wind[:, k + 1], time=k * dt,
                 rotor_failure_time=fail)  # fmt: skip
        np.testing.assert_array_equal(x, h.state[:, k + 1])
    assert h.thrust[0, -1, 2] == 0.0 and h.thrust[1, -1, 2] != 0.0


def test_free_pitch_and_roll_swing_at_the_closed_form_frequencies(neutral):
    # rotors off, neutral buoyancy: a small pitch or roll swings about its dynamic
    # center at omega^2 = spring / inertia about the DC (core/mass_properties closed
    # forms, independent of the 6x6 mass matrix the nonlinear model inverts)
    veh = neutral.vehicle.take([0, 0])
    props = neutral.analysis.props
    x0 = np.repeat(neutral.x0, 2, axis=0)
    x0[0, 3:7] = quaternion_from_euler(0.0, np.radians(1.0), 0.0)
    x0[1, 3:7] = quaternion_from_euler(np.radians(1.0), 0.0, 0.0)
    dt, nt = 0.05, 1201
    h = simulate(veh, x0, _hold(np.repeat(neutral.u0, 2, axis=0), nt), None, dt,
                 rotor_failure_time=np.zeros((2, veh.n_rotors)))  # fmt: skip
    euler = euler_from_quaternion(h.state[:, :, 3:7])
    for k, (angle, omega) in enumerate(((1, props.omega_theta[0]), (0, props.omega_phi[0]))):
        a = euler[k, :, angle]
        up = np.flatnonzero((a[:-1] < 0.0) & (a[1:] >= 0.0))
        # crossing times by linear interpolation between the samples
        t_cross = (up + a[up] / (a[up] - a[up + 1])) * dt
        period = np.mean(np.diff(t_cross))
        assert period == pytest.approx(2 * np.pi / omega, rel=1e-3), (angle, period)  # 2e-5, 3e-4
