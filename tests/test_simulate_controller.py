"""Closed loop in ``hoverlta simulate`` (issue 15): the simulation's controller callback,
the scenario's ``[controller]`` table, and the station-keeping design flown through it.

The callback is checked against a hand-written loop of ``step`` (two routes through the
same equations); the scenario's closed loop against ``nonlinear_closed_loop`` of the
control analysis on the same trimmed model (pieces of ``fly_plan`` against one run).
"""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from hoverlta.analysis.control_simulation import nonlinear_closed_loop
from hoverlta.analysis.nonlinear import build_nonlinear
from hoverlta.analysis.simulation import fly_plan, plan_scenario
from hoverlta.cli.main import app
from hoverlta.core.nonlinear.simulate import simulate, step
from hoverlta.model.loader import load_vehicle
from hoverlta.model.scenario import ScenarioError, controller_spec, read_scenario_text

runner = CliRunner()

BASE = """
[scenario]
name = "closed"
duration = "10 s"
step = "0.05 s"
"""


def _problems(text: str) -> dict[str, str]:
    with pytest.raises(ScenarioError) as info:
        read_scenario_text(BASE + text, "s.toml")
    return {p.path: p.reason for p in info.value.problems}


@pytest.fixture(scope="module")
def trirotor():
    return build_nonlinear(load_vehicle("trirotor"), rotor_nodes=8)


def test_the_callback_equals_a_loop_of_steps(trirotor):
    veh, x0, u0 = trirotor.vehicle, trirotor.x0.copy(), trirotor.u0
    x0[:, 1] += 2.0  # 2 m east of the trim point
    gain = np.zeros((veh.n_inputs, veh.n_states))
    gain[2::3, 1] = -0.01  # lateral cyclic against the east offset [rad/m]
    gain[2::3, 8] = -0.05  # and against v [rad s/m]
    dt, nt = 0.1, 40
    calls = []

    def feedback(k, t, x):
        calls.append((k, t))
        return (x - trirotor.x0) @ gain.T

    h = simulate(veh, x0, np.repeat(u0[:, None], nt, axis=1), None, dt, controller=feedback)
    assert [k for k, _ in calls] == list(range(nt - 1))  # once per step, in order
    assert calls[5][1] == pytest.approx(5 * dt)
    x = x0.copy()
    for k in range(nt - 1):
        assert np.array_equal(h.state[:, k], x)
        x = step(veh, x, u0 + feedback(k, k * dt, x), None, dt)
    assert np.array_equal(h.state[:, -1], x)
    held = simulate(veh, x0, np.repeat(u0[:, None], nt, axis=1), None, dt)
    assert abs(h.state[0, -1, 1] - held.state[0, -1, 1]) > 1e-3  # the feedback acted [m]
    # zero feedback: the open-loop run, bit for bit
    zero = simulate(veh, x0, np.repeat(u0[:, None], 5, axis=1), None, dt,
                    controller=lambda k, t, x: np.zeros((1, veh.n_inputs)))  # fmt: skip
    plain = simulate(veh, x0, np.repeat(u0[:, None], 5, axis=1), None, dt)
    assert np.array_equal(zero.state, plain.state)
    with pytest.raises(ValueError, match="controller must return"):
        simulate(veh, x0, np.repeat(u0[:, None], 3, axis=1), None, dt,
                 controller=lambda k, t, x: np.zeros(2))  # fmt: skip


def test_controller_tables_are_checked_with_field_paths(tmp_path):
    assert "controller" in _problems('[controller]\ndesign = "default"\nspec = "c.toml"\n')
    assert "controller" in _problems("[controller]\n")
    assert "controller.design" in _problems('[controller]\ndesign = "bryson"\n')
    p = _problems('[controller.limits]\ncyclic = "10 m"\n')
    assert "controller.limits.cyclic" in p and "angle" in p["controller.limits.cyclic"]
    assert "controller.inputs" in _problems('[controller]\ndesign = "default"\ninputs = "x"\n')
    assert "controller.weights.foo" in _problems("[controller.weights]\nfoo = 2.0\n")
    # a spec file relative to the scenario file; inputs override it
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "c.toml").write_text('[design]\ninputs = "rotors"\n[limits]\n'
                                             'cyclic = "5 deg"\n')  # fmt: skip
    source = str(tmp_path / "sub" / "s.toml")
    sc = read_scenario_text(BASE + '[controller]\nspec = "c.toml"\n', source)
    spec = controller_spec(sc, source)
    assert spec.inputs == "rotors" and spec.limit("cyclic") == pytest.approx(np.radians(5))
    sc = read_scenario_text(BASE + '[controller]\nspec = "c.toml"\ninputs = "dc_mixings"\n')
    assert controller_spec(sc, source).inputs == "dc_mixings"
    with pytest.raises(ScenarioError) as info:
        controller_spec(sc, str(tmp_path / "s.toml"))
    assert info.value.problems[0].path == "controller.spec"
    inline = read_scenario_text(BASE + '[controller]\ninputs = "rotors"\n[controller.limits]\n'
                                'position = "2 m"\n')  # fmt: skip
    spec = controller_spec(inline)
    assert spec.inputs == "rotors" and spec.limit("position") == 2.0
    assert spec.limit("cyclic") == pytest.approx(np.radians(10))  # the defaults otherwise


def test_the_scenario_closed_loop_is_the_control_analysis_one():
    """fly_plan (in pieces, the scenario's initial offset) against nonlinear_closed_loop on
    the same trimmed model: the same feedback at every step."""
    sc = read_scenario_text(BASE + """
[initial]
position = ["0.5 m", "1 m", "-0.5 m"]
attitude = ["0 deg", "0 deg", "0.5 deg"]
[controller]
design = "default"
""")
    plan = plan_scenario(load_vehicle("trirotor"), sc)
    assert plan.controller is not None and not plan.linear_comparable
    result = fly_plan(plan)
    offset = np.array([[0.5, 1.0, 0.5, np.radians(0.5)]])  # north, east, up, heading
    run = nonlinear_closed_loop(plan.controller, None, plan.dt, plan.t.size, offset=offset,
                                setup=plan.setup)  # fmt: skip
    fed = result.controls[0, :-1] - plan.setup.u0[0]
    assert not run.saturated.any()
    assert np.max(np.abs(fed - run.deflections[0, :-1])) <= 1e-12
    assert np.max(np.abs(run.deflections)) > np.radians(0.05)  # the feedback acted
    ctl = result.to_dict()["controller"]
    assert np.array(ctl["K"]).shape == (len(ctl["inputs"]), len(ctl["states"]))
    assert ctl["runs"][0]["clipped_fraction"] == 0.0
    assert 0 < ctl["runs"][0]["peak_limit_fraction"] < 1


def test_simulate_command_flies_the_controller(tmp_path):
    (tmp_path / "s.toml").write_text(BASE.replace('"10 s"', '"2 s"').replace("0.05", "0.1")
                                     + '[controller]\ndesign = "default"\n'
                                     '[[gusts]]\nstart = "0 s"\nduration = "2 s"\n'
                                     'speed = "3 knot"\n')  # fmt: skip
    out = tmp_path / "out"
    r = runner.invoke(app, ["simulate", "quadrotor", str(tmp_path / "s.toml"), "--out", str(out)])
    assert r.exit_code == 0, r.output
    assert "closed loop: station-keeping LQR over dc_mixings" in r.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["controller"]["input_set"] == "dc_mixings"
    assert len(summary["controller"]["closed_loop_poles"]) == 16
    # a lighter vehicle's controller is faster than the step samples: refused, exit 2
    r = runner.invoke(app, ["simulate", "quadrotor", str(tmp_path / "s.toml"), "--payload",
                            "5000 lbf", "--out", str(tmp_path / "o2")])  # fmt: skip
    assert r.exit_code == 2
    assert "scenario.step" in r.output and "too coarse for the controller" in r.output
