"""``hoverlta report``: the design-review page of one vehicle, end to end."""

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.cli.main import app
from hoverlta.model.loader import load_vehicle
from hoverlta.report import vehicle_report as vr

METRIC = Path(__file__).resolve().parents[1] / "examples" / "metric-quadrotor.toml"
runner = CliRunner()


@pytest.fixture(scope="module")
def metric_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("rep") / "metric"
    r = runner.invoke(app, ["report", str(METRIC), "--out", str(out), "--format", "json"])
    assert r.exit_code == 0, r.output
    return out, json.loads(r.stdout)


def test_the_report_has_every_section_and_figure(metric_report):
    out, d = metric_report
    html = (out / "index.html").read_text()
    heads = re.findall(r"<h2>([^<]*)</h2>", html)
    assert heads == ["Vehicle", "Configuration", "Mass properties, dynamic and instant centers",
                     "Trim in hover", "Thrust limits (Table 1 method)",
                     "Stability derivatives (Eqs. 8-9, per unit mass and inertia)", "Modes",
                     "Control power", "Station keeping", "Step responses",
                     "Nonlinear simulation"]  # fmt: skip
    stems = {"views", "centers", "roots", "mode_shapes", "response_collective",
             "response_longitudinal_cyclic", "response_lateral_cyclic",
             "response_differential_cyclic", "response_pitch", "response_yaw",
             "nonlinear_lateral_cyclic_10deg", "nonlinear_gust_6_5knot",
             "nonlinear_rotor_failure"}  # fmt: skip
    assert sorted(d["figures"]) == sorted(f"{s}.{e}" for s in stems for e in ("png", "svg"))
    for name in d["figures"]:
        assert (out / "figures" / name).stat().st_size > 5000
    assert html.count("data:image/png;base64,") == len(stems)
    assert d["skipped"] == []
    # the file's own mixings are in the control-power table, in the file's units (SI)
    assert "pitch (file)" in html and "yaw (file)" in html
    assert "m/s^2/deg" in html and "ft/s" not in html
    # the station-keeping design (hoverlta control's default): its margins and gust hold
    assert "Loop margins" in html and "Steady gust held within the limits [m/s]" in html


def test_the_json_beside_the_page_is_the_analysis(metric_report):
    out, _ = metric_report
    mine = json.loads((out / "analysis.json").read_text())
    ref = analyze(load_vehicle(str(METRIC))).to_dict()
    assert mine["derivatives"] == pytest.approx(ref["derivatives"], rel=1e-12)
    assert mine["dynamic_center"] == ref["dynamic_center"]
    lay = json.loads((out / "layout.json").read_text())
    assert set(lay["points"]) >= {"CG", "CB", "DC_longitudinal", "IC_lateral"}
    mass = json.loads((out / "mass.json").read_text())
    assert mass  # non-empty, valid JSON without NaN
    assert "NaN" not in (out / "mass.json").read_text()


def test_us_units_and_default_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = runner.invoke(app, ["report", "birotor", "--units", "us"])
    assert r.exit_code == 0, r.output
    html = (tmp_path / "birotor-report" / "index.html").read_text()
    assert "ft/s^2/deg" in html and "lbf" in html
    assert "inferred" in html  # the bundled file's note


def test_controls_the_layout_cannot_form_are_said_not_drawn(monkeypatch):
    a = analyze(load_vehicle("birotor"))
    weights = a.mixing_weights()
    weights["differential_cyclic"] = None
    monkeypatch.setattr(type(a), "mixing_weights", lambda self: weights)
    controls, skipped = vr.response_controls(a)
    assert [c for c, _ in controls] == ["collective", "longitudinal_cyclic", "lateral_cyclic"]
    assert skipped == ["differential_cyclic: the rotor layout cannot form this mixing"]


def test_a_failed_run_keeps_the_old_report(tmp_path, monkeypatch):
    out = tmp_path / "r"
    out.mkdir()
    (out / "index.html").write_text("old")
    (out / ".hoverlta-report").write_text('{"written_by": "hoverlta", "files": ["index.html"]}')

    def boom(ctx, stem):
        raise RuntimeError("figure failed")

    spec = vr.FigureSpec("x", "x", "x", "x", boom)
    monkeypatch.setattr(vr, "_specs", lambda ctx, controls: [spec])
    with pytest.raises(RuntimeError, match="figure failed"):
        vr.build_vehicle_report(load_vehicle("birotor"), out, workers=1)
    assert (out / "index.html").read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r"]


@pytest.mark.parametrize(
    "args, words",
    [
        (["birotor", "--out", "missing/dir"], "does not exist"),
        (["birotor", "--out", "afile"], "is not a directory"),
        (["nosuch.toml"], "no such file"),
        (["birotor", "--payload", "3 m"], "--payload"),
    ],
)
def test_bad_input_exits_2(args, words, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("x")
    r = runner.invoke(app, ["report", *args])
    assert r.exit_code == 2, r.output
    assert words in " ".join(r.output.split())
    assert "Traceback" not in r.output
