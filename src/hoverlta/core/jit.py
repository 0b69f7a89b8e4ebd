"""Loop kernels of the core: one source, run by Python for small batches, compiled for large.

Some of the core's equations are written as *loop kernels*: plain Python
functions that loop over the leading batch dimension of their array arguments
and do scalar arithmetic (``math`` functions, indexing, no allocation: outputs
are arrays the caller passes in). The same function is

- run as it is by the Python interpreter for small batches (``analyze`` of one
  vehicle, a report's few vehicles): no compiler is imported, so the command
  line starts as fast as before (``tests/test_cli_startup.py``), and at a batch
  of one scalar Python is faster than a thousand small numpy operations;
- compiled by numba (``njit(cache=True)``, once per installation, cached beside
  the module) and run compiled where that pays (sweeps), replacing whole-array
  numpy passes by one pass over the batch in cache.

Which mode runs is a cost rule (:func:`compiles`), the ski-rental rule: a
kernel runs in Python, each call adding its estimated time (``n`` times the
kernel's :func:`python_seconds` per element) to what this process has spent on
it, until that spending, this call included, reaches what compiling would cost
this process: :data:`LOAD_SECONDS` to import numba (shared by all kernels: the
spending of every kernel counts against it) and, per kernel,
:data:`CACHED_LOAD_SECONDS` if its compiled form is cached on disk or
:data:`COMPILE_SECONDS` if numba would have to compile it. From then on it runs
compiled. So ``analyze`` of one vehicle never loads numba, a sweep of a million
variants compiles everything in its first batch, and a loop of ``analyze``
calls runs in Python until its kernels' time in Python has paid for loading
them (a few hundred vehicles), compiled after: never more than about twice the
cheaper of the two choices made in hindsight. The choice changes the time,
never the numbers.

A kernel may call scalar helpers, plain functions of the same subset named by
module globals (returning floats or tuples of floats); they are compiled with it.
There is one implementation: the compiled kernel *is* the Python function,
translated. Floating-point results are the same in both modes (IEEE ``+ - * /``
and ``sqrt`` are correctly rounded; numba calls the same libm for ``math``
functions; no fast-math, no contraction to FMA), which the tests check bit for
bit (``tests/test_jit_*.py``). A kernel keeps the arguments of ``math``
functions inside their domains and divides only by nonzero numbers (Python raises
where compiled code returns ``nan``/``inf``), so both modes also fail alike: never.
``HOVERLTA_JIT=never`` runs every kernel in
Python, ``always`` compiles every call (used by the tests to compare the modes).
"""

from __future__ import annotations

import os
import types
from collections.abc import Callable
from typing import Any

__all__ = [
    "CACHED_LOAD_SECONDS",
    "COMPILE_SECONDS",
    "DEFAULT_PYTHON_SECONDS",
    "LOAD_SECONDS",
    "batch_empty",
    "compiled",
    "compiles",
    "kernel_mode",
    "python_seconds",
    "run_kernel",
]

LOAD_SECONDS = 0.5
"""What a process pays to import numba and load its first cached kernel [s]
(measured 0.4-0.9 s on the 2-core machine)."""

CACHED_LOAD_SECONDS = 0.005
"""What one more cached kernel costs to load once numba is loaded [s] (2-5 ms)."""

COMPILE_SECONDS = 1.0
"""What numba takes to compile a kernel not cached on disk [s] (0.3-3 s, with its helpers)."""

DEFAULT_PYTHON_SECONDS = 20e-6
"""A kernel's time per batch element in Python when it does not state its own [s]."""

_COMPILED: dict[Callable[..., Any], Callable[..., Any]] = {}

_SPENT: dict[Callable[..., Any], float] = {}
"""Per kernel, its estimated time in Python in this process so far [s]."""

_CACHED: dict[Callable[..., Any], bool] = {}

_MODE: list[str | None] = [None, "auto"]  # HOVERLTA_JIT as last read, and its mode

_F = Callable[..., Any]


def python_seconds(seconds: float) -> Callable[[_F], _F]:
    """Decorator: the kernel's measured time per batch element in Python [s].

    Returns the function itself (a plain function, as numba needs), marked with
    the attribute ``python_seconds`` that :func:`compiles` reads.
    """

    def mark(fn: _F) -> _F:
        fn.python_seconds = float(seconds)  # type: ignore[attr-defined]
        return fn

    return mark


def compiles(fn: Callable[..., Any], n: int) -> bool:
    """Whether ``run_kernel(fn, n, ...)`` runs compiled (``HOVERLTA_JIT``, then the cost rule).

    Parameters
    ----------
    fn : callable
        The kernel.
    n : int
        Batch size [-].
    """
    mode = kernel_mode()
    if mode != "auto":
        return mode == "always"
    if fn in _COMPILED:
        return True
    rent = _SPENT.get(fn, 0.0) + _python_estimate(fn, n)
    if rent < (CACHED_LOAD_SECONDS if _cached(fn) else COMPILE_SECONDS):
        return False
    return bool(_COMPILED) or rent + sum(_SPENT.values()) - _SPENT.get(fn, 0.0) >= LOAD_SECONDS


def _python_estimate(fn: Callable[..., Any], n: int) -> float:
    """The kernel's estimated time in Python for a batch of ``n`` [s]."""
    return n * getattr(fn, "python_seconds", DEFAULT_PYTHON_SECONDS)


def _cached(fn: Callable[..., Any]) -> bool:
    """Whether numba's cache beside ``fn``'s module holds it, as far as a file's age tells.

    Checks for numba's index file of ``fn`` in the module's ``__pycache__`` (numba's
    default place when the package directory is writable; elsewhere this says
    "not cached" and the rule waits longer than needed), without importing numba.
    An index made from another version of the source (numba compares a hash of
    its text) is taken as cached: an installed package's sources do not change.
    """
    out = _CACHED.get(fn)
    if out is None:
        import sys
        from pathlib import Path

        code = fn.__code__
        path = Path(code.co_filename)
        name = (
            f"{path.stem}.{fn.__qualname__}-{code.co_firstlineno}"
            f".py{sys.version_info[0]}{sys.version_info[1]}.nbi"
        )
        out = _CACHED[fn] = (path.parent / "__pycache__" / name).is_file()
    return out


def kernel_mode() -> str:
    """``auto`` (default), ``never`` or ``always``, from ``HOVERLTA_JIT``."""
    raw = os.environ.get("HOVERLTA_JIT")
    if raw != _MODE[0]:
        mode = (raw or "auto").strip().lower()
        _MODE[:] = [raw, mode if mode in ("never", "always") else "auto"]
    return _MODE[1]  # type: ignore[return-value]


def compiled(fn: Callable[..., Any]) -> Callable[..., Any]:
    """The numba-compiled form of the loop kernel ``fn`` (compiled once, cached on disk).

    Plain Python functions that ``fn`` calls by a global name (scalar helpers of
    the same subset, e.g. a quadratic's roots) are compiled too and called
    compiled: ``fn`` is compiled with those globals bound to their compiled forms.
    """
    out = _COMPILED.get(fn)
    if out is None:
        from numba import njit  # only here: importing numba costs ~0.2 s

        names = fn.__globals__
        helpers = {
            name: compiled(names[name])
            for name in fn.__code__.co_names
            if isinstance(names.get(name), types.FunctionType)
        }
        source = fn
        if helpers:
            source = types.FunctionType(
                fn.__code__, {**names, **helpers}, fn.__name__, fn.__defaults__, fn.__closure__
            )
            source.__qualname__, source.__module__ = fn.__qualname__, fn.__module__
        out = njit(cache=True, nogil=True, error_model="numpy")(source)
        _COMPILED[fn] = out
    return out


def batch_empty(lead: tuple[int, ...], nb: int) -> Any:
    """An uninitialised float64 array ``lead + (nb,)`` (a view), its rows an odd number of
    cache lines apart.

    A kernel that loops over the batch reads and writes many rows at once; rows a power
    of two bytes apart (a batch of 8192) fall into the same cache sets and evict each
    other (measured: the paper's models 1.18 ms vs 0.41 ms per 8192 vehicles). Batches
    below 64 are not padded (one vehicle: the rows are C-contiguous).
    """
    import numpy as np

    if nb < 64:
        return np.empty(lead + (nb,))
    lines = -(-nb // 8)
    return np.empty(lead + ((lines | 1) * 8,))[..., :nb]


def run_kernel(fn: Callable[..., Any], n: int, *args: Any) -> Any:
    """Run the loop kernel ``fn(*args)`` over a batch of ``n`` [-]: compiled or in Python.

    Parameters
    ----------
    fn : callable
        The kernel (plain Python in the numba subset; outputs among ``args``).
    n : int
        Batch size [-], which with the kernel's cost chooses the mode (:func:`compiles`).
    *args
        The kernel's arguments (numpy arrays, floats, ints).

    Returns
    -------
    Whatever ``fn`` returns.
    """
    out = _COMPILED.get(fn)
    if out is not None and _MODE[1] != "never" and os.environ.get("HOVERLTA_JIT") == _MODE[0]:
        return out(*args)  # the common case first, cheaply
    if compiles(fn, n):
        return compiled(fn)(*args)
    if kernel_mode() == "auto":
        _SPENT[fn] = _SPENT.get(fn, 0.0) + _python_estimate(fn, n)
    return fn(*args)
