"""Time responses of the vehicles' linear models (hoverlta.analysis.responses, Figs. 6-9)."""

from __future__ import annotations

from types import SimpleNamespace

import control
import numpy as np
import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.response_results import OUTPUTS
from hoverlta.analysis.responses import (
    augmented_model,
    forced_responses,
    step_responses,
    time_vector,
)
from hoverlta.analysis.steady_states import climb_rate_per_radian
from hoverlta.model.loader import load_vehicle
from hoverlta.paper.figures import paper_figure_responses
from published import DEG, FT, published

CONFIGS = ("birotor", "trirotor", "quadrotor")


@pytest.fixture(scope="module")
def an():
    return {n: analyze(load_vehicle(n)) for n in CONFIGS}


def _stub(A8: np.ndarray, B8: np.ndarray):
    """A stand-in for HoverAnalysis with one rotor and a given 8-state model."""
    names = ["r_collective", "r_longitudinal_cyclic", "r_lateral_cyclic"]
    return SimpleNamespace(
        n=1,
        input_names=names,
        vehicle=SimpleNamespace(name="stub", rotor_names=("r",)),
        batch=SimpleNamespace(props=SimpleNamespace(beta=np.array([0.9]))),
        state_space=lambda axis, model="paper": (A8, B8),
        mixing_weights=lambda: {"collective": np.array([[1.0, 0.0, 0.0]])},
    )


def test_step_matches_analytic_small_system() -> None:
    # heave lag w' = -w/tau + b theta0, u_DC' = c B1 (pure integrator), r' = k A1 -> psi = k t^2/2
    tau, b, c, k = 40.0, -0.3, 0.02, 0.004
    A = np.zeros((8, 8))
    A[2, 2] = -1.0 / tau
    B = np.zeros((8, 3))
    B[2, 0], B[0, 1], B[5, 2] = b, c, k
    stub = _stub(A, B)
    amp = np.radians(2.0)
    rs = step_responses([stub], np.array([1.0, 1.0, 1.0]), amplitude=amp, duration=300.0, dt=0.5)
    r = rs.responses[0]
    t = r.t
    np.testing.assert_allclose(
        r.outputs["w_DC"], b * tau * amp * (1 - np.exp(-t / tau)), rtol=1e-12, atol=1e-14
    )
    np.testing.assert_allclose(r.outputs["u_DC"], c * amp * t, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(r.outputs["r"], k * amp * t, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(r.outputs["psi"], 0.5 * k * amp * t**2, rtol=1e-12, atol=1e-14)
    assert r.steady_value["w_DC"] == pytest.approx(b * tau * amp, rel=1e-10)
    assert r.growth_order["u_DC"] == 1 and r.drift_rate["u_DC"] == pytest.approx(c * amp)
    assert r.growth_order["psi"] == 2
    assert r.input.amplitude == amp and r.input.kind == "step"


@pytest.mark.parametrize("name", CONFIGS)
@pytest.mark.parametrize(
    ("mixing", "axis"),
    [
        ("collective", "longitudinal"),
        ("longitudinal_cyclic", "longitudinal"),
        ("lateral_cyclic", "lateral"),
        ("differential_cyclic", "lateral"),
    ],
)
def test_steps_match_python_control_on_exported_models(an, name, mixing, axis) -> None:
    a = an[name]
    A, B = a.state_space(axis)  # exported 4-state model (Eqs. 8-9)
    w = a.mixing_weights()[mixing].reshape(-1)
    amp = np.radians(1.0)
    t = time_vector(300.0, 0.5)
    sys = control.ss(A, (B @ w)[:, None], np.eye(4), np.zeros((4, 1)))
    ref = control.forced_response(sys, T=t, U=np.full(t.size, amp)).outputs  # (4, N)
    r = step_responses(a, mixing, amplitude=amp, duration=300.0, dt=0.5).responses[0]
    states = ("u_DC", "w_DC", "q", "theta") if axis == "longitudinal" else ("v_DC", "p", "r", "phi")
    for i, s in enumerate(states):
        scale = max(float(np.max(np.abs(ref[i]))), 1e-30)
        assert np.max(np.abs(r.outputs[s] - ref[i])) <= 1e-9 * scale, s


def test_batched_figure_equals_one_vehicle_at_a_time(an) -> None:
    fig = paper_figure_responses(8, analyses=an, duration=60.0, dt=0.5)
    assert fig.labels == list(CONFIGS) and fig.figure == 8
    for name in CONFIGS:
        one = step_responses(an[name], "lateral_cyclic", duration=60.0, dt=0.5).responses[0]
        for o in OUTPUTS:
            np.testing.assert_allclose(fig[name].outputs[o], one.outputs[o], rtol=1e-12, atol=1e-15)


def test_per_rotor_history_equals_named_control(an) -> None:
    a = an["trirotor"]
    t = time_vector(100.0, 0.5)
    amp = np.radians(1.0) * np.sin(2 * np.pi * t / 37.0)  # a non-step history
    named = forced_responses(a, "differential_cyclic", t, amp).responses[0]
    w = a.mixing_weights()["differential_cyclic"].reshape(-1)
    per_rotor = forced_responses(a, None, t, amp[:, None] * w[None, :]).responses[0]
    for o in OUTPUTS:
        np.testing.assert_allclose(per_rotor.outputs[o], named.outputs[o], rtol=1e-12, atol=1e-15)
    import json

    json.dumps(per_rotor.to_dict(), allow_nan=False)  # no NaN for the per-rotor weights
    # against python-control's discrete ZOH simulation of the augmented model
    A9, B9 = augmented_model(a)
    sysd = control.c2d(control.ss(A9, B9 @ w[:, None], np.eye(9), np.zeros((9, 1))), 0.5, "zoh")
    ref = control.forced_response(sysd, T=t, U=amp).outputs
    for j, o in enumerate(OUTPUTS):
        scale = max(float(np.max(np.abs(ref[j]))), 1e-30)
        assert np.max(np.abs(named.outputs[o] - ref[j])) <= 1e-9 * scale, o


@pytest.mark.parametrize("name", CONFIGS)
def test_fig6_steady_climb_about_14_ft_s(an, name) -> None:
    # published id txt_climb_rate: "about 14 ft/s" per deg of collective, without hull drag
    r = paper_figure_responses(6, analyses=an).responses[CONFIGS.index(name)]
    climb = -r.steady_value["w_DC"] / FT
    assert abs(climb - published("txt_climb_rate")) <= 0.5
    # the linear model's limit equals the rotor-derivative balance sum T_theta / sum T_w
    assert -r.steady_value["w_DC"] == pytest.approx(climb_rate_per_radian(an[name]) * DEG, rel=1e-9)
    # 300 s is long enough: the response is within 2 % of its limit (tau 38-67 s)
    assert r.outputs["w_DC"][-1] / r.steady_value["w_DC"] == pytest.approx(1.0, abs=0.02)


def test_fig9_yaw_starts_at_the_table2_acceleration(an) -> None:
    fig = paper_figure_responses(9, analyses=an)
    assert len(fig.responses) == 4  # plus the quadrotor's equal lateral cyclic
    for name in CONFIGS:
        r = fig[name]
        r_dot = an[name].control_sensitivity()["differential_cyclic"]["r_dot"] * DEG
        # r(t) = r_dot t + O(t^2) at the first sample; psi = r_dot t^2 / 2
        assert r.outputs["r"][1] / r.t[1] == pytest.approx(r_dot, rel=1e-3)
        assert r.outputs["psi"][1] / (0.5 * r.t[1] ** 2) == pytest.approx(r_dot, rel=1e-3)
    assert fig.responses[0].t[-1] == pytest.approx(120.0)


def test_figures_have_the_paper_panels(an) -> None:
    expected = {
        6: ("w_DC", "u_DC", "q", "theta"),
        7: ("u_DC", "w_DC", "q", "theta"),
        8: ("v_DC", "p", "r", "phi"),
        9: ("r", "psi", "v_DC", "p"),
    }
    for f, outs in expected.items():
        fig = paper_figure_responses(f, analyses=an, duration=20.0, dt=0.5)
        assert fig.outputs == outs and f"Fig. {f}" in fig.title
        assert all(r.beta == pytest.approx(0.8544, abs=1e-4) for r in fig.responses)


def test_to_dict_is_finite_json(an) -> None:
    import json

    d = step_responses(an["birotor"], "collective", duration=30.0, dt=1.0).to_dict(every=3)
    text = json.dumps(d, allow_nan=False)
    assert '"w_DC"' in text and len(d["responses"][0]["t"]) == 11


def test_bad_requests_raise(an) -> None:
    with pytest.raises(ValueError, match="unknown control"):
        step_responses(an["birotor"], "nope")
    with pytest.raises(ValueError, match="cannot be formed"):
        step_responses(an["birotor"], "geared_collective")
    with pytest.raises(ValueError, match="positive"):
        step_responses(an["birotor"], "collective", duration=-1.0)
    with pytest.raises(ValueError, match="figure"):
        paper_figure_responses(3, analyses=an)


# --- hoverlta response ----------------------------------------------------------------------


def test_cli_response_json_and_plot(tmp_path) -> None:
    import json

    from typer.testing import CliRunner

    from hoverlta.cli.main import app

    out = tmp_path / "r.png"
    res = CliRunner().invoke(
        app,
        [
            "response",
            "quadrotor",
            "--input",
            "collective",
            "--duration",
            "200 s",
            "--dt",
            "1 s",
            "--plot",
            str(out),
            "-f",
            "json",
        ],
    )
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["t"][-1] == 200.0 and len(d["t"]) == 201
    assert -d["steady_value"]["w_DC"] / FT == pytest.approx(13.89, abs=0.01)
    assert out.stat().st_size > 10_000 and d["plot"] == [str(out)]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--input", "nope"], "unknown control"),
        (["--input", "geared_collective"], "cannot be formed"),
        (["--input", "collective", "--amplitude", "1"], "give the unit"),
        (["--input", "collective", "--duration", "3 ft"], "not a time"),
        (["--input", "collective", "--dt", "10 min", "--duration", "1 min"], "must not exceed"),
        (["--input", "collective", "--plot", "/nonexistent/dir/x.png"], "does not exist"),
    ],
)
def test_cli_response_errors_exit_2(args, message) -> None:
    from typer.testing import CliRunner

    from hoverlta.cli.main import app

    res = CliRunner().invoke(app, ["response", "birotor", *args])
    assert res.exit_code == 2
    assert message in res.output and "Traceback" not in res.output
