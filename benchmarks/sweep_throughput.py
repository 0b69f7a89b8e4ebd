"""Throughput of the full hover analysis per variant: sweep engine vs per-variant loops.

Run:  /work/venv/bin/python benchmarks/sweep_throughput.py [--variants 1000000] [--repeats 3]

The variants are those of ``examples/sweeps/payload-height-grid.toml`` (the
quadrotor over payload x CB height x rotor height, 1e6 variants). Timed, in
one run:

``engine``
    :func:`hoverlta.sweeps.engine.evaluate_sweep` on chunks of 65536
    variants (the one hover analysis, :func:`hoverlta.core.hover.evaluate`, over
    blocks): trim, rotor derivatives (annular model through the rotor table),
    dynamic centers, the paper's 4-state models (Eqs. 8-9), their eigenvalues,
    named modes, Table 2 sensitivities and the maximum thrusts. Once in this
    process (one core) and once with one worker process per core (the chunks
    split between them), after a warm-up that builds the rotor table (its
    one-time cost is printed separately). Building the variants' arrays is
    timed too; writing Parquet is not (that is I/O: see docs/sweeps.md for
    the end-to-end command).
``api loop``
    per variant, ``analyze(variant_vehicle(spec, i))`` with its named modes and
    control sensitivities (hoverlta's single-vehicle API: the same core as the
    engine on a batch of one, with the annular trim by Newton instead of the
    table and the modes' eigenvectors), on a sample of the variants.
``python-control loop``
    per variant, ``control.ss(A, B, C, D)`` of the longitudinal and lateral
    models, ``poles()`` and ``damp()``. The matrices are given (built by
    hoverlta beforehand, not timed), so this loop does less than the others:
    the ratio to it is conservative.
``numpy eigvals``
    for scale: batched ``numpy.linalg.eigvals`` on the same 4x4 matrices
    (eigenvalues only, no analysis).

BLAS is limited to one thread (small matrices; parallelism is over chunks).
Methods are repeated ``--repeats`` times and the median is reported. The last
line printed is one JSON object with the figures.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # before numpy is imported

import argparse  # noqa: E402
import json  # noqa: E402
import multiprocessing as mp  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from hoverlta.analysis.hover import analyze  # noqa: E402
from hoverlta.sweeps.engine import evaluate_sweep  # noqa: E402
from hoverlta.sweeps.parse import load_sweep  # noqa: E402
from hoverlta.sweeps.runner import _limit_blas  # noqa: E402
from hoverlta.sweeps.variants import (  # noqa: E402
    chunk_arrays,
    parameter_values,
    variant_vehicle,
)

SPEC = Path(__file__).resolve().parents[1] / "examples" / "sweeps" / "payload-height-grid.toml"
CHUNK = 65536

_SPEC = None  # set in the parent before the workers fork


def _engine_chunk(bounds: tuple[int, int], coupled: bool = False) -> int:
    """Arrays and engine for variants [start, stop); returns the feasible count."""
    start, stop = bounds
    vals = parameter_values(_SPEC, start, stop)
    arrays = chunk_arrays(_SPEC.bases[0], vals, stop - start)
    return int(np.count_nonzero(evaluate_sweep(arrays, coupled=coupled).status == 0))


def _warm(_: int) -> int:
    _limit_blas()
    return _engine_chunk((0, 8192))


def _chunks(n: int) -> list[tuple[int, int]]:
    return [(s, min(s + CHUNK, n)) for s in range(0, n, CHUNK)]


def engine_one_process(n: int) -> float:
    t = time.perf_counter()
    for b in _chunks(n):
        _engine_chunk(b)
    return n / (time.perf_counter() - t)


def engine_coupled_one_process(n: int) -> float:
    """The engine with the coupled 8-state model (``coupled = true``), one process."""
    t = time.perf_counter()
    for b in _chunks(n):
        _engine_chunk(b, coupled=True)
    return n / (time.perf_counter() - t)


def engine_processes(pool, n: int) -> float:
    t = time.perf_counter()
    pool.map(_engine_chunk, _chunks(n), chunksize=1)
    return n / (time.perf_counter() - t)


def api_loop(spec, idx: np.ndarray) -> float:
    t = time.perf_counter()
    for i in idx:
        a = analyze(variant_vehicle(spec, int(i)))
        _ = a.modes
        _ = a.control_sensitivity()
    return idx.size / (time.perf_counter() - t)


def models(spec, idx: np.ndarray):
    """(A, B) of the paper's longitudinal and lateral models of the variants ``idx``."""
    from hoverlta.analysis.batch import vehicle_arrays
    from hoverlta.core.hover import evaluate
    from hoverlta.core.vehicle_arrays import VariantBlock

    vehicles = [variant_vehicle(spec, int(i)) for i in idx]
    r = evaluate(VariantBlock(vehicle_arrays(vehicles), slice(0, len(vehicles))))
    return r.model.longitudinal, r.model.lateral


def control_loop(lon, lat) -> float:
    import warnings

    import control

    warnings.filterwarnings("ignore", category=RuntimeWarning)  # damp() of poles at 0

    (a_lon, b_lon), (a_lat, b_lat) = lon, lat
    c, d4 = np.eye(4), None
    t = time.perf_counter()
    for k in range(a_lon.shape[0]):
        for a, b in ((a_lon[k], b_lon[k]), (a_lat[k], b_lat[k])):
            d4 = np.zeros((4, b.shape[1]))
            sys = control.ss(a, b, c, d4)
            sys.poles()
            control.damp(sys, doprint=False)
    return a_lon.shape[0] / (time.perf_counter() - t)


def numpy_eigvals(stack: np.ndarray) -> float:
    t = time.perf_counter()
    np.linalg.eigvals(stack)
    return stack.shape[0] / 2 / (time.perf_counter() - t)


def main() -> None:
    global _SPEC
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variants", type=int, default=1_000_000)
    ap.add_argument("--api", type=int, default=200, help="variants in the analyze loop")
    ap.add_argument("--control", type=int, default=2000, help="variants in the python-control loop")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--processes", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args()
    import control

    _limit_blas()
    spec = load_sweep(SPEC)
    _SPEC = spec
    n = min(args.variants, spec.size)
    print(f"{platform.machine()}, {os.cpu_count()} cores, numpy {np.__version__}, "
          f"python-control {control.__version__}; BLAS 1 thread")  # fmt: skip
    print(f"variants: {n:,} of {SPEC.name} ({spec.name})")
    t = time.perf_counter()
    _warm(0)  # builds the rotor table (once per process and blade)
    print(f"one-time rotor table build and warm-up: {time.perf_counter() - t:.2f} s")
    rng = np.random.default_rng(1)
    idx_api = np.sort(rng.choice(spec.size, args.api, replace=False))
    idx_ctl = np.sort(rng.choice(spec.size, args.control, replace=False))
    lon, lat = models(spec, idx_ctl)
    stack = np.concatenate([lon[0], lat[0]])
    stack = np.concatenate([stack] * max(1, 200_000 // stack.shape[0]))
    ctx = mp.get_context("fork")
    rates: dict[str, list[float]] = {
        k: [] for k in ("engine", "engine1", "coupled1", "api", "control", "np")
    }
    with ctx.Pool(args.processes) as pool:
        pool.map(_warm, range(args.processes), chunksize=1)
        for _ in range(args.repeats):  # interleaved: the machine is shared and noisy
            rates["engine"].append(engine_processes(pool, n))
            rates["engine1"].append(engine_one_process(min(n, 262_144)))
            rates["coupled1"].append(engine_coupled_one_process(min(n, 65_536)))
            rates["api"].append(api_loop(spec, idx_api))
            rates["control"].append(control_loop(lon, lat))
            rates["np"].append(numpy_eigvals(stack))
    med = {k: statistics.median(v) for k, v in rates.items()}
    print(f"  engine, {args.processes} processes  {med['engine']:12,.0f} variants/s")
    print(f"  engine, 1 process     {med['engine1']:12,.0f} variants/s")
    print(f"  engine, coupled model {med['coupled1']:12,.0f} variants/s  (1 process)")
    print(f"  analyze() loop        {med['api']:12,.1f} variants/s  ({args.api} variants)")
    print(f"  python-control loop   {med['control']:12,.0f} variants/s  ({args.control} variants,"
          " matrices given)")  # fmt: skip
    print(f"  numpy eigvals only    {med['np']:12,.0f} variants/s  (batched, 2 x 4x4 per variant)")
    print(f"  engine / analyze loop        = {med['engine'] / med['api']:,.0f}")
    print(f"  engine / python-control loop = {med['engine'] / med['control']:,.0f}")
    print(f"  engine / numpy eigvals       = {med['engine'] / med['np']:.2f}  "
          f"(1 process: {med['engine1'] / med['np']:.2f})")  # fmt: skip
    print(f"  coupled / decoupled engine   = {med['coupled1'] / med['engine1']:.3f}  (1 process); "
          f"coupled / analyze loop = {med['coupled1'] / med['api']:,.0f}")  # fmt: skip
    result = {
        "engine_variants_per_s": med["engine"],
        "api_loop_variants_per_s": med["api"],
        "python_control_loop_variants_per_s": med["control"],
        "variants": n,
        "engine_processes": args.processes,
        "engine_1process_variants_per_s": med["engine1"],
        "engine_coupled_1process_variants_per_s": med["coupled1"],
        "numpy_eigvals_variants_per_s": med["np"],
        "ratio_engine_over_python_control": med["engine"] / med["control"],
        "ratio_engine_over_api_loop": med["engine"] / med["api"],
        "repeats": args.repeats,
    }
    print(json.dumps(result))


if __name__ == "__main__":
    main()
