"""Hover coefficients from C_T: the table and the closed form against the direct trim.

Two methods each: the annular rotor's table (cubic Hermite cells) against the
root finder plus quadrature; the uniform rotor's closed form against the root
finder on the uniform model; the batched dimensional state against
``rotor_hover_state`` one rotor at a time.
"""

import numpy as np
import pytest

from hoverlta.core.rotor.coefficients import (
    QUANTITIES,
    coefficients_at,
    direct_coefficients,
    direct_trim,
    uniform_hover_coefficients,
)
from hoverlta.core.rotor.hover import hover_coefficients
from hoverlta.core.rotor.state import hover_state, rotor_disks, rotor_hover_state
from hoverlta.core.rotor.table import BladeKey, RotorTable

DEG = np.pi / 180.0

BLADES = [
    BladeKey(0.089, 5.73, "hyperbolic", 6.5 * DEG),  # the paper's XV-15 equivalent
    BladeKey(0.05, 6.0, "hyperbolic", 0.0),  # untwisted: sqrt branch at zero thrust
    BladeKey(0.12, 5.73, "hyperbolic", -3.0 * DEG),  # wash-in
    BladeKey(0.089, 5.73, "linear", -10.0 * DEG),  # two kinks
]


@pytest.mark.parametrize("key", BLADES, ids=lambda k: f"{k.twist_law}{k.twist / DEG:+.1f}")
def test_rotor_table_error_bound_against_direct_trim(key):
    table = RotorTable(key)
    rng = np.random.default_rng(7)
    c = rng.uniform(table.c_min, table.c_max, 3000)
    c = np.concatenate([c, [table.c_min, table.c_max, 0.0], np.linspace(-2e-5, 2e-5, 41)])
    c = c[table.in_range(c)]
    est = table.coefficients(c)
    truth = direct_coefficients(c, model="annular", **key.blade())
    # one Newton step on the direct trim (its own tolerance is 1e-12 rad)
    f = coefficients_at(truth["theta0"], model="annular", **key.blade())
    ok = f["C_T_theta0"] > 0
    theta = truth["theta0"] - np.divide(
        f["C_T"] - c, f["C_T_theta0"], out=np.zeros_like(c), where=ok
    )
    truth = coefficients_at(theta, model="annular", **key.blade())
    assert table.bad_fraction < 0.01
    for q in QUANTITIES:
        scale = np.max(np.abs(truth[q]))
        err = np.abs(est[q] - truth[q])
        assert np.all(err <= 1e-10 * np.abs(truth[q]) + 1e-12 * scale), (q, np.max(err) / scale)
        assert table.max_error[q] <= 1e-11  # the verified bound of the build


TABULATED = dict(twist_table_x=np.array([0.0, 0.3, 0.7, 1.0]),
                 twist_table=np.array([0.2, 0.12, 0.05, 0.0]))  # fmt: skip


@pytest.mark.parametrize("law", ["hyperbolic", "linear", "tabulated"])
def test_uniform_closed_form_equals_the_root_finder(law):
    """Closed form against root finder + uniform model: the derivatives to rounding, the
    collective to the root finder's 1e-12 rad."""
    rng = np.random.default_rng(3)
    c = np.concatenate([rng.uniform(-0.01, 0.02, 500), [0.0]])
    sig, lift = 0.089, 5.73
    if law == "tabulated":
        blade = dict(twist_law=law, twist=None, twist_table_x=TABULATED["twist_table_x"],
                     twist_table=np.tile(TABULATED["twist_table"], (c.size, 1)))  # fmt: skip
    else:
        blade = dict(twist_law=law, twist=np.full(c.size, 6.5 * DEG if law == "hyperbolic"
                                                  else -8 * DEG))  # fmt: skip
    got = uniform_hover_coefficients(c, np.full(c.size, sig), np.full(c.size, lift), **blade)
    ref = direct_coefficients(c, model="uniform", solidity=sig, lift_slope=lift, **blade)
    for q in QUANTITIES:
        if q == "theta0":
            np.testing.assert_allclose(got[q], ref[q], rtol=0, atol=2e-12)
        else:
            np.testing.assert_allclose(got[q], ref[q], rtol=1e-13, atol=1e-17)
    zero = c == 0.0
    assert np.all(got["C_T_theta0"][zero] == 0.0) and np.all(got["C_T_wbar"][zero] == 0.0)


@pytest.mark.parametrize("model", ["annular", "uniform"])
def test_batched_state_equals_rotor_hover_state_one_by_one(model):
    """hover_coefficients + hover_state on a (n, B) batch of mixed blades against the
    general rotor_hover_state of each rotor (root finder, dimensional assembly)."""
    rng = np.random.default_rng(5)
    n, b = 3, 40
    rho = rng.uniform(1.0, 1.25, b)
    radius = rng.uniform(3.0, 5.0, (n, b))
    omega = rng.uniform(40.0, 60.0, (n, b))
    sig = rng.choice([0.08, 0.1], (n, b))
    twist = rng.choice([3 * DEG, 6.5 * DEG], (n, b))
    cd0, fm, eta = 0.01, 0.7, 0.95
    thrust = rng.uniform(-2e3, 1.2e4, (n, b))
    disks = rotor_disks(rho, radius, omega)
    C_T = thrust / disks.force
    coef, ok = hover_coefficients(C_T, np.ones((n, b), bool), model=model, solidity=sig,
                                  lift_slope=5.73, twist_law="hyperbolic", twist=twist)  # fmt: skip
    assert np.all(ok)
    s = hover_state(disks, thrust, C_T, coef, solidity=sig, profile_drag_coefficient=cd0,
                    figure_of_merit=fm, transmission_efficiency=eta)  # fmt: skip
    ref = rotor_hover_state(thrust, model=model, rho=rho, radius=radius, rotor_speed=omega,
                            solidity=sig, lift_slope=5.73, twist_law="hyperbolic", twist=twist,
                            profile_drag_coefficient=cd0, figure_of_merit=fm,
                            transmission_efficiency=eta)  # fmt: skip
    for name in ("theta0", "torque", "C_Q", "shaft_power", "T_theta0", "T_w", "T_Omega",
                 "Q_theta0", "Q_w", "Q_Omega", "induced_velocity"):  # fmt: skip
        a, r = getattr(s, name), getattr(ref, name)
        atol = 2e-12 if name == "theta0" else 1e-12 * np.abs(r).max()
        np.testing.assert_allclose(a, r, rtol=1e-11, atol=atol, err_msg=name)
    p = s.torque_power
    np.testing.assert_allclose(p, s.torque * omega, rtol=0)
    # momentum theory's ideal power is a lower bound of the blade-element power (profile
    # drag, and the annular model's non-uniform inflow): 0 < FM < 1 for any thrust
    fom = s.torque_figure_of_merit
    assert np.all((fom[thrust != 0] > 0) & (fom[thrust != 0] < 1.0))


def test_unreachable_thrust_is_flagged_not_raised():
    key = BLADES[0]
    c = np.array([0.005, 1.0, -1.0])
    vals, inside = direct_trim(c, model="annular", **key.blade())
    assert inside.tolist() == [True, False, False]
    assert np.all(vals["theta0"][~inside] == 0.0) and vals["C_T_theta0"][0] > 0


@pytest.mark.parametrize("key", BLADES, ids=lambda k: f"{k.twist_law}{k.twist / DEG:+.1f}")
def test_newton_trim_equals_the_bracketed_root_finder(key):
    """Two methods: the Newton trim of direct_trim against Chandrupatla's bracketed root
    finder (1e-12 rad) on the same quadrature model, over the reachable range (zero
    thrust and the untwisted blade's square-root branch included) and beyond it."""
    from hoverlta.core.rotor.trim import collective_for_thrust_coefficient

    lo, hi = RotorTable(key).c_min, RotorTable(key).c_max
    rng = np.random.default_rng(11)
    c = np.concatenate([rng.uniform(lo, hi, 400), [lo, hi, 0.0, 1e-9, -1e-9, hi * 1.01, lo * 2]])
    vals, inside = direct_trim(c, model="annular", **key.blade())
    reach = (c >= lo) & (c <= hi)
    np.testing.assert_array_equal(inside, reach)
    theta = collective_for_thrust_coefficient(c[reach], model="annular", **key.blade())
    np.testing.assert_allclose(vals["theta0"][reach], theta, rtol=0, atol=2e-12)
    ref = coefficients_at(vals["theta0"][reach], model="annular", **key.blade())
    np.testing.assert_allclose(ref["C_T"], c[reach], rtol=1e-13, atol=1e-17)  # at its root
    assert np.all(vals["theta0"][~reach] == 0.0)


def test_the_thrust_limits_use_the_shaft_power_model():
    """Rotor power: the thrust a rotor's installed power gives (Table 1's limit) is the
    thrust whose shaft_power (momentum theory with the file's FM) equals that power; the
    torque power is Q Omega and implies the figure of merit the JSON reports."""
    from hoverlta.analysis.hover import analyze
    from hoverlta.core.rotor.power import hover_thrust_limit
    from hoverlta.model.loader import load_vehicle

    v = load_vehicle("birotor")
    a = analyze(v)
    r = v.rotors[0]
    area = np.pi * r.radius**2
    t_max = hover_thrust_limit(r.installed_power, v.rho, area, r.figure_of_merit,
                               r.transmission_efficiency)  # fmt: skip
    disks = rotor_disks(v.rho, r.radius, r.rotor_speed)
    coef, _ = hover_coefficients(np.array([t_max / disks.force]), np.ones(1, bool),
                                 model="annular", solidity=r.solidity, lift_slope=r.lift_slope,
                                 twist_law=r.twist_law, twist=r.twist)  # fmt: skip
    s = hover_state(disks, np.array([t_max]), np.array([t_max / disks.force]), coef,
                    solidity=r.solidity, profile_drag_coefficient=r.profile_drag_coefficient,
                    figure_of_merit=r.figure_of_merit,
                    transmission_efficiency=r.transmission_efficiency)  # fmt: skip
    assert s.shaft_power[0] == pytest.approx(r.installed_power, rel=1e-12)
    assert a.max_thrust()["untrimmed"] == pytest.approx(2 * t_max, rel=1e-12)
    p = a.power()
    assert p["limits_from"] == "shaft_power" and p["figure_of_merit"] == r.figure_of_merit
    assert p["torque_power"] == pytest.approx(float(np.sum(a.rotors.torque)) * r.rotor_speed)
    assert p["torque_figure_of_merit"] == pytest.approx(0.885, abs=5e-4)  # the figure
    assert all(t["torque_figure_of_merit"] == pytest.approx(p["torque_figure_of_merit"])
               for t in a.trim())  # fmt: skip
