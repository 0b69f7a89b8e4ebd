"""Vehicle files written by hoverlta read back to the same vehicle, exactly."""

import dataclasses
import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.cli.main import app
from hoverlta.model.loader import bundled_text, load_vehicle, read_vehicle_text
from hoverlta.model.writer import vehicle_to_toml
from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.variants import variant_vehicle

ROOT = Path(__file__).resolve().parents[1]
FINS_PROFILE = (
    re.sub(r'^shape = "spheroid".*$',
           'shape = "custom"\nprofile = [[0, 0], [0.2, 0.85], [0.4, 1.0], [1, 0]]',
           bundled_text("quadrotor"), flags=re.M)
    .replace('added_inertia_axes = ["roll"]', 'added_inertia_axes = ["roll", "yaw"]')
    + '\n[[mixings]]\nname = "yaw"\nlongitudinal_cyclic = { front_left = 1.0, rear_left = 1.0, '
    'front_right = -1.0, rear_right = -1.0 }\n'
)  # fmt: skip
TABULATED = re.sub(
    r'^twist = "6\.5 deg".*$', 'twist_table = [[0.0, "8 deg"], [0.5, "2 deg"], [1.0, "-3 deg"]]',
    bundled_text("trirotor").replace('twist_law = "hyperbolic"', 'twist_law = "tabulated"'),
    flags=re.M,
)  # fmt: skip


@pytest.mark.parametrize(
    "vehicle",
    [
        load_vehicle("birotor"),
        load_vehicle("trirotor", "2000 kg"),
        load_vehicle("quadrotor"),
        load_vehicle(str(ROOT / "examples" / "metric-quadrotor.toml")),
        read_vehicle_text(FINS_PROFILE, "fp.toml"),
        read_vehicle_text(TABULATED, "tab.toml"),
    ],
    ids=["birotor", "trirotor-payload", "quadrotor", "metric", "profile-mixings", "tabulated"],
)
def test_round_trip_is_exact(vehicle):
    text = vehicle_to_toml(vehicle, "a comment\nover two lines")
    assert text.startswith("# a comment\n# over two lines\n")
    assert read_vehicle_text(text, "rt.toml") == vehicle


def test_sweep_variants_round_trip_and_analyze_alike(tmp_path):
    spec = read_sweep_text(
        '[sweep]\nname = "w"\nseed = 3\nsamples = 2\n\n[[parameters]]\nname = "vehicle"\n'
        'values = ["birotor", "quadrotor"]\n\n[[parameters]]\nname = "Z_B"\n'
        'distribution = "normal"\nmean = "24 ft"\nstd = "2 ft"\n\n[[parameters]]\n'
        'name = "rotor.x_shift"\nvalues = ["-3 ft", "4 ft"]\n', "w.toml")  # fmt: skip
    for i in range(spec.size):
        v = variant_vehicle(spec, i)
        assert read_vehicle_text(vehicle_to_toml(v), "v.toml") == v
    out = tmp_path / "v214.toml"  # trirotor, 2500 lbf (1134 kg), x_shift 0
    r = CliRunner().invoke(app, ["sweep", str(ROOT / "examples" / "sweeps" / "rotor-count.toml"),
                                 "--variant", "214", "--vehicle-file", str(out)])  # fmt: skip
    assert r.exit_code == 0, r.output
    assert out.read_text().startswith("# Variant 214 of the sweep")
    mine = json.loads(CliRunner().invoke(app, ["analyze", str(out), "-f", "json"]).stdout)
    from hoverlta.sweeps.parse import load_sweep

    ref = analyze(variant_vehicle(load_sweep(ROOT / "examples" / "sweeps" / "rotor-count.toml"),
                                  214)).to_dict()  # fmt: skip
    assert mine["derivatives"] == ref["derivatives"]


def test_what_a_file_cannot_hold_is_refused():
    v = load_vehicle("birotor")
    with pytest.raises(ValueError, match="non-finite"):
        vehicle_to_toml(v.with_options(Z_B=float("nan")))
    tail = dataclasses.replace(v.tail, added_inertia=(1.0, 2.0, None))
    with pytest.raises(ValueError, match="differs between axes"):
        vehicle_to_toml(v.with_options(tail=tail))


def test_vehicle_file_option_needs_a_variant_and_a_toml_name(tmp_path):
    spec = str(ROOT / "examples" / "sweeps" / "rotor-count.toml")
    cases = [(["--vehicle-file", "x.toml"], "needs --variant"),
             (["--variant", "0", "--vehicle-file", "x.json"], "must end in .toml")]  # fmt: skip
    for args, words in cases:
        r = CliRunner().invoke(app, ["sweep", spec, *args])
        assert r.exit_code == 2, r.output
        assert words in r.output
