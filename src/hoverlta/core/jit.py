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

Which mode runs is a cost estimate (:func:`compiles`): a batch's time in Python
(``n`` times the kernel's :func:`python_seconds` per element) against what
compiling costs this process: :data:`LOAD_SECONDS` while numba is not loaded,
:data:`CACHED_LOAD_SECONDS` for one more cached kernel once it is, nothing for
a kernel already compiled. So ``analyze`` of one vehicle never loads numba, a
sweep of a million variants compiles everything, and a small sweep loads numba
only if its batches would take longer in Python. The choice changes the time,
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

DEFAULT_PYTHON_SECONDS = 20e-6
"""A kernel's time per batch element in Python when it does not state its own [s]."""

_COMPILED: dict[Callable[..., Any], Callable[..., Any]] = {}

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
    """Whether ``run_kernel(fn, n, ...)`` runs compiled (``HOVERLTA_JIT``, then the cost).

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
    in_python = n * getattr(fn, "python_seconds", DEFAULT_PYTHON_SECONDS)
    return in_python >= (CACHED_LOAD_SECONDS if _COMPILED else LOAD_SECONDS)


def kernel_mode() -> str:
    """``auto`` (default), ``never`` or ``always``, from ``HOVERLTA_JIT``."""
    mode = os.environ.get("HOVERLTA_JIT", "auto").strip().lower()
    return mode if mode in ("never", "always") else "auto"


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
    if compiles(fn, n):
        return compiled(fn)(*args)
    return fn(*args)
