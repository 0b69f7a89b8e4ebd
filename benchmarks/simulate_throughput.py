"""Throughput of the nonlinear simulation: a batched Monte Carlo run vs JSBSim.

hoverlta flies N turbulence seeds of one scenario at once: the bundled quadrotor at
full payload hovering in moderate Dryden turbulence at 150 ft with an 8-knot mean
wind, for ``duration`` at a 20-ms step (``plan_scenario`` then ``fly_plan``: the
wind generation, the RK4 integration of :func:`hoverlta.core.nonlinear.simulate.
simulate`, the summaries; the trim is not timed). JSBSim (the ``jsbsim`` Python
package, a dev dependency) flies its bundled airship, the Zeppelin NT model
``ZLT-NT``, for the same number of steps: N runs of the same length, each from its
initial conditions at 1000 ft (only ``FGFDMExec.run`` is timed, not the
re-initialisation), at the same step. BLAS is pinned to one thread; the nonlinear
model's compiled kernel splits the batch over the cores (threads); JSBSim runs on one.
The two are measured interleaved, ``ROUNDS`` times each (default 3: hoverlta, JSBSim,
hoverlta, ...), after a short untimed hoverlta run that loads (or compiles) the kernel;
the best round of each is reported (the others printed), with the load average.
Prints both rates in vehicle-steps per second and their ratio; the last line is one
JSON object with ``vehicle_steps_per_s`` and ``jsbsim_steps_per_s``.

The issue's example size is 1,000 seeds x 600 s at 20 ms (3e7 vehicle-steps); the
default here is 1,000 seeds x 10 s (5e5), which the 2-core machine runs in about a
minute; give others on the command line.

Usage: ``python benchmarks/simulate_throughput.py [SEEDS] [DURATION_S] [STEP_S] [ROUNDS]``
"""

from __future__ import annotations

import json
import os
import platform
import sys
import time

import numpy as np
from threadpoolctl import threadpool_limits

SCENARIO = """
[scenario]
name = "benchmark"
duration = "{duration} s"
step = "{step} s"
output_step = "{output} s"

[wind]
speed = "8 knot"
direction_from = "315 deg"

[turbulence]
level = "moderate"
altitude = "150 ft"
seed = 1
runs = {runs}
"""


def hoverlta_rate(runs: int, duration: float, step: float) -> dict:
    """Vehicle-steps per second of one batched run, and where the time went."""
    from hoverlta.analysis.simulation import PIECE_VALUES, fly_plan, plan_scenario
    from hoverlta.model.loader import load_vehicle
    from hoverlta.model.scenario import read_scenario_text

    text = SCENARIO.format(duration=duration, step=step, output=max(step, duration / 100),
                           runs=runs)  # fmt: skip
    vehicle = load_vehicle("quadrotor")
    plan = plan_scenario(vehicle, read_scenario_text(text))
    start = time.perf_counter()
    # the wind alone, once, in pieces of the length fly_plan draws
    rows = max(50, min(plan.t.size, PIECE_VALUES // (8 * runs)))
    wind = sum(w.shape[1] for w in plan.wind_pieces(rows))
    wind_s = time.perf_counter() - start
    assert wind == plan.t.size
    start = time.perf_counter()
    result = fly_plan(plan)
    seconds = time.perf_counter() - start
    steps = runs * plan.steps
    return {"vehicle_steps": steps, "seconds": seconds, "wind_seconds": wind_s,
            "rate": steps / seconds,
            "finite": bool(np.all(np.isfinite(result.states)))}  # fmt: skip


def jsbsim_rate(runs: int, steps: int, step: float) -> dict:
    """Steps per second of JSBSim flying its Zeppelin NT for ``runs`` x ``steps`` steps."""
    import jsbsim

    sys.stdout.flush()
    devnull = os.open(os.devnull, os.O_WRONLY)
    saved = [os.dup(1), os.dup(2)]
    os.dup2(devnull, 1)  # JSBSim's banner and the model's XML notices
    os.dup2(devnull, 2)
    try:
        fdm = jsbsim.FGFDMExec(None)
        fdm.set_debug_level(0)
        fdm.load_model("ZLT-NT")
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (devnull, *saved):
            os.close(fd)
    fdm.set_dt(step)
    elapsed, done = 0.0, 0
    for _ in range(runs):
        fdm["ic/h-sl-ft"] = 1000.0
        fdm["ic/u-fps"] = 0.0
        fdm.run_ic()
        run = fdm.run
        start = time.perf_counter()
        for _ in range(steps):
            run()
        elapsed += time.perf_counter() - start
        done += steps
    return {"steps": done, "seconds": elapsed, "rate": done / elapsed,
            "version": jsbsim.__version__, "sim_time": fdm.get_sim_time()}  # fmt: skip


def _rates(results: list[dict]) -> str:
    return ", ".join(f"{r['rate']:,.0f}" for r in results)


def main(runs: int = 1000, duration: float = 10.0, step: float = 0.02, rounds: int = 3) -> dict:
    from hoverlta.core.nonlinear.simulate import default_threads

    steps = int(round(duration / step))
    with threadpool_limits(1):
        hoverlta_rate(2, 2 * step, step)  # load (or compile) the kernel, untimed
        ours_all, theirs_all = [], []
        for _ in range(max(1, rounds)):
            ours_all.append(hoverlta_rate(runs, duration, step))
            theirs_all.append(jsbsim_rate(runs, steps, step))
    ours = max(ours_all, key=lambda r: r["rate"])
    theirs = max(theirs_all, key=lambda r: r["rate"])
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    print(f"hoverlta: {runs} seeds x {duration:g} s at {1000 * step:g} ms = "
          f"{ours['vehicle_steps']:,} vehicle-steps in {ours['seconds']:.2f} s "
          f"(wind alone {ours['wind_seconds']:.2f} s; {default_threads()} threads): "
          f"{ours['rate']:,.0f} vehicle-steps/s (rounds: "
          f"{_rates(ours_all)})")
    print(f"jsbsim {theirs['version']} (ZLT-NT): {theirs['steps']:,} steps in "
          f"{theirs['seconds']:.2f} s: {theirs['rate']:,.0f} steps/s (rounds: "
          f"{_rates(theirs_all)})")
    print(f"ratio hoverlta / jsbsim: {ours['rate'] / theirs['rate']:.3g} (goal: at least 10); "
          f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    result = {
        "seeds": runs, "duration_s": duration, "step_s": step, "rounds": rounds,
        "vehicle_steps": ours["vehicle_steps"],
        "vehicle_steps_per_s": ours["rate"],
        "jsbsim_steps_per_s": theirs["rate"],
        "ratio": ours["rate"] / theirs["rate"],
        "hoverlta_rounds": [r["rate"] for r in ours_all],
        "jsbsim_rounds": [r["rate"] for r in theirs_all],
        "hoverlta_seconds": ours["seconds"], "wind_seconds": ours["wind_seconds"],
        "jsbsim_seconds": theirs["seconds"], "all_finite": all(r["finite"] for r in ours_all),
        "threads": default_threads(), "load_average": list(load),
        "jsbsim": theirs["version"], "numpy": np.__version__,
        "python": platform.python_version(), "blas_threads": 1,
    }  # fmt: skip
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    argv = sys.argv[1:5]
    kinds = (int, float, float, int)
    main(*(kind(a) for kind, a in zip(kinds, argv, strict=False)))
