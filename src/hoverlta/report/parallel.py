"""Draw a report's figures in forked worker processes, one per core.

One reason: drawing (text layout and rasterising in matplotlib) is most of a
report's time and each figure is independent, so two cores halve it. The
workers are forked after the analyses are computed, so they inherit them;
where fork is not available (or with one worker) the figures are drawn one
after the other. The figures come back in the order of the specs.

The workers end with the report, however it ends: on Linux the kernel kills
each one when its parent dies (``prctl(PR_SET_PDEATHSIG, SIGKILL)``, set in
the worker's initializer), elsewhere (and as a second guard) a thread in the
worker ends it within half a second of its parent's death. Ctrl-C is left to
the parent (the workers ignore SIGINT): it stops the pool, kills the workers
still drawing, and the interrupted report leaves nothing behind.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["FigureSpec", "default_workers", "draw_figures", "png_svg"]


@dataclass(frozen=True)
class FigureSpec:
    """One figure of a report.

    Attributes
    ----------
    stem : str
        File name without suffix.
    title, caption : str
        Short title (progress) and caption (page).
    section : str
        Where it goes on the page.
    draw : callable
        ``draw(ctx, path_stem) -> (png_path, svg_path)``; ``ctx`` is what the
        report draws from (the paper's analyses, or one vehicle's).
    """

    stem: str
    title: str
    caption: str
    section: str
    draw: Callable[[Any, Path], tuple[Path, Path]]


def png_svg(paths: Sequence[Path]) -> tuple[Path, Path]:
    """The PNG and the SVG among the files a figure writer returned."""
    png = next(p for p in paths if p.suffix == ".png")
    svg = next(p for p in paths if p.suffix == ".svg")
    return png, svg


#: (specs, context) of the current drawing, inherited by the forked workers
_WORK: tuple[Sequence[Any], Any] | None = None


def default_workers() -> int:
    """Processes for drawing: ``HOVERLTA_WORKERS`` or the available cores (at most 4)."""
    env = os.environ.get("HOVERLTA_WORKERS")
    if env is not None and env.strip().isdigit() and int(env) >= 1:
        return int(env)
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(4, cores or 1))


#: how often a worker checks that its parent lives (where the kernel cannot tell it) [s]
WATCH_INTERVAL = 0.5

_PR_SET_PDEATHSIG = 1


def _watch_parent(parent: int) -> None:
    """Worker thread: end this process once ``parent`` is gone (it is then re-parented)."""
    while True:
        time.sleep(WATCH_INTERVAL)
        if os.getppid() != parent:
            os._exit(1)


def _worker_start(parent: int) -> None:
    """Initializer of a figure worker: die with ``parent``; Ctrl-C is the parent's to handle."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):  # blocked across the fork by _forking
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL))
        except (OSError, AttributeError):  # no prctl: the watching thread alone
            pass
    if os.getppid() != parent:  # the parent died before the kernel was told
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()


@contextmanager
def _forking() -> Iterator[None]:
    """Block SIGINT in this thread while workers fork, so none sees Ctrl-C before it ignores it."""
    if not hasattr(signal, "pthread_sigmask") or threading.current_thread() is not (
        threading.main_thread()
    ):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _stop(pool: ProcessPoolExecutor) -> None:
    """Stop a pool at once (an error or Ctrl-C in the parent): cancel the rest, kill the workers."""
    pool.shutdown(wait=False, cancel_futures=True)
    workers = list((getattr(pool, "_processes", None) or {}).values())  # no public handle (3.11)
    for p in workers:
        p.kill()
    for p in workers:
        p.join(timeout=5.0)


def _draw_one(k: int, figdir: Path) -> tuple[int, Path, Path]:
    """Draw spec ``k`` in a worker (forked: it inherits the specs and the context)."""
    assert _WORK is not None, "draw_figures sets the work before forking"
    specs, ctx = _WORK
    png, svg = specs[k].draw(ctx, figdir / specs[k].stem)
    return k, png, svg


def draw_figures(
    specs: Sequence[Any],
    ctx: Any,
    figdir: Path,
    workers: int,
    step: Callable[[str, int], None],
) -> list[tuple[Path, Path]]:
    """Draw every spec's figure; return ``(png, svg)`` per spec, in order.

    Parameters
    ----------
    specs : sequence
        Objects with ``stem``, ``title`` and ``draw(ctx, path_stem) -> (png, svg)``.
    ctx : object
        What the specs draw from (computed before the workers fork).
    figdir : pathlib.Path
        Directory of the figure files.
    workers : int
        Processes; 1 draws in this process.
    step : callable
        ``step(message, done)`` after each figure (progress).

    Returns
    -------
    list of (pathlib.Path, pathlib.Path)
    """
    global _WORK
    n = len(specs)
    if workers <= 1 or n <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        out = []
        for k, spec in enumerate(specs):
            step(f"drawing {spec.title}", k)
            out.append(spec.draw(ctx, figdir / spec.stem))
        return out
    _WORK = (specs, ctx)
    results: list[tuple[Path, Path] | None] = [None] * n
    pool = ProcessPoolExecutor(min(workers, n), mp_context=multiprocessing.get_context("fork"),
                               initializer=_worker_start, initargs=(os.getpid(),))  # fmt: skip
    try:
        with _forking():  # the workers fork at the first submit
            futures = [pool.submit(_draw_one, k, figdir) for k in range(n)]
        for done, fut in enumerate(as_completed(futures)):
            k, png, svg = fut.result()
            results[k] = (png, svg)
            step(f"drew {specs[k].title}", done)
    except BaseException:
        _stop(pool)
        raise
    else:
        pool.shutdown(wait=True)
    finally:
        _WORK = None
    return [r for r in results if r is not None]
