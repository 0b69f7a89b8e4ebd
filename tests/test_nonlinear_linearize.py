"""The nonlinear model linearized numerically against the linear models (issue 14).

Two independent methods: central differences of the nonlinear state derivative
(core/nonlinear) and the linear model assembled from the analytic rotor derivatives
(core/hover.coupled_model, paper_model)."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.nonlinear import LINEAR_MODEL_OPTIONS, build_nonlinear, linearize_vehicle
from hoverlta.cli.main import app
from hoverlta.core.linear_model import hover_model
from hoverlta.core.nonlinear.linearize import force_jacobians
from hoverlta.model.loader import load_vehicle

RTOL = 1e-6


def _nonzero(e, scale):
    e = e[np.abs(e) > 1e-9 * scale]
    return e[np.lexsort((e.imag, e.real))]


def _compare(a_nonlinear, a_coupled):
    e_nl, e_c = np.linalg.eigvals(a_nonlinear), np.linalg.eigvals(a_coupled)
    scale = np.abs(e_c).max()
    nl, c = _nonzero(e_nl, scale), _nonzero(e_c, scale)
    assert nl.size == c.size == 6  # 12 - (x, y, z, psi) - (u, v drift) zeros
    # the zeros: position and heading, and the coupled model's surge and sway integrators
    assert np.sum(np.abs(e_nl) <= 1e-9 * scale) == 6
    return np.max(np.abs(nl - c) / np.abs(c))


CASES = [(v, p) for v in ("birotor", "trirotor", "quadrotor") for p in (0, 5000, 10000)]


@pytest.mark.parametrize(("name", "payload_lbf"), CASES)
def test_eigenvalues_equal_the_coupled_model(name, payload_lbf):
    v = load_vehicle(name, f"{payload_lbf} lbf")
    result = linearize_vehicle(v, as_linear_model=True)
    a8, _ = analyze(v).state_space("coupled", "coupled")
    assert result.linear.state_names[:12] == (
        "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")  # fmt: skip
    assert _compare(result.A, a8) <= RTOL


def test_eigenvalues_of_the_metric_example_through_both_commands(tmp_path):
    runner = CliRunner()
    path = "examples/metric-quadrotor.toml"
    lin = runner.invoke(app, ["linearize", path, "--as-linear-model", "--format", "json"])
    ana = runner.invoke(app, ["analyze", path, "--format", "json"])
    assert lin.exit_code == 0 and ana.exit_code == 0, lin.output
    d, c = json.loads(lin.stdout), json.loads(ana.stdout)
    assert d["inputs"] == c["state_space"]["coupled"]["inputs"]
    assert set(d) >= {"states", "inputs", "A", "B", "trim"}
    assert np.shape(d["B"]) == (12, len(d["inputs"]))
    assert _compare(np.array(d["A"]), np.array(c["state_space"]["coupled"]["A"])) <= RTOL


def test_eigenvalues_of_a_custom_hull_with_its_added_mass_centre_off_the_cb():
    # examples/custom-hull.toml: the panel method puts the hull's lateral added mass
    # 0.78 m aft of the CB (r_A); both models must carry it there
    v = load_vehicle("examples/custom-hull.toml")
    arrays = analyze(v).batch.block.a
    assert not np.allclose(arrays.hull_added_mass_centre, arrays.r_B)
    result = linearize_vehicle(v, as_linear_model=True)
    a8, _ = analyze(v).state_space("coupled", "coupled")
    assert _compare(result.A, a8) <= RTOL


@pytest.mark.parametrize("name", ["trirotor", "quadrotor"])
def test_with_flapping_the_eigenvalues_are_those_of_the_in_plane_coupled_model(name):
    # the rotors' in-plane forces give surge and sway roots: 8 nonzero eigenvalues
    runner = CliRunner()
    args = ["--as-linear-model", "--in-plane", "--format", "json"]
    lin = runner.invoke(app, ["linearize", name, *args])
    ana = runner.invoke(app, ["analyze", name, "--in-plane", "--format", "json"])
    assert lin.exit_code == 0 and ana.exit_code == 0, lin.output
    a_nl = np.array(json.loads(lin.stdout)["A"])
    a8 = np.array(json.loads(ana.stdout)["state_space"]["coupled"]["A"])
    e_nl, e_c = np.linalg.eigvals(a_nl), np.linalg.eigvals(a8)
    scale = np.abs(e_c).max()
    nl, c = _nonzero(e_nl, scale), _nonzero(e_c, scale)
    assert nl.size == c.size == 8
    assert np.max(np.abs(nl - c) / np.abs(c)) <= RTOL


def test_control_columns_equal_the_coupled_model_about_the_dynamic_center():
    # B: the rows of the velocities about the DC, v_DC = v + T omega, and the rates
    v = load_vehicle("trirotor")
    a = analyze(v)
    result = linearize_vehicle(v, as_linear_model=True)
    t = a.props.dc_transform[0]
    b = result.B
    b_dc = np.vstack([b[6:9] + t @ b[9:12], b[9:12]])
    _, b8 = a.state_space("coupled", "coupled")
    scale = np.abs(b8).max(axis=1, keepdims=True)
    np.testing.assert_allclose(b_dc, b8[:6], rtol=1e-6, atol=1e-7 * scale.max())


def test_paper_equations_8_9_follow_with_its_simplifications():
    # the nonlinear forces' Jacobians through the general builder with the paper's
    # simplifications (diagonal DC mass matrix, no cross terms) give Eqs. 8-9
    for name in ("birotor", "trirotor", "quadrotor"):
        v = load_vehicle(name)
        s = build_nonlinear(v, **LINEAR_MODEL_OPTIONS)
        d, k, g = force_jacobians(s.vehicle, s.x0, s.u0)
        p = s.analysis.batch.props
        j = np.zeros((1, 3, 3))
        j[:, 0, 0], j[:, 1, 1], j[:, 2, 2] = p.I_xx_DC, p.I_yy_DC, p.I_zz_DC
        m = hover_model(s.vehicle.mass_matrix, p.dc_transform, k, d, g, paper=True,
                        inertia_dc=j)  # fmt: skip
        for axis in ("longitudinal", "lateral"):
            a_ref, b_ref = getattr(s.analysis.batch.model, axis)
            a_nl, b_nl = getattr(m, axis)
            np.testing.assert_allclose(a_nl, a_ref, rtol=1e-6, atol=1e-9 * np.abs(a_ref).max())
            np.testing.assert_allclose(b_nl, b_ref, rtol=1e-6, atol=1e-9 * np.abs(b_ref).max())


def test_thrust_tilt_of_the_trim_cyclic_is_what_the_linear_model_leaves_out():
    # the trirotor's torque-trim cyclic tilts the thrust; only the cyclic form differs
    v = load_vehicle("trirotor")
    a8, _ = analyze(v).state_space("coupled", "coupled")
    tilt = linearize_vehicle(v, **dict(LINEAR_MODEL_OPTIONS, cyclic_force="tilt"))
    diff = _compare(tilt.A, a8)
    assert 1e-4 < diff < 0.1  # the slow yaw mode moves by a few per cent
    # the birotor has no trim cyclic: the two forms agree
    b = load_vehicle("birotor")
    same = linearize_vehicle(b, **dict(LINEAR_MODEL_OPTIONS, cyclic_force="tilt"))
    assert _compare(same.A, analyze(b).state_space("coupled", "coupled")[0]) <= RTOL


def test_linearize_cli_table_and_bad_input():
    runner = CliRunner()
    out = runner.invoke(app, ["linearize", "birotor"])
    assert out.exit_code == 0
    assert "Eigenvalues of A" in out.stdout and "left_collective" in out.stdout
    bad = runner.invoke(app, ["linearize", "birotor", "--actuator-time-constant", "-1 s"])
    assert bad.exit_code == 2 and "--actuator-time-constant" in bad.output
    both = runner.invoke(app, ["linearize", "birotor", "--as-linear-model", "--inflow-dynamics"])
    assert both.exit_code == 2
    args = ["--inflow-dynamics", "--actuator-time-constant", "0.2 s", "--format", "json"]
    lags = runner.invoke(app, ["linearize", "birotor", *args])
    d = json.loads(lags.stdout)
    assert len(d["states"]) == 12 + 2 * 2 + 6
    assert np.all(np.array([e["real"] for e in d["eigenvalues"]]) <= 1e-9)
