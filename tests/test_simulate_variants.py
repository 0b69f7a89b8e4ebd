"""Vehicle variants in one batch (issue 14's Monte Carlo over variants): the joined
nonlinear vehicles, the plan's per-variant trims and inputs, ``--variants SWEEP.toml``.

Each variant of a batch is checked against the same vehicle flown alone (two routes:
one batch of all, one plan per vehicle).
"""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from hoverlta.analysis.nonlinear import build_nonlinear
from hoverlta.analysis.simulation import fly_plan, plan_scenario
from hoverlta.cli.main import app
from hoverlta.core.nonlinear.batch import concatenate_vehicles
from hoverlta.core.nonlinear.simulate import simulate
from hoverlta.model.loader import load_vehicle
from hoverlta.model.parameters import apply_parameters
from hoverlta.model.scenario import read_scenario_text

runner = CliRunner()

SCENARIO = """
[scenario]
name = "variants"
duration = "6 s"
step = "0.1 s"
[[inputs]]
mixing = "lateral_cyclic"
amplitude = "3 deg"
start = "0.5 s"
[[gusts]]
start = "1 s"
duration = "4 s"
speed = "4 knot"
direction_from = "90 deg"
"""

SWEEP = """
[sweep]
name = "z"
base = "quadrotor"
[[parameters]]
name = "Z_B"
values = ["20 ft", "28 ft"]
[[parameters]]
name = "payload"
values = ["0 lbf", "8000 lbf"]
"""


def test_joined_vehicles_fly_as_each_alone():
    v = load_vehicle("quadrotor")
    a = build_nonlinear(v, rotor_nodes=8)
    b = build_nonlinear(apply_parameters(v, {"rotor.diameter": 8.0, "Z_B": 7.0}), rotor_nodes=8)
    joined = concatenate_vehicles([a.vehicle, b.vehicle.take([0, 0])])
    assert joined.size == 3 and joined.rotors.table.shape[0] == 2  # two blades, one table
    x0 = np.concatenate([a.x0, b.x0, b.x0])
    x0[:, 1] += 1.0
    nt = 30
    u = np.repeat(np.concatenate([a.u0, b.u0, b.u0])[:, None], nt, axis=1)
    u[:, 10:, 2] += 0.05
    wind = np.zeros((3, nt, 3))
    wind[:, :, 1] = 2.0
    h = simulate(joined, x0, u, wind, 0.1)
    alone_a = simulate(a.vehicle, x0[:1], u[:1], wind[:1], 0.1)
    alone_b = simulate(b.vehicle, x0[1:2], u[1:2], wind[1:2], 0.1)
    assert np.array_equal(h.state[0], alone_a.state[0])
    assert np.array_equal(h.state[1], alone_b.state[0])
    assert np.array_equal(h.state[2], alone_b.state[0])
    assert np.abs(alone_a.state[0] - alone_b.state[0]).max() > 1e-3  # they differ
    tri = build_nonlinear(load_vehicle("trirotor"), rotor_nodes=8)
    with pytest.raises(ValueError, match="rotor_names"):
        concatenate_vehicles([a.vehicle, tri.vehicle])


def test_each_variant_of_a_batch_is_the_vehicle_flown_alone():
    sc = read_scenario_text(SCENARIO)
    base = load_vehicle("quadrotor")
    labels = [{"Z_B": 6.0}, {"Z_B": 8.5, "payload": 2000.0}]
    variants = [(lab, apply_parameters(base, lab), base) for lab in labels]
    plan = plan_scenario(base, sc, variants=variants, calibration_vehicle=base)
    assert plan.runs == 2 and list(plan.run_variant) == [0, 1]
    result = fly_plan(plan)
    for i, lab in enumerate(labels):
        alone = fly_plan(plan_scenario(variants[i][1], sc, calibration_vehicle=base))
        assert np.allclose(result.states[i], alone.states[0], rtol=0, atol=1e-12), i
        s, a = result.summaries[i], alone.summaries[0]
        assert s.variant == i and s.parameters == lab
        for o in ("east", "roll", "yaw"):
            assert s.peak[o] == pytest.approx(a.peak[o], rel=1e-12, abs=1e-15)
    rows = result.variants_summary()
    assert [r["parameters"] for r in rows] == labels
    assert rows[0]["peak_magnitude"]["east"] != rows[1]["peak_magnitude"]["east"]
    cols = result.history_columns()
    assert set(np.unique(cols["variant"])) == {0, 1}


def test_simulate_variants_command(tmp_path):
    (tmp_path / "s.toml").write_text(SCENARIO.replace('"6 s"', '"2 s"')
                                     + "[turbulence]\nlevel = \"light\"\naltitude = \"100 ft\"\n"
                                     "runs = 2\n")  # fmt: skip
    (tmp_path / "v.toml").write_text(SWEEP)
    out = tmp_path / "out"
    r = runner.invoke(app, ["simulate", "quadrotor", str(tmp_path / "s.toml"), "--variants",
                            str(tmp_path / "v.toml"), "--out", str(out)])  # fmt: skip
    assert r.exit_code == 0, r.output
    assert "4 vehicle variants x 2 seeds" in r.output and "per variant" in r.output
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["variants"]) == 4 and len(summary["runs_summary"]) == 8
    first = summary["variants"][0]
    assert first["parameters"] == pytest.approx({"Z_B": 20 * 0.3048, "payload": 0.0})
    assert first["runs"] == [0, 1]
    assert [s["seed"] for s in summary["runs_summary"][:4]] == [0, 1, 0, 1]  # seeds per variant
    # a sweep over base vehicles is refused, and a [variants] file that is not there
    (tmp_path / "bad.toml").write_text('[sweep]\nname = "b"\n[[parameters]]\nname = "vehicle"\n'
                                       'values = ["quadrotor", "trirotor"]\n')  # fmt: skip
    r = runner.invoke(app, ["simulate", "quadrotor", str(tmp_path / "s.toml"), "--variants",
                            str(tmp_path / "bad.toml"), "--out", str(tmp_path / "o2")])  # fmt: skip
    assert r.exit_code == 2 and "simulate one vehicle at a time" in r.output
    (tmp_path / "s2.toml").write_text(SCENARIO + '[variants]\nsweep = "nowhere.toml"\n')
    r = runner.invoke(app, ["simulate", "quadrotor", str(tmp_path / "s2.toml"), "--out",
                            str(tmp_path / "o3")])  # fmt: skip
    assert r.exit_code == 2 and "variants.sweep" in r.output


def test_each_variant_flies_its_own_controller():
    """With [controller], every variant gets its own design; its closed loop in the batch
    is the closed loop of that vehicle flown alone."""
    sc = read_scenario_text(SCENARIO.replace('"6 s"', '"4 s"').replace('"0.1 s"', '"0.05 s"')
                            + '[controller]\ndesign = "default"\n')  # fmt: skip
    base = load_vehicle("quadrotor")
    labels = [{"Z_B": 6.0}, {"Z_B": 8.5}]
    variants = [(lab, apply_parameters(base, lab), base) for lab in labels]
    plan = plan_scenario(base, sc, variants=variants, calibration_vehicle=base)
    assert len(plan.designs) == 2
    assert not np.allclose(plan.designs[0].K, plan.designs[1].K)
    result = fly_plan(plan)
    assert len(result.controller["designs"]) == 2
    for i in range(2):
        alone = fly_plan(plan_scenario(variants[i][1], sc, calibration_vehicle=base))
        assert np.allclose(result.controls[i], alone.controls[0], rtol=0, atol=1e-12), i
        assert np.allclose(result.states[i], alone.states[0], rtol=0, atol=1e-12), i
