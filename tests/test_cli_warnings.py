"""One static-stability warning, decided in the analysis layer, shown by every command.

A vehicle whose CB is below the CG (``Z_B < 0``) has negative pitch and roll springs
about the DC: ``mass``, ``analyze`` and the other commands that analyse it say so on
stderr (also with ``--format json``, whose stdout stays one JSON document), and the
JSON of ``analyze`` and ``mass`` carries the same warnings.
"""

from __future__ import annotations

import json
import re

import pytest
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.mass import analyze_mass
from hoverlta.cli.main import app
from hoverlta.model.loader import bundled_text, load_vehicle
from hoverlta.report.vehicle_sections import summary

runner = CliRunner()
PITCH = "statically unstable in pitch"
ROLL = "statically unstable in roll"


@pytest.fixture(scope="module")
def unstable(tmp_path_factory) -> str:
    """The trirotor with its CB 5 ft below the CG."""
    text, n = re.subn(r'(?m)^Z_B = "[^"]*"', 'Z_B = "-5 ft"', bundled_text("trirotor"))
    assert n == 1
    path = tmp_path_factory.mktemp("unstable") / "unstable.toml"
    path.write_text(text)
    return str(path)


def _args(command: str, tmp_dir) -> list[str]:
    """The command's arguments after the vehicle."""
    return {
        "mass": [],
        "analyze": [],
        "rotor": [],
        "steady": [],
        "mix": ["--want", "yaw"],
        "response": ["--input", "collective", "--duration", "20 s"],
        "draw": ["--out", str(tmp_dir / "views.png")],
    }[command]


@pytest.mark.parametrize("fmt", ["table", "json"])
@pytest.mark.parametrize("command", ["mass", "analyze", "rotor", "steady", "mix", "response",
                                     "draw"])  # fmt: skip
def test_every_command_warns_once_about_an_unstable_vehicle(unstable, tmp_path, command, fmt):
    r = runner.invoke(app, [command, unstable, *_args(command, tmp_path), "--format", fmt],
                      env={"COLUMNS": "200"})  # fmt: skip
    assert r.exit_code == 0, r.output
    assert r.stderr.count(PITCH) == 1 and r.stderr.count(ROLL) == 1, r.stderr
    if fmt == "json":  # stdout is still one JSON document (which may carry them too)
        data = json.loads(r.stdout)
        if command in ("mass", "analyze"):
            assert [w.split(":")[0] for w in data["warnings"]] == [PITCH, ROLL]
    else:
        assert PITCH not in r.stdout


@pytest.mark.parametrize("command", ["mass", "analyze", "rotor", "steady"])
def test_a_stable_vehicle_gets_no_warning(command):
    r = runner.invoke(app, [command, "trirotor"], env={"COLUMNS": "200"})
    assert r.exit_code == 0, r.output
    assert "warning" not in r.stderr


def test_json_and_report_carry_the_same_warnings(unstable):
    v = load_vehicle(unstable)
    a, m = analyze(v), analyze_mass(v)
    assert a.warnings() == m.warnings() and len(a.warnings()) == 2
    assert PITCH in a.warnings()[0] and ROLL in a.warnings()[1]
    out = {}
    for command in ("analyze", "mass"):
        r = runner.invoke(app, [command, unstable, "--format", "json"])
        out[command] = json.loads(r.stdout)["warnings"]
    assert out["analyze"] == out["mass"] == a.warnings()
    html = summary(a, m, "us", unstable)
    assert all(w in html for w in a.warnings())
    stable = load_vehicle("trirotor")
    assert analyze(stable).warnings() == [] == analyze_mass(stable).warnings()


def test_report_prints_the_warnings_and_its_page_and_json_carry_them(unstable, tmp_path):
    out = tmp_path / "report"
    r = runner.invoke(app, ["report", unstable, "--out", str(out), "--format", "json"])
    assert r.exit_code == 0, r.output
    assert r.stderr.count(PITCH) == 1 and r.stderr.count(ROLL) == 1, r.stderr
    json.loads(r.stdout)
    warnings = json.loads((out / "analysis.json").read_text())["warnings"]
    assert [w.split(":")[0] for w in warnings] == [PITCH, ROLL]
    page = (out / "index.html").read_text()
    assert all(w in page for w in warnings)
