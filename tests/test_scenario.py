"""Scenario files (hoverlta.model.scenario): units, defaults, and refusals with field paths."""

import math

import pytest

from hoverlta.core.constants import KNOT
from hoverlta.model.scenario import ScenarioError, load_scenario, read_scenario_text

BASE = """
[scenario]
duration = "60 s"
step = "0.05 s"
"""


def _problems(text: str) -> dict[str, str]:
    with pytest.raises(ScenarioError) as info:
        read_scenario_text(text, "s.toml")
    return {p.path: p.reason for p in info.value.problems}


def test_a_full_scenario_reads_in_si():
    s = read_scenario_text(BASE + """
output_step = "0.5 s"
[initial]
position = ["0 m", "10 ft", "0 m"]
attitude = ["1 deg", "0 deg", "0 deg"]
angular_velocity = ["0 deg/s", "0.5 deg/s", "0 rad/s"]
[[inputs]]
mixing = "lateral_cyclic"
amplitude = "10 deg"
start = "2 s"
[[inputs]]
rotor = "tail"
control = "collective"
shape = "table"
table = [["0 s", "0 deg"], ["0.5 min", "1 deg"]]
[wind]
speed = "6.5 knot"
direction_from = "90 deg"
[[gusts]]
start = "5 s"
length = "200 ft"
speed = "10 ft/s"
[turbulence]
level = "moderate"
altitude = "150 ft"
seed = 7
runs = 20
[[rotor_failures]]
rotor = "tail"
time = "30 s"
[payload]
offset = ["1 m", "0 m", "0 m"]
[slung_load]
cable_length = "100 ft"
mass = "5000 lbf"
""")
    assert s.scenario.output_step == 0.5
    assert s.initial.position[1] == pytest.approx(3.048)
    assert s.initial.angular_velocity[1] == pytest.approx(math.radians(0.5))
    assert s.inputs[0].amplitude == pytest.approx(math.radians(10))
    assert s.inputs[1].table[1] == pytest.approx((30.0, math.radians(1)))
    assert s.wind.speed == pytest.approx(6.5 * KNOT)
    assert s.gusts[0].length == pytest.approx(60.96)
    assert (s.turbulence.seed, s.turbulence.runs) == (7, 20)
    assert s.slung_load.mass == pytest.approx(5000 * 0.45359237)  # a weight read as a mass
    assert s.slung_load.cable_length == pytest.approx(30.48)


def test_defaults():
    s = read_scenario_text(BASE)
    assert s.inputs == [] and s.gusts == [] and s.wind is None and s.turbulence is None
    assert s.initial.attitude == (0.0, 0.0, 0.0)


@pytest.mark.parametrize(
    ("extra", "path", "words"),
    [
        ('[[inputs]]\nmixing = "collective"\namplitude = "1 ft"\n', "inputs[0].amplitude",
         "not an angle"),
        ('[[inputs]]\nmixing = "collective"\namplitude = 1\n', "inputs[0].amplitude",
         "missing unit"),
        ('[[inputs]]\nmixing = "collective"\n', "inputs[0]", "needs an 'amplitude'"),
        ('[[inputs]]\nmixing = "a"\nrotor = "b"\namplitude = "1 deg"\n', "inputs[0]",
         "either 'mixing' or 'rotor'"),
        ('[[inputs]]\nrotor = "b"\namplitude = "1 deg"\n', "inputs[0]", "needs 'control'"),
        ('[[inputs]]\nrotor = "b"\ncontrol = "yaw"\namplitude = "1 deg"\n', "inputs[0].control",
         "collective"),
        ('[[inputs]]\nmixing = "c"\nshape = "doublet"\namplitude = "1 deg"\n', "inputs[0]",
         "needs a 'duration'"),
        ('[[inputs]]\nmixing = "c"\nshape = "table"\ntable = [["2 s", "0 deg"], ["1 s", '
         '"1 deg"]]\n', "inputs[0]", "increase strictly"),
        ('[[inputs]]\nmixing = "c"\namplitude = "100 deg"\n', "inputs[0].amplitude",
         "within 90 deg"),
        ('[[inputs]]\nmixing = "c"\namplitude = "1 deg"\nstart = "2 min"\n', "",
         "after the scenario ends"),
        ('[wind]\nspeed = "-3 m/s"\n', "wind.speed", "must not be negative"),
        ('[wind]\nspeed = "3 m/s"\ndirection = "9 deg"\n', "wind.direction", "unknown field"),
        ('[[gusts]]\nstart = "1 s"\nspeed = "1 m/s"\n', "gusts[0]", "'duration' or 'length'"),
        ('[[gusts]]\nstart = "1 s"\nduration = "3 s"\n', "gusts[0]", "needs a 'speed'"),
        ('[turbulence]\nlevel = "strong"\naltitude = "50 ft"\n', "turbulence.level", "severe"),
        ('[turbulence]\nlevel = "light"\naltitude = "2000 ft"\n', "turbulence.altitude",
         "1000 ft"),
        ('[turbulence]\nlevel = "light"\n', "turbulence.altitude", "missing field"),
        ('[turbulence]\nlevel = "light"\naltitude = "50 ft"\nruns = 2.5\n', "turbulence.runs",
         "whole number"),
        ('[turbulence]\naltitude = "50 ft"\n', "turbulence", "exactly one of 'level'"),
        ('[[rotor_failures]]\nrotor = "tail"\ntime = "-1 s"\n', "rotor_failures[0].time",
         "negative"),
        ('[slung_load]\ncable_length = "0 m"\nmass = "1 kg"\n', "slung_load.cable_length",
         "greater than zero"),
        ('[initial]\nposition = ["1 m", "2 m"]\n', "initial.position[2]", "missing field"),
        ('[initial]\nattitude = ["1 m", "0 deg", "0 deg"]\n', "initial.attitude[0]",
         "not an angle"),
    ],
)
def test_refusals_name_the_field(extra, path, words):
    problems = _problems(BASE + extra)
    assert path in problems, problems
    assert words in problems[path]


def test_scenario_section_rules():
    p = _problems('[scenario]\nduration = "1 s"\nstep = "2 s"\n')
    assert "must not exceed the duration" in p["scenario"]
    p = _problems('[scenario]\nduration = "1 s"\nstep = "0.3 s"\n')
    assert "whole number of steps" in p["scenario"]
    p = _problems('[scenario]\nduration = "1e6 s"\nstep = "0.01 s"\n')
    assert "time steps" in p["scenario"]
    p = _problems('[scenario]\nduration = "10 s"\nstep = "0.1 s"\noutput_step = "0.15 s"\n')
    assert "output_step" in p["scenario"]
    p = _problems('[scenario]\nduration = "10 m"\nstep = "0.1"\n')
    assert "not a time" in p["scenario.duration"] and "missing unit" in p["scenario.step"]
    assert "missing field" in _problems("[initial]\n")["scenario"]


def test_files(tmp_path):
    assert "empty" in str(pytest.raises(ScenarioError, read_scenario_text, "  ").value)
    assert "TOML syntax" in str(pytest.raises(ScenarioError, read_scenario_text, "[a").value)
    deep = BASE + "x = " + "[" * 40 + "]" * 40 + "\n"
    assert "nested" in str(pytest.raises(ScenarioError, read_scenario_text, deep).value)
    with pytest.raises(ScenarioError, match="no such scenario file"):
        load_scenario(tmp_path / "missing.toml")
    with pytest.raises(ScenarioError, match="directory"):
        load_scenario(tmp_path)
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b"\xff\xfe")
    with pytest.raises(ScenarioError, match="UTF-8"):
        load_scenario(bad)
    good = tmp_path / "good.toml"
    good.write_text(BASE)
    assert load_scenario(good).scenario.duration == 60.0


def test_the_examples_read_and_resolve():
    """Every example scenario is valid, and its names resolve for the vehicle it is for."""
    from pathlib import Path

    from hoverlta.analysis.simulation import plan_scenario
    from hoverlta.model.loader import load_vehicle

    folder = Path(__file__).parent.parent / "examples" / "scenarios"
    files = sorted(folder.glob("*.toml"))
    assert len(files) >= 5
    for f in files:
        vehicle = "trirotor" if "hoverlta simulate trirotor" in f.read_text() else "quadrotor"
        plan = plan_scenario(load_vehicle(vehicle), load_scenario(f), source=str(f))
        assert plan.steps > 0 and plan.runs >= 1, f.name
