"""``hoverlta draw`` end to end: files, terminal output, JSON and bad options."""

import json

import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app

runner = CliRunner()


def _run(*args):
    return runner.invoke(app, ["draw", *map(str, args)])


def test_draw_writes_all_three_drawings(tmp_path):
    views, centers, modes = tmp_path / "b.png", tmp_path / "c.svg", tmp_path / "m.png"
    r = _run("birotor", "--out", views, "--centers", centers, "--modes", modes)
    assert r.exit_code == 0, r.output
    for f in (views, centers, modes):
        assert f.stat().st_size > 5000, f
    assert centers.read_text().lstrip().startswith("<?xml")
    out = " ".join(r.output.split())
    for words in ("IC lon", "DC lat", "CB", "left", "right", "pitch oscillation",
                  "roll-sway oscillation", "inferred", "wrote", "ft"):  # fmt: skip
        assert words in out, words
    # no stray temporary files next to the outputs
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.png", "c.svg", "m.png"]


def test_default_file_name_and_si_units(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = _run("quadrotor", "--units", "si")
    assert r.exit_code == 0, r.output
    assert (tmp_path / "quadrotor-views.png").stat().st_size > 5000
    assert "[m]" in r.output and "[ft]" not in r.output


def test_json_output_is_the_geometry_and_the_motions(tmp_path):
    r = _run("trirotor", "--out", tmp_path / "t.png", "--format", "json", "--snapshots", "3")
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert set(d["layout"]["points"]) >= {"CG", "CB", "DC_longitudinal", "DC_lateral",
                                          "IC_longitudinal", "IC_lateral"}  # fmt: skip
    assert [m["name"] for m in d["mode_shapes"]] == ["pitch oscillation", "roll-sway oscillation"]
    assert all(len(m["times"]) == 3 for m in d["mode_shapes"])
    assert d["files"] == [str(tmp_path / "t.png")]
    assert [r["name"] for r in d["layout"]["rotors"]] == ["front_left", "front_right", "tail"]


def test_payload_moves_the_centers(tmp_path):
    full = json.loads(_run("birotor", "-o", tmp_path / "a.png", "-f", "json").output)
    empty = json.loads(_run("birotor", "-o", tmp_path / "b.png", "-f", "json", "--payload",
                            "0 lbf").output)  # fmt: skip
    z_full = full["layout"]["points"]["DC_longitudinal"][2]
    z_empty = empty["layout"]["points"]["DC_longitudinal"][2]
    assert z_full != pytest.approx(z_empty, abs=1e-3)


@pytest.mark.parametrize(
    "args, words",
    [
        (["--amplitude", "10"], "--amplitude"),
        (["--amplitude", "95 deg"], "between 0 and 90"),
        (["--amplitude", "3 m"], "not an angle"),
        (["--snapshots", "1"], "--snapshots"),
        (["--out", "views.jpg"], "--out"),
        (["--modes", "nowhere/m.png"], "does not exist"),
        (["--centers", "c.pdf"], "--centers"),
    ],
)
def test_bad_options_exit_2_with_the_option_named(args, words, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = _run("birotor", *args)
    assert r.exit_code == 2, r.output
    assert words in " ".join(r.output.split())
    assert "Traceback" not in r.output
    assert list(tmp_path.iterdir()) == []


def test_bad_vehicle_file_exits_2(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text('[hull]\nlength = "3 kg"\n')
    r = _run(f, "--out", tmp_path / "x.png")
    assert r.exit_code == 2
    assert "hull.length" in r.output


@pytest.mark.parametrize(
    "args",
    [
        ["steady", "quadrotor", "--plot", "fig4.jpg"],
        ["response", "birotor", "--input", "collective", "--plot", "missing/r.png"],
        ["rotor-curve", "--out", "fig3.pdf"],
    ],
)
def test_every_figure_option_checks_its_path_first(args, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = runner.invoke(app, args)
    assert r.exit_code == 2, r.output
    option = args[-2]
    assert option in r.output and ("png or .svg" in r.output or "does not exist" in r.output)
    assert list(tmp_path.iterdir()) == []


def test_modes_of_a_vehicle_without_oscillations_are_refused_before_writing(tmp_path):
    from hoverlta.model.loader import bundled_text

    f = tmp_path / "unstable.toml"
    f.write_text(bundled_text("birotor").replace('Z_B = "24.0 ft"', 'Z_B = "-5.0 ft"'))
    r = _run(f, "--out", tmp_path / "v.png", "--modes", tmp_path / "m.png")
    assert r.exit_code == 2, r.output
    assert "no oscillatory mode" in r.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["unstable.toml"]
    r = _run(f, "--out", tmp_path / "v.png")  # the views alone are fine
    assert r.exit_code == 0, r.output
    note = "Pitch instant center undefined: no oscillatory longitudinal mode (the pitch spring"
    assert note + " about the DC is negative" in " ".join(r.output.split())


def test_an_unwritable_output_is_an_error_not_a_traceback(tmp_path, monkeypatch):
    import hoverlta.plotting.style as style

    def denied(*args, **kwargs):
        raise PermissionError(13, "Permission denied", str(tmp_path / "v.png"))

    monkeypatch.setattr(style.tempfile, "mkstemp", denied)
    r = _run("birotor", "--out", tmp_path / "v.png")
    assert r.exit_code == 2, r.output
    assert "Permission denied" in r.output and "Traceback" not in r.output
