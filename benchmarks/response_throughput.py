"""Throughput of step responses: hoverlta batched ZOH vs a python-control loop.

N hover-like longitudinal systems (states [u_DC, w_DC, q, theta], 3 inputs,
parameters spread around Z_w=-0.015, Z_q=0.1, M_w=1e-4, M_q=-0.02,
w_th^2=0.07, g_eff=0.5) respond to a step of one input combination over
0-300 s at 0.5 s (601 samples). BLAS is pinned to one thread. hoverlta runs
the whole batch in one call; python-control runs ``ss`` + ``forced_response``
per system (on a subset, extrapolated per system). Prints systems/s for both,
the ratio and the worst relative disagreement; the last line is one JSON
object.

Usage: ``python benchmarks/response_throughput.py [N] [N_control]``
"""

from __future__ import annotations

import json
import platform
import sys
import time

import control
import numpy as np
from threadpoolctl import threadpool_limits

from hoverlta.core.responses import step_response

REPEATS = 3


def hover_systems(n: int, seed: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Return A (n, 4, 4) and B (n, 4, 3) of hover-like longitudinal models."""
    rng = np.random.default_rng(seed)
    s = lambda: rng.uniform(0.5, 1.5, n)  # noqa: E731
    A = np.zeros((n, 4, 4))
    A[:, 0, 3] = 0.5 * s()
    A[:, 1, 1] = -0.015 * s()
    A[:, 1, 2] = 0.1 * s()
    A[:, 2, 1] = 1e-4 * s()
    A[:, 2, 2] = -0.02 * s()
    A[:, 2, 3] = -0.07 * s()
    A[:, 3, 2] = 1.0
    B = np.array([[0.0, 0.024, 0.0], [-0.30, 0.0, -0.05], [0.002, 0.0006, 0.004], [0, 0, 0]])
    return A, B * rng.uniform(0.5, 1.5, (n, 1, 3))


def best_of(fn, repeats: int = REPEATS) -> tuple[float, object]:
    """Median wall time [s] of ``repeats`` calls and the last result."""
    times, out = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - start)
    return float(np.median(times)), out


def main(n: int = 2000, n_control: int = 200) -> dict:
    t = np.arange(0.0, 300.0 + 0.5, 0.5)
    mix = np.array([1.0, 1.0, 0.0])
    A, B = hover_systems(n)
    n_control = min(n_control, n)

    def ours():
        return step_response(A, B, t, mix, amplitude=np.radians(1.0)).states

    def theirs():
        U = np.radians(1.0) * np.outer(mix, np.ones(t.size))
        out = []
        for i in range(n_control):
            sys_i = control.ss(A[i], B[i], np.eye(4), np.zeros((4, 3)))
            out.append(control.forced_response(sys_i, T=t, U=U).outputs.T)
        return np.stack(out)

    with threadpool_limits(limits=1, user_api="blas"):
        ours()  # warm up
        t_ours, x_ours = best_of(ours)
        t_ctrl, x_ctrl = best_of(theirs)
    err = np.max(np.abs(x_ours[:n_control] - x_ctrl), axis=(1, 2))
    err /= np.max(np.abs(x_ctrl), axis=(1, 2))
    rate_ours, rate_ctrl = n / t_ours, n_control / t_ctrl
    print(f"time vector: 0-300 s at 0.5 s ({t.size} samples); 4 states, 3 inputs; BLAS 1 thread")
    print(f"hoverlta batched ZOH: {n:6d} systems in {t_ours:8.4f} s = {rate_ours:10.1f} /s")
    print(f"python-control loop : {n_control:6d} systems in {t_ctrl:8.4f} s = {rate_ctrl:10.1f} /s")
    print(f"ratio (hoverlta / python-control): {rate_ours / rate_ctrl:.1f}")
    print(f"max relative disagreement over {n_control} systems: {err.max():.2e}")
    result = {
        "benchmark": "response_throughput",
        "n_systems": n,
        "n_systems_control": n_control,
        "n_samples": int(t.size),
        "hoverlta_systems_per_s": rate_ours,
        "control_systems_per_s": rate_ctrl,
        "ratio": rate_ours / rate_ctrl,
        "max_rel_error": float(err.max()),
        "repeats": REPEATS,
        "blas_threads": 1,
        "numpy": np.__version__,
        "control": control.__version__,
        "python": platform.python_version(),
    }
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:3]]
    main(*args)
