"""Tables keep their full width in a file or a pipe, and fit a terminal's width on a terminal."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest

ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")
CMD = [sys.executable, "-m", "hoverlta.cli.main", "analyze", "trirotor"]
LONG_CELLS = ("longitudinal IC (eigenvector)", "longitudinal IC (closed form)", "trim cyclic B1")


def _env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("COLUMNS", "LINES", "FORCE_COLOR")}
    return env | extra


def _widest(text: str) -> int:
    return max(len(line.rstrip()) for line in text.splitlines())


def test_piped_tables_are_not_cut_to_80_columns():
    done = subprocess.run(CMD, capture_output=True, text=True, env=_env(), timeout=120)
    assert done.returncode == 0, done.stderr
    assert "…" not in done.stdout
    for cell in LONG_CELLS:
        assert cell in done.stdout, cell
    assert _widest(done.stdout) > 80  # the modes table is wider than 80 columns


def test_columns_set_by_the_user_is_honoured_in_a_pipe():
    done = subprocess.run(CMD, capture_output=True, text=True, env=_env(COLUMNS="60"),
                          timeout=120)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert _widest(done.stdout) <= 60


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="needs a Linux pty")
def test_terminal_output_fits_the_terminal():
    import fcntl
    import pty
    import struct
    import termios

    leader, follower = pty.openpty()
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 50, 100, 0, 0))
    proc = subprocess.Popen(CMD, stdout=follower, stderr=subprocess.PIPE, env=_env(TERM="xterm"))
    os.close(follower)
    chunks = []
    while True:
        try:
            data = os.read(leader, 65536)
        except OSError:  # the follower side closed: the command is done
            break
        if not data:
            break
        chunks.append(data)
    os.close(leader)
    assert proc.wait(timeout=120) == 0, proc.stderr.read()
    text = ANSI.sub("", b"".join(chunks).decode()).replace("\r", "")
    assert "Modes" in text
    assert _widest(text) <= 100
