"""Station-keeping design (issue 15): exported matrices, LQR, margins, gust hold.

Independent methods against each other: the poles against eig(A - B K) of the JSON
matrices, the gains and margins against python-control, the wind-acceleration columns
against the closed form of the DC masses; and the paper's gust statement in the
closed loop.
"""

from dataclasses import replace

import control
import numpy as np
import pytest

from hoverlta.analysis.control import (
    STATES,
    design_model,
    design_station_keeping,
    single_axis,
)
from hoverlta.analysis.hover import analyze
from hoverlta.core.control_design import loop_margins
from hoverlta.model.control_spec import DEFAULTS
from hoverlta.model.loader import load_vehicle
from published import DEG, KNOT, published

VEHICLES = ("birotor", "trirotor", "quadrotor")
GUST = published("txt_gust_balance") * KNOT  # "10 deg of lateral cyclic ... 6.5-knot gust"


@pytest.fixture(scope="module")
def full():
    return {name: analyze(load_vehicle(name)) for name in VEHICLES}


@pytest.fixture(scope="module")
def quad_design(full):
    return design_station_keeping(full["quadrotor"], DEFAULTS)


def test_poles_are_the_eigenvalues_of_the_exported_closed_loop(quad_design):
    data = quad_design.to_dict(responses=False)
    a, b, k = (np.array(data[key]) for key in ("A", "B", "K"))
    assert a.shape == (len(STATES), len(STATES)) and k.shape == (b.shape[1], len(STATES))
    ours = np.array([complex(*p) for p in data["closed_loop_poles"]])
    theirs = np.linalg.eigvals(a - b @ k)
    assert np.all(ours.real < 0.0)
    for p in theirs:
        assert np.min(np.abs(ours - p)) <= 1e-8 * max(1.0, abs(p))


def test_gains_equal_python_control_lqr(quad_design):
    d = quad_design
    k, _, _ = control.lqr(d.A, d.B, d.Q, d.R)
    assert np.allclose(d.K, k, rtol=1e-6, atol=1e-9 * np.abs(k).max())


def test_margins_agree_with_python_control_and_meet_the_lqr_guarantee(quad_design):
    d = quad_design
    margins = loop_margins(d.A, d.B, d.K)
    for j, m in enumerate(margins):
        others = [i for i in range(d.B.shape[1]) if i != j]
        loop = control.ss(d.A - d.B[:, others] @ d.K[others], d.B[:, [j]], d.K[[j]], 0.0)
        gm, pm, _, w180, wc, _ = control.stability_margins(loop, returnall=True)
        assert np.allclose(np.sort(m.gain_crossovers), np.sort(wc), rtol=1e-5)
        assert np.allclose(np.sort(np.degrees(m.phase_margins)), np.sort(pm), atol=1e-3)
        assert np.allclose(np.sort(m.gain_margins), np.sort(gm[w180 > 1e-5]), rtol=1e-4)
        # LQR with a diagonal R: each loop has at least 60 deg of phase margin and
        # tolerates any gain increase (Safonov and Athans)
        assert np.degrees(m.phase_margin) >= 60.0 - 1e-6
        assert m.gain_margin_upper == np.inf


def test_wind_acceleration_column_is_the_displaced_and_added_mass_over_the_dc_mass(full):
    a = full["quadrotor"]
    v, p = a.vehicle, a.props
    model = design_model(a, "coupled")
    # sway per unit sideways air acceleration: (F_B / g + M'_y - M) / M'_y, the displaced
    # air (Froude-Krylov) and the added masses along y over the DC's mass
    m_y, mass = float(p.M_y[0]), float(p.mass[0])
    expected = (float(p.buoyancy[0]) / v.g + m_y - mass) / m_y
    assert model.E[1, 4] == pytest.approx(expected, rel=1e-12)
    assert 0.9 < expected < 1.0  # carried along by the air's acceleration, nearly
    # empty, the vehicle is as heavy as the air it displaces: it follows the air exactly
    empty = design_model(analyze(load_vehicle("quadrotor", "0 lbf")), "coupled")
    assert empty.E[1, 4] == pytest.approx(1.0, rel=1e-12)
    assert empty.E[0, 3] == pytest.approx(1.0, rel=1e-12)
    # relative velocity: the wind columns are the negated velocity columns
    assert np.array_equal(model.E[:8, :3], -model.A[:8, :3])


@pytest.mark.parametrize("name", VEHICLES)
def test_paper_statement_ten_degrees_of_lateral_cyclic_hold_six_and_a_half_knots(full, name):
    """In the closed loop with the Table 2 mixings at full payload, the steady
    lateral cyclic that holds the published 6.5-knot gust is the paper's "10 deg"
    (+-0.5 deg: the statement's printed digits), although the steady state also has
    roll tilt and the moments balanced (which the paper's force balance leaves out)."""
    spec = DEFAULTS.with_inputs("table2_mixings")
    for model in ("paper", "coupled"):
        d = design_station_keeping(full[name], replace(spec, model=model))
        steady = d.steady_gust(1, GUST)
        assert abs(abs(steady["inputs"]["lateral_cyclic"]) - 10 * DEG) <= 0.5 * DEG


@pytest.mark.parametrize("name", VEHICLES)
def test_every_bundled_vehicle_at_payloads(name):
    """Full payload: the per-rotor design holds the 6.5-knot gust within the limits.
    5000 lbf: stabilised, and holds less (cyclic force scales with thrust, Fig. 4).
    (0 lbf, the partial design without horizontal states: tests/test_control_gust_check.py.)"""
    full = load_vehicle(name)
    spec = DEFAULTS.with_inputs("rotors")
    holds = {}
    for payload in ("10000 lbf", "5000 lbf"):
        d = design_station_keeping(analyze(load_vehicle(name, payload)), spec, full)
        assert np.all(d.poles.real < 0.0)
        holds[payload] = d.gust_hold["y"]["speed"]
    d = design_station_keeping(analyze(full), spec)
    assert d.steady_gust(1, GUST)["largest_limit_fraction"] <= 1.0
    assert holds["10000 lbf"] >= GUST > holds["5000 lbf"]
    # the hold scales roughly as the square root of the thrust (drag ~ V^2)
    assert holds["5000 lbf"] / holds["10000 lbf"] == pytest.approx(np.sqrt(0.5), rel=0.1)


def test_steady_gust_balances_forces(full):
    """The steady state is an equilibrium: side force of the cyclic, the roll tilt and the
    hull drag sum to zero (the y acceleration row)."""
    a = full["trirotor"]
    d = design_station_keeping(a, DEFAULTS)
    steady = d.steady_gust(1, GUST)
    t = a.rotors.thrust
    a1 = np.array([steady["deflections"][f"{r}_lateral_cyclic"] for r in a.vehicle.rotor_names])
    drag = 0.5 * a.vehicle.rho * d.drag_area[1] * GUST**2
    tilt = -float(a.props.Z_A[0]) * steady["phi"]
    assert float(t @ a1) + tilt + drag == pytest.approx(0.0, abs=1e-9 * drag)


def test_dc_mixings_move_one_axis_each_and_the_cg_ones_do_not(full):
    """The paper's recommendation: mixed about the DC, each input gives one acceleration
    (coupling 0); mixed about the CG, forces also turn the vehicle about the DC. Either
    way each input closed on its own axis only still stabilises (the DCs are close to the
    CG for these vehicles), the DC mixings holding more gust that way."""
    a = full["trirotor"]
    dc = design_station_keeping(a, DEFAULTS.with_inputs("dc_mixings"))
    cg = design_station_keeping(a, DEFAULTS.with_inputs("cg_mixings"))
    assert max(dc.coupling().values()) <= 1e-12
    assert max(cg.coupling().values()) > 1e-3
    axis_dc, axis_cg = single_axis(dc), single_axis(cg)
    assert np.all(np.linalg.eigvals(axis_dc.A_cl).real < 0.0)
    assert np.all(np.linalg.eigvals(axis_cg.A_cl).real < 0.0)
    assert axis_dc.gust_hold["y"]["speed"] > axis_cg.gust_hold["y"]["speed"]
    assert single_axis(design_station_keeping(a, DEFAULTS.with_inputs("rotors"))) is None


def test_largest_feasible_and_driven_closure():
    """The bisection brackets the largest x with measure(x) <= 1 to its ratio (x^2 / 4:
    x = 2), returns an end when that end decides it; the closure follows A's columns."""
    from hoverlta.core.control_design import driven_closure, largest_feasible

    x, value, n = largest_feasible(lambda x: x * x / 4.0, 0.01, 10.0, ratio=1.001)
    assert value <= 1.0 and 2.0 / 1.001 <= x <= 2.0 and n > 2
    assert largest_feasible(lambda x: x, 0.1, 0.5)[0] == 0.5  # the top end is feasible
    assert largest_feasible(lambda x: 2.0 + x, 0.1, 0.5)[:2] == (0.1, 2.1)  # none is
    a = np.zeros((5, 5))
    a[1, 0] = a[2, 1] = 1.0  # 0 drives 1 drives 2; 3 drives 4; 4 drives nothing
    a[4, 3] = 2.0
    assert driven_closure(a, [0]) == [0, 1, 2]
    assert driven_closure(a, [3, 1]) == [1, 2, 3, 4]
