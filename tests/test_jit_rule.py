"""The cost rule of the loop kernels (hoverlta.core.jit.compiles): Python until it has paid."""

from __future__ import annotations

import numpy as np
import pytest

from hoverlta.core import jit


@jit.python_seconds(0.3)
def _slow_kernel(x, out):  # a kernel said to cost 0.3 s per element in Python
    for i in range(x.shape[0]):
        out[i] = 2.0 * x[i] + 1.0


def _fresh(monkeypatch, cached: bool, numba_loaded: bool) -> None:
    """This process as if no kernel had run: nothing spent, nothing compiled (or one other)."""
    monkeypatch.delenv("HOVERLTA_JIT", raising=False)
    monkeypatch.setattr(jit, "_SPENT", {})
    monkeypatch.setattr(jit, "_COMPILED", {print: print} if numba_loaded else {})
    monkeypatch.setattr(jit, "_CACHED", {_slow_kernel: cached})


def test_numba_load_is_paid_by_the_spending_of_all_kernels(monkeypatch):
    def other():
        pass

    _fresh(monkeypatch, cached=True, numba_loaded=False)
    assert not jit.compiles(_slow_kernel, 1)  # 0.3 s pays its 5 ms load, not numba's 0.5 s
    jit._SPENT[other] = 0.2  # other kernels have spent 0.2 s in Python: 0.5 s in all
    assert jit.compiles(_slow_kernel, 1)
    _fresh(monkeypatch, cached=False, numba_loaded=False)
    jit._SPENT[other] = 0.2
    assert not jit.compiles(_slow_kernel, 3)  # 0.9 s of its own < 1 s to compile it
    assert jit.compiles(_slow_kernel, 4)


def test_an_uncached_kernel_waits_for_its_compile_time(monkeypatch):
    _fresh(monkeypatch, cached=False, numba_loaded=True)
    below = int(jit.COMPILE_SECONDS / 0.3)  # 3 elements: 0.9 s < 1 s
    assert not jit.compiles(_slow_kernel, below)
    assert jit.compiles(_slow_kernel, below + 1)
    _fresh(monkeypatch, cached=True, numba_loaded=True)
    assert jit.compiles(_slow_kernel, 1)  # cached: 0.3 s of Python pays its 5 ms load


def test_calls_in_python_add_up_until_the_kernel_compiles(monkeypatch):
    _fresh(monkeypatch, cached=False, numba_loaded=True)
    x = np.arange(1.0, 4.0)
    runs = []
    for _ in range(6):  # batches of one: 0.3 s each in the estimate
        out = np.empty(1)
        jit.run_kernel(_slow_kernel, 1, x[:1], out)
        runs.append((_slow_kernel in jit._COMPILED, float(out[0])))
    # three calls (0.9 s) in Python, the fourth reaches the 1 s compile cost; the same numbers
    assert [c for c, _ in runs] == [False, False, False, True, True, True]
    assert {v for _, v in runs} == {3.0}
    assert jit._SPENT[_slow_kernel] == pytest.approx(0.9)


@pytest.mark.parametrize("mode", ["never", "always"])
def test_environment_overrides_the_rule_and_spends_nothing(monkeypatch, mode):
    _fresh(monkeypatch, cached=False, numba_loaded=True)
    monkeypatch.setenv("HOVERLTA_JIT", mode)
    assert jit.compiles(_slow_kernel, 10**9) == (mode == "always")
    assert jit.compiles(_slow_kernel, 0) == (mode == "always")
    out = np.empty(1)
    jit.run_kernel(_slow_kernel, 1, np.ones(1), out)
    assert out[0] == 3.0 and _slow_kernel not in jit._SPENT


def test_cache_index_found_once_a_kernel_has_been_compiled(monkeypatch):
    monkeypatch.setenv("HOVERLTA_JIT", "always")
    out = np.empty(1)
    jit.run_kernel(_slow_kernel, 1, np.ones(1), out)  # numba compiles it and writes its cache
    assert out[0] == 3.0
    jit._CACHED.pop(_slow_kernel, None)
    assert jit._cached(_slow_kernel)  # its index, in this module's __pycache__

    def never_compiled():
        pass

    assert not jit._cached(never_compiled)
