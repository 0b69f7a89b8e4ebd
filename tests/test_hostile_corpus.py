"""The hostile corpus: vehicle files and names that once broke hoverlta (tests/hostile/).

Every file says what it is and what must happen (``# expect:``): refused with the
field path in the message and exit code 2, or answered with exit code 0 and
finite JSON whose every null is explained under ``"undefined"``. Never a
traceback, an internal error, a Python warning or a hang. ``mass`` and
``analyze`` run in-process on every file; the views and centers are drawn for
the accepted ones; a few reports and refusals run as real processes.
"""

from __future__ import annotations

import html
import importlib.util
import json
import os
import re
import signal
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from json_nulls import unexplained_nulls

HERE = Path(__file__).resolve().parent / "hostile"
CORPUS = sorted((HERE / "vehicles").glob("*.toml"))
SECONDS = 20.0  # per command in-process: a hang fails, it does not stall CI
# drawn (views and centers): text that reaches a figure, and odd geometry (the path and
# markup names' figures are those of "name--all"; markup is the terminal's concern)
DRAWN = ("name--mathtext", "name--html", "name--unicode", "name--all", "name--description",
         "name--notes", "name--mixing", "odd--")
BAD_WORDS = ("Traceback", "internal error", "Warning:", "RuntimeWarning", "UserWarning")


class CommandTimeout(BaseException):
    """A command ran longer than allowed (a BaseException: the CLI's guard does not catch it)."""


def _expectation(path: Path, command: str = "analyze") -> tuple[str, str]:
    """(``"accepted"`` | ``"refused"`` | ``"refused-file"``, path or words) of a corpus file
    for ``command`` (``refused <path> analyze``: refused by analyze, answered by mass)."""
    head = path.read_bytes()[:400].decode("ascii", "replace")
    m = re.search(r"^# expect: (accepted|refused-file|refused)(?: (.+))?$", head, re.M)
    assert m, f"{path.name}: no '# expect:' line"
    verdict, detail = m.group(1), (m.group(2) or "").strip()
    if verdict == "refused" and detail.endswith(" analyze"):
        return ("refused", detail.removesuffix(" analyze")) if command != "mass" else (
            "accepted", "")  # fmt: skip
    return verdict, detail


def _invoke(args: list[str]):
    """Run the CLI in-process within :data:`SECONDS`; no Python warning may be raised (pytest
    would capture it where a user's terminal shows it), hoverlta's own filters applied."""
    from hoverlta.plotting.style import ignore_missing_glyphs

    def expired(signum, frame):
        raise CommandTimeout(f"{' '.join(args[:2])} ran longer than {SECONDS} s")

    old = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, SECONDS)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            ignore_missing_glyphs()
            result = CliRunner().invoke(app, [str(a) for a in args])
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    hidden = DeprecationWarning | PendingDeprecationWarning  # not shown to users by default
    shown = [f"{w.category.__name__}: {w.message}" for w in caught
             if not issubclass(w.category, hidden)]  # fmt: skip
    assert not shown, f"{' '.join(map(str, args[:2]))}: {shown[:3]}"
    return result


def _finite_json(text: str) -> dict:
    def refuse(constant):
        raise AssertionError(f"{constant} in the JSON")

    return json.loads(text, parse_constant=refuse)


def _check_clean(result, what: str) -> None:
    for bad in BAD_WORDS:
        assert bad not in result.output, f"{what}: {bad!r} in\n{result.output[-2000:]}"


@pytest.mark.parametrize("path", CORPUS, ids=[p.stem for p in CORPUS])
def test_hostile_vehicle_file(path, tmp_path):
    for command in ("mass", "analyze"):
        verdict, detail = _expectation(path, command)
        r = _invoke([command, path, "--format", "json"])
        _check_clean(r, f"{command} {path.name}")
        if verdict == "accepted":
            assert r.exit_code == 0, f"{command} {path.name}: {r.output[-2000:]}"
            document = _finite_json(r.stdout)
            assert not unexplained_nulls(document), (command, unexplained_nulls(document))
        else:
            assert r.exit_code == 2, f"{command} {path.name}: exit {r.exit_code}: {r.output}"
            assert r.stdout == "", f"{command} {path.name} wrote to stdout: {r.stdout[:500]}"
            words = f"{detail}:" if verdict == "refused" else detail
            assert words in r.stderr, f"{command} {path.name}: {words!r} not in {r.stderr}"
    if verdict != "accepted":
        return
    r = _invoke(["analyze", path])  # the tables too (rich markup)
    _check_clean(r, f"analyze {path.name} (tables)")
    assert r.exit_code == 0, r.output[-2000:]
    if path.stem.startswith(DRAWN):
        r = _invoke(["draw", path, "--out", tmp_path / "v.png", "--centers", tmp_path / "c.png"])
        _check_clean(r, f"draw {path.name}")
        assert r.exit_code == 0, r.output[-2000:]
        assert (tmp_path / "v.png").stat().st_size > 10_000
        assert (tmp_path / "c.png").stat().st_size > 10_000


def _vehicle_name(path: Path) -> str:
    import tomllib

    return tomllib.loads(path.read_text(encoding="utf-8"))["vehicle"]["name"]


def test_names_are_shown_literally():
    """Markup and mathtext in names reach the terminal as the same characters."""
    for stem in ("name--markup-close", "name--markup-open", "name--all", "name--mathtext-open"):
        path = HERE / "vehicles" / f"{stem}.toml"
        name = _vehicle_name(path)
        for command in ("mass", "analyze"):
            r = _invoke([command, path])
            assert r.exit_code == 0, r.output
            assert name in r.stdout, (command, name, r.stdout[:300])


def _run(args: list[str], cwd: Path, timeout: float = 120.0) -> subprocess.CompletedProcess:
    env = dict(os.environ, COLUMNS="120")
    env.pop("HOVERLTA_DEBUG", None)
    return subprocess.run([sys.executable, "-m", "hoverlta.cli.main", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout, env=env)  # fmt: skip


@pytest.mark.parametrize("stem", ["name--all", "odd--cb-at-cg"])
def test_report_of_a_hostile_vehicle(stem, tmp_path):
    """A real process: a whole report (figures, finite JSON, the name escaped in the HTML)
    for a vehicle named with a path, markup, mathtext and HTML, and one with the CB at the
    CG (its instant centers undefined, said in the report)."""
    path = HERE / "vehicles" / f"{stem}.toml"
    out = tmp_path / "rep"
    p = _run(["report", path, "--out", out, "--format", "json"], cwd=tmp_path)
    for bad in BAD_WORDS:
        assert bad not in p.stderr + p.stdout, p.stderr[-2000:]
    assert p.returncode == 0, p.stderr[-2000:]
    summary = _finite_json(p.stdout)
    assert summary["figures"] and not [s for s in summary["skipped"] if "error" in s.lower()]
    for j in out.glob("*.json"):
        document = _finite_json(j.read_text(encoding="utf-8"))
        if j.name in ("analysis.json", "mass.json"):
            assert not unexplained_nulls(document), (j.name, unexplained_nulls(document))
    page = (out / "index.html").read_text(encoding="utf-8")
    name = _vehicle_name(path)
    assert html.escape(name) in page
    if "<" in name:
        assert name not in page  # never raw HTML from a file
    if stem == "odd--cb-at-cg":
        assert "the CB is at the CG" in page
    assert sorted(q.name for q in tmp_path.iterdir()) == ["rep"]  # nothing written elsewhere


@pytest.mark.parametrize("stem", ["expression--tower", "nested--arrays-5000",
                                  "overflow--int-5000-digits", "units--no-number"])  # fmt: skip
def test_refusals_in_a_real_process(stem, tmp_path):
    """The parser cannot be made to work without bound: a refusal within seconds, exit 2."""
    path = HERE / "vehicles" / f"{stem}.toml"
    _, detail = _expectation(path)
    p = _run(["mass", path], cwd=tmp_path, timeout=15.0)
    assert p.returncode == 2, p.stderr
    assert f"{detail}:" in p.stderr and "Traceback" not in p.stderr


def _generator():
    spec = importlib.util.spec_from_file_location("make_corpus", HERE / "make_corpus.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_corpus_files_are_what_the_generator_writes():
    """tests/hostile/vehicles is exactly make_corpus.py's output (regenerate it after a
    change), and it holds every kind the issue lists."""
    files = _generator().corpus()
    assert sorted(files) == [p.name for p in CORPUS]
    for p in CORPUS:
        assert p.read_bytes() == files[p.name], f"{p.name}: run tests/hostile/make_corpus.py"
    kinds = {p.name.split("--")[0] for p in CORPUS}
    assert kinds >= {"name", "overflow", "units", "expression", "nested", "types", "structure",
                     "bound", "odd"}  # fmt: skip
    verdicts = [_expectation(p)[0] for p in CORPUS]
    assert verdicts.count("accepted") >= 20 and verdicts.count("refused") >= 80
