"""Run a sweep: chunks in this process or on Dask, results streamed to disk, resumable.

:func:`run_sweep` counts the variants still to compute, estimates a large run
from a measured pilot (:mod:`.estimate`) and refuses one above the limits
without ``force``, then evaluates the chunks that are not on disk yet, one
task per chunk, generated as they are needed, and writes each as it finishes
(:class:`.store.PartStore`); at the end the parts are merged into the output
file. At most two chunks per process are in memory at a time. With a Dask
client (a scheduler address, a local cluster of ``workers`` processes, or a
``client`` object) the chunks run on the workers and come back as Arrow
tables; the results do not depend on where a chunk ran.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Iterator
from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path

from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.sweeps.definition import SweepSpec
from hoverlta.sweeps.estimate import ESTIMATE_FROM, SweepEstimate, estimate_sweep
from hoverlta.sweeps.store import PartStore, write_part
from hoverlta.sweeps.variants import chunk_table

__all__ = ["DaskRunError", "SweepRun", "run_sweep"]


class DaskRunError(RuntimeError):
    """The Dask cluster could not finish a run (a worker died too often running a chunk,
    the scheduler went away); the chunks on disk stay for the next run."""


MAX_WORKERS = 4 * (os.cpu_count() or 1)
"""Largest local cluster of ``--workers`` (more processes than that only slow a sweep down,
and each takes a few hundred MB) [-]."""

_LIMITED = False


def _limit_blas() -> None:
    """Tune this process for the engine (once): one BLAS thread, and no malloc trimming.

    The engine works on many short-lived temporaries of a few hundred kB. With
    glibc, memory returned to the system after each (Dask's nanny sets
    ``MALLOC_TRIM_THRESHOLD_=65536``) is page-faulted back in on the next
    allocation, which made chunks 3x slower on Dask workers; so large blocks
    are kept in the heap (``mallopt``; no effect on other C libraries).
    """
    global _LIMITED
    if _LIMITED:
        return
    try:
        from threadpoolctl import threadpool_limits

        threadpool_limits(1)
    except ImportError:  # pragma: no cover
        pass
    try:
        import ctypes

        libc = ctypes.CDLL("libc.so.6")
        libc.mallopt(-1, 512 * 2**20)  # M_TRIM_THRESHOLD
        libc.mallopt(-3, 512 * 2**20)  # M_MMAP_THRESHOLD
    except (OSError, AttributeError):  # pragma: no cover - not glibc
        pass
    _LIMITED = True


def _task(spec: SweepSpec, index: int):
    """One chunk on a worker (or here): the Arrow table of its results."""
    _limit_blas()
    return chunk_table(spec, index)


def _task_to_disk(spec: SweepSpec, index: int, directory: str) -> int:
    """One chunk on a worker that shares the file system: write the part, return the rows."""
    table = _task(spec, index)
    write_part(Path(directory), index, table)
    return table.num_rows


@dataclass(frozen=True)
class SweepRun:
    """What a run did.

    Attributes
    ----------
    out : pathlib.Path
        The output file.
    variants : int
        Variants in the sweep.
    computed : int
        Variants evaluated in this run (the rest were on disk already).
    seconds : float
        Wall time of this run [s].
    feasible : int
        Feasible variants in the output [-].
    estimate : SweepEstimate or None
        The estimate made before the run (None: too small to need one).
    """

    out: Path
    variants: int
    computed: int
    seconds: float
    feasible: int = 0
    estimate: SweepEstimate | None = None

    @property
    def rate(self) -> float:
        """Variants evaluated per second in this run [1/s]."""
        return self.computed / self.seconds if self.seconds > 0 else float("nan")


def run_sweep(
    spec: SweepSpec,
    out: str | Path,
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    client=None,
    restart: bool = False,
    overwrite: bool = False,
    force: bool = False,
    shared_filesystem: bool | None = None,
    on_estimate: Callable[[SweepEstimate], None] | None = None,
    on_start: Callable[[int, int], None] | None = None,
    on_chunk: Callable[[int], None] | None = None,
) -> SweepRun:
    """Evaluate every variant of ``spec`` and write the results to ``out``.

    Parameters
    ----------
    spec : SweepSpec
    out : str or pathlib.Path
        ``.parquet`` or ``.csv`` output file.
    scheduler : str, optional
        Address of a Dask scheduler (``tcp://host:port``).
    workers : int, optional
        Start a local Dask cluster with this many single-threaded worker processes.
    client : distributed.Client, optional
        An existing Dask client (tests, notebooks).
    restart : bool
        Discard partial results of an earlier interrupted run.
    overwrite : bool
        Replace an existing output file.
    force : bool
        Run even when the estimate is above the limits
        (:meth:`.estimate.SweepEstimate.problems`: more than an hour of computing,
        more disk than is free).
    shared_filesystem : bool, optional
        The Dask workers see the output directory and write their parts
        themselves (default: True for a local cluster, False otherwise, when
        the tables are sent back and written here).
    on_estimate : callable, optional
        ``on_estimate(estimate)`` before a run of at least
        :data:`.estimate.ESTIMATE_FROM` variants starts (or is refused).
    on_start : callable, optional
        ``on_start(total_variants, variants_already_done)``.
    on_chunk : callable, optional
        ``on_chunk(rows)`` after each chunk is on disk.

    Returns
    -------
    SweepRun

    Raises
    ------
    hoverlta.model.errors.InputError
        Output in the way, partial results of another sweep, bad options, a run
        above the limits without ``force``.
    DaskRunError
        The Dask cluster could not finish (a chunk's worker died more often than
        Dask allows, the scheduler went away); the finished chunks stay on disk.
    KeyboardInterrupt
        Passed on; the finished chunks stay on disk for the next run.
    """
    if sum(x is not None for x in (scheduler, workers, client)) > 1:
        raise ValueError("give at most one of --scheduler, --workers and a client")
    if workers is not None and not 1 <= workers <= MAX_WORKERS:
        raise ValueError(f"--workers must be 1 to {MAX_WORKERS} (4 processes per core)")
    _limit_blas()
    store = PartStore(Path(out), spec, restart=restart, overwrite=overwrite)
    done = store.done()
    already = sum(spec.chunk(i)[1] - spec.chunk(i)[0] for i in done)
    pending = (i for i in range(spec.n_chunks) if i not in done)
    estimate = None
    computed = 0
    with ExitStack() as held, ExitStack() as dask:  # the store's lock outlives the client
        if client is None and scheduler is not None:
            client = dask.enter_context(_Client(scheduler, None))
        processes = workers or (_n_workers(client) if client is not None else 1)
        if spec.size - already >= ESTIMATE_FROM:
            estimate = estimate_sweep(spec, spec.size - already, spec.n_chunks - len(done),
                                      processes, store.out.parent)  # fmt: skip
            if on_estimate is not None:
                on_estimate(estimate)
            if estimate.problems() and not force:
                raise _refusal(spec, estimate)
        if client is None and workers is not None:
            client = dask.enter_context(_Client(None, workers))
        store.open()
        held.callback(store.close)  # the lock; the directory if no part was written
        if on_start is not None:
            on_start(spec.size, already)
        t0 = time.perf_counter()
        if client is None:
            computed = _run_here(spec, pending, store, on_chunk)
        else:
            shared = workers is not None if shared_filesystem is None else shared_filesystem
            computed = _run_dask(client, spec, pending, store, on_chunk, shared)
        seconds = time.perf_counter() - t0
        dask.close()  # the cluster is not needed for the merge
        feasible = store.finish()
    return SweepRun(out=Path(out), variants=spec.size, computed=computed, seconds=seconds,
                    feasible=feasible, estimate=estimate)  # fmt: skip


def _refusal(spec: SweepSpec, estimate: SweepEstimate) -> InputError:
    """The error for a run above the limits: what it would take, and what to do."""
    return InputError(
        [
            FieldProblem(
                "",
                f"{estimate.variants:,} variants to compute: {'; '.join(estimate.problems())}; "
                f"at {estimate.speed()}. Run fewer variants, use --workers or "
                "--scheduler, or add --force to run it anyway",
            )
        ],
        spec.source,
    )


def _n_workers(client) -> int:
    """Worker processes of a Dask client's cluster (at least 1)."""
    try:
        return max(1, len(client.scheduler_info().get("workers", {})))
    except Exception:  # pragma: no cover - a client without scheduler information
        return 1


CONNECT_TIMEOUT = "10s"
"""How long to try to reach a ``--scheduler`` before giving up (a Dask time)."""


class _Client:
    """A Dask client for a scheduler address or a local cluster (context manager)."""

    def __init__(self, scheduler: str | None, workers: int | None):
        self.scheduler, self.workers = scheduler, workers
        self.cluster = self.client = None

    def __enter__(self):
        from distributed import Client, LocalCluster

        if self.scheduler is not None:
            try:
                self.client = Client(self.scheduler, timeout=CONNECT_TIMEOUT)
            except (OSError, TimeoutError) as exc:
                raise ValueError(f"--scheduler {self.scheduler}: cannot connect ({exc})") from None
        else:
            env = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
            self.cluster = LocalCluster(
                n_workers=self.workers,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                env=env,
                silence_logs=40,
            )
            self.client = Client(self.cluster)
        return self.client

    def __exit__(self, *exc):
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()
        return False


def _run_here(spec: SweepSpec, pending: Iterator[int], store: PartStore, on_chunk) -> int:
    """Chunks in this process; each part is written by a background thread while the next
    chunk is computed (pyarrow releases the GIL while it encodes and writes)."""
    from concurrent.futures import ThreadPoolExecutor

    computed = 0
    with ThreadPoolExecutor(max_workers=1) as pool:
        last = None
        for i in pending:
            table = _task(spec, i)
            if last is not None:
                computed += _finish_write(last, on_chunk)
            last = (pool.submit(store.write, i, table), table.num_rows)
        if last is not None:
            computed += _finish_write(last, on_chunk)
    return computed


def _finish_write(item, on_chunk) -> int:
    future, rows = item
    future.result()
    if on_chunk is not None:
        on_chunk(rows)
    return rows


def _run_dask(
    client, spec: SweepSpec, pending: Iterator[int], store: PartStore, on_chunk, shared: bool
) -> int:
    """One task per chunk, a bounded number in flight.

    With ``shared`` (a local cluster) the workers write their parts themselves;
    otherwise the tables come back here and are written as they arrive.
    """
    from distributed import as_completed

    todo = iter(pending)
    first = next(todo, None)
    if first is None:
        return 0
    window = 2 * _n_workers(client)
    spec_f = client.scatter(spec, broadcast=True)
    futures = {}

    def submit(i):
        key = f"hoverlta-sweep-{spec.digest}-{i}"
        if shared:
            f = client.submit(_task_to_disk, spec_f, i, str(store.dir), pure=False, key=key)
        else:
            f = client.submit(_task, spec_f, i, pure=False, key=key)
        futures[f] = i
        return f

    start = [first, *(i for _, i in zip(range(window - 1), todo, strict=False))]
    ac = as_completed([submit(i) for i in start])
    computed = 0
    try:
        for f in ac:
            i = futures.pop(f)
            result = f.result()
            if shared:
                rows = int(result)
            else:
                store.write(i, result)
                rows = result.num_rows
            computed += rows
            if on_chunk is not None:
                on_chunk(rows)
            nxt = next(todo, None)
            if nxt is not None:
                ac.add(submit(nxt))
    except (KeyboardInterrupt, SystemExit):
        _cancel(futures)
        raise
    except Exception as exc:
        _cancel(futures)
        from concurrent.futures import CancelledError

        from distributed import KilledWorker

        # a worker died too often on a task, the scheduler went away (its futures cancelled)
        if isinstance(exc, KilledWorker | CancelledError | OSError | TimeoutError):
            reason = str(exc).splitlines()[0] if str(exc) else ""
            raise DaskRunError(f"{type(exc).__name__}: {reason}".rstrip(": ")) from None
        raise
    return computed


def _cancel(futures) -> None:
    for f in list(futures):
        try:
            f.cancel()
        except Exception:  # pragma: no cover - the client is already gone
            pass
