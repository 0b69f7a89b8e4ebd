"""``hoverlta control``: the JSON contract and the refusals (exit 2 with the field path)."""

import json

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


def test_zero_thrust_payload_is_refused_with_the_reason():
    done = runner.invoke(app, ["control", "quadrotor", "--payload", "0 lbf"])
    assert done.exit_code == 2
    assert "no thrust" in done.output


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
