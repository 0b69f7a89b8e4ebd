"""Where the time of the sweep engine and of ``analyze()`` goes, stage by stage, in one run.

Run:  /work/venv/bin/python benchmarks/where_time_goes.py [--variants 262144] [--analyze 300]

The stages are timed by wrapping the functions the engine and ``analyze`` call (in
the modules that call them; inclusive times, so a stage contains the stages it
calls, and the wrappers add about a microsecond per call):

``engine``
    :func:`hoverlta.sweeps.engine.evaluate_sweep` on chunks of 65536 variants of
    ``examples/sweeps/payload-height-grid.toml`` whose arrays are built beforehand,
    one process, BLAS one thread, after a warm-up (the rotor table). Beside it, in
    the same run, batched ``numpy.linalg.eigvals`` of the same variants' two 4x4
    matrices (what ``benchmarks/sweep_throughput.py`` compares with).
``analyze``
    ``analyze(v)`` with its named modes and control sensitivities, for the bundled
    trirotor, repeated (the loop of ``benchmarks/sweep_throughput.py`` without the
    variant's vehicle file).

Seconds per million variants (engine) and microseconds per call (analyze) are
printed per stage with the share of the total, and the load average; the last line
is one JSON object.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # before numpy is imported

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from collections import defaultdict  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

SPEC = Path(__file__).resolve().parents[1] / "examples" / "sweeps" / "payload-height-grid.toml"
CHUNK = 65536

_spent: dict[str, float] = defaultdict(float)
_calls: dict[str, int] = defaultdict(int)
_wrapped: list[tuple[object, str, object]] = []
_order: list[str] = []  # labels in the order wrapped: a stage before the stages it calls


def _wrap(module, name: str, label: str) -> None:
    """Replace ``module.name`` by a timed wrapper that adds to ``_spent[label]``."""
    inner = getattr(module, name)

    def timed(*args, **kwargs):
        t = time.perf_counter()
        try:
            return inner(*args, **kwargs)
        finally:
            _spent[label] += time.perf_counter() - t
            _calls[label] += 1

    _wrapped.append((module, name, inner))
    _order.append(label)
    setattr(module, name, timed)


def _unwrap() -> None:
    _order.clear()
    while _wrapped:
        module, name, inner = _wrapped.pop()
        setattr(module, name, inner)


def _reset() -> None:
    _spent.clear()
    _calls.clear()


def _sweep_modules():
    try:  # the sweep package of this tree, or where it was before the layout of issue 13
        from hoverlta.sweeps import engine
        from hoverlta.sweeps.parse import load_sweep
        from hoverlta.sweeps.variants import chunk_arrays, parameter_values
    except ModuleNotFoundError:
        from hoverlta.analysis.sweep import engine
        from hoverlta.analysis.sweep.variants import chunk_arrays, parameter_values
        from hoverlta.model.sweep_spec import load_sweep
    return engine, load_sweep, chunk_arrays, parameter_values


def engine_stages(n: int, repeats: int) -> dict:
    from hoverlta.core import hover, paper_modes

    engine, load_sweep, chunk_arrays, parameter_values = _sweep_modules()
    spec = load_sweep(SPEC)
    chunks = [(s, min(s + CHUNK, n)) for s in range(0, n, CHUNK)]
    pre = [chunk_arrays(spec.bases[0], parameter_values(spec, a, b), b - a) for a, b in chunks]
    engine.evaluate_sweep(pre[0])  # warm-up: the rotor table
    # the paper's 4x4 matrices of the same variants, for numpy's eigvals
    mats = []
    for a in pre:
        with np.errstate(all="ignore"):
            h = hover.evaluate(hover.VariantBlock(a, slice(0, a.size)))
        ok = h.status == hover.OK
        mats += [h.model.longitudinal[0][ok], h.model.lateral[0][ok]]
    stack = np.concatenate(mats)
    _wrap(engine, "evaluate", "hover core (core.hover.evaluate)")
    _wrap(hover, "hover_coefficients", "  rotor hover coefficients (tables)")
    _wrap(hover, "paper_model", "  paper's models (Eqs. 8-9)")
    _wrap(hover, "standard_mixings", "  Table 2 mixings")
    _wrap(hover, "mass_properties", "  mass properties, DCs")
    _wrap(hover, "validity", "  input checks")
    _wrap(hover, "thrust_distribution", "  thrust trim")
    _wrap(engine, "paper_modes", "modes (core.paper_modes)")
    _wrap(paper_modes, "eigvals3", "  3x3 eigenvalues (core.eig4)")
    _wrap(engine, "put_control_sensitivities", "control sensitivity columns")
    _wrap(engine, "put_max_thrust", "maximum thrusts")
    best_total, best = np.inf, {}
    for _ in range(repeats):
        _reset()
        t = time.perf_counter()
        for a in pre:
            engine.evaluate_sweep(a)
        total = time.perf_counter() - t
        if total < best_total:
            best_total, best = total, {k: _spent[k] for k in _order}
    _unwrap()
    t_np = np.inf
    for _ in range(repeats):
        t = time.perf_counter()
        np.linalg.eigvals(stack)
        t_np = min(t_np, time.perf_counter() - t)
    per = 1e6 / n
    print(f"engine, {n:,} variants, one process (best of {repeats}): "
          f"{n / best_total:,.0f} variants/s")  # fmt: skip
    for label, s in best.items():
        print(f"  {label:40s} {s * per:7.3f} s per 1e6 variants  {100 * s / best_total:5.1f} %")
    rest = best_total - sum(s for k, s in best.items() if not k.startswith("  "))
    print(f"  {'the rest (columns, checks, names)':40s} {rest * per:7.3f} s per 1e6 variants  "
          f"{100 * rest / best_total:5.1f} %")  # fmt: skip
    np_rate = stack.shape[0] / 2 / t_np
    print(f"  numpy eigvals of the same 4x4 matrices (2 per variant): {np_rate:,.0f} variants/s"
          f" = {t_np * 1e6 / (stack.shape[0] / 2):.3f} s per 1e6 variants; "
          f"engine / numpy = {n / best_total / np_rate:.2f} (one process)")  # fmt: skip
    return {"engine_variants_per_s": n / best_total, "numpy_eigvals_variants_per_s": np_rate,
            "engine_stages_s_per_1e6": {k.strip(): s * per for k, s in best.items()}}  # fmt: skip


def analyze_stages(calls: int, repeats: int) -> dict:
    from hoverlta.analysis import hover as ah
    from hoverlta.core import hover
    from hoverlta.model.loader import load_vehicle

    v = load_vehicle("trirotor")

    def once():
        a = ah.analyze(v)
        _ = a.modes
        _ = a.control_sensitivity()

    for _ in range(20):
        once()
    _wrap(ah, "vehicle_arrays", "vehicle arrays (added masses, stacking)")
    _wrap(ah, "evaluate", "hover core (core.hover.evaluate)")
    _wrap(hover, "hover_coefficients", "  rotor trim (Newton on the annular model)")
    _wrap(hover, "paper_model", "  paper's models (Eqs. 8-9)")
    _wrap(hover, "standard_mixings", "  Table 2 mixings")
    _wrap(hover, "mass_properties", "  mass properties, DCs")
    _wrap(hover, "validity", "  input checks")
    _wrap(hover, "thrust_distribution", "  thrust trim")
    _wrap(ah, "paper_modes", "modes: roots, names (core.paper_modes)")
    _wrap(ah, "axis_mode_list", "modes: eigenvectors, participation")
    # all mixings in one array (sensitivity_table), all at once (sensitivities), or one call
    # per mixing before (accelerations)
    _wrap(ah, next(f for f in ("sensitivity_table", "sensitivities", "accelerations")
                   if hasattr(ah, f)), "control sensitivity")  # fmt: skip
    best_total, best = np.inf, {}
    for _ in range(repeats):
        _reset()
        t = time.perf_counter()
        for _ in range(calls):
            once()
        total = time.perf_counter() - t
        if total < best_total:
            best_total, best = total, {k: _spent[k] for k in _order}
    _unwrap()
    us = 1e6 / calls
    print(f"analyze() + modes + control sensitivity, trirotor, {calls} calls (best of {repeats}): "
          f"{calls / best_total:,.0f} calls/s, {best_total * us:,.0f} us per call")  # fmt: skip
    for label, s in best.items():
        print(f"  {label:44s} {s * us:7.0f} us  {100 * s / best_total:5.1f} %")
    rest = best_total - sum(s for k, s in best.items() if not k.startswith("  "))
    print(f"  {'the rest (result object, Python)':44s} {rest * us:7.0f} us  "
          f"{100 * rest / best_total:5.1f} %")  # fmt: skip
    return {"analyze_calls_per_s": calls / best_total,
            "analyze_stages_us": {k.strip(): s * us for k, s in best.items()}}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variants", type=int, default=262_144)
    ap.add_argument("--analyze", type=int, default=300, help="calls of analyze() per repeat")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    result = analyze_stages(args.analyze, args.repeats)
    result.update(engine_stages(args.variants, args.repeats))
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
