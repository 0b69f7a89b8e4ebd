"""Nothing of the user's is lost, and names never become paths (issue 12).

What a user does: point ``--out`` of ``hoverlta report`` and ``hoverlta reproduce``
at their own directory, the current one, an empty path, a symbolic link; replace a
previous report; give vehicles and mixings hostile names. The refusals are checked
through the command line (exit 2, the path named, every file of the user's
unchanged); the replacements draw a stand-in figure (the directory logic does not
depend on what is drawn); one whole report is drawn for the hostile names.
"""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.model.files import MAX_NAME_LENGTH, safe_file_name
from hoverlta.model.loader import bundled_text
from hoverlta.report import atomic
from hoverlta.report import vehicle_report as vr
from hoverlta.report.parallel import FigureSpec

runner = CliRunner()
COMMANDS = {"report": ["report", "birotor"], "reproduce": ["reproduce"]}
SAFE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


def _snapshot(d: Path) -> dict[str, bytes | None]:
    """Every entry below ``d`` (symbolic links not followed) with its bytes (None: a directory)."""
    out: dict[str, bytes | None] = {}
    for root, dirs, files in os.walk(d):
        for name in dirs + files:
            p = Path(root) / name
            key = p.relative_to(d).as_posix()
            out[key] = os.readlink(p).encode() if p.is_symlink() else (
                p.read_bytes() if p.is_file() else None)  # fmt: skip
    return out


def _listing(d: Path) -> list[str]:
    """The entries below ``d`` as the marker lists them (directories end in ``/``)."""
    entries = _snapshot(d).items()
    return sorted(k + "/" if v is None else k for k, v in entries if k != atomic.MARKER)


def _users_files(d: Path) -> None:
    (d / "sub").mkdir(parents=True, exist_ok=True)
    (d / "mydata.txt").write_text("measured 2026-12-17\n")
    (d / "sub" / "run1.csv").write_text("t,x\n0,1\n")


def _hidden(d: Path) -> list[str]:
    return sorted(p.name for p in d.rglob(".*.hoverlta-*"))


def _stand_in(stems):
    """Figure specs that write small files instead of drawing (the directory is what's tested)."""

    def draw(ctx, stem):
        png, svg = stem.with_suffix(".png"), stem.with_suffix(".svg")
        png.write_bytes(b"\x89PNG stand-in " + stem.name.encode())
        svg.write_text(f"<svg>{stem.name}</svg>")
        return png, svg

    return [FigureSpec(s, s, f"caption {s}", "geometry", draw) for s in stems]


def _marker(d: Path) -> dict:
    return json.loads((d / atomic.MARKER).read_text())


def _refused(r, *words):
    text = " ".join(r.output.split())
    assert r.exit_code == 2, r.output
    assert "Traceback" not in r.output and "internal error" not in text
    assert "--out" in text
    for w in words:
        assert w in text, (w, text)


# -- refused: every file of the user's unchanged, nothing of ours left -----------------------


@pytest.mark.parametrize("cmd", sorted(COMMANDS))
@pytest.mark.parametrize(
    "out, words",
    [
        (".", ["'.' is the current directory", "name a new one"]),
        ("", ["an empty path"]),
        ("sub/..", ["is the current directory"]),
        ("sub", ["'sub' is not empty and is not a hoverlta report", "'run1.csv'",
                 "hoverlta replaces only a report it wrote"]),
        ("mydata.txt", ["exists and is not a directory"]),
        ("missing/rep", ["the directory 'missing' does not exist"]),
    ],
)  # fmt: skip
def test_a_directory_of_the_users_is_refused(cmd, out, words, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _users_files(tmp_path)
    before = _snapshot(tmp_path)
    r = runner.invoke(app, [*COMMANDS[cmd], "--out", out])
    _refused(r, *words)
    assert _snapshot(tmp_path) == before


@pytest.mark.parametrize("cmd", sorted(COMMANDS))
def test_a_directory_holding_the_current_one_is_refused(cmd, tmp_path, monkeypatch):
    _users_files(tmp_path)
    monkeypatch.chdir(tmp_path / "sub")
    before = _snapshot(tmp_path)
    _refused(runner.invoke(app, [*COMMANDS[cmd], "--out", ".."]), "holding the current one")
    _refused(runner.invoke(app, [*COMMANDS[cmd], "--out", str(tmp_path)]), "holding the current")
    assert _snapshot(tmp_path) == before


@pytest.mark.parametrize("cmd", sorted(COMMANDS))
def test_a_link_to_the_users_directory_is_followed_and_refused(cmd, tmp_path, monkeypatch):
    theirs = tmp_path / "theirs"
    _users_files(theirs)
    work = tmp_path / "work"
    work.mkdir()
    (work / "link").symlink_to(theirs, target_is_directory=True)
    (work / "dangling").symlink_to(tmp_path / "nowhere")
    monkeypatch.chdir(work)
    before = _snapshot(tmp_path)
    _refused(runner.invoke(app, [*COMMANDS[cmd], "--out", "link"]),
             "'link' is not empty and is not a hoverlta report", "'mydata.txt'")  # fmt: skip
    _refused(runner.invoke(app, [*COMMANDS[cmd], "--out", "dangling"]),
             "is a symbolic link to", "which does not exist")  # fmt: skip
    assert _snapshot(tmp_path) == before


def test_files_the_user_added_to_a_report_are_not_deleted(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(vr, "_specs", lambda ctx, controls: _stand_in(["a"]))
    assert runner.invoke(app, ["report", "birotor", "--out", "rep"]).exit_code == 0
    (tmp_path / "rep" / "notes.txt").write_text("review comments")
    (tmp_path / "rep" / "figures" / "sketch.png").write_bytes(b"mine")
    before = _snapshot(tmp_path)
    r = runner.invoke(app, ["report", "birotor", "--out", "rep"])
    _refused(r, "is a hoverlta report that also holds files hoverlta did not write",
             "'figures/sketch.png'", "'notes.txt'", "move them out")  # fmt: skip
    assert _snapshot(tmp_path) == before
    # a marker we did not write is no marker: the directory is the user's
    (tmp_path / "rep" / atomic.MARKER).write_text("{}")
    _refused(runner.invoke(app, ["report", "birotor", "--out", "rep"]), "not a hoverlta report")


def test_the_library_refuses_the_same_as_the_command(tmp_path, monkeypatch):
    from hoverlta.model.errors import InputError
    from hoverlta.model.loader import load_vehicle
    from hoverlta.report.build import build_report

    monkeypatch.chdir(tmp_path)
    _users_files(tmp_path)
    before = _snapshot(tmp_path)
    for out in (".", "", Path("."), "sub"):
        with pytest.raises(InputError, match="--out"):
            vr.build_vehicle_report(load_vehicle("birotor"), out, workers=1)
        with pytest.raises(InputError, match="--out"):
            build_report(out, workers=1)
    assert _snapshot(tmp_path) == before


# -- replaced: a previous report of ours, whole ---------------------------------------------------


def test_a_previous_report_is_replaced_whole(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _users_files(tmp_path)
    mine = _snapshot(tmp_path)
    monkeypatch.setattr(vr, "_specs", lambda ctx, controls: _stand_in(["a", "b"]))
    r = runner.invoke(app, ["report", "birotor", "--out", "rep", "--format", "json"])
    assert r.exit_code == 0, r.output
    first = _marker(tmp_path / "rep")
    assert first["written_by"] == "hoverlta" and first["kind"] == "vehicle report"
    assert first["files"] == _listing(tmp_path / "rep")
    assert {"figures/a.png", "figures/b.svg", "index.html", "analysis.json"} <= set(first["files"])

    monkeypatch.setattr(vr, "_specs", lambda ctx, controls: _stand_in(["a"]))
    r = runner.invoke(app, ["report", "birotor", "--out", "rep"])
    assert r.exit_code == 0, r.output
    second = _marker(tmp_path / "rep")
    assert second["written"] > first["written"]
    assert second["files"] == _listing(tmp_path / "rep")
    assert not (tmp_path / "rep" / "figures" / "b.png").exists()  # the old report went whole
    # the user's files beside it untouched, and nothing hidden of ours left
    now = _snapshot(tmp_path)
    assert {k: now.get(k) for k in mine} == mine
    assert _hidden(tmp_path) == []


def test_a_report_of_the_other_kind_or_with_files_missing_is_still_ours(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(vr, "_specs", lambda ctx, controls: _stand_in(["a"]))
    assert runner.invoke(app, ["report", "birotor", "--out", "rep"]).exit_code == 0
    (tmp_path / "rep" / "figures" / "a.svg").unlink()  # the user deleted a figure of ours
    data = _marker(tmp_path / "rep")
    data["kind"] = "reproduction"
    (tmp_path / "rep" / atomic.MARKER).write_text(json.dumps(data))
    assert runner.invoke(app, ["report", "birotor", "--out", "rep"]).exit_code == 0
    assert (tmp_path / "rep" / "figures" / "a.svg").exists()
    assert _marker(tmp_path / "rep")["kind"] == "vehicle report"


def test_an_empty_directory_and_a_link_to_a_report_are_written_in_place(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(vr, "_specs", lambda ctx, controls: _stand_in(["a"]))
    (tmp_path / "empty").mkdir()
    assert runner.invoke(app, ["report", "birotor", "--out", "empty"]).exit_code == 0
    assert (tmp_path / "empty" / "index.html").exists()
    # a link to a previous report: the report it points to is replaced, the link stays
    (tmp_path / "latest").symlink_to(tmp_path / "empty", target_is_directory=True)
    first = _marker(tmp_path / "empty")["written"]
    assert runner.invoke(app, ["report", "birotor", "--out", "latest"]).exit_code == 0
    assert (tmp_path / "latest").is_symlink()
    assert os.readlink(tmp_path / "latest") == str(tmp_path / "empty")
    assert _marker(tmp_path / "empty")["written"] > first
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty", "latest"]


def test_the_swap_is_one_step_where_the_system_can(tmp_path, monkeypatch):
    """With an exchange of two directories, the report's path is never renamed away."""
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir()
    b.mkdir()
    (a / "x").write_text("a")
    if not atomic._exchange(a, b):
        pytest.skip("this system cannot exchange two directories (two renames, then repair)")
    assert (b / "x").read_text() == "a" and not (a / "x").exists()

    def fill(d):
        (d / "index.html").write_text("new")

    atomic.write_directory_atomically(tmp_path / "rep", fill)
    renames = []
    real = os.rename
    monkeypatch.setattr(atomic.os, "rename", lambda s, d: (renames.append((s, d)), real(s, d)))
    atomic.write_directory_atomically(tmp_path / "rep", fill)
    assert renames == []  # replaced by the exchange alone
    assert (tmp_path / "rep" / "index.html").read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a", "b", "rep"]


# -- names are text, never paths -------------------------------------------------------------

HOSTILE = ["../../escaped", "..", ".", "", " ", "/", "a/b", "a\\b", "C:\\x", "/etc/passwd",
           "<script>alert(1)</script>", "$x^", "[/]", "%s%n", "\x00", "a\nb", "\u202egnp.exe",
           "名前", "Zeppelin NT Ü", "CON", "nul.txt", "-rf", ".hidden", "x" * 300,
           "response_collective", "pitch"]  # fmt: skip


def _names(rng, n=300):
    pool = list("abcXYZ019 ./\\:*?\"<>|\t\n\x00-_~$^[]{}") + ["é", "日", "\u202e", ".."]
    return [
        "".join(pool[int(k)] for k in rng.integers(0, len(pool), int(rng.integers(0, 90))))
        for _ in range(n)
    ]


def test_a_safe_file_name_is_a_name_in_its_directory(tmp_path, rng):
    taken: set[str] = set()
    for name in HOSTILE + _names(rng):
        slug = safe_file_name(name, taken)
        assert SAFE.match(slug), (name, slug)
        assert len(slug) <= MAX_NAME_LENGTH + 4, (name, slug)
        assert slug == safe_file_name(name, taken)  # deterministic
        p = tmp_path / slug
        assert p.resolve().parent == tmp_path.resolve()  # stays in the directory
        with open(p, "x"):  # a new file: unique among those made before
            pass
        taken.add(slug)
    assert len(list(tmp_path.iterdir())) == len(HOSTILE) + 300


def test_safe_names_stay_as_they_are_and_clashes_are_numbered():
    for name in ("birotor", "metric-quadrotor", "response_collective", "v1.2", "A_b-3"):
        assert safe_file_name(name) == name
    assert safe_file_name("../../escaped") == "escaped"
    assert safe_file_name("<script>alert(1)</script>") == "script-alert-1-script"
    taken: list[str] = []
    for name in ("a/b", "a b", "A-B", "a-b"):
        taken.append(safe_file_name(name, taken))
    assert taken == ["a-b", "a-b-2", "A-B-3", "a-b-4"]  # unique without case
    long1, long2 = "w" * 200 + "1", "w" * 200 + "2"
    assert safe_file_name(long1) != safe_file_name(long2)
    assert safe_file_name("") != safe_file_name(" ") and safe_file_name("日本") != safe_file_name(
        "名前")
    with pytest.raises(ValueError):
        safe_file_name("x", max_length=3)


def _evil(path: Path) -> None:
    text = bundled_text("birotor").replace('name = "birotor"', 'name = "../../escaped"', 1)
    text += "".join(
        f'\n[[mixings]]\nname = "{name}"\n{control} = {{ left = 1.0, right = {sign}1.0 }}\n'
        for name, control, sign in (("<script>alert(1)</script>", "collective", "-"),
                                    ("a/b", "longitudinal_cyclic", ""),
                                    ("a-b", "lateral_cyclic", ""))
    )  # fmt: skip
    path.write_text(text)


def test_hostile_names_give_a_whole_report_where_it_was_asked(tmp_path):
    """``hoverlta report evil.toml`` in a/b/ writes a/b/escaped-report/, whole."""
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    _evil(work / "evil.toml")
    env = dict(os.environ, HOVERLTA_WORKERS="2", COLUMNS="100")
    done = subprocess.run([sys.executable, "-c", "from hoverlta.cli import main; main()", "report",
                           "evil.toml", "--format", "json"], cwd=work, env=env,
                          capture_output=True, text=True, timeout=300)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a"]  # nothing escaped
    assert sorted(p.name for p in work.iterdir()) == ["escaped-report", "evil.toml"]
    out = work / "escaped-report"
    figures = json.loads(done.stdout)["figures"]
    assert len(set(figures)) == len(figures)
    for stem in ("response_script-alert-1-script", "response_a-b", "response_a-b-2"):
        assert (out / "figures" / f"{stem}.png").stat().st_size > 5000, stem
        assert f"{stem}.svg" in figures
    html = (out / "index.html").read_text()
    assert "<script>" not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert html.count("data:image/png;base64,") == len(figures) // 2
    assert _marker(out)["files"] == _listing(out)


def test_hostile_vehicle_names_give_safe_default_file_names(tmp_path, monkeypatch):
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    _evil(work / "evil.toml")
    monkeypatch.chdir(work)
    r = runner.invoke(app, ["draw", "evil.toml"])
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a"]
    assert (work / "escaped-views.png").stat().st_size > 5000
