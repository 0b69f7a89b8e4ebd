"""Start-up time of the ``hoverlta`` command line, as ratios to ``python -c "import numpy"``.

Run:  /work/venv/bin/python benchmarks/startup.py [--repeats 7]

Each command runs ``repeats`` times as a fresh subprocess (output discarded),
interleaved with the baseline ``python -c "import numpy"`` so that a busy
shared machine slows both alike; the median wall time of each is reported
with its ratio to the baseline's median and the goal of issue 11
(``--help`` and ``vehicles`` <= 3x, ``analyze trirotor --format json`` <= 5x).
The last line printed is one JSON object with the figures.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

#: (label, arguments after ``hoverlta``, goal as a ratio to the baseline [-])
COMMANDS: tuple[tuple[str, tuple[str, ...], float], ...] = (
    ("hoverlta --help", ("--help",), 3.0),
    ("hoverlta vehicles", ("vehicles",), 3.0),
    ("hoverlta analyze trirotor --format json", ("analyze", "trirotor", "--format", "json"), 5.0),
)
BASELINE = 'python -c "import numpy"'


def hoverlta_command() -> list[str]:
    """The installed console script next to this interpreter, else ``python -m``."""
    script = Path(sys.executable).with_name("hoverlta")
    if script.is_file():
        return [str(script)]
    found = shutil.which("hoverlta")
    return [found] if found else [sys.executable, "-m", "hoverlta.cli.main"]


def wall_time(argv: list[str], env: dict[str, str]) -> float:
    """Wall time [s] of one run of ``argv``; a failing command is an error."""
    t0 = time.perf_counter()
    done = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    elapsed = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(argv)} failed ({done.returncode}): {done.stderr.decode()}")
    return elapsed


def main() -> None:
    """Measure, print a table and one JSON line."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7, help="runs of each command")
    args = parser.parse_args()
    env = dict(os.environ, COLUMNS="100")
    base_argv = [sys.executable, "-c", "import numpy"]
    cli = hoverlta_command()
    # one untimed run of each warms the file cache and the bytecode cache
    wall_time(base_argv, env)
    for _, extra, _ in COMMANDS:
        wall_time(cli + list(extra), env)
    times: dict[str, list[float]] = {BASELINE: []} | {label: [] for label, _, _ in COMMANDS}
    for _ in range(args.repeats):
        times[BASELINE].append(wall_time(base_argv, env))
        for label, extra, _ in COMMANDS:
            times[label].append(wall_time(cli + list(extra), env))
    base = statistics.median(times[BASELINE])
    print(f"{'command':<42} {'median [s]':>10} {'ratio':>7} {'goal':>6}")
    print(f"{BASELINE:<42} {base:>10.3f} {1.0:>7.2f}")
    results = {"baseline_s": base, "repeats": args.repeats, "python": platform.python_version(),
               "commands": {}}  # fmt: skip
    all_met = True
    for label, _, goal in COMMANDS:
        med = statistics.median(times[label])
        ratio = med / base
        met = ratio <= goal
        all_met &= met
        print(f"{label:<42} {med:>10.3f} {ratio:>7.2f} {'<=' + format(goal, 'g'):>6} "
              f"{'met' if met else 'NOT met'}")  # fmt: skip
        results["commands"][label] = {"median_s": med, "ratio": ratio, "goal": goal, "met": met}
    results["all_met"] = all_met
    print(json.dumps(results))


if __name__ == "__main__":
    main()
