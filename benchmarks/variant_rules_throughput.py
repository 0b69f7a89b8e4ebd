"""Cost of building sweep variants: this tree against a baseline commit, in the same run.

Run:  /work/venv/bin/python benchmarks/variant_rules_throughput.py --baseline COMMIT
      [--current COMMIT] [--rounds 5]

The baseline's ``src`` (and with ``--current`` another commit's, instead of
this working tree) is exported with ``git archive`` into a temporary
directory; each round runs one worker process per tree, alternating (the
machine is shared: the figures move with its load, their ratio much less).
Every worker times, on one process, with BLAS limited to one thread:

``arrays``
    building the variants of a chunk (parameter values and
    :func:`hoverlta.sweeps.variants.chunk_arrays`), 65536 variants of
    ``examples/sweeps/payload-height-grid.toml`` (quadrotor: payload x Z_B x
    rotor height; nothing computed from geometry varies);
``chunk``
    the whole evaluation of such a chunk as ``hoverlta sweep`` runs it
    (:func:`hoverlta.sweeps.variants.range_table`: variants, bounds,
    engine, Arrow table);
``geometry``
    ``range_table`` of 16384 variants of the metric example over tail arm,
    density and hull scale (the fins', hull's and tail's added masses vary per
    variant: recomputed from each variant's geometry since the variant rules
    are one, scaled from the base before).

The medians of the rounds are printed per tree in variants/s, then the ratio
this tree / baseline; the last line is one JSON object with the figures.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # before numpy is imported

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
GRID = ROOT / "examples" / "sweeps" / "payload-height-grid.toml"
METRIC = ROOT / "examples" / "metric-quadrotor.toml"
CHUNK = 65536
GEOMETRY = f"""[sweep]
name = "geometry"
base = "{METRIC}"

[[parameters]]
name = "tail_arm"
start = "40 m"
stop = "58 m"
num = 64

[[parameters]]
name = "density"
start = "1.0 kg/m^3"
stop = "1.2 kg/m^3"
num = 16

[[parameters]]
name = "hull_scale"
start = 0.98
stop = 1.02
num = 16
"""


def _best(f, repeats: int = 3) -> float:
    """The shortest of ``repeats`` timings of ``f()`` [s]."""
    out = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        out.append(time.perf_counter() - t)
    return min(out)


def worker() -> None:
    """Time the three cases with the hoverlta on ``sys.path``; print one JSON line."""
    try:  # the sweep package of this tree, or where a baseline before the layout of issue 13 had it
        from hoverlta.sweeps.parse import load_sweep, read_sweep_text
        from hoverlta.sweeps.runner import _limit_blas
        from hoverlta.sweeps.variants import chunk_arrays, parameter_values, range_table
    except ModuleNotFoundError:
        from hoverlta.analysis.sweep.runner import _limit_blas
        from hoverlta.analysis.sweep.variants import chunk_arrays, parameter_values, range_table
        from hoverlta.model.sweep_spec import load_sweep, read_sweep_text

    _limit_blas()
    grid = load_sweep(GRID)
    geometry = read_sweep_text(GEOMETRY, "geometry.toml")
    starts = [k * CHUNK for k in (1, 5, 9)]
    range_table(grid, 0, 8192)  # rotor table, caches
    range_table(geometry, 0, 1024)

    def arrays():
        for s in starts:
            chunk_arrays(grid.bases[0], parameter_values(grid, s, s + CHUNK), CHUNK)

    def chunks():
        for s in starts:
            range_table(grid, s, s + CHUNK)

    n_geo = min(16384, geometry.size)
    rates = {
        "arrays": len(starts) * CHUNK / _best(arrays),
        "chunk": len(starts) * CHUNK / _best(chunks),
        "geometry": n_geo / _best(lambda: range_table(geometry, 0, n_geo)),
    }
    print(json.dumps(rates))


def _export(commit: str, into: Path) -> Path:
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", commit, "src"], check=True,
                             capture_output=True).stdout  # fmt: skip
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive, check=True)
    return into / "src"


def _run(src: Path) -> dict[str, float]:
    env = dict(os.environ, PYTHONPATH=str(src))
    out = subprocess.run([sys.executable, __file__, "--worker"], env=env, check=True,
                         capture_output=True, text=True).stdout  # fmt: skip
    return json.loads(out.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", help="the commit to compare with (e.g. HEAD~1)")
    ap.add_argument("--current", help="a commit to time instead of this working tree")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        worker()
        return
    if not args.baseline:
        ap.error("--baseline COMMIT is required")
    with tempfile.TemporaryDirectory() as tmp:
        current = ROOT / "src"
        if args.current:
            (Path(tmp) / "current").mkdir()
            current = _export(args.current, Path(tmp) / "current")
        (Path(tmp) / "baseline").mkdir()
        trees = {"baseline": _export(args.baseline, Path(tmp) / "baseline"), "this tree": current}
        rates: dict[str, list[dict[str, float]]] = {k: [] for k in trees}
        for _ in range(args.rounds):
            for name, src in trees.items():
                rates[name].append(_run(src))
    med = {name: {k: statistics.median(r[k] for r in runs) for k in runs[0]}
           for name, runs in rates.items()}  # fmt: skip
    what = args.current or "the working tree"
    print(f"{what} against {args.baseline}; medians of {args.rounds} alternating rounds, "
          "one process")
    for case in med["baseline"]:
        b, t = med["baseline"][case], med["this tree"][case]
        print(f"  {case:9s} baseline {b:12,.0f}  this tree {t:12,.0f} variants/s"
              f"  ratio {t / b:5.2f}")  # fmt: skip
    print(json.dumps({"baseline": args.baseline, "current": what, "medians": med}))


if __name__ == "__main__":
    main()
