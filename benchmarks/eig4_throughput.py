"""Throughput of the closed-form 4x4 eigenvalue kernel against numpy and python-control.

Run:  /work/venv/bin/python benchmarks/eig4_throughput.py [--n 200000] [--repeats 5]

BLAS is limited to one thread (threadpoolctl if importable, and the usual
environment variables, set before numpy is imported). Methods are timed
interleaved, ``repeats`` times each, and the median is reported, since the
machines are shared. The last line printed is one JSON object with the figures.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # before numpy is imported

import argparse  # noqa: E402
import itertools  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402

import numpy as np  # noqa: E402

try:
    from threadpoolctl import threadpool_limits
except ImportError:  # pragma: no cover
    threadpool_limits = None

import control  # noqa: E402

from hoverlta.core.eig4 import eigvals4, eigvals4_bound  # noqa: E402


def hover_matrices(n: int, rng: np.random.Generator) -> np.ndarray:
    """Half longitudinal [u_DC, w_DC, q, theta], half lateral [v_DC, p, r, phi] (Eqs. 8-9)."""
    u = lambda lo, hi, k: rng.uniform(lo, hi, k)  # noqa: E731
    h = n // 2
    A = np.zeros((n, 4, 4))
    lon, lat = A[:h], A[h:]
    k = n - h
    lon[:, 0, 3] = u(-1.5, 1.5, h)  # g_eff [m/s^2]
    lon[:, 1, 1] = -u(0.005, 0.05, h)  # Z_w
    lon[:, 1, 2] = u(-0.5, 0.5, h)  # Z_q
    lon[:, 2, 1] = u(-1e-3, 1e-3, h)  # M_w
    lon[:, 2, 2] = -u(0.005, 0.05, h)  # M_q
    lon[:, 2, 3] = -u(0.02, 0.2, h)  # -omega_theta^2
    lon[:, 3, 2] = 1.0
    lat[:, 0, 3] = u(-1.5, 1.5, k)  # -z_A
    lat[:, 1, 1] = -u(0.001, 0.05, k)  # L_p
    lat[:, 1, 2] = u(-1e-3, 1e-3, k)  # L_r
    lat[:, 1, 3] = -u(0.5, 2.0, k)  # -omega_phi^2
    lat[:, 2, 1] = u(-1e-3, 1e-3, k)  # N_p
    lat[:, 2, 2] = -u(1e-5, 1e-3, k)  # N_r
    lat[:, 3, 1] = 1.0
    return A


def matched_error(z: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """max_k |z_k - ref_pi(k)| / (1 + |z_k|), minimised over permutations pi."""
    perms = np.array(list(itertools.permutations(range(4))))
    err = np.abs(ref[:, perms] - z[:, None, :]) / (1.0 + np.abs(z[:, None, :]))
    return err.max(axis=-1).min(axis=-1)


def control_loop(A: np.ndarray) -> list[np.ndarray]:
    B, C, D = np.zeros((4, 1)), np.eye(4), np.zeros((4, 1))
    return [control.ss(a, B, C, D).poles() for a in A]


def timed(fun: Callable[[], object]) -> float:
    t0 = time.perf_counter()
    fun()
    return time.perf_counter() - t0


def run(n: int, repeats: int, n_control: int, seed: int) -> dict:
    rng = np.random.default_rng(seed)
    families = {"hover": hover_matrices(n, rng), "random": rng.standard_normal((n, 4, 4))}
    out: dict = {"n": n, "repeats": repeats, "n_control": n_control}
    for name, A in families.items():
        sub = A[rng.permutation(n)[:n_control]]
        eigvals4(A[:1000])  # warm-up
        np.linalg.eigvals(A[:1000])
        times: dict[str, list[float]] = {"closed_form": [], "numpy": [], "control": []}
        for _ in range(repeats):  # interleaved
            times["closed_form"].append(timed(lambda A=A: eigvals4(A)))
            times["numpy"].append(timed(lambda A=A: np.linalg.eigvals(A)))
            times["control"].append(timed(lambda sub=sub: control_loop(sub)))
        rate = {
            "closed_form": n / statistics.median(times["closed_form"]),
            "numpy": n / statistics.median(times["numpy"]),
            "control": n_control / statistics.median(times["control"]),
        }
        k = min(n, 50_000)
        err = matched_error(eigvals4(A[:k]), np.linalg.eigvals(A[:k]))
        z, bound = eigvals4_bound(A)
        fallback = float(np.mean(~np.all(bound <= 1e-10 * (1 + np.abs(z)), axis=-1)))
        out[name] = {
            "matrices_per_s": rate,
            "ratio_closed_form_over_numpy": rate["closed_form"] / rate["numpy"],
            "ratio_closed_form_over_control": rate["closed_form"] / rate["control"],
            "max_error_vs_numpy": float(err.max()),
            "median_error_vs_numpy": float(np.median(err)),
            "fallback_fraction": fallback,
        }
        print(f"{name} matrices (N = {n}, python-control on {n_control}):")
        for key, r in rate.items():
            print(f"  {key:12s} {r:12.4g} matrices/s")
        print(
            f"  closed form / numpy = {rate['closed_form'] / rate['numpy']:.2f}, "
            f"closed form / python-control = {rate['closed_form'] / rate['control']:.0f}"
        )
        print(
            f"  error vs numpy (max over {k}) {err.max():.2e}, median {np.median(err):.2e}; "
            f"numpy fallback on {100 * fallback:.3f} % of matrices"
        )
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=200_000, help="matrices per family")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--control-n", type=int, default=2000, help="matrices for python-control")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    pinning = "environment variables"
    if threadpool_limits is not None:
        threadpool_limits(limits=1)
        pinning = "threadpoolctl + environment variables"
    print(
        f"BLAS threads limited to 1 via {pinning}; numpy {np.__version__}, "
        f"python-control {control.__version__}, {platform.processor() or platform.machine()}"
    )
    out = run(args.n, args.repeats, args.control_n, args.seed)
    out["blas_pinning"] = pinning
    print(json.dumps(out))


if __name__ == "__main__":
    main()
