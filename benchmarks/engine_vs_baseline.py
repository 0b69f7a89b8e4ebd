"""The sweep engine of this tree against the engine of a baseline commit, in the same run.

Run:  /work/venv/bin/python benchmarks/engine_vs_baseline.py [--baseline COMMIT]
      [--variants 262144] [--repeats 5] [--processes 2]

The baseline (default: the commit before the one-physics refactoring of issue 13,
``8d909e1``) is exported with ``git archive`` into a temporary directory (the
repository and its work tree are not touched) and imported from there, the
current tree from ``src/``. Each measurement runs in its own subprocess with
``sys.path`` set to one of the two, on the variants of
``examples/sweeps/payload-height-grid.toml`` (quadrotor: payload x CB height x
rotor height) in chunks of 65536, after a warm-up that builds the rotor table:

``engine``
    :func:`hoverlta.sweeps.engine.evaluate_sweep` on chunks whose arrays
    were built beforehand (the physics only), the median of three passes;
``arrays + engine``
    :func:`~hoverlta.sweeps.variants.chunk_arrays` and the engine per chunk
    (what a sweep does, Parquet writing aside);
``2 processes``
    arrays + engine with the chunks split between worker processes (fork);
``analyze() loop``
    per variant of 200 spread over the grid, ``analyze(variant_vehicle(spec, i))``
    with its named modes and control sensitivities (the loop of
    ``benchmarks/sweep_throughput.py``), after 20 untimed calls; the fastest of three
    passes over the 200.

The two trees alternate, ``--repeats`` times (which goes first alternates too), and
the medians are printed with the ratio new / baseline (> 1: the current tree is
faster), and the ratio of the best rates; the load average before and after. The
last line is one JSON object with the figures.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BASELINE = "8d909e1"

CHILD = r"""
import os, sys, json, time
for v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[v] = "1"
sys.path.insert(0, sys.argv[1])
mode, n, procs = sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
import multiprocessing as mp
import numpy as np
import hoverlta
assert hoverlta.__file__.startswith(sys.argv[1]), hoverlta.__file__
try:  # the sweep package of this tree, or where a baseline before the layout of issue 13 had it
    from hoverlta.sweeps.engine import evaluate_sweep
    from hoverlta.sweeps.parse import load_sweep
    from hoverlta.sweeps.runner import _limit_blas
    from hoverlta.sweeps.variants import chunk_arrays, parameter_values, variant_vehicle
except ModuleNotFoundError:
    from hoverlta.analysis.sweep.engine import evaluate_sweep
    from hoverlta.analysis.sweep.runner import _limit_blas
    from hoverlta.analysis.sweep.variants import chunk_arrays, parameter_values, variant_vehicle
    from hoverlta.model.sweep_spec import load_sweep

_limit_blas()
spec = load_sweep(sys.argv[5])
CHUNK = 65536
chunks = [(s, min(s + CHUNK, n)) for s in range(0, n, CHUNK)]

def arrays(b):
    return chunk_arrays(spec.bases[0], parameter_values(spec, *b), b[1] - b[0])

def run(b):
    return int(np.count_nonzero(evaluate_sweep(arrays(b)).status == 0))

run((0, 8192))  # warm-up: rotor table, caches
if mode == "analyze":
    from hoverlta.analysis.hover import analyze
    idx = np.linspace(0, spec.size - 1, 200).astype(int)
    vehicles = [variant_vehicle(spec, int(i)) for i in idx]
    for v in vehicles[:20]:
        a = analyze(v); a.modes; a.control_sensitivity()
    passes = []
    for _ in range(3):  # three passes over the 200 variants: the fastest pass
        t = time.perf_counter()
        for v in vehicles:
            a = analyze(v); a.modes; a.control_sensitivity()
        passes.append(time.perf_counter() - t)
    t = time.perf_counter() - min(passes)
    n, feasible = len(vehicles), len(vehicles)
elif mode == "engine":
    pre = [arrays(b) for b in chunks]
    passes = []
    for _ in range(3):  # three passes in this process: the median pass
        t = time.perf_counter()
        feasible = sum(int(np.count_nonzero(evaluate_sweep(a).status == 0)) for a in pre)
        passes.append(time.perf_counter() - t)
    t = time.perf_counter() - sorted(passes)[1]
elif mode == "arrays":
    t = time.perf_counter()
    feasible = sum(run(b) for b in chunks)
else:
    with mp.get_context("fork").Pool(procs, initializer=_limit_blas) as pool:
        pool.map(run, [(0, 8192)] * procs, chunksize=1)
        t = time.perf_counter()
        feasible = sum(pool.map(run, chunks, chunksize=1))
print(json.dumps({"rate": n / (time.perf_counter() - t), "feasible": feasible}))
"""


def _export(commit: str, into: Path) -> Path:
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", commit, "src"], check=True, capture_output=True
    ).stdout
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive, check=True)
    return into / "src"


def _measure(src: Path, mode: str, n: int, procs: int) -> dict:
    spec = ROOT / "examples" / "sweeps" / "payload-height-grid.toml"
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(src), mode, str(n), str(procs), str(spec)],
        check=True, capture_output=True, text=True,
    )  # fmt: skip
    return json.loads(out.stdout.strip().splitlines()[-1])


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default=BASELINE)
    ap.add_argument("--variants", type=int, default=262_144)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--processes", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--modes", default="engine,arrays,processes,analyze",
                    help="comma-separated subset of engine, arrays, processes, analyze")
    args = ap.parse_args()
    head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                          check=True, capture_output=True, text=True).stdout.strip()  # fmt: skip
    print(f"baseline {args.baseline} against this tree (HEAD {head} + work tree), "
          f"{args.variants:,} variants of payload-height-grid.toml, "
          f"{os.cpu_count()} cores; load average {_load()}")  # fmt: skip
    modes = tuple(args.modes.split(","))
    rates = {(m, t): [] for m in modes for t in ("baseline", "new")}
    with tempfile.TemporaryDirectory(prefix="hoverlta-baseline-") as tmp:
        trees = {"baseline": _export(args.baseline, Path(tmp)), "new": ROOT / "src"}
        feasible = {}
        for k in range(args.repeats):  # interleaved: the machine is shared and noisy
            order = ("baseline", "new") if k % 2 == 0 else ("new", "baseline")  # no order bias
            for mode in modes:
                for tree in order:
                    r = _measure(trees[tree], mode, args.variants, args.processes)
                    rates[(mode, tree)].append(r["rate"])
                    feasible.setdefault(tree, r["feasible"])
    med = {k: statistics.median(v) for k, v in rates.items()}
    top = {k: max(v) for k, v in rates.items()}
    labels = {"engine": "engine (arrays given)", "arrays": "arrays + engine",
              "processes": f"arrays + engine, {args.processes} processes",
              "analyze": "analyze() loop (200 variants)"}  # fmt: skip
    result = {"baseline": args.baseline, "variants": args.variants, "repeats": args.repeats}
    for mode in modes:
        b, n = med[(mode, "baseline")], med[(mode, "new")]
        bt, nt = top[(mode, "baseline")], top[(mode, "new")]
        print(f"  {labels[mode]:34s} baseline {b:12,.1f}  new {n:12,.1f} variants/s"
              f"   new / baseline = {n / b:.3f} (medians; best: {nt / bt:.3f})")  # fmt: skip
        result[f"{mode}_baseline"], result[f"{mode}_new"], result[f"{mode}_ratio"] = b, n, n / b
        result[f"{mode}_best_ratio"] = nt / bt
    print(f"  load average after: {_load()}")
    if feasible["baseline"] != feasible["new"]:
        print(f"  note: feasible variants differ: {feasible}")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
