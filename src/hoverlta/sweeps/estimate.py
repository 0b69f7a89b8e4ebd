"""How long a sweep will run and how much disk it needs, from a measured pilot.

One reason: before a large sweep starts, count its variants (from the grid
sizes, without making them), evaluate a few thousand of them here to measure
the cost of one variant (time, bytes of its Parquet rows), and say what the
whole run will take: :func:`estimate_sweep` gives a :class:`SweepEstimate`,
whose :meth:`~SweepEstimate.problems` are what ``hoverlta sweep`` refuses
without ``--force`` — more than :data:`MAX_SECONDS` of computing, or more disk
than is free where the output goes.
"""

from __future__ import annotations

import io
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from hoverlta.sweeps.definition import SweepSpec
from hoverlta.sweeps.variants import range_table

__all__ = [
    "ESTIMATE_FROM",
    "MAX_SECONDS",
    "SweepEstimate",
    "estimate_sweep",
    "format_bytes",
    "format_seconds",
]

MAX_SECONDS = 3600.0
"""Longest run started without ``--force``: one hour of computing, by the estimate [s]."""

ESTIMATE_FROM = 100_000
"""Runs of fewer variants are not estimated: even the slowest kind of sweep (random blade
parameters, every rotor trimmed directly, about 250 variants/s) takes minutes, within
:data:`MAX_SECONDS` [-]."""

_WARM = 1024  # variants evaluated and written first, untimed: rotor tables, caches, codecs
_PILOT = 8192  # variants timed: their cost per variant is within ~15 % of a whole chunk's


@dataclass(frozen=True)
class SweepEstimate:
    """What a run will take, from the measured cost of a pilot of variants.

    Attributes
    ----------
    variants : int
        Variants this run computes (those on disk already left out) [-].
    chunks : int
        Parts this run writes [-].
    processes : int
        Processes that compute them [-].
    seconds_per_variant : float
        Measured cost of one variant on one process, its part written [s].
    measured : int
        Variants timed [-].
    part_bytes_per_variant, output_bytes_per_variant : float
        Bytes per variant of the parts (lz4) and of the merged output (zstd) [B].
    part_overhead, output_overhead : float
        Bytes per file (schema, metadata, footer) [B].
    free_bytes : int or None
        Free space where the output goes [B] (None: unknown).
    """

    variants: int
    chunks: int
    processes: int
    seconds_per_variant: float
    measured: int
    part_bytes_per_variant: float
    output_bytes_per_variant: float
    part_overhead: float
    output_overhead: float
    free_bytes: int | None

    @property
    def seconds(self) -> float:
        """Computing time of the run [s]."""
        return self.variants * self.seconds_per_variant / max(self.processes, 1)

    @property
    def rate(self) -> float:
        """Measured variants per second of all processes [1/s]."""
        return max(self.processes, 1) / self.seconds_per_variant

    @property
    def disk_bytes(self) -> float:
        """Disk the run needs at its peak: its parts and the merged output [B]."""
        parts = self.variants * self.part_bytes_per_variant + self.chunks * self.part_overhead
        return parts + self.variants * self.output_bytes_per_variant + self.output_overhead

    def problems(self) -> list[str]:
        """Why the run is refused without ``--force`` (empty: it is not)."""
        out = []
        if self.seconds > MAX_SECONDS:
            out.append(f"about {format_seconds(self.seconds)} of computing (the limit is "
                       f"{format_seconds(MAX_SECONDS)})")  # fmt: skip
        if self.free_bytes is not None and self.disk_bytes > self.free_bytes:
            out.append(f"about {format_bytes(self.disk_bytes)} on disk "
                       f"({format_bytes(self.free_bytes)} free)")  # fmt: skip
        return out

    def speed(self) -> str:
        """``"410,000 variants/s on 1 process, measured on 8,192 variants"``."""
        procs = f"{self.processes} process" + ("es" if self.processes != 1 else "")
        return f"{self.rate:,.0f} variants/s on {procs}, measured on {self.measured:,} variants"

    def text(self) -> str:
        """One line: ``"about 2 min of computing (410,000 variants/s on 1 process) and 1.2 GB
        on disk"``."""
        return (f"about {format_seconds(self.seconds)} of computing ({self.speed()}) and "
                f"{format_bytes(self.disk_bytes)} on disk")  # fmt: skip


def format_seconds(s: float) -> str:
    """A duration for a message: ``"40 s"``, ``"12 min"``, ``"3.5 h"``, ``"41 days"``."""
    if s < 90:
        return f"{s:.0f} s"
    if s < 3600:
        return f"{s / 60:.0f} min"
    if s < 2 * 86400:
        return f"{s / 3600:.1f}".removesuffix(".0") + " h"
    return f"{s / 86400:,.0f} days"


def format_bytes(b: float) -> str:
    """A size for a message: ``"820 kB"``, ``"1.2 GB"``, ``"3.4 TB"`` (powers of 1000)."""
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if b >= size:
            return f"{b / size:,.1f} {unit}" if b < 10 * size else f"{b / size:,.0f} {unit}"
    return f"{b:.0f} B"


def _parquet_bytes(table: pa.Table, compression: str) -> int:
    buf = io.BytesIO()
    strings = [f.name for f in table.schema if pa.types.is_string(f.type)]
    pq.write_table(table, buf, compression=compression, use_dictionary=strings)
    return buf.tell()


def _timed(spec: SweepSpec, start: int, n: int) -> tuple[float, pa.Table]:
    """Seconds per variant of ``n`` variants from ``start``, their part written (lz4)."""
    t0 = time.perf_counter()
    table = range_table(spec, start, start + n)
    _parquet_bytes(table, "lz4")
    return (time.perf_counter() - t0) / n, table


def estimate_sweep(
    spec: SweepSpec, variants: int, chunks: int, processes: int = 1, directory: Path | None = None
) -> SweepEstimate:
    """Estimate a run of ``variants`` variants of ``spec`` from a pilot evaluated here.

    1024 variants are evaluated and written first (rotor tables, caches, the
    Parquet codecs: costs of the first chunk only), then 8192 in the middle of
    the sweep are timed, their part written (per variant within about 15 % of
    a whole chunk's cost). For a run of at least :data:`ESTIMATE_FROM` variants
    the pilot is at most 9 % of the run.

    Parameters
    ----------
    spec : SweepSpec
    variants : int
        Variants the run will compute [-].
    chunks : int
        Parts the run will write [-].
    processes : int
        Processes computing them (the Dask workers) [-].
    directory : pathlib.Path, optional
        Where the output goes, for its free space.

    Returns
    -------
    SweepEstimate
    """
    size = spec.size
    _timed(spec, 0, min(_WARM, size))
    n = min(_PILOT, size)
    per, table = _timed(spec, max(0, min(size // 2, size - n)), n)
    measured = n
    one = table.slice(0, 1)
    part1, out1 = _parquet_bytes(one, "lz4"), _parquet_bytes(one, "zstd")
    part_n, out_n = _parquet_bytes(table, "lz4"), _parquet_bytes(table, "zstd")
    rows = max(table.num_rows - 1, 1)
    part_slope = max(part_n - part1, 0) / rows
    out_slope = max(out_n - out1, 0) / rows
    free = None
    if directory is not None:
        try:
            free = shutil.disk_usage(directory).free
        except OSError:
            free = None
    return SweepEstimate(
        variants=variants,
        chunks=chunks,
        processes=max(processes, 1),
        seconds_per_variant=per,
        measured=measured,
        part_bytes_per_variant=part_slope,
        output_bytes_per_variant=out_slope,
        part_overhead=max(part1 - part_slope, 0.0),
        output_overhead=max(out1 - out_slope, 0.0),
        free_bytes=free,
    )
