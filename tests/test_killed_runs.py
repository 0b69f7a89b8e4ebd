"""Killed runs leave nothing behind (issue 12).

What a user does: ``kill -9`` a ``hoverlta report`` or ``hoverlta reproduce``, or
press Ctrl-C (SIGINT to the whole foreground process group), at moments drawn
with a fixed seed, among them moments while its figure workers draw. After each:
no process of the run's group is left (the workers end with their parent), the
previous report is still at its path, whole and readable, and Ctrl-C printed one
line and exited 130. A later run removes what the killed ones left. A run killed
between the two renames of the fallback swap is repaired by the next run.
"""

import json
import os
import random
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import psutil
import pytest

from hoverlta.report import atomic

SEED = 20261217
ENV = dict(os.environ, HOVERLTA_WORKERS="2", COLUMNS="100")
SCRIPT = Path(sys.executable).with_name("hoverlta")
#: the installed console script, or what it runs
HOVERLTA = [str(SCRIPT)] if SCRIPT.exists() else [
    sys.executable, "-c", "from hoverlta.cli import main; main()"]  # fmt: skip

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="POSIX signals")


def _group(pgid: int) -> list[psutil.Process]:
    """The live (not zombie) processes of process group ``pgid``."""
    found = []
    for p in psutil.process_iter(["status"]):
        try:
            if os.getpgid(p.pid) == pgid and p.info["status"] != psutil.STATUS_ZOMBIE:
                found.append(p)
        except (ProcessLookupError, psutil.Error):
            pass
    return found


def _start(args: list[str], cwd: Path, log: Path) -> subprocess.Popen:
    """Start ``hoverlta ARGS`` in a process group of its own, output to files (no pipes an
    orphan could hold open)."""
    with open(log.with_suffix(".out"), "w") as out, open(log.with_suffix(".err"), "w") as err:
        return subprocess.Popen([*HOVERLTA, *args], cwd=cwd, env=ENV, stdout=out, stderr=err,
                                start_new_session=True)  # fmt: skip


def _wait_for_workers(proc: subprocess.Popen, timeout: float = 60.0) -> None:
    t0 = time.monotonic()
    while len(_group(proc.pid)) < 2:
        assert proc.poll() is None, "the run ended before its workers started"
        assert time.monotonic() - t0 < timeout, "no figure workers started"
        time.sleep(0.02)


def _kill(proc: subprocess.Popen, sig: int) -> tuple[int, int]:
    """Send ``sig`` (SIGKILL to the process, as ``kill -9 PID``; SIGINT to its group, as Ctrl-C);
    return (processes in its group just before, its exit code). Fails if any process of the
    group outlives it by more than 5 s (they are killed then, by pid)."""
    before = len(_group(proc.pid))
    if sig == signal.SIGKILL:
        proc.send_signal(sig)
    else:
        os.killpg(proc.pid, sig)
    rc = proc.wait(timeout=60)
    t0 = time.monotonic()
    while (left := _group(proc.pid)) and time.monotonic() - t0 < 5.0:
        time.sleep(0.02)
    for p in left:
        p.kill()
    assert not left, f"processes left running after the run ended: {[p.pid for p in left]}"
    return before, rc


def _intact(rep: Path) -> str:
    """Check the report at ``rep`` is whole and readable; return when it was written."""
    marker = json.loads((rep / atomic.MARKER).read_text())
    for name in marker["files"]:
        assert (rep / name).exists(), name
    assert (rep / "index.html").read_text(encoding="utf-8").endswith("</html>")
    return marker["written"]


def _hidden(d: Path) -> set[str]:
    return {p.name for p in d.iterdir() if p.name.startswith(".") and ".hoverlta-" in p.name}


def _check_interrupt(rc: int, log: Path) -> None:
    """Ctrl-C: one line and exit 130; or it had finished (0), or the signal came before Python
    could handle it or while it was exiting (killed by SIGINT, nothing printed about it)."""
    err = log.with_suffix(".err").read_text()
    assert "Traceback" not in err, err
    assert rc in (0, 130, -signal.SIGINT), (rc, err)
    if rc == 130:
        assert err.strip().splitlines()[-1] == "interrupted", err


@pytest.fixture(scope="module")
def previous(tmp_path_factory) -> Path:
    """A previous vehicle report (the smallest vehicle), written once."""
    d = tmp_path_factory.mktemp("previous")
    done = subprocess.run([*HOVERLTA, "report", "birotor", "--out", "rep"], cwd=d, env=ENV,
                          capture_output=True, text=True, timeout=300)  # fmt: skip
    assert done.returncode == 0, done.stderr
    return d / "rep"


def _copy(previous: Path, tmp_path: Path) -> tuple[Path, str]:
    rep = tmp_path / "rep"
    shutil.copytree(previous, rep, symlinks=True)
    return rep, _intact(rep)


@pytest.mark.parametrize(
    "cmd, plan",
    [
        # (signal, "workers": after the figure workers started + U(0, 1.5) s, or "any": U(0.1, 4) s)
        (["report", "birotor"], [(signal.SIGKILL, "any"), (signal.SIGKILL, "workers"),
                                 (signal.SIGINT, "workers")]),
        (["reproduce"], [(signal.SIGINT, "any"), (signal.SIGKILL, "workers"),
                         (signal.SIGINT, "workers")]),
    ],
    ids=["report", "reproduce"],
)  # fmt: skip
def test_a_killed_run_keeps_the_previous_report_and_leaves_no_process(
    cmd, plan, previous, tmp_path
):
    rng = random.Random(f"{SEED}-{cmd[0]}")
    rep, written = _copy(previous, tmp_path)
    caught_workers = 0
    for k, (sig, when) in enumerate(plan):
        log = tmp_path / f"run{k}"
        hidden_before = _hidden(tmp_path)
        proc = _start([*cmd, "--out", "rep"], tmp_path, log)
        if when == "workers":
            _wait_for_workers(proc)
            time.sleep(rng.uniform(0.0, 1.5))
        else:
            time.sleep(rng.uniform(0.1, 4.0))
        before, rc = _kill(proc, sig)
        caught_workers += before > 1
        now = _intact(rep)  # the previous report, or (killed after the swap) the new one, whole
        assert now >= written
        if sig == signal.SIGINT:
            _check_interrupt(rc, log)
            assert _hidden(tmp_path) <= hidden_before  # Ctrl-C cleans up its own
        else:
            assert rc == -signal.SIGKILL
    assert caught_workers >= 1  # the kills did meet running workers
    # the last run was interrupted after its start, so it removed what the killed ones left
    assert _hidden(tmp_path) == set()
    assert sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith("run")) == ["rep"]


def test_ctrl_c_at_any_moment_of_the_start_is_one_line(tmp_path):
    """Ctrl-C in the first two seconds of a command (imports, loading, analysis, drawing): exit
    130 and the one line ``interrupted``, never a traceback."""
    rng = random.Random(SEED)
    # Before the interpreter runs any code of ours nothing can catch SIGINT; the moments
    # start once a bare interpreter would have started on this machine, measured now.
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    started = time.perf_counter() - t0
    codes = []
    for k, (args, until) in enumerate([(["vehicles"], 0.3), (["analyze", "birotor"], 0.4),
                                       (["mass", "trirotor"], 0.4), (["draw", "birotor"], 1.5),
                                       (["report", "birotor", "--out", "r"], 2.0),
                                       (["reproduce", "--out", "p"], 2.0)]):  # fmt: skip
        log = tmp_path / f"int{k}"
        proc = _start(args, tmp_path, log)
        time.sleep(started + rng.uniform(0.0, until))  # until: about when it is done [s]
        _, rc = _kill(proc, signal.SIGINT)
        _check_interrupt(rc, log)
        codes.append(rc)
    assert codes.count(130) >= 4, codes  # most of them were interrupted while running
    assert _hidden(tmp_path) == set()


def test_ctrl_c_while_the_command_line_is_imported_is_one_line(tmp_path):
    """SIGINT as soon as the interpreter reports importing the command line's own modules."""
    for module in ("typer", "hoverlta.cli.common", "hoverlta.cli.main"):
        proc = subprocess.Popen([sys.executable, "-X", "importtime", "-c",
                                 "from hoverlta.cli import main; main()", "vehicles"],
                                cwd=tmp_path, env=ENV, stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, text=True)  # fmt: skip
        lines = []
        for line in proc.stderr:
            lines.append(line)
            if line.split("|")[-1].strip() == module:  # "import time: self | total | name"
                break
        proc.send_signal(signal.SIGINT)
        rest = proc.stderr.read()
        rc = proc.wait(timeout=60)
        err = "".join(lines) + rest
        assert "Traceback" not in err, err
        assert rc in (0, 130), (module, rc, err[-500:])
        if rc == 130:
            assert rest.strip().splitlines()[-1] == "interrupted", rest


def test_a_run_killed_between_the_two_renames_is_repaired_by_the_next(tmp_path):
    """The fallback swap (no exchange of directories), killed between its renames: the path is
    empty until the next run, which moves the complete copy back before anything else."""

    def fill(d: Path, text: str) -> None:
        (d / "index.html").write_text(f"<html>{text}</html>")

    atomic.write_directory_atomically(tmp_path / "rep", lambda d: fill(d, "old"))
    code = f"""
import os, signal
from pathlib import Path
from hoverlta.report import atomic
atomic._exchange = lambda a, b: False  # a system that cannot exchange directories
real = os.rename
def rename(src, dst):
    if Path(dst).name == "rep":  # the second rename: die just before it
        os.kill(os.getpid(), signal.SIGKILL)
    real(src, dst)
atomic.os.rename = rename
atomic.write_directory_atomically({str(tmp_path / "rep")!r},
    lambda d: (d / "index.html").write_text("<html>new</html>"))
"""
    done = subprocess.run([sys.executable, "-c", code], env=ENV, capture_output=True, timeout=60)
    assert done.returncode == -signal.SIGKILL, done.stderr
    assert not (tmp_path / "rep").exists()  # the moment the issue describes
    assert len(_hidden(tmp_path)) == 2  # the old copy aside and the new one

    def fail(d: Path) -> None:
        raise RuntimeError("a later run that fails")

    with pytest.raises(RuntimeError):
        atomic.write_directory_atomically(tmp_path / "rep", fail)
    assert (tmp_path / "rep" / "index.html").read_text() == "<html>new</html>"  # moved back
    assert _intact(tmp_path / "rep")
    assert _hidden(tmp_path) == set()  # and the other copy removed


def test_an_interrupt_that_surfaces_as_another_exception_is_reported_as_an_interrupt():
    """Ctrl-C while a C extension initialises came back as ``ImportError: initialization
    failed`` (numba's import in a fresh clone's reproduce): once SIGINT has arrived, any
    exception ends the command with ``interrupted`` and 130, not 'internal error' and 1."""
    code = textwrap.dedent("""
        import signal, sys
        import typer
        import hoverlta.cli as cli
        from hoverlta.cli.common import run_guarded
        signal.signal(signal.SIGINT, cli._on_sigint)
        def body(after_interrupt):
            if not after_interrupt:
                raise ImportError("initialization failed")
            try:
                signal.raise_signal(signal.SIGINT)
            except KeyboardInterrupt:
                raise ImportError("initialization failed") from None
        try:
            run_guarded(body, sys.argv[1] == "1")
        except typer.Exit as e:
            sys.exit(e.exit_code)
    """)
    for after, rc, said in ((True, 130, "interrupted"), (False, 1, "internal error")):
        p = subprocess.run([sys.executable, "-c", code, str(int(after))], capture_output=True,
                           text=True, timeout=60)  # fmt: skip
        assert p.returncode == rc, p.stderr
        assert said in p.stderr and "Traceback" not in p.stderr
