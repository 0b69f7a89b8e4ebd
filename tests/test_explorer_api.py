"""The explorer's HTTP API (``hoverlta explore``) without a browser: the figures are
``hoverlta analyze``'s, edits are the vehicle file's and refused like it, nothing is
written, and the command line refuses what it should before serving."""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from starlette.testclient import TestClient  # the dev extra has starlette and httpx2
from typer.testing import CliRunner

import hoverlta as hl
from hoverlta.cli.main import app as cli_app
from hoverlta.explore.app import create_app
from hoverlta.model.catalogue import bundled_text

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.fixture(scope="module")
def client():
    return TestClient(create_app(allowed_hosts=("testserver",)))


def _view(client, **query):
    res = client.get("/api/view", params=query)
    assert res.status_code == 200, res.text
    return res.json()


def _modes(analysis) -> list[tuple]:
    return [(m["axis"], m["name"], m["damping_ratio"], m["period"], m["time_constant"])
            for m in analysis["modes"]]  # fmt: skip


def _same(a: list[tuple], b: list[tuple], rel: float = 1e-12) -> bool:
    """Mode lists equal: names exactly, figures within ``rel`` (None where undefined)."""
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        assert x[:2] == y[:2]
        for p, q in zip(x[2:], y[2:], strict=True):
            assert (p is None) == (q is None), (x, y)
            assert p is None or p == pytest.approx(q, rel=rel), (x, y)
    return True


def _cli_json(*args) -> dict:
    res = CliRunner().invoke(cli_app, ["analyze", *args, "--format", "json"])
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)


def test_the_views_are_analyze_json_of_the_vehicle(client):
    d = _view(client, vehicle="trirotor")
    cli = _cli_json("trirotor")
    assert _modes(d) == _modes(cli)
    assert [m["eigenvalue"] for m in d["coupled_modes"]] == [
        m["eigenvalue"] for m in cli["coupled_modes"]]  # fmt: skip
    # Table 2 in the trirotor's US units: ft/s^2/deg and deg/s^2/deg, as analyze prints it
    rows = {r["mixing"]: r["values"] for r in d["table2"]["rows"]}
    cs = cli["control_sensitivity"]["collective"]
    assert rows["collective"][1] == pytest.approx(cs["w_dot"] / 0.3048 * 3.141592653589793 / 180)
    assert rows["collective"][2] == pytest.approx(cs["q_dot"])  # rad/s^2/rad = deg/s^2/deg
    assert d["table2"]["units"][:3] == ["ft/s^2/deg", "ft/s^2/deg", "deg/s^2/deg"]
    # the roots: every eigenvalue and its conjugate
    assert len(d["roots"]["coupled"]) == 8 and len(d["roots"]["decoupled"]) == 8
    assert d["timing_ms"].keys() >= {"analyze", "drawing", "roots", "table2", "margins",
                                      "response"}  # fmt: skip


def test_payload_edit_gives_analyze_at_that_payload(client):
    d = _view(client, vehicle="trirotor", payload="5000 lbf")
    assert _same(_modes(d), _modes(_cli_json("trirotor", "--payload", "5000 lbf")))
    assert d["vehicle"]["payload"] == pytest.approx(5000.0)
    assert _modes(d) != _modes(_view(client, vehicle="trirotor"))


def test_group_shift_equals_every_rotor_moved(client):
    """Two ways to move the rotors aft by 2 m: the group shift, and each rotor's own x."""
    v = hl.load_vehicle("quadrotor")
    shifted = _view(client, vehicle="quadrotor", **{"rotor.x_shift": "-2 m"})
    each = _view(client, vehicle="quadrotor",
                 **{f"rotor.{r.name}.x": f"{r.x - 2.0!r} m" for r in v.rotors})  # fmt: skip
    assert _same(_modes(shifted), _modes(each), rel=1e-9)
    assert _modes(shifted) != _modes(_view(client, vehicle="quadrotor"))
    hubs = {h["name"]: h["position"][0] for h in shifted["drawing"]["hubs"]}
    assert hubs == pytest.approx({r.name: (r.x - 2.0) / 0.3048 for r in v.rotors})


def test_download_is_the_vehicle_the_page_shows(client):
    query = {"vehicle": "trirotor", "payload": "3 t", "rotor.tail.z": "10 ft", "dc": "paper"}
    res = client.get("/api/download", params=query)
    assert res.status_code == 200
    assert res.headers["content-disposition"] == 'attachment; filename="trirotor-edited.toml"'
    v = hl.read_vehicle_text(res.text)
    assert v.payload_mass == pytest.approx(3000.0) and v.dc_convention == "paper"
    assert v.rotors[2].z == pytest.approx(3.048)
    assert _modes(hl.analyze(v).to_dict()) == _modes(_view(client, **query))


def test_edits_apply_all_rotors_first_then_each_rotor_then_the_placement(client):
    query = {"vehicle": "trirotor", "rotor.z": "10 ft", "rotor.tail.z": "12 ft",
             "rotor.tail.x": "-190 ft", "rotor.x_shift": "1 ft", "rotor.y_scale": "2"}  # fmt: skip
    v = hl.read_vehicle_text(client.get("/api/download", params=query).text)
    base = hl.load_vehicle("trirotor")
    ft = 0.3048
    assert [r.z / ft for r in v.rotors] == pytest.approx([10.0, 10.0, 12.0])
    assert v.rotors[2].x / ft == pytest.approx(-189.0)
    assert v.rotors[0].x == pytest.approx(base.rotors[0].x + ft)
    assert [r.y for r in v.rotors] == pytest.approx([2 * r.y for r in base.rotors])
    cells = {c["key"]: c for c in _view(client, **query)["controls"]}
    assert cells["rotor.tail.x"]["value"] == pytest.approx(-190.0)  # the input ...
    assert cells["rotor.tail.x"]["result"] == pytest.approx(-189.0)  # ... and the hub it gives
    assert cells["rotor.front_left.z"]["result"] == pytest.approx(10.0)


def test_bad_value_is_refused_with_the_command_lines_reason(client):
    res = client.get("/api/view", params={"vehicle": "trirotor", "payload": "5 m"})
    assert res.status_code == 422
    (p,) = res.json()["error"]["problems"]
    with pytest.raises(hl.InputError) as cli:
        hl.load_vehicle("trirotor", payload="5 m")
    assert p["path"] == "payload" and p["controls"] == ["payload"]
    assert p["reason"] == cli.value.problems[0].reason
    assert res.json()["controls"]  # the page can still show its fields


def test_an_edit_outside_the_files_bounds_names_the_field(client):
    res = client.get("/api/view", params={"vehicle": "trirotor", "rotor.tail.diameter": "-3 ft",
                                          "rotor.x_scale": "1.1"})  # fmt: skip
    assert res.status_code == 422
    err = res.json()["error"]
    paths = {p["path"]: p for p in err["problems"]}
    assert "rotors[2].diameter" in paths
    assert paths["rotors[2].diameter"]["controls"] == ["rotor.tail.diameter"]
    assert err["message"].startswith("trirotor: ")
    # the same as reading that vehicle file
    text = bundled_text("trirotor").replace('\ndiameter = "25.0 ft"', '\ndiameter = "-3 ft"')
    with pytest.raises(hl.InputError) as file_err:
        hl.read_vehicle_text(text)
    assert any(p.path.endswith(".diameter") and p.reason == paths["rotors[2].diameter"]["reason"]
               for p in file_err.value.problems)  # fmt: skip


def test_unknown_names_are_refused(client):
    res = client.get("/api/view", params={"vehicle": "trirotor", "rotor.nose.x": "1 m",
                                          "colour": "red", "units": "imperial"})  # fmt: skip
    assert res.status_code == 422
    paths = {p["path"]: p["reason"] for p in res.json()["error"]["problems"]}
    assert "no rotor named 'nose'" in paths["rotor.nose.x"]
    assert "unknown control" in paths["colour"]
    assert "must be one of si, us" in paths["units"]
    res = client.get("/api/view", params={"vehicle": "Quadrotr"})
    assert res.status_code == 422 and "did you mean 'quadrotor'" in res.text
    res = client.get("/api/view", params={"vehicle": "f-0123456789abcdef"})
    assert res.status_code == 422 and "load the file again" in res.text


def test_upload_is_validated_like_the_file_and_kept_by_content(client, tmp_path):
    data = (EXAMPLES / "metric-quadrotor.toml").read_bytes()
    res = client.post("/api/vehicles", content=data, headers={"X-Filename": "my%20ship.toml"})
    assert res.status_code == 200
    key = res.json()["key"]
    assert key.startswith("f-") and res.json()["label"] == "my ship.toml"
    assert client.post("/api/vehicles", content=data).json()["key"] == key
    d = _view(client, vehicle=key)
    assert _modes(d) == _modes(_cli_json(str(EXAMPLES / "metric-quadrotor.toml")))
    assert d["units"]["length"] == "m"  # the file's display units
    bad = data.replace(b'length = "120 m"', b'length = "120 kg"')
    res = client.post("/api/vehicles", content=bad, headers={"X-Filename": "bad.toml"})
    assert res.status_code == 422
    (p,) = res.json()["error"]["problems"]
    (tmp_path / "bad.toml").write_bytes(bad)
    with pytest.raises(hl.InputError) as cli:
        hl.load_vehicle(tmp_path / "bad.toml")
    assert (p["path"], p["reason"]) == (cli.value.problems[0].path, cli.value.problems[0].reason)
    assert res.json()["error"]["message"].startswith("bad.toml: hull.length: ")
    res = client.post("/api/vehicles", content=b"\xff\xfe name = 1")
    assert res.status_code == 422 and "not a UTF-8 text file" in res.text
    assert client.post("/api/vehicles", content=b"#" * 1_000_001).status_code == 413


def test_a_vehicle_the_rotors_cannot_trim_is_fixed_on_the_page(client):
    heavy = bundled_text("trirotor").replace('payload = "10000 lbf"', 'payload = "60000 lbf"')
    assert heavy != bundled_text("trirotor")
    key = client.post("/api/vehicles", content=heavy.encode()).json()["key"]
    res = client.get("/api/view", params={"vehicle": key})
    assert res.status_code == 422 and res.json()["controls"]  # the fields to fix it with
    (p,) = res.json()["error"]["problems"]
    assert p["path"] == "buoyancy" and p["controls"] == ["payload"]
    assert "cannot be trimmed with the rotors" in p["reason"]
    fixed = _view(client, vehicle=key, payload="10000 lbf")
    assert _same(_modes(fixed), _modes(_view(client, vehicle="trirotor")))


def test_a_bug_is_reported_as_one(monkeypatch):
    import hoverlta.explore.app as app_module

    def broken(item, state):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(app_module, "explore_view", broken)
    c = TestClient(app_module.create_app(allowed_hosts=("testserver",)))
    res = c.get("/api/view", params={"vehicle": "trirotor"})
    assert res.status_code == 500
    assert res.json()["error"]["message"].startswith("internal error: ZeroDivisionError: ")


def test_nothing_is_written_and_hosts_are_checked(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    c = TestClient(create_app(allowed_hosts=("testserver",)))
    c.post("/api/vehicles", content=(EXAMPLES / "metric-quadrotor.toml").read_bytes())
    assert c.get("/api/download", params={"vehicle": "birotor", "payload": "1 t"}).is_success
    assert c.get("/").is_success and "hoverlta explore" in c.get("/").text
    assert list(tmp_path.iterdir()) == []
    evil = c.get("/api/view", headers={"Host": "attacker.example"})
    assert evil.status_code == 400
    assert "frame-ancestors 'none'" in c.get("/").headers["content-security-policy"]


def test_command_line_refuses_bad_vehicle_and_busy_port():
    runner = CliRunner()
    res = runner.invoke(cli_app, ["explore", "Quadrotr", "--no-browser"])
    assert res.exit_code == 2 and "did you mean 'quadrotor'" in res.output
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen(1)
        port = busy.getsockname()[1]
        res = runner.invoke(cli_app, ["explore", "--port", str(port), "--no-browser"])
    assert res.exit_code == 2 and f"port {port} on 127.0.0.1 is in use" in res.output


def test_the_command_serves_the_page_and_stops_on_ctrl_c(tmp_path):
    """``hoverlta explore FILE --port 0 --no-browser`` as a user runs it, then Ctrl-C."""
    import signal
    import urllib.request

    (tmp_path / "ship.toml").write_bytes((EXAMPLES / "metric-quadrotor.toml").read_bytes())
    cmd = [sys.executable, "-c", "from hoverlta.cli.main import main; main()", "explore",
           str(tmp_path / "ship.toml"), "--port", "0", "--no-browser"]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=tmp_path)  # fmt: skip
    try:
        line = proc.stdout.readline()
        assert line.startswith("hoverlta explore: http://127.0.0.1:"), line + proc.stderr.read()
        url = line.split()[2]
        assert "?vehicle=f-" in url
        with urllib.request.urlopen(url.replace("/?", "/api/view?"), timeout=60) as res:
            d = json.loads(res.read())
        assert d["vehicle"]["label"] == "ship.toml" and d["units"]["length"] == "m"
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    # the server shuts down, then Ctrl-C ends the command as every command: one line, 130
    assert (proc.returncode, err.strip()) == (130, "interrupted")
    assert sorted(f.name for f in tmp_path.iterdir()) == ["ship.toml"]  # nothing written


def test_the_command_module_imports_no_web_stack():
    code = ("import hoverlta.cli.explore, json, sys\n"
            "print(json.dumps(sorted(sys.modules)))")  # fmt: skip
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=dict(os.environ), timeout=120, check=True)  # fmt: skip
    modules = set(json.loads(out.stdout))
    assert "hoverlta.cli.explore" in modules
    assert not {"starlette", "uvicorn", "plotly", "numpy", "hoverlta.explore"} & modules
