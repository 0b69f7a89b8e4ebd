"""``hoverlta control``: the JSON contract and the refusals (exit 2 with the field path)."""

import json

import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app

runner = CliRunner()


def test_json_has_the_contract_keys():
    done = runner.invoke(app, ["control", "birotor", "--format", "json"])
    assert done.exit_code == 0, done.output
    data = json.loads(done.stdout)
    for key in ("A", "B", "K", "closed_loop_poles", "margins", "gust_hold", "turbulence"):
        assert key in data
    assert data["turbulence"] is None and "turbulence" in data["undefined"]
    assert len(data["K"]) == len(data["inputs"]) and len(data["K"][0]) == len(data["states"])
    assert {row["inputs"] for row in data["comparison"]} == {
        "dc_mixings", "cg_mixings", "table2_mixings", "rotors"}  # fmt: skip
    assert set(data["gust_hold"]) == {"x", "y", "z"}


def test_bad_spec_names_the_field(tmp_path):
    spec = tmp_path / "c.toml"
    spec.write_text('[limits]\ncyclic = "10 m"\n[design]\ninputs = "all"\n')
    done = runner.invoke(app, ["control", "quadrotor", "--spec", str(spec)])
    assert done.exit_code == 2
    assert "limits.cyclic" in done.output and "design.inputs" in done.output


def test_zero_thrust_leaves_the_horizontal_states_out_and_says_why():
    """At 0 lbf the rotors carry no thrust: the design holds height, heading and attitude,
    leaves the horizontal states out (text and JSON); a layout whose inputs cannot reach
    a state other than those is still refused, naming it."""
    done = runner.invoke(app, ["control", "quadrotor", "--payload", "0 lbf"])
    assert done.exit_code == 0, done.output
    assert "not controlled" in done.output and "no thrust" in done.output
    data = json.loads(runner.invoke(app, ["control", "quadrotor", "--payload", "0 lbf",
                                          "--format", "json"]).stdout)  # fmt: skip
    left = {e["state"] for e in data["uncontrollable"]}
    assert left == {"u_DC", "v_DC", "x", "y", "int_x", "int_y"}
    assert all("no thrust" in e["reason"] for e in data["uncontrollable"])
    assert data["gust_hold"]["y"]["speed"] == 0.0 and data["gust_check"]["held"] is False
    # the Table 2 mixings of the quadrotor at zero thrust cannot reach the yaw rate either
    done = runner.invoke(app, ["control", "quadrotor", "--payload", "0 lbf",
                               "--inputs", "table2_mixings"])  # fmt: skip
    assert done.exit_code == 2
    named = done.output.split("stabilise")[1].split("(")[0]
    assert "r" in [n.strip() for n in named.split(",")]


def test_turbulence_monte_carlo_in_the_json(tmp_path):
    spec = tmp_path / "t.toml"
    spec.write_text('[turbulence]\nseeds = 2\nduration = "4 s"\nstep = "0.1 s"\n'
                    'wind_speed_20ft = "30 knot"\n')  # fmt: skip
    args = ["control", "trirotor", "--spec", str(spec), "--turbulence", "--format", "json"]
    first = json.loads(runner.invoke(app, args).stdout)["turbulence"]
    again = json.loads(runner.invoke(app, args).stdout)["turbulence"]
    assert first == again  # seeded: the same runs
    assert first["case"]["seeds"] == 2 and first["case"]["step"] == 0.1
    for s in ("x", "y", "h", "phi", "theta", "psi"):
        e = first["states"][s]
        assert 0.0 < e["rms"] <= e["peak"]
    assert 0.0 <= first["saturated_fraction"] <= 1.0


def test_simulate_flies_the_zero_thrust_design(tmp_path):
    """`hoverlta simulate` with the partial design at 0 lbf: the nonlinear vehicle is
    carried with the 6.5-knot discrete gust (40 s) by about V T / 2 = 66.9 m and says
    which states it does not control (measured: 67.03 m)."""
    from pathlib import Path

    scenario = Path(__file__).parents[1] / "examples/scenarios/station-keeping-discrete-gust.toml"
    out = tmp_path / "run"
    done = runner.invoke(app, ["simulate", "trirotor", str(scenario), "--payload", "0 lbf",
                               "-o", str(out)])  # fmt: skip
    assert done.exit_code == 0, done.output
    assert "not controlled: u_DC, v_DC, x, y, int_x, int_y" in done.output
    summary = json.loads((out / "summary.json").read_text())
    drift = summary["runs_summary"][0]["final"]["east"]
    assert drift == pytest.approx(-6.5 * 1852.0 / 3600.0 * 40.0 / 2.0, rel=0.01)
    assert {e["state"] for e in summary["controller"]["uncontrollable"]} == {
        "u_DC", "v_DC", "x", "y", "int_x", "int_y"}  # fmt: skip
