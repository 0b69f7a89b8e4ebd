"""Cost of a custom hull's added masses by the panel method, solved and cached.

Run:  /work/venv/bin/python benchmarks/hull_panel.py [--rounds 7]

With BLAS limited to one thread, on the docs' example profile (L 120 m, D 30 m,
seven points) and on a prolate spheroid (L/D 4), times per call:

``solve N``
    one panel solution with N panels on the meridian
    (:func:`hoverlta.core.hull_panel.unit_profile_added_mass`, cache cleared),
    for N = 100, 200 (the vehicles' default) and 400;
``cached``
    the same call again (the per-geometry cache: what every further vehicle,
    sweep chunk or ``hull_scale`` variant of the hull pays);
``added_masses``
    :func:`hoverlta.analysis.added_mass.added_masses` of ``examples/custom-hull.toml``
    once cached, beside the same for ``examples/metric-quadrotor.toml`` (the spheroid's
    closed form): the baseline measured in the same run.

Medians of the rounds are printed in ms, with the error of the spheroid's
coefficients against Lamb's closed form at each N (the accuracy the time buys)
and the ratios solve/cached and custom/spheroid ``added_masses``; the last line
is one JSON object with the figures.

``--accuracy`` prints instead the table of docs/mass-properties.md: the relative
error of k1, k2 and k' of prolate spheroids L/D 1 to 10 against Lamb's closed
form (:func:`hoverlta.core.hull.lamb_coefficients`) with 100, 200 and 400 panels.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # before numpy is imported

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from hoverlta.analysis.added_mass import added_masses  # noqa: E402
from hoverlta.core.hull import lamb_coefficients  # noqa: E402
from hoverlta.core.hull_panel import panel_added_mass, unit_profile_added_mass  # noqa: E402
from hoverlta.model.loader import load_vehicle  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PROFILE = ((0, 0), (0.05, 0.45), (0.2, 0.85), (0.4, 1.0), (0.7, 0.8), (0.95, 0.2), (1, 0))


def _median_ms(fn, rounds: int, before=None) -> float:
    times = []
    for _ in range(rounds):
        if before is not None:
            before()
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def _spheroid_errors(f: float, n: int) -> np.ndarray:
    """Relative errors of k1, k2, k' of the spheroid L/D = f with n panels [-] (k' of the
    sphere, zero: its added inertia over the displaced air's)."""
    t = np.linspace(0.0, np.pi, n + 1)
    a, b = f / 2, 0.5
    x, r = -a * np.cos(t), b * np.sin(t)
    r[0] = r[-1] = 0.0
    p = panel_added_mass(x, r)
    v = 4 / 3 * np.pi * a * b * b
    got = np.array([p.axial / v, p.lateral / v, p.rotation_centroid / (v * (a * a + b * b) / 5)])
    k = np.array(list(vars(lamb_coefficients(f)).values()), dtype=float)
    return np.where(k > 0, got / np.where(k > 0, k, 1.0) - 1, got)


def _spheroid_error(n: int) -> float:
    """Largest relative error of k1, k2, k' of the L/D 4 spheroid with n panels [-]."""
    return float(np.max(np.abs(_spheroid_errors(4.0, n))))


def accuracy() -> None:
    """The accuracy table: relative errors against Lamb's closed form."""
    panels = (100, 200, 400)
    head = " ".join(f"{'k1':>9} {'k2':>9} {chr(107) + chr(39):>9} " for _ in panels)
    print(f"{'L/D':>5}  " + "  ".join(f"{n:^29d}" for n in panels))
    print(f"{'':>5}  {head}")
    for f in (1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0):
        row = "  ".join(" ".join(f"{e:+9.1e}" for e in _spheroid_errors(f, n)) for n in panels)
        print(f"{f:5.1f}  {row}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--accuracy", action="store_true", help="print the accuracy table")
    args = ap.parse_args()
    if args.accuracy:
        accuracy()
        return
    rounds = args.rounds
    out: dict = {}
    for n in (100, 200, 400):
        solve = _median_ms(lambda n=n: unit_profile_added_mass(PROFILE, 4.0, n), rounds,
                           before=unit_profile_added_mass.cache_clear)  # fmt: skip
        cached = _median_ms(lambda n=n: unit_profile_added_mass(PROFILE, 4.0, n), rounds)
        err = _spheroid_error(n)
        out[n] = {"solve_ms": solve, "cached_ms": cached, "spheroid_error": err}
        print(f"solve {n:4d} panels: {solve:8.2f} ms   cached: {cached * 1e3:7.2f} us   "
              f"solve/cached {solve / cached:9.0f}   spheroid L/D 4 error {err:.1e}")  # fmt: skip
    custom = load_vehicle(str(ROOT / "examples" / "custom-hull.toml"))
    spheroid = load_vehicle(str(ROOT / "examples" / "metric-quadrotor.toml"))
    added_masses(custom)  # fill the cache
    c_ms = _median_ms(lambda: added_masses(custom), rounds * 10)
    s_ms = _median_ms(lambda: added_masses(spheroid), rounds * 10)
    print(f"added_masses: custom (cached) {c_ms * 1e3:.1f} us, spheroid {s_ms * 1e3:.1f} us, "
          f"ratio {c_ms / s_ms:.2f}")  # fmt: skip
    out["added_masses"] = {"custom_ms": c_ms, "spheroid_ms": s_ms, "ratio": c_ms / s_ms}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
