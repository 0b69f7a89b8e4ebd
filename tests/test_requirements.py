"""Design requirements (``hoverlta check``, ``report --limit``) on one vehicle."""

import json

import pytest
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.cli.main import app
from hoverlta.model.errors import InputError
from hoverlta.model.loader import load_vehicle
from hoverlta.sweeps.requirements import check_requirements, vehicle_figures
from published import LBF

runner = CliRunner()


@pytest.fixture(scope="module")
def tri():
    return load_vehicle("trirotor")


def test_the_figures_are_analyzes(tri):
    values, reason = vehicle_figures(tri)
    assert reason is None
    a = analyze(tri)
    modes = {m.mode.name: m.mode for m in a.modes}
    assert values["pitch_damping_ratio"] == pytest.approx(
        modes["pitch oscillation"].damping_ratio, rel=1e-9)  # fmt: skip
    assert values["heave_time_constant"] == pytest.approx(modes["heave"].time_constant, rel=1e-9)
    mt = a.max_thrust()
    load = float(-a.batch.props.Z_A[0])
    assert values["thrust_margin"] == pytest.approx(mt["trimmed"] - load, rel=1e-9)
    coupled = {m.mode.name: m.mode for m in a.coupled_modes}
    assert values["coupled_roll_damping_ratio"] == pytest.approx(
        coupled["roll-sway oscillation"].damping_ratio, rel=1e-9)  # fmt: skip
    r_dot = a.control_sensitivity()["differential_cyclic"]["r_dot"]
    assert values["differential_cyclic_r_dot"] == pytest.approx(r_dot, rel=1e-9)


def test_pass_fail_and_units(tri):
    r = check_requirements(tri, ["pitch_damping_ratio>=0.05", "roll_damping_ratio>=0.05",
                                 "thrust_margin>=5000 lbf", "thrust_margin>=7000 lbf",
                                 "heave_time_constant<=1 min"])  # fmt: skip
    assert [c.passed for c in r.checks] == [True, False, True, False, True]
    assert not r.passed
    assert r.checks[2].limit.value == pytest.approx(5000 * LBF)
    assert r.checks[2].shown_value("us") == "6641 lbf"
    d = r.to_dict("us")
    assert d["passed"] is False and d["checks"][1]["shown"]["value"] == "0.02663"
    assert check_requirements(tri, ["pitch_damping_ratio>=0.05"]).passed


def test_an_undefined_value_never_passes():
    # the birotor cannot form the geared collective (its two rotors are abeam the CG)
    r = check_requirements(load_vehicle("birotor"), ["geared_collective_w_dot<=0",
                                                     "geared_collective_w_dot>=0"])  # fmt: skip
    assert [c.value for c in r.checks] == [None, None]
    assert [c.passed for c in r.checks] == [False, False]


@pytest.mark.parametrize(
    "text, words",
    [
        ("pitch_dampin>=0.05", "did you mean 'pitch_damping_ratio'"),
        ("thrust_margin>=3 s", "thrust_margin"),
        ("pitch_damping_ratio=>0.05", "COLUMN OP VALUE"),
    ],
)
def test_bad_requirements_are_input_errors(tri, text, words):
    with pytest.raises(InputError) as info:
        check_requirements(tri, [text])
    assert words in info.value.message


def test_cli_check_exit_codes(tmp_path):
    ok = runner.invoke(app, ["check", "trirotor", "--limit", "pitch_damping_ratio>=0.05"])
    assert ok.exit_code == 0, ok.output
    assert "all requirements met" in ok.output
    bad = runner.invoke(app, ["check", "trirotor", "--limit", "pitch_damping_ratio>=0.05",
                              "--limit", "roll_damping_ratio>=0.05"])  # fmt: skip
    assert bad.exit_code == 1, bad.output
    assert "FAIL" in bad.output and "1 of 2 not met" in bad.output
    js = runner.invoke(app, ["check", "quadrotor", "--limit", "thrust_margin>=4000 N",
                             "-f", "json", "--units", "si"])  # fmt: skip
    assert js.exit_code == 0, js.output
    d = json.loads(js.stdout)
    assert d["passed"] is True and d["checks"][0]["shown"]["requirement"].endswith("N")
    for args in (["check", "trirotor"], ["check", "trirotor", "--limit", "nope>1"]):
        r = runner.invoke(app, args)
        assert r.exit_code == 2, r.output
        assert "--limit" in r.output and "Traceback" not in r.output


def test_report_with_requirements(tmp_path):
    out = tmp_path / "r"
    r = runner.invoke(app, ["report", "birotor", "--out", str(out), "--limit",
                            "pitch_damping_ratio>=0.05"])  # fmt: skip
    assert r.exit_code == 0, r.output
    assert "requirements not met: pitch_damping_ratio>=0.05" in " ".join(r.output.split())
    html = (out / "index.html").read_text()
    assert "<h2>Design requirements</h2>" in html and "FAIL" in html
    assert json.loads((out / "requirements.json").read_text())["passed"] is False
    bad = runner.invoke(app, ["report", "birotor", "--out", str(tmp_path / "x"), "--limit",
                              "nope>1"])  # fmt: skip
    assert bad.exit_code == 2 and not (tmp_path / "x").exists()


def test_an_analysis_is_not_evaluated_again(tri, monkeypatch):
    """report --limit checks the analysis it made: the hover analysis runs once, and the
    figures equal those of the vehicle evaluated on its own."""
    import hoverlta.analysis.hover as hover
    import hoverlta.sweeps.requirements as req

    calls = []

    def counted(f, *args, **kwargs):
        calls.append(f)
        return real(f, *args, **kwargs)

    real = hover.evaluate
    monkeypatch.setattr(hover, "evaluate", counted)
    monkeypatch.setattr(req, "evaluate", counted)
    a = analyze(tri)
    from_analysis, reason = vehicle_figures(a)
    check_requirements(a, ["pitch_damping_ratio>=0.05"])
    assert len(calls) == 1 and reason is None
    from_vehicle, _ = vehicle_figures(tri)
    assert len(calls) == 2
    assert from_analysis.keys() == from_vehicle.keys()
    for k, v in from_vehicle.items():
        assert from_analysis[k] == v, k
