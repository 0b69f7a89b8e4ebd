"""Throughput of the closed-form eigenvalue kernel against numpy, python-control and its
previous (whole-array numpy) version.

Run:  /work/venv/bin/python benchmarks/eig4_throughput.py [--n 200000] [--repeats 5]
      [--baseline REV]

Families: the paper's 4x4 hover models (half Eq. 8, half Eq. 9), random 4x4,
and their 3x3 blocks ``[w, q, theta]`` / ``[p, r, phi]`` (what ``core.paper_modes``
and the sweep engine solve with ``eigvals3``). ``baseline`` is
``src/hoverlta/core/eig4.py`` of git revision REV (default: the last commit before
the loop kernels), imported from a temporary file and timed in the same run. The
kernel is compiled (and cached) before timing; the batch of two, what ``analyze``
of one vehicle solves, runs it in Python (:mod:`hoverlta.core.jit`).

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
import importlib.util  # noqa: E402
import itertools  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402
from pathlib import Path  # noqa: E402
from types import ModuleType  # noqa: E402

import numpy as np  # noqa: E402

try:
    from threadpoolctl import threadpool_limits
except ImportError:  # pragma: no cover
    threadpool_limits = None

import control  # noqa: E402

from hoverlta.core import eig4  # noqa: E402

BASELINE = "2ca9aa5~1"
"""The last revision whose eig4 is the whole-array numpy version."""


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


def load_baseline(rev: str) -> ModuleType:
    """``core/eig4.py`` of git revision ``rev`` as a module (its imports from the tree)."""
    root = Path(__file__).resolve().parents[1]
    source = subprocess.run(
        ["git", "show", f"{rev}:src/hoverlta/core/eig4.py"],
        cwd=root,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    path = Path(tempfile.mkdtemp()) / "eig4_baseline.py"
    path.write_text(source)
    spec = importlib.util.spec_from_file_location("eig4_baseline", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def matched_error(z: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """max_k |z_k - ref_pi(k)| / (1 + |z_k|), minimised over permutations pi."""
    perms = np.array(list(itertools.permutations(range(z.shape[-1]))))
    err = np.abs(ref[:, perms] - z[:, None, :]) / (1.0 + np.abs(z[:, None, :]))
    return err.max(axis=-1).min(axis=-1)


def control_loop(A: np.ndarray) -> list[np.ndarray]:
    n = A.shape[-1]
    B, C, D = np.zeros((n, 1)), np.eye(n), np.zeros((n, 1))
    return [control.ss(a, B, C, D).poles() for a in A]


def timed(fun: Callable[[], object]) -> float:
    t0 = time.perf_counter()
    fun()
    return time.perf_counter() - t0


def run(n: int, repeats: int, n_control: int, seed: int, old: ModuleType) -> dict:
    rng = np.random.default_rng(seed)
    hover, rand = hover_matrices(n, rng), rng.standard_normal((n, 4, 4))
    families = {
        "hover": hover,
        "random": rand,
        "hover 3x3": np.ascontiguousarray(hover[:, 1:, 1:]),
        "random 3x3": np.ascontiguousarray(rand[:, 1:, 1:]),
    }
    out: dict = {"n": n, "repeats": repeats, "n_control": n_control}
    for name, A in families.items():
        size = A.shape[-1]
        new_fn, old_fn = (
            (eig4.eigvals4, old.eigvals4) if size == 4 else (eig4.eigvals3, old.eigvals3)
        )
        sub = A[rng.permutation(n)[:n_control]]
        new_fn(A[:1000])  # warm-up: loads (or compiles) the kernel
        old_fn(A[:1000])
        np.linalg.eigvals(A[:1000])
        methods = {
            "kernel": lambda A=A, f=new_fn: f(A),
            "previous": lambda A=A, f=old_fn: f(A),
            "numpy": lambda A=A: np.linalg.eigvals(A),
            "control": lambda sub=sub: control_loop(sub),
        }
        times: dict[str, list[float]] = {key: [] for key in methods}
        for _ in range(repeats):  # interleaved
            for key, fun in methods.items():
                times[key].append(timed(fun))
        rate = {key: (n_control if key == "control" else n) / statistics.median(t)
                for key, t in times.items()}  # fmt: skip
        two = A[:2]  # analyze of one vehicle: a batch of two, the kernel in Python
        small = {key: [] for key in ("kernel", "previous")}
        for _ in range(repeats):
            for key, f in (("kernel", new_fn), ("previous", old_fn)):
                small[key].append(timed(lambda f=f, two=two: [f(two) for _ in range(100)]) / 100)
        small_us = {key: 1e6 * statistics.median(t) for key, t in small.items()}
        k = min(n, 50_000)
        err = matched_error(new_fn(A[:k]), np.linalg.eigvals(A[:k]))
        z_new, z_old = new_fn(A[:k]), old_fn(A[:k])
        diff = np.abs(z_new - z_old) / (1 + np.abs(z_old))
        entry = {
            "matrices_per_s": rate,
            "ratio_kernel_over_previous": rate["kernel"] / rate["previous"],
            "ratio_kernel_over_numpy": rate["kernel"] / rate["numpy"],
            "ratio_kernel_over_control": rate["kernel"] / rate["control"],
            "batch_of_two_us": small_us,
            "max_error_vs_numpy": float(err.max()),
            "median_error_vs_numpy": float(np.median(err)),
            "max_difference_vs_previous": float(diff.max()),
            "bit_identical_to_previous": float(np.mean(np.all(z_new == z_old, axis=-1))),
        }
        if size == 4:
            z, bound = eig4.eigvals4_bound(A)
            entry["fallback_fraction"] = float(
                np.mean(~np.all(bound <= 1e-10 * (1 + np.abs(z)), axis=-1))
            )
        out[name] = entry
        print(f"{name} matrices (N = {n}, python-control on {n_control}):")
        for key, r in rate.items():
            print(f"  {key:12s} {r:12.4g} matrices/s")
        print(
            f"  kernel / previous = {entry['ratio_kernel_over_previous']:.2f}, "
            f"kernel / numpy = {entry['ratio_kernel_over_numpy']:.2f}, "
            f"kernel / python-control = {entry['ratio_kernel_over_control']:.0f}"
        )
        print(
            f"  batch of two (in Python): kernel {small_us['kernel']:.0f} us, "
            f"previous {small_us['previous']:.0f} us per call"
        )
        print(
            f"  error vs numpy (max over {k}) {err.max():.2e}, median {np.median(err):.2e}; "
            f"vs previous: max {diff.max():.1e}, "
            f"{100 * entry['bit_identical_to_previous']:.1f} % bit-identical"
            + (
                f"; numpy fallback on {100 * entry['fallback_fraction']:.3f} % of matrices"
                if size == 4
                else ""
            )
        )
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=200_000, help="matrices per family")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--control-n", type=int, default=2000, help="matrices for python-control")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--baseline", default=BASELINE, help="git revision of the previous eig4")
    args = parser.parse_args()
    pinning = "environment variables"
    if threadpool_limits is not None:
        threadpool_limits(limits=1)
        pinning = "threadpoolctl + environment variables"
    print(
        f"BLAS threads limited to 1 via {pinning}; numpy {np.__version__}, "
        f"python-control {control.__version__}, {platform.processor() or platform.machine()}"
    )
    out = run(args.n, args.repeats, args.control_n, args.seed, load_baseline(args.baseline))
    out["blas_pinning"] = pinning
    out["baseline"] = args.baseline
    print(json.dumps(out))


if __name__ == "__main__":
    main()
