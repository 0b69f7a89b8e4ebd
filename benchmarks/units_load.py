"""Cost of the unit layer: importing it and loading a bundled vehicle, as ratios to numpy.

Run:  /work/venv/bin/python benchmarks/units_load.py [--repeats 7]

Each case runs ``repeats`` times as a fresh subprocess, interleaved with the
baseline ``python -c "import numpy"`` so that a busy shared machine slows all
alike; the median wall time of each is reported with its ratio to the
baseline's median. The child also reports whether pint was imported. In the
same process, the time to read one quantity string (``to_si("9.446e6
slug*ft^2", "inertia")``) is measured against pint's own
``Quantity(text).to(unit)`` on a registry built beforehand. The last line
printed is one JSON object with the figures.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
import time
import timeit

#: (label, Python code run in a fresh interpreter; it prints whether pint was imported)
CASES: tuple[tuple[str, str], ...] = (
    ("import hoverlta.model.units", "import hoverlta.model.units"),
    (
        'load_vehicle("trirotor")',
        'from hoverlta.model.loader import load_vehicle; load_vehicle("trirotor")',
    ),
    (
        'load_vehicle("trirotor", payload="10000 lbf")',
        'from hoverlta.model.loader import load_vehicle; load_vehicle("trirotor", '
        'payload="10000 lbf")',
    ),
)
BASELINE = 'python -c "import numpy"'
_REPORT = "; import sys; print('pint' in sys.modules)"


def run(code: str) -> tuple[float, bool]:
    """Wall time [s] of one fresh interpreter running ``code``, and whether it imported pint."""
    t0 = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", code + _REPORT], capture_output=True, text=True, check=False
    )
    elapsed = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"{code!r} failed ({done.returncode}): {done.stderr}")
    return elapsed, done.stdout.strip().endswith("True")


def per_parse_us() -> tuple[float, float]:
    """Time of one quantity read [us]: hoverlta's ``to_si`` and pint's ``Quantity().to()``."""
    from hoverlta.model.units import to_si

    text = "9.446e6 slug*ft^2"
    n = 2000
    ours = min(timeit.repeat(lambda: to_si(text, "inertia"), number=n, repeat=5)) / n
    import pint

    ureg = pint.UnitRegistry()
    theirs = (
        min(timeit.repeat(lambda: ureg.Quantity(text).to("kg*m^2").magnitude, number=n, repeat=5))
        / n
    )
    return ours * 1e6, theirs * 1e6


def main() -> None:
    """Measure, print a table and one JSON line."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7, help="runs of each case")
    args = parser.parse_args()
    run("import numpy")  # warm the file and bytecode caches
    for _, code in CASES:
        run(code)
    times: dict[str, list[float]] = {BASELINE: []} | {label: [] for label, _ in CASES}
    pint_loaded: dict[str, bool] = {}
    for _ in range(args.repeats):
        times[BASELINE].append(run("import numpy")[0])
        for label, code in CASES:
            elapsed, pint_loaded[label] = run(code)
            times[label].append(elapsed)
    base = statistics.median(times[BASELINE])
    print(f"{'case':<48} {'median [s]':>10} {'ratio':>7} {'pint':>6}")
    print(f"{BASELINE:<48} {base:>10.3f} {1.0:>7.2f}")
    results: dict = {"baseline_s": base, "repeats": args.repeats,
                     "python": platform.python_version(), "cases": {}}  # fmt: skip
    for label, _ in CASES:
        med = statistics.median(times[label])
        print(f"{label:<48} {med:>10.3f} {med / base:>7.2f} {str(pint_loaded[label]):>6}")
        results["cases"][label] = {"median_s": med, "ratio": med / base,
                                   "imports_pint": pint_loaded[label]}  # fmt: skip
    ours, theirs = per_parse_us()
    print(f"one quantity read: hoverlta {ours:.1f} us, pint {theirs:.1f} us "
          f"(ratio {theirs / ours:.1f})")  # fmt: skip
    results["parse_us"] = {"hoverlta": ours, "pint": theirs}
    print(json.dumps(results))


if __name__ == "__main__":
    main()
