"""Sweep definition files: values in SI, variant indexing, and a corpus of malformed files.

A malformed file is refused before any computation with the field path and the
reason; the CLI exits with code 2 and prints no traceback (as for vehicle files).
"""

import math

import numpy as np
import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.model.loader import bundled_text, load_vehicle
from hoverlta.sweeps.parse import SweepError, load_sweep, read_sweep_text
from hoverlta.sweeps.variants import parameter_values, variant_values, variant_vehicle

FT, LBF, DEG = 0.3048, 4.4482216152605, math.pi / 180

GOOD = """
[sweep]
name = "good"
base = "quadrotor"
seed = 5
samples = 4

[[parameters]]
name = "payload"
start = "0 lbf"
stop = "1000 lbf"
step = "250 lbf"

[[parameters]]
name = "Z_B"
values = ["20 ft", "24 ft"]

[[parameters]]
name = "rotor.front_left.installed_power"
start = "500 hp"
stop = "800 hp"
num = 3
spacing = "log"

[[parameters]]
name = "rotor.twist"
distribution = "normal"
mean = "6.5 deg"
std = "0.5 deg"
low = "5 deg"
"""


def test_valid_file_values_in_si_and_variant_order():
    spec = read_sweep_text(GOOD, "good.toml")
    assert spec.grid_shape == (5, 2, 3)
    assert spec.size == 5 * 2 * 3 * 4
    pay = spec.parameters[0].values
    np.testing.assert_allclose(pay, np.arange(5) * 250 * LBF / 9.80665, rtol=1e-12)
    np.testing.assert_allclose(spec.parameters[1].values, [20 * FT, 24 * FT], rtol=1e-12)
    p = spec.parameters[2].values
    np.testing.assert_allclose(p[1] ** 2, p[0] * p[2], rtol=1e-12)  # logarithmic
    # the first parameter varies slowest, samples fastest
    v = parameter_values(spec, 0, spec.size)
    assert np.all(v["payload"][: 2 * 3 * 4] == 0.0)
    assert np.allclose(v["Z_B"][:12], 20 * FT) and np.allclose(v["Z_B"][12:24], 24 * FT)
    assert v["rotor.twist"].min() >= 5 * DEG  # truncated normal
    assert abs(np.mean(v["rotor.twist"]) - 6.6 * DEG) < 0.2 * DEG
    # one variant's vehicle carries exactly its values
    i = 77
    vals = variant_values(spec, i)
    veh = variant_vehicle(spec, i)
    assert veh.payload_mass == pytest.approx(vals["payload"])
    assert veh.Z_B == pytest.approx(vals["Z_B"])
    assert veh.rotors[0].installed_power == pytest.approx(vals["rotor.front_left.installed_power"])
    assert veh.rotors[1].installed_power == load_vehicle("quadrotor").rotors[1].installed_power
    assert all(r.twist == pytest.approx(vals["rotor.twist"]) for r in veh.rotors)


def test_random_draws_are_reproducible_and_independent_of_the_range():
    spec = read_sweep_text(GOOD, "good.toml")
    whole = parameter_values(spec, 0, spec.size)["rotor.twist"]
    part = parameter_values(spec, 37, 101)["rotor.twist"]
    np.testing.assert_array_equal(part, whole[37:101])
    other = read_sweep_text(GOOD.replace("seed = 5", "seed = 6"), "x.toml")
    assert not np.allclose(parameter_values(other, 0, 20)["rotor.twist"], whole[:20])


def test_relative_vehicle_path_and_bundled_example(tmp_path):
    (tmp_path / "v.toml").write_text(bundled_text("birotor"))
    (tmp_path / "s.toml").write_text(GOOD.replace('base = "quadrotor"', 'base = "v.toml"')
                                     .replace("front_left", "left"))  # fmt: skip
    spec = load_sweep(tmp_path / "s.toml")
    assert spec.bases[0].name == "birotor"


def _with(text: str, old: str, new: str) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


CORPUS = [
    ("unknown-parameter", lambda t: _with(t, 'name = "Z_B"', 'name = "Z_CB"'),
     "parameters[1].name", "unknown parameter"),
    ("rotor-x-for-all", lambda t: _with(t, 'name = "Z_B"', 'name = "rotor.x"'),
     "parameters[1].name", "rotor.x_shift"),
    ("unknown-rotor", lambda t: _with(t, "front_left", "middle"),
     "parameters[2].name", "no rotor 'middle'"),
    ("wrong-dimension", lambda t: _with(t, 'start = "0 lbf"', 'start = "0 m"'),
     "parameters[0].start", "neither a mass nor a weight"),
    ("missing-unit", lambda t: _with(t, '"20 ft"', "20"), "parameters[1].values[0]",
     "missing unit"),
    ("negative-payload", lambda t: _with(t, 'start = "0 lbf"', 'start = "-10 lbf"'),
     "parameters[0].start", "must not be negative"),
    ("num-and-step", lambda t: _with(t, 'step = "250 lbf"', 'step = "250 lbf"\nnum = 3'),
     "parameters[0]", "exactly one of 'num' or 'step'"),
    ("log-with-zero", lambda t: _with(t, 'start = "500 hp"', 'start = "0 hp"'),
     "parameters[2].spacing", "start and stop > 0"),
    ("grid-and-list", lambda t: _with(t, 'values = ["20 ft", "24 ft"]',
                                      'values = ["20 ft"]\nstart = "1 ft"'),
     "parameters[1]", "give one of"),
    ("no-samples", lambda t: _with(t, "samples = 4\n", ""), "sweep.samples", "random"),
    ("normal-without-std", lambda t: _with(t, 'std = "0.5 deg"\n', ""),
     "parameters[3].std", "missing field"),
    ("uniform-with-mean", lambda t: _with(t, 'distribution = "normal"', 'distribution = "uniform"'),
     "parameters[3].mean", "not an argument"),
    ("zero-std", lambda t: _with(t, 'std = "0.5 deg"', 'std = "0 deg"'), "parameters[3].std",
     "greater than zero"),
    ("unknown-field", lambda t: _with(t, "seed = 5", "seed = 5\nsed = 3"), "sweep.sed",
     "unknown field"),
    ("missing-base", lambda t: _with(t, 'base = "quadrotor"\n', ""), "sweep.base",
     "missing field"),
    ("bad-base", lambda t: _with(t, 'base = "quadrotor"', 'base = "pentarotor.toml"'),
     "sweep.base", "no such file"),
    ("duplicate", lambda t: _with(t, 'name = "Z_B"', 'name = "payload"'), "parameters[1].name",
     "given twice"),
    ("bad-distribution", lambda t: _with(t, '"normal"', '"gaussian"'),
     "parameters[3].distribution", "must be"),
    ("vehicle-grid", lambda t: _with(t, 'base = "quadrotor"\n', "")
     .replace('name = "payload"', 'name = "vehicle"'), "parameters[0]", "list of vehicles"),
]  # fmt: skip


@pytest.mark.parametrize("case,mutate,path,words", CORPUS, ids=[c[0] for c in CORPUS])
def test_malformed_sweep_refused_with_field_path(case, mutate, path, words, tmp_path):
    text = mutate(GOOD)
    with pytest.raises(SweepError) as exc:
        read_sweep_text(text, "bad.toml")
    problems = {p.path: p.reason for p in exc.value.problems}
    assert path in problems, (case, problems)
    assert words in problems[path], (case, problems[path])
    f = tmp_path / "bad.toml"
    f.write_text(text)
    result = CliRunner().invoke(app, ["sweep", str(f), "--out", str(tmp_path / "r.parquet")])
    assert result.exit_code == 2, result.output
    assert path in result.output and "Traceback" not in result.output
    assert not (tmp_path / "r.parquet").exists()


@pytest.mark.parametrize("content", ["", "[sweep\nname=1"], ids=["empty", "syntax"])
def test_empty_or_broken_toml(content, tmp_path):
    f = tmp_path / "s.toml"
    f.write_text(content)
    result = CliRunner().invoke(app, ["sweep", str(f), "--out", str(tmp_path / "r.parquet")])
    assert result.exit_code == 2
    assert ("empty" in result.output) or ("TOML syntax error" in result.output)


def test_missing_file_and_bad_output(tmp_path):
    r = CliRunner().invoke(app, ["sweep", str(tmp_path / "none.toml"), "--out", "x.parquet"])
    assert r.exit_code == 2 and "no such file" in r.output
    f = tmp_path / "s.toml"
    f.write_text(GOOD)
    r = CliRunner().invoke(app, ["sweep", str(f), "--out", str(tmp_path / "r.xlsx")])
    assert r.exit_code == 2 and "--out" in r.output and ".parquet or .csv" in r.output
