"""The rotor's hover coefficients, loop kernels against the numpy code they replaced, in one run.

Run:  /work/venv/bin/python benchmarks/rotor_kernel_throughput.py [--baseline COMMIT]

The baseline is the package at ``COMMIT`` (default: the parent of the commit that
added ``core/rotor/annular_trim.py``), extracted with ``git archive`` to a
temporary directory and imported as ``hoverlta_base`` beside this tree's
``hoverlta``; both are timed in the same process, BLAS one thread, best of
``--repeats``. Timed (the same inputs for both):

``sweep, table``
    :func:`hoverlta.core.rotor.hover.hover_coefficients` as the sweep engine calls
    it on chunks of ``examples/sweeps/payload-height-grid.toml`` (every rotor
    through the blade's table, built beforehand): the stage "rotor hover
    coefficients (tables)" of ``benchmarks/where_time_goes.py``, per 1e6 variants.
``sweep, direct``
    the same with the blade's twist drawn per variant (a sweep with a random blade
    parameter trims every rotor directly: Newton on the annular model), per 1e6
    variants (measured on ``--direct`` variants).
``analyze``
    the call of ``analyze()`` of one bundled vehicle (its rotors trimmed by Newton,
    in Python: a batch of a few rotors), per call; also of the quadrotor with its
    twist as a table of three stations (the tabulated law's quadrature pieces).

The last line printed is one JSON object with the figures.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # before numpy is imported

import argparse  # noqa: E402
import importlib  # noqa: E402
import json  # noqa: E402
import re  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tarfile  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from io import BytesIO  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "examples" / "sweeps" / "payload-height-grid.toml"
CHUNK = 65536
BASE = "hoverlta_base"


def _git(*args: str) -> bytes:
    return subprocess.run(["git", "-C", str(ROOT), *args], check=True, capture_output=True).stdout


def default_baseline() -> str:
    """The parent of the commit that added the annular trim kernel (or HEAD before it)."""
    added = _git("log", "-1", "--format=%H", "--diff-filter=A", "--",
                 "src/hoverlta/core/rotor/annular_trim.py").decode().strip()  # fmt: skip
    return f"{added}^" if added else "HEAD"


def import_baseline(commit: str, into: Path) -> str:
    """Extract ``src/hoverlta`` at ``commit`` as the package ``hoverlta_base``; its hash."""
    sha = _git("rev-parse", commit).decode().strip()
    with tarfile.open(fileobj=BytesIO(_git("archive", sha, "src/hoverlta"))) as tar:
        tar.extractall(into, filter="data")
    pkg = into / BASE
    (into / "src" / "hoverlta").rename(pkg)
    pattern = re.compile(r"\b(from|import) hoverlta(?=[.\s])")
    for path in pkg.rglob("*.py"):
        path.write_text(pattern.sub(rf"\1 {BASE}", path.read_text()))
    sys.path.insert(0, str(into))
    return sha


def best_of(fn, repeats: int, inner: int = 1) -> float:
    """Best time of ``inner`` calls of ``fn`` over ``repeats`` repeats, per call [s]."""
    fn()
    best = np.inf
    for _ in range(repeats):
        t = time.perf_counter()
        for _ in range(inner):
            fn()
        best = min(best, (time.perf_counter() - t) / inner)
    return best


def hover_arguments(block_of) -> tuple[tuple, dict]:
    """The arguments ``core.hover.evaluate`` passes to ``hover_coefficients`` for a block."""
    from hoverlta.core import hover

    seen: dict = {}
    inner = hover.hover_coefficients

    def spy(*args, **kwargs):
        seen.setdefault("call", (args, kwargs))
        return inner(*args, **kwargs)

    hover.hover_coefficients = spy
    try:
        with np.errstate(all="ignore"):
            block_of()
    except Exception:  # noqa: BLE001 - only the arguments are needed, taken before
        if "call" not in seen:
            raise
    finally:
        hover.hover_coefficients = inner
    args, kwargs = seen["call"]
    return args, {k: v for k, v in kwargs.items() if k not in ("table_of", "direct")}


def sweep_arguments(n: int, random_twist: bool) -> list[tuple[tuple, dict]]:
    """``hover_coefficients`` arguments of the grid sweep's chunks (of ``n`` variants)."""
    from hoverlta.core import hover
    from hoverlta.sweeps.parse import load_sweep
    from hoverlta.sweeps.variants import chunk_arrays, parameter_values

    spec = load_sweep(SPEC)
    rng = np.random.default_rng(0)
    out = []
    for a in range(0, n, CHUNK):
        b = min(a + CHUNK, n)
        arrays = chunk_arrays(spec.bases[0], parameter_values(spec, a, b), b - a)
        args, kwargs = hover_arguments(
            lambda arrays=arrays: hover.evaluate(hover.VariantBlock(arrays, slice(0, arrays.size)))
        )
        kwargs["tables"] = None  # every blade through its table, as the engine's sweeps
        if random_twist:
            twist = np.broadcast_to(kwargs["twist"], args[0].shape)
            kwargs["twist"] = twist * rng.uniform(0.8, 1.2, (1, twist.shape[1]))
            kwargs["tables"] = frozenset()  # a random blade: every rotor trimmed directly
        out.append((args, kwargs))
    return out


TABULATED = "quadrotor, tabulated twist"
"""The bundled quadrotor with its blade's twist given as a table of three stations."""


def analyze_arguments(name: str) -> tuple[tuple, dict]:
    """``hover_coefficients`` arguments of ``analyze()`` of a bundled vehicle (or TABULATED)."""
    from hoverlta.analysis.hover import analyze
    from hoverlta.model.loader import bundled_text, load_vehicle, read_vehicle_text

    if name == TABULATED:
        text = bundled_text("quadrotor").replace('twist_law = "hyperbolic"',
                                                 'twist_law = "tabulated"')  # fmt: skip
        table = 'twist_table = [[0.0, "0 deg"], [0.5, "-5 deg"], [1.0, "-10 deg"]]'
        text = re.sub(r'^twist = "6\.5 deg".*$', table, text, flags=re.M)
        vehicle = read_vehicle_text(text, "tabulated.toml")
    else:
        vehicle = load_vehicle(name)
    return hover_arguments(lambda: analyze(vehicle))


def stage(calls: list[tuple[tuple, dict]], repeats: int, inner: int = 1) -> dict[str, float]:
    """Seconds per pass over ``calls`` with the baseline's and this tree's modules."""
    from hoverlta.core.rotor import hover as new

    old = importlib.import_module(f"{BASE}.core.rotor.hover")
    out = {}
    for label, mod in (("baseline", old), ("kernels", new)):
        given = {"table_of": mod.rotor_table, "direct": mod.direct_trim}
        bound = [(a, {**k, **given}) for a, k in calls]

        def run(mod=mod, bound=bound):
            for a, k in bound:
                mod.hover_coefficients(*a, **k)

        out[label] = best_of(run, repeats, inner)
    return out


def same_results(calls: list[tuple[tuple, dict]]) -> float:
    """Largest difference of the quantities, baseline vs kernels, relative to each's scale."""
    from hoverlta.core.rotor import hover as new

    old = importlib.import_module(f"{BASE}.core.rotor.hover")
    worst = 0.0
    for a, k in calls:
        ro, _ = old.hover_coefficients(*a, **k, table_of=old.rotor_table, direct=old.direct_trim)
        rn, _ = new.hover_coefficients(*a, **k)
        for q, v in rn.items():
            scale = max(float(np.max(np.abs(v))), 1e-300)
            worst = max(worst, float(np.max(np.abs(v - ro[q]))) / scale)
    return worst


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default=None, help="commit of the numpy version")
    ap.add_argument("--variants", type=int, default=262_144, help="table sweep variants")
    ap.add_argument("--direct", type=int, default=16_384, help="direct-trim sweep variants")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    commit = args.baseline or default_baseline()
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    result: dict = {}
    with tempfile.TemporaryDirectory() as tmp:
        sha = import_baseline(commit, Path(tmp))
        print(f"baseline {commit} = {sha[:10]} (as {BASE}) vs this tree")
        result["baseline"] = sha
        for label, n, random_twist in (("table", args.variants, False),
                                        ("direct", args.direct, True)):  # fmt: skip
            calls = sweep_arguments(n, random_twist)
            t = stage(calls, args.repeats)  # the first pass builds the tables, compiles
            diff = same_results(calls)
            per = 1e6 / n
            print(f"sweep, {label} ({n:,} variants, 4 rotors each): baseline "
                  f"{t['baseline'] * per:.3f} s per 1e6 variants, kernels {t['kernels'] * per:.3f}"
                  f" ({t['baseline'] / t['kernels']:.1f}x); largest difference {diff:.1e} of "
                  "each quantity's scale")  # fmt: skip
            result[f"sweep_{label}_s_per_1e6"] = {k: v * per for k, v in t.items()}
            result[f"sweep_{label}_difference"] = diff
        for name in ("birotor", "trirotor", "quadrotor", TABULATED):
            call = analyze_arguments(name)
            t = stage([call], args.repeats, inner=200)
            diff = same_results([call])
            us = {k: v * 1e6 for k, v in t.items()}
            print(f"analyze {name} ({call[0][0].size} rotors, Python): baseline "
                  f"{us['baseline']:.0f} us per call, kernels {us['kernels']:.0f} us "
                  f"({us['baseline'] / us['kernels']:.2f}x); difference {diff:.1e}")  # fmt: skip
            result[f"analyze_{re.sub(r'[, ]+', '_', name)}_us"] = us
    print(f"numba imported: {'numba' in sys.modules} (the sweeps compile the kernels)")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
