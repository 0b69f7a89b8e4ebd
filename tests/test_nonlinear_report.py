"""The nonlinear runs beside the linear answers (issue 14): Figs. 6-9 overlaid, and the
reports' "Nonlinear simulation" section of large inputs.

The overlaid curve is checked against ``hoverlta simulate``'s machinery driven by the
mixing's name (another route to the same per-rotor inputs), and against the linear model
for a small step (within 1 % of its peak, drag and tilting thrust included).
"""

import numpy as np
import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.nonlinear_comparison import (
    large_input_cases,
    nonlinear_response_set,
    nonlinear_setup,
)
from hoverlta.analysis.responses import step_responses
from hoverlta.analysis.simulation import fly_plan, plan_scenario
from hoverlta.model.loader import load_vehicle
from hoverlta.model.scenario import read_scenario_text
from hoverlta.report.nonlinear_section import nonlinear_section


@pytest.fixture(scope="module")
def quad():
    return analyze(load_vehicle("quadrotor"))


def test_overlay_is_the_simulation_and_a_small_step_is_linear(quad):
    rs = step_responses(quad, "lateral_cyclic", amplitude=np.radians(0.1), duration=30.0,
                        dt=0.1, model="coupled")  # fmt: skip
    nl = nonlinear_response_set(rs, [quad]).responses[0]
    sc = read_scenario_text('[scenario]\nduration = "30 s"\nstep = "0.1 s"\n[[inputs]]\n'
                            'mixing = "lateral_cyclic"\namplitude = "0.1 deg"\n')  # fmt: skip
    sim = fly_plan(plan_scenario(quad.vehicle, sc, setup=nonlinear_setup(quad)))
    for o, s in (("phi", "roll"), ("psi", "yaw"), ("p", "p")):
        assert np.allclose(nl.outputs[o], sim.outputs[s][0] - sim.trim_outputs[s], rtol=0,
                           atol=1e-12), o  # fmt: skip
        lin = rs.responses[0].outputs[o]
        peak = np.max(np.abs(lin))
        assert np.max(np.abs(nl.outputs[o] - lin)) <= 0.01 * peak, o  # measured <= 0.7 %
        assert peak > 0
    assert nl.model == "nonlinear" and np.array_equal(nl.t, rs.responses[0].t)


def test_large_inputs_depart_from_the_linear_answer(quad):
    cases = {c.key: c for c in large_input_cases(quad)}
    assert set(cases) == {"lateral_cyclic_10deg", "gust_6.5knot", "rotor_failure"}
    rows = {r["output"]: r for r in cases["lateral_cyclic_10deg"].rows}
    # the linear yaw grows without bound (no yaw damping); the hull drag holds it
    assert abs(rows["psi"]["linear_peak"]) > 10 * abs(rows["psi"]["nonlinear_peak"])
    assert rows["p"]["relative_difference"] < 0.1  # the roll oscillation itself is linear
    gust = {r["output"]: r for r in cases["gust_6.5knot"].rows}
    assert abs(gust["y"]["nonlinear_peak"]) > 1.5 * abs(gust["y"]["linear_peak"])  # clipped
    for c in cases.values():
        for r in c.rows:
            assert np.isfinite(r["linear_peak"]) and np.isfinite(r["nonlinear_peak"])
        assert c.linear.outputs == c.nonlinear.outputs
    html = nonlinear_section(list(cases.values()), "", "us")
    assert "<h2>Nonlinear simulation</h2>" in html
    assert html.count("<h3>") == 3 and "largest difference" in html
