"""Sweeps killed as users kill them, then resumed; and a Dask worker killed mid-run (issue 12).

``hoverlta sweep`` runs as a separate process and is stopped with SIGKILL or
SIGINT (Ctrl-C) at random moments (a seeded generator), several times, then
run again until it completes: the result must equal an uninterrupted run
exactly — the same rows, no variant twice, the same values — and nothing of
the killed runs may be left. A sweep on a local Dask cluster (listening on
127.0.0.1 only) whose worker is killed mid-run must complete correctly or stop
with a clear message; every wait is bounded by a timeout.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.runner import run_sweep

# random twist: every rotor trimmed directly, about 250 variants/s: a 600-variant sweep of
# 30 chunks runs for about 2.5 s, long enough to be killed in the middle of anything
SPEC = """
[sweep]
name = "kill test"
base = "trirotor"
seed = 11
samples = 100
chunk_size = 20

[[parameters]]
name = "payload"
start = "0 lbf"
stop = "9000 lbf"
num = 6

[[parameters]]
name = "rotor.twist"
distribution = "normal"
mean = "6.5 deg"
std = "0.5 deg"
"""

TIMEOUT = 60.0  # s: no run of this file may take longer (a hang fails the test)


def _hoverlta() -> list[str]:
    exe = Path(sys.executable).with_name("hoverlta")
    return [str(exe)] if exe.exists() else [shutil.which("hoverlta") or "hoverlta"]


def _start(spec: Path, out: Path, *extra: str) -> subprocess.Popen:
    cmd = [*_hoverlta(), "sweep", str(spec), "--out", str(out), "--no-progress", *extra]
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env)  # fmt: skip


def _finish(proc: subprocess.Popen, timeout: float = TIMEOUT) -> tuple[int, str]:
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail(f"hoverlta sweep did not end within {timeout} s")
    return proc.returncode, out + err


def _ours_left(directory: Path, name: str) -> list[str]:
    """Files of a run beside the output: temporaries, a parts directory."""
    return sorted(p.name for p in directory.iterdir() if p.name.startswith((f".{name}", name))
                  and p.name != name)  # fmt: skip


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted run (in-process) and the spec file."""
    d = tmp_path_factory.mktemp("kill")
    (d / "s.toml").write_text(SPEC)
    run_sweep(read_sweep_text(SPEC), d / "ref.parquet")
    return d, pq.read_table(d / "ref.parquet")


def _parts_on_disk(out: Path) -> int:
    parts = Path(f"{out}.parts")
    return len(list(parts.glob("part-*.parquet"))) if parts.is_dir() else 0


def _merging(out: Path) -> bool:
    return any(out.parent.glob(f".{out.name}.tmp-*"))


def _wait_for(proc: subprocess.Popen, out: Path, parts: int, merge: bool = False) -> None:
    """Until ``parts`` chunks are on disk, or with ``merge`` until the merge has begun (or
    the run ends), bounded by :data:`TIMEOUT`."""
    deadline = time.monotonic() + TIMEOUT
    while proc.poll() is None and (_parts_on_disk(out) < parts or merge and not _merging(out)):
        if time.monotonic() > deadline:
            proc.kill()
            pytest.fail("no progress within the timeout")
        time.sleep(0.01)


def test_killed_and_interrupted_many_times_then_resumed_equals_an_uninterrupted_run(reference):
    """Moments drawn by a seeded generator, relative to the run's progress so that they fall
    where they are meant to on a fast or a slow machine: during start-up, after a random
    number of chunks (mid-chunk, mid-write: a random delay after a part appears), and while
    the parts are merged; SIGKILL and SIGINT alternating."""
    d, ref = reference
    rng = np.random.default_rng(20261217)
    out = d / "killed.parquet"
    chunks = read_sweep_text(SPEC).n_chunks
    stopped = {"SIGKILL": 0, "SIGINT": 0, "merge": 0}
    plan = ["start", "chunks", "chunks", "chunks", "chunks", "merge", "merge"]
    done = False
    for attempt, moment in enumerate(plan):
        sig = (signal.SIGKILL, signal.SIGINT)[attempt % 2]
        have = _parts_on_disk(out)
        proc = _start(d / "s.toml", out)
        if moment == "start":
            time.sleep(float(rng.uniform(0.1, 0.8)))
        else:
            left = chunks - have
            target = chunks if moment == "merge" else have + int(rng.integers(1, max(left // 2, 2)))
            _wait_for(proc, out, min(target, chunks), merge=moment == "merge")
            if moment == "chunks":  # mid-chunk or mid-write; the merge is killed at once
                time.sleep(float(rng.uniform(0.0, 0.15)))
        if proc.poll() is None:
            proc.send_signal(sig)
        code, text = _finish(proc)
        assert "Traceback" not in text and "internal error" not in text, text
        if code == 130:
            assert "interrupted" in text, text
            stopped["SIGINT"] += 1
        elif code == -signal.SIGKILL:
            stopped["SIGKILL"] += 1
            stopped["merge"] += moment == "merge" and _merging(out)  # the merge's temporary
        else:
            assert code == 0, (code, text)
        done = code == 0
        if done:
            break
    assert stopped["SIGKILL"] >= 2 and stopped["SIGINT"] >= 2, stopped
    if not done:  # the resume that completes it
        code, text = _finish(_start(d / "s.toml", out))
        assert code == 0, text
    t = pq.read_table(out)
    ids = t.column("variant").to_numpy()
    assert t.num_rows == ref.num_rows == 600
    assert np.unique(ids).size == ids.size and np.array_equal(ids, np.arange(600))
    assert t.equals(ref), "the resumed run differs from the uninterrupted one"
    assert _ours_left(d, "killed.parquet") == [], "temporaries or parts left behind"


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("allowed_failures", [3, 0])
def test_a_dask_worker_killed_mid_run(reference, allowed_failures):
    """A scheduler and two workers on 127.0.0.1; one worker is killed (SIGKILL) once the run
    has written its first chunk. With Dask's default of 3 allowed failures per task the
    run completes with the uninterrupted run's results (the nanny restarts the worker, the
    scheduler reruns its tasks); with none allowed it stops with a clear message and exit 1,
    its chunks kept for the next run. Never a hang (every wait bounded) or a traceback."""
    distributed = pytest.importorskip("distributed")
    import dask

    d, ref = reference
    out = d / f"dask{allowed_failures}.parquet"
    config = {"distributed.scheduler.allowed-failures": allowed_failures}
    with dask.config.set(config), distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
        scheduler_port=_free_port(), dashboard_address=None, silence_logs=50,
    ) as cluster, distributed.Client(cluster, timeout="20s") as client:  # fmt: skip
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        pids = list(client.run(os.getpid).values())
        assert len(pids) == 2
        for _ in range(3):  # on a loaded machine the run may end before the kill: again
            proc = _start(d / "s.toml", out, "--scheduler", cluster.scheduler_address,
                          "--overwrite")  # fmt: skip
            _wait_for(proc, out, 1)
            if proc.poll() is None:
                break
            code, text = _finish(proc)
            assert code == 0 and pq.read_table(out).equals(ref), text
        else:
            pytest.fail("the run ended three times before a worker could be killed")
        os.kill(pids[0], signal.SIGKILL)
        code, text = _finish(proc)
    assert "Traceback" not in text and "internal error" not in text, text
    if allowed_failures:
        assert code == 0, text
        assert pq.read_table(out).equals(ref), text
        assert _ours_left(d, out.name) == [], text
    else:
        assert code == 1, text
        assert "error: the Dask run failed (KilledWorker" in text, text
        assert "variants are on disk in" in text and "run the same command again" in text
        assert _parts_on_disk(out) >= 1
