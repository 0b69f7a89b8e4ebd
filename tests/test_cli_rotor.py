"""``hoverlta rotor`` and ``hoverlta rotor-curve``: numbers, JSON, files and bad input."""

import json

import numpy as np
import pytest
from matplotlib.image import imread
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.cli.common import fmt, load_checked
from hoverlta.cli.main import app
from hoverlta.model.display import to_display
from hoverlta.model.loader import load_vehicle

RUNNER = CliRunner()


def _run(*args):
    return RUNNER.invoke(app, list(args))


def _json(*args):
    result = _run(*args)
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


@pytest.mark.parametrize("name", ["birotor", "trirotor", "quadrotor"])
def test_rotor_json_equals_analyze(name):
    d = _json("rotor", name, "--format", "json")
    ref = analyze(load_vehicle(name)).rotor_derivatives()
    assert d["vehicle"] == name and d["rotor_model"] == "annular"
    assert len(d["rotors"]) == len(ref)
    for got, want in zip(d["rotors"], ref, strict=True):
        assert {k: got[k] for k in want} == want  # JSON floats round-trip exactly
        assert got["torque_power"] == pytest.approx(got["torque"] * got["rotor_speed"], rel=1e-15)
        assert got["shaft_power"] == pytest.approx(
            got["induced_power"] / (got["figure_of_merit"] * got["transmission_efficiency"]),
            rel=1e-14,
        )


def test_rotor_birotor_full_payload_numbers():
    (left, right) = _json("rotor", "birotor", "--format", "json")["rotors"]
    assert left["thrust"] == pytest.approx(5000 * 4.4482216152605, rel=1e-9)  # 5000 lbf each
    assert left["C_T"] == pytest.approx(0.01190, abs=1e-5)
    for key, value in left.items():  # mirror-image rotors: equal to rounding
        if key != "rotor":
            assert right[key] == pytest.approx(value, rel=1e-12, abs=1e-12), key
    # T_theta0 = rho A (Omega R)^2 dC_T/dtheta0 with dC_T/dtheta0 = 0.0605 (docs/rotor.md 8)
    assert left["T_theta0"] / (left["thrust"] / left["C_T"]) == pytest.approx(0.0605, abs=1e-4)
    assert left["T_Omega"] == pytest.approx(2 * left["thrust"] / 48.0, rel=1e-14)


def test_rotor_uniform_model_at_zero_thrust():
    """Eq. 10 at zero thrust: no collective control, no damping; annular keeps both."""
    args = ("rotor", "birotor", "--payload", "0 lbf", "--format", "json")
    uniform = _json(*args, "--rotor-model", "uniform")
    annular = _json(*args, "--rotor-model", "annular")
    assert uniform["rotor_model"] == "uniform"
    for u, a in zip(uniform["rotors"], annular["rotors"], strict=True):
        assert u["thrust"] == 0.0 and u["T_theta0"] == 0.0 and u["T_w"] == 0.0
        assert a["T_theta0"] > 1000.0 and a["T_w"] > 100.0  # [N/rad], [N s/m]
    want = analyze(load_checked("birotor", "0 lbf", rotor_model="uniform")).rotor_derivatives()
    assert [{k: r[k] for k in want[0]} for r in uniform["rotors"]] == want


def test_rotor_table_units():
    ref = analyze(load_vehicle("birotor")).rotor_derivatives()[0]
    us = _run("rotor", "birotor")
    assert us.exit_code == 0, us.output
    for key, kind in (("T_theta0", "force_per_angle"), ("Q_w", "moment_per_speed")):
        assert fmt(to_display(ref[key], kind, "us")[0]) in us.output
    for word in ("left", "right", "lbf/deg", "lbf*s/ft", "lbf*ft*s/rad", "hp", "T_Omega"):
        assert word in us.output
    si = _run("rotor", "birotor", "--units", "si")
    assert si.exit_code == 0, si.output
    assert "N/deg" in si.output and "N*m*s/rad" in si.output and "kW" in si.output
    assert fmt(to_display(ref["thrust"], "force", "si")[0]) in si.output


@pytest.fixture(scope="module")
def curve_json(tmp_path_factory):
    out = tmp_path_factory.mktemp("fig") / "fig3.png"
    d = _json("rotor-curve", "--out", str(out), "--svg", "--format", "json")
    return out, d


def test_rotor_curve_json_and_files(curve_json):
    out, d = curve_json
    assert d["files"] == [str(out), str(out.with_suffix(".svg"))]
    assert [c["twist_deg"] for c in d["curves"]] == pytest.approx([0, 3, 6.5, 10])
    assert d["solidity"] == 0.089 and d["lift_slope"] == 5.73
    ct = np.array(d["C_T"])
    z = int(np.flatnonzero(ct == 0.0)[0])
    assert d["curves"][0]["C_T_theta0"][z] == 0.0 and d["eq10"]["C_T_theta0"][z] == 0.0
    assert d["curves"][2]["zero_to_reference_ratio"] == pytest.approx(0.5436, abs=5e-4)
    # the marked birotor point carries the same numbers as hoverlta analyze
    v = load_vehicle("birotor")
    ref = analyze(v).rotor_derivatives()[0]
    (bi,) = [p for p in d["trim_points"] if p["configuration"] == "birotor"]
    r = v.rotors[0]
    scale = v.rho * np.pi * r.radius**2 * (r.rotor_speed * r.radius) ** 2
    assert bi["C_T"] == ref["C_T"] and bi["rotors"] == ["left", "right"]
    assert bi["C_T_theta0"] == pytest.approx(ref["T_theta0"] / scale, rel=1e-14)
    assert bi["normalised_theta0"] == pytest.approx(2 * bi["C_T_theta0"] / (0.089 * 5.73))


def test_rotor_curve_png_is_a_real_image(curve_json):
    out, _ = curve_json
    assert out.stat().st_size > 10_000
    img = imread(out)
    h, w = img.shape[:2]
    assert 600 <= h <= 1200 and 1500 <= w <= 2500
    assert img[..., :3].std() > 0.05
    svg = out.with_suffix(".svg")
    assert svg.stat().st_size > 10_000 and "<svg" in svg.read_text()


def test_rotor_curve_table_default_out(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = _run("rotor-curve", "--vehicle", "quadrotor", "--twist", "0 deg", "--twist", "6.5 deg")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "fig3.png").stat().st_size > 10_000
    assert not (tmp_path / "fig3.svg").exists()
    text = result.output
    assert "quadrotor: rotor front_left" in text and "Eq. 10" in text
    assert "0 deg" in text and "6.5 deg" in text and "3 deg" not in text
    assert "-9.949" in text  # zero-thrust collective of the 6.5 deg rotor [deg]
    assert "0.544" in text  # zero-thrust / full-payload ratio
    # the C_T = 0.0120 row: Eq. 10 (2/(a sigma)) dC_T/dtheta0 = 0.2362
    row = next(line for line in text.splitlines() if line.startswith("0.0120"))
    assert row.split()[-1] == "0.2362"
    assert "figure: fig3.png" in text


@pytest.mark.parametrize(
    "args, words",
    [
        (("rotor-curve", "--twist", "6.5 m"), ["--twist", "wrong dimension"]),
        (("rotor-curve", "--twist", "6.5"), ["--twist", "missing unit"]),
        (("rotor-curve", "--twist", "25 deg"), ["--twist", "twist 25 deg", "C_T = -0.004"]),
        (("rotor-curve", "--out", "fig3.pdf"), ["--out", ".png or .svg"]),
        (("rotor-curve", "--out", "/no/such/dir/f.png"), ["--out", "does not exist"]),
        (("rotor-curve", "--vehicle", "trirotor", "--rotor", "nose"), ["--rotor", "front_left"]),
        (("rotor-curve", "--vehicle", "nosuch"), ["nosuch", "not a bundled vehicle"]),
        (("rotor", "nosuch"), ["nosuch", "not a bundled vehicle"]),
        (("rotor", "birotor", "--rotor-model", "vortex"), ["--rotor-model", "annular"]),
        (("rotor", "birotor", "--payload", "3 m"), ["--payload", "wrong dimension"]),
    ],
)
def test_bad_input_exit_2_with_field(args, words, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = _run(*args)
    assert result.exit_code == 2, result.output
    for w in words:
        assert w in result.output, result.output
    assert "Traceback" not in result.output
    assert list(tmp_path.iterdir()) == []  # no figure, no temporary file
