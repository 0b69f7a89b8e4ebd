"""``hoverlta simulate``: a scenario end to end, its outputs re-read, refusals, Monte Carlo.

Small scenarios (tens to hundreds of steps) keep this file to seconds. The
nonlinear run is checked against the linear model's step response (two
independent routes from the same mixing name to the motion), the written files
against each other and against the summary, and the Monte Carlo runs against
single runs of the same seeds.
"""

import json
import math

import numpy as np
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import pytest
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.responses import step_responses
from hoverlta.analysis.simulation import OUTPUTS, control_history, fly_plan, plan_scenario
from hoverlta.cli.main import app
from hoverlta.model.loader import load_vehicle
from hoverlta.model.scenario import ScenarioError, read_scenario_text
from hoverlta.report.atomic import MARKER

runner = CliRunner()

SMALL = """
[scenario]
name = "small"
duration = "4 s"
step = "0.1 s"
output_step = "0.2 s"

[[inputs]]
mixing = "lateral_cyclic"
amplitude = "2 deg"
start = "0.5 s"

[[gusts]]
start = "1 s"
duration = "2 s"
speed = "3 knot"
direction_from = "90 deg"

[[rotor_failures]]
rotor = "tail"
time = "3 s"
"""

TURBULENT = """
[scenario]
duration = "2 s"
step = "0.1 s"

[wind]
speed = "10 knot"
direction_from = "45 deg"

[turbulence]
level = "moderate"
altitude = "100 ft"
seed = 11
runs = 3
"""


@pytest.fixture(scope="module")
def trirotor():
    return load_vehicle("trirotor")


def _invoke(args):
    r = runner.invoke(app, args)
    text = " ".join(r.output.split())
    assert "Traceback" not in text and "internal error" not in text, text
    return r, text


def test_a_small_scenario_end_to_end(tmp_path):
    scenario = tmp_path / "small.toml"
    scenario.write_text(SMALL)
    out = tmp_path / "run"
    r, text = _invoke(["simulate", "trirotor", str(scenario), "--out", str(out), "--format",
                       "json"])  # fmt: skip
    assert r.exit_code == 0, text
    data = json.loads(r.stdout)
    files = {"history.parquet", "history.csv", "summary.json", "scenario.toml", "states.png",
             "controls.png", "track.png"}  # fmt: skip
    assert set(data["files"]) == files
    assert {p.name for p in out.iterdir()} == files | {MARKER}
    assert (out / "scenario.toml").read_text() == SMALL
    assert json.loads((out / MARKER).read_text())["kind"] == "simulation"
    # the summary file is what was printed (less the directory listing and the clock)
    summary = json.loads((out / "summary.json").read_text())
    for key in ("runs_summary", "trim", "wind", "rotor_failures", "rotor_limits"):
        assert summary[key] == data[key], key
    assert summary["rotor_failures"] == {"tail": 3.0}
    # Parquet and CSV hold the same table: 21 kept samples (every 0.2 s of 4 s)
    table = pq.read_table(out / "history.parquet")
    csv = pacsv.read_csv(out / "history.csv")
    assert table.num_rows == csv.num_rows == 21
    assert table.column_names == csv.column_names
    for name in ("time", "east", "roll", "tail_thrust", "wind_east"):
        np.testing.assert_allclose(table[name].to_numpy(), csv[name].to_numpy(), rtol=1e-15)
    t = table["time"].to_numpy()
    np.testing.assert_allclose(t, np.arange(21) * 0.2, atol=1e-12)
    # the failed tail rotor: thrust from 3 s on is zero, before it is not
    thrust = table["tail_thrust"].to_numpy()
    assert np.all(thrust[t >= 3.0 - 1e-9] == 0.0) and np.all(thrust[t < 3.0 - 1e-9] > 0.0)
    # the gust from the east blows west at its peak (2 s)
    wind = table["wind_east"].to_numpy()
    assert wind[np.isclose(t, 2.0)][0] == pytest.approx(-3 * 1852 / 3600, rel=1e-12)
    # peaks are taken at every step: at least the largest kept deviation, at most 0 apart
    run = summary["runs_summary"][0]
    for o in ("east", "roll", "p"):
        kept = table[o].to_numpy() - summary["trim"]["outputs"][o]
        assert abs(run["peak"][o]) >= np.abs(kept).max() - 1e-15
    # the final state is the history's last row
    for name in ("x", "q0", "v", "r"):
        assert run["final_state"][name] == pytest.approx(table[name].to_numpy()[-1], rel=1e-12)
    # the lateral cyclic (applied in the history) is trim + 2 deg from 0.5 s
    col = table["tail_lateral_cyclic"].to_numpy()
    trim = summary["trim"]["controls"]["tail_lateral_cyclic"]
    np.testing.assert_allclose(col[t >= 0.5], trim + math.radians(2.0), atol=1e-12)
    np.testing.assert_allclose(col[t < 0.5], trim, atol=1e-12)
    # a second run replaces the first (ours), the table form prints the peaks
    r, text = _invoke(["simulate", "trirotor", str(scenario), "--out", str(out), "--units", "us"])
    assert r.exit_code == 0, text
    assert "Peaks from trim" in text and "ft/s" in text and "wrote" in text


@pytest.mark.parametrize(
    ("body", "words"),
    [
        (SMALL.replace('mixing = "lateral_cyclic"', 'mixing = "sideways"'),
         ["inputs[0].mixing", "'sideways' is not a mixing", "lateral_cyclic",
          "differential_cyclic"]),
        (SMALL.replace('rotor = "tail"', 'rotor = "rear"'),
         ["rotor_failures[0].rotor", "front_left, front_right, tail"]),
        (SMALL.replace('amplitude = "2 deg"', 'amplitude = "2 m"'),
         ["inputs[0].amplitude", "not an angle"]),
        (SMALL.replace('mixing = "lateral_cyclic"', 'rotor = "nose"\ncontrol = "collective"'),
         ["inputs[0].rotor", "'nose' is not a rotor", "front_left, front_right, tail"]),
        (SMALL + "\n[turbulence]\nlevel = \"violent\"\naltitude = \"100 ft\"\n",
         ["turbulence.level", "'light', 'moderate' or 'severe'"]),
    ],
)
def test_bad_scenarios_exit_2_with_the_field(tmp_path, body, words):
    scenario = tmp_path / "bad.toml"
    scenario.write_text(body)
    r, text = _invoke(["simulate", "trirotor", str(scenario), "--out", str(tmp_path / "o")])
    assert r.exit_code == 2, text
    for w in words:
        assert w in text, (w, text)
    assert not (tmp_path / "o").exists()


def test_other_refusals(tmp_path):
    scenario = tmp_path / "small.toml"
    scenario.write_text(SMALL)
    r, text = _invoke(["simulate", "trirotor", str(scenario), "--seeds", "4"])
    assert r.exit_code == 2 and "--seeds" in text and "[turbulence]" in text
    big = tmp_path / "big.toml"  # 1000 runs x 30001 samples kept: refused, not swapped to disk
    big.write_text('[scenario]\nduration = "600 s"\nstep = "0.02 s"\n[turbulence]\n'
                   'level = "light"\naltitude = "100 ft"\nruns = 1000\n')
    r, text = _invoke(["simulate", "trirotor", str(big), "--out", str(tmp_path / "big")])
    assert r.exit_code == 2 and "scenario.output_step" in text and "GB" in text
    r, text = _invoke(["simulate", "trirotor", str(tmp_path / "none.toml")])
    assert r.exit_code == 2 and "no such scenario file" in text
    # the user's own directory is never replaced
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep me")
    r, text = _invoke(["simulate", "trirotor", str(scenario), "--out", str(mine)])
    assert r.exit_code == 2 and "not a hoverlta report" in text
    assert [p.name for p in mine.iterdir()] == ["notes.txt"]
    assert (mine / "notes.txt").read_text() == "keep me"


def test_small_steps_follow_the_linear_model(trirotor):
    """A 0.1-deg step with what the linear model lacks switched off: the nonlinear roll,
    yaw and rates match ``step_responses`` (coupled model) to 1e-3 of their peaks, for a
    mixing and for one rotor's control (the mapping of names to per-rotor inputs)."""
    a = analyze(trirotor)
    head = ('[scenario]\nduration = "30 s"\nstep = "0.1 s"\n[model]\ndrag = false\n'
            'thrust_limits = false\ncyclic_force = "trim_thrust"\n[[inputs]]\n'
            'amplitude = "0.1 deg"\n')  # fmt: skip
    for control, line in (("lateral_cyclic", 'mixing = "lateral_cyclic"'),
                          ("tail_lateral_cyclic", 'rotor = "tail"\ncontrol = "lateral_cyclic"')):
        result = fly_plan(plan_scenario(trirotor, read_scenario_text(head + line)))
        linear = step_responses(a, control, amplitude=math.radians(0.1), duration=30.0, dt=0.1,
                                model="coupled").responses[0]  # fmt: skip
        for o, lin in (("roll", "phi"), ("yaw", "psi"), ("p", "p"), ("r", "r")):
            nl = result.outputs[o][0] - result.trim_outputs[o]
            peak = np.abs(linear.outputs[lin]).max()
            assert peak > 0
            assert np.abs(nl - linear.outputs[lin]).max() < 1e-3 * peak, (control, o)
            # the result's own linear comparison is the same linear answer
            np.testing.assert_allclose(result.linear[o], linear.outputs[lin], atol=1e-12 * peak)
        comparison = result.linear_comparison()
        assert max(comparison["relative_difference"][o] for o in ("roll", "p", "r")) < 1e-3


def test_input_shapes(trirotor):
    a = analyze(trirotor)
    sc = read_scenario_text("""
[scenario]
duration = "10 s"
step = "0.5 s"
[[inputs]]
rotor = "tail"
control = "collective"
shape = "doublet"
amplitude = "1 deg"
start = "2 s"
duration = "4 s"
[[inputs]]
rotor = "front_left"
control = "longitudinal_cyclic"
amplitude = "2 deg"
start = "1 s"
duration = "3 s"
[[inputs]]
rotor = "front_right"
control = "lateral_cyclic"
shape = "table"
table = [["2 s", "1 deg"], ["6 s", "3 deg"]]
""")
    t = 0.5 * np.arange(21)
    names = tuple(a.input_names)
    u = np.degrees(control_history(a, sc.inputs, t, names))
    doublet = u[:, names.index("tail_collective")]
    np.testing.assert_allclose(doublet[(t >= 2) & (t < 4)], 1.0)
    np.testing.assert_allclose(doublet[(t >= 4) & (t < 6)], -1.0)
    assert np.all(doublet[(t < 2) | (t >= 6)] == 0.0) and doublet.sum() == pytest.approx(0.0)
    pulse = u[:, names.index("front_left_longitudinal_cyclic")]
    np.testing.assert_allclose(pulse, np.where((t >= 1) & (t < 4), 2.0, 0.0))
    table = u[:, names.index("front_right_lateral_cyclic")]
    np.testing.assert_allclose(table, np.interp(t, [2, 6], [1, 3]))  # held outside
    assert np.count_nonzero(np.abs(u).sum(axis=0)) == 3  # nothing else moves


def test_monte_carlo_shape_and_seeds(trirotor):
    sc = read_scenario_text(TURBULENT)
    batch = fly_plan(plan_scenario(trirotor, sc))
    assert batch.states.shape == (3, 21, len(batch.state_names))
    assert [s.seed for s in batch.summaries] == [11, 12, 13]
    assert [int(s) for s in batch.plan.seeds] == [11, 12, 13]
    mc = batch.monte_carlo()
    assert mc["runs"] == 3 and set(mc["peak_magnitude"]) == set(OUTPUTS)
    for o in OUTPUTS:
        peaks = [abs(s.peak[o]) for s in batch.summaries]
        assert mc["peak_magnitude"][o]["max"] == pytest.approx(max(peaks), rel=1e-12)
    # a run depends on its seed alone: seed 12 flown by itself, as the second of --seeds 2
    alone = read_scenario_text(TURBULENT.replace("seed = 11", "seed = 12"))
    single = fly_plan(plan_scenario(trirotor, alone, runs=1))
    np.testing.assert_allclose(single.wind[0], batch.wind[1], rtol=0, atol=0)
    np.testing.assert_allclose(single.states[0], batch.states[1], rtol=1e-9, atol=1e-12)
    again = fly_plan(plan_scenario(trirotor, sc, runs=2))
    np.testing.assert_allclose(again.states, batch.states[:2], rtol=1e-12, atol=1e-12)
    assert not np.allclose(batch.states[0], batch.states[2])
    assert batch.linear is None and batch.to_dict()["linear"] is None  # wind: no linear answer
    with pytest.raises(ScenarioError, match="--seeds"):
        plan_scenario(trirotor, read_scenario_text(SMALL), runs=3)


def test_settling_times():
    from hoverlta.analysis.simulation import _settling

    t = np.linspace(0.0, 100.0, 1001)
    decay = np.exp(-t / 10.0)
    ramp = t.copy()
    still = np.zeros_like(t)
    got = _settling(t, np.stack([decay, ramp, still]), 1e-6)
    # exp(-t/10) - exp(-10) within 5 % of its largest deviation (1 - exp(-10)) after 30 s
    expected = 10.0 * np.log(1.0 / (0.05 * (1 - np.exp(-10.0)) + np.exp(-10.0)))
    assert got[0] == pytest.approx(expected, abs=0.1)
    assert got[1] is None and got[2] == 0.0  # a ramp never settles; no motion: at once


def test_names_from_files_are_text(tmp_path, monkeypatch):
    """A hostile scenario name makes a safe directory in the current one, and is drawn and
    printed as it is (no markup, no mathtext, no path)."""
    monkeypatch.chdir(tmp_path)
    scenario = tmp_path / "s.toml"
    scenario.write_text(SMALL.replace('name = "small"', 'name = "../../[bold]$x^2$/run"')
                        .replace('duration = "4 s"', 'duration = "1 s"'))  # fmt: skip
    r, text = _invoke(["simulate", "trirotor", str(scenario)])
    assert r.exit_code == 0, text
    made = [p for p in tmp_path.iterdir() if p.is_dir()]
    assert len(made) == 1 and made[0].name.endswith("-simulation")
    assert "/" not in made[0].name and made[0].parent == tmp_path
    assert "../../[bold]$x^2$/run" in text
    assert json.loads((made[0] / "summary.json").read_text())["scenario"] == \
        "../../[bold]$x^2$/run"
