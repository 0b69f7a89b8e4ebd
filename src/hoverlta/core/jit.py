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
  the module) and run compiled for batches of at least :data:`COMPILE_AT`
  (sweeps), where it replaces whole-array numpy passes by one pass over the
  batch in cache.

A kernel may call scalar helpers, plain functions of the same subset named by
module globals (returning floats or tuples of floats); they are compiled with it.
There is one implementation: the compiled kernel *is* the Python function,
translated. Floating-point results are the same in both modes (IEEE ``+ - * /``
and ``sqrt`` are correctly rounded; numba calls the same libm for ``math``
functions; no fast-math, no contraction to FMA), which the tests check bit for
bit (``tests/test_jit_kernels.py``). A kernel keeps the arguments of ``math``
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

__all__ = ["COMPILE_AT", "compiled", "kernel_mode", "run_kernel"]

COMPILE_AT = 512
"""Batch size from which a kernel runs compiled [-] (below it, in Python).

Loading numba and the cached machine code costs about 0.4 s per process; a
kernel in Python costs of order 10-100 us per batch element: from a few hundred
elements on, compiling pays."""

_COMPILED: dict[Callable[..., Any], Callable[..., Any]] = {}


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


def run_kernel(fn: Callable[..., Any], n: int, *args: Any) -> Any:
    """Run the loop kernel ``fn(*args)`` over a batch of ``n`` [-]: compiled or in Python.

    Parameters
    ----------
    fn : callable
        The kernel (plain Python in the numba subset; outputs among ``args``).
    n : int
        Batch size [-], which chooses the mode (:data:`COMPILE_AT`, ``HOVERLTA_JIT``).
    *args
        The kernel's arguments (numpy arrays, floats, ints).

    Returns
    -------
    Whatever ``fn`` returns.
    """
    mode = kernel_mode()
    if mode == "always" or (mode == "auto" and n >= COMPILE_AT):
        return compiled(fn)(*args)
    return fn(*args)
