"""Sweep results on disk: finished chunks as atomic part files, merged at the end.

While a sweep runs, every finished chunk is written to
``<out>.parts/part-<chunk>.parquet`` (temporary file + ``os.replace``, so a
part is either complete or absent). The directory also holds a manifest with
the sweep's digest and chunking: rerunning the same command skips the chunks
that are there (resume after an interruption). When every chunk is done the
parts are merged, one at a time, into the output file (Parquet, or CSV for
small sweeps), again through a temporary file and ``os.replace``, and the
parts directory is removed.

Nothing of ours is left behind, and nothing else is touched: a run holds a
lock on its parts directory (a second run on the same output is refused); it
removes the temporaries of earlier runs that were killed (``.part-*.tmp-*``
in the parts directory, ``.<out>.tmp-*`` beside the output) when it opens the
directory, the directory again when it stops before writing any part, and
the parts left by a run killed between its final rename and their removal.
Only files of those exact names are removed, never a directory tree.

A Parquet output carries every column's SI unit, kind of quantity and
description as field metadata. CSV has no place for them: they go to a
sidecar ``<out>.units.json`` (:func:`units_sidecar`), written atomically
before the CSV itself, so a CSV from ``hoverlta sweep`` always has its units.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.model.files import write_text_atomically
from hoverlta.sweeps.definition import SweepSpec

__all__ = [
    "CSV_MAX_ROWS",
    "PartStore",
    "output_digest",
    "output_format",
    "read_units_sidecar",
    "units_sidecar",
    "units_sidecar_data",
]

CSV_MAX_ROWS = 5_000_000
"""Largest sweep written as CSV [-] (Parquet has no limit)."""

_PART = re.compile(r"^part-(\d{7})\.parquet$")
_PART_TMP = re.compile(r"^\.part-\d{7}\.tmp-\d+-\d+$")
_MANIFEST_TMP = re.compile(r"^\.manifest\.json\.\w+\.tmp$")  # write_text_atomically's
_LOCK = "lock"
_FORMAT = 1
_SIDECAR_FORMAT = 1


def units_sidecar(out: Path) -> Path:
    """The units sidecar of a CSV results file: ``<out>.units.json``."""
    out = Path(out)
    return out.with_name(out.name + ".units.json")


def units_sidecar_data(schema: pa.Schema) -> dict:
    """The sidecar's content for a results schema: the schema and field metadata as JSON.

    ``{"format": 1, "display_units": "us", "sweep": {...}, "columns": {name:
    {"unit": ..., "kind": ..., "description": ...}}}``
    """
    meta = schema.metadata or {}
    cols = {}
    for f in schema:
        m = {k.decode(): v.decode() for k, v in (f.metadata or {}).items()}
        cols[f.name] = {k: m[k] for k in ("unit", "kind", "description") if k in m}
    return {
        "format": _SIDECAR_FORMAT,
        "digest": meta.get(b"hoverlta.digest", b"").decode() or None,
        "display_units": meta.get(b"hoverlta.display_units", b"").decode() or None,
        "sweep": json.loads(meta.get(b"hoverlta.sweep", b"{}").decode() or "{}"),
        "columns": cols,
    }


def read_units_sidecar(out: Path) -> dict | None:
    """The sidecar of a CSV results file, or None if it is missing or unreadable."""
    try:
        data = json.loads(units_sidecar(out).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(data, dict) or not isinstance(data.get("columns"), dict):
        return None
    return data


def output_format(out: Path) -> str:
    """``"parquet"`` or ``"csv"`` from the output file name."""
    suffix = out.suffix.lower()
    if suffix in (".parquet", ".pq"):
        return "parquet"
    if suffix == ".csv":
        return "csv"
    raise InputError(
        [
            FieldProblem(
                "--out", f"unknown output format {suffix or '(none)'!r}: use .parquet or .csv"
            )
        ]
    )


def _atomic_json(path: Path, data: dict) -> None:
    write_text_atomically(path, json.dumps(data, indent=2) + "\n")


class PartStore:
    """The part files of one sweep run (see the module docstring).

    Made in two steps, so that a run refused before it starts leaves nothing
    behind: the constructor only checks (it removes nothing but the parts left
    by a finished run of the same sweep), and :meth:`open` creates the parts
    directory and its manifest (or, with ``restart``, empties an earlier run's),
    takes the lock and removes stale temporaries. :meth:`close` releases the
    lock and removes the directory if this run created it and wrote no part.

    Parameters
    ----------
    out : pathlib.Path
        Final output file (``.parquet`` or ``.csv``).
    spec : SweepSpec
    restart : bool
        Discard partial results of an earlier run instead of resuming.
    overwrite : bool
        Replace an existing output file.

    Raises
    ------
    InputError
        The output exists (without ``overwrite``), or partial results of a
        different sweep are in the way (without ``restart``).
    """

    def __init__(self, out: Path, spec: SweepSpec, restart: bool = False, overwrite: bool = False):
        self.out = Path(out)
        self.format = output_format(self.out)
        self.spec = spec
        self.restart = restart
        self.dir = self.out.with_name(self.out.name + ".parts")
        self.manifest = {
            "format": _FORMAT,
            "sweep": spec.name,
            "digest": spec.digest,
            "variants": spec.size,
            "chunk_size": spec.chunk_size,
            "chunks": spec.n_chunks,
        }
        self.opened = self.created = False
        self._lock = None
        if self.format == "csv" and spec.size > CSV_MAX_ROWS:
            raise InputError(
                [
                    FieldProblem(
                        "--out",
                        f"{spec.size} variants are too many for CSV "
                        f"(at most {CSV_MAX_ROWS}); write .parquet",
                    )
                ]
            )
        if self.out.exists() and not overwrite:
            self._drop_parts_of_a_finished_run()
            raise InputError([FieldProblem("--out", f"{self.out} exists (use --overwrite)")])
        if not self.out.parent.is_dir():
            raise InputError([FieldProblem("--out", f"no such directory {self.out.parent}")])
        if self.dir.exists() and not restart:
            old = self._old_manifest()
            if old != self.manifest and not (old is None and not self._parts()):
                raise InputError(
                    [
                        FieldProblem(
                            "--out",
                            f"{self.dir} holds partial results of a different sweep "
                            "definition (or chunking); rerun with --restart to discard them",
                        )
                    ]
                )

    def _old_manifest(self) -> dict | None:
        try:
            return json.loads((self.dir / "manifest.json").read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None

    def _parts(self) -> list[Path]:
        if not self.dir.is_dir():
            return []
        return [p for p in self.dir.iterdir() if _PART.match(p.name)]

    def _drop_parts_of_a_finished_run(self) -> None:
        """Parts of this sweep beside an output merged from them (a run killed after its
        final rename): ours, done with; removed."""
        if not self.dir.is_dir() or self._old_manifest() != self.manifest:
            return
        if output_digest(self.out) != self.spec.digest or not self._lock_dir():
            return
        self._remove_ours()

    def open(self) -> None:
        """Create the parts directory and its manifest (after ``restart``: anew), take its
        lock and remove the temporaries of earlier runs that were killed.

        Raises
        ------
        InputError
            Another run is writing this output.
        """
        if not self.dir.exists():
            self.dir.mkdir()
            self.created = True
        if not self._lock_dir():
            raise InputError([FieldProblem("--out", f"another hoverlta sweep is writing "
                                           f"{self.out} (its parts: {self.dir})")])  # fmt: skip
        if self.restart:
            for p in self._parts():
                p.unlink()
        self._remove_temporaries()
        if self._old_manifest() != self.manifest:
            _atomic_json(self.dir / "manifest.json", self.manifest)
        self.opened = True

    def _lock_dir(self) -> bool:
        """Take the parts directory's lock (held until :meth:`close` or the process ends)."""
        if self._lock is not None:
            return True
        try:
            import fcntl
        except ImportError:  # pragma: no cover - not POSIX: no lock
            return True
        fd = os.open(self.dir / _LOCK, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            return False
        self._lock = fd
        return True

    def _remove_temporaries(self) -> None:
        """Temporaries of killed runs: ours by their exact names (the lock is held)."""
        for p in self.dir.iterdir():
            if _PART_TMP.match(p.name) or _MANIFEST_TMP.match(p.name):
                p.unlink(missing_ok=True)
        ours = re.compile(rf"^\.{re.escape(self.out.name)}\.tmp-\d+$")
        side = re.compile(rf"^\.{re.escape(units_sidecar(self.out).name)}\.\w+\.tmp$")
        for p in self.out.parent.iterdir():
            if ours.match(p.name) or side.match(p.name):
                p.unlink(missing_ok=True)

    def _remove_ours(self) -> None:
        """Remove the parts, the manifest, temporaries and the lock; the directory if it is
        then empty (a file someone else put there stays, and so does the directory)."""
        for p in self.dir.iterdir():
            if _PART.match(p.name) or _PART_TMP.match(p.name) or _MANIFEST_TMP.match(p.name):
                p.unlink(missing_ok=True)
        (self.dir / "manifest.json").unlink(missing_ok=True)
        self._release()
        (self.dir / _LOCK).unlink(missing_ok=True)
        try:
            self.dir.rmdir()
        except OSError:
            pass

    def _release(self) -> None:
        if self._lock is not None:
            os.close(self._lock)
            self._lock = None

    def close(self) -> None:
        """Release the lock; remove the parts directory if this run created it and it holds
        no part (a run that stopped before its first chunk leaves nothing)."""
        if self.created and self.dir.is_dir() and not self._parts():
            self._remove_ours()
        self._release()

    def done(self) -> set[int]:
        """Indices of the chunks already written (none before :meth:`open` with ``restart``)."""
        if self.restart and not self.opened:
            return set()
        return chunks_on_disk(self.out, self.spec)

    def part(self, index: int) -> Path:
        """The part file of one chunk, ``<out>.parts/part-<index>.parquet``.

        Parameters
        ----------
        index : int
            Chunk index [-].

        Returns
        -------
        pathlib.Path
        """
        return part_path(self.dir, index)

    def write(self, index: int, table: pa.Table) -> None:
        """Write one finished chunk atomically."""
        write_part(self.dir, index, table)

    def finish(self) -> int:
        """Merge the parts (in chunk order) into the output file, atomically; remove the parts.

        Returns
        -------
        int
            Number of feasible variants [-] (counted while merging, one part at a time).
        """
        missing = [i for i in range(self.spec.n_chunks) if not self.part(i).exists()]
        if missing:
            raise RuntimeError(f"chunks not finished: {missing[:5]}")
        tmp = self.out.with_name(f".{self.out.name}.tmp-{os.getpid()}")
        schema = pq.read_schema(self.part(0))
        feasible = 0
        try:
            if self.format == "parquet":
                with pq.ParquetWriter(
                    tmp, schema, compression="zstd", use_dictionary=_string_columns(schema)
                ) as w:
                    for i in range(self.spec.n_chunks):
                        table = pq.read_table(self.part(i))
                        feasible += _feasible(table)
                        w.write_table(table)
            else:
                plain = pa.schema([f.remove_metadata() for f in schema]).remove_metadata()
                with pacsv.CSVWriter(tmp, plain) as w:
                    for i in range(self.spec.n_chunks):
                        table = pq.read_table(self.part(i))
                        feasible += _feasible(table)
                        w.write_table(table.cast(plain))
                # the units first: a CSV of this run is never without its sidecar
                _atomic_json(units_sidecar(self.out), units_sidecar_data(schema))
            os.replace(tmp, self.out)
        finally:
            if tmp.exists():
                tmp.unlink()
        self._remove_ours()
        return feasible


def output_digest(out: Path) -> str | None:
    """The sweep digest recorded in a results file (Parquet metadata, or a CSV's sidecar),
    None if there is none (an older version's file, or not ours)."""
    try:
        if output_format(Path(out)) == "csv":
            side = read_units_sidecar(Path(out))
            return None if side is None else side.get("digest")
        meta = pq.read_schema(out).metadata or {}
    except (InputError, OSError, pa.ArrowException):
        return None
    value = meta.get(b"hoverlta.digest")
    return value.decode() if value else None


def _feasible(table: pa.Table) -> int:
    return int(pc.sum(table.column("feasible")).as_py() or 0)


def chunks_on_disk(out: Path, spec: SweepSpec) -> set[int]:
    """Chunks of ``spec`` whose parts are next to ``out`` (empty if none)."""
    directory = Path(out).with_name(Path(out).name + ".parts")
    if not directory.is_dir():
        return set()
    found = {int(m.group(1)) for p in directory.iterdir() if (m := _PART.match(p.name))}
    return {i for i in found if i < spec.n_chunks}


def part_path(directory: Path, index: int) -> Path:
    """The part file of chunk ``index`` in a parts directory."""
    return Path(directory) / f"part-{index:07d}.parquet"


def write_part(directory: Path, index: int, table: pa.Table) -> None:
    """Write chunk ``index`` into a parts directory atomically (temporary file + os.replace).

    Safe to call from several processes at once (the temporary name holds the
    process id and the thread id).
    """
    import threading

    final = part_path(directory, index)
    tmp = Path(directory) / f".part-{index:07d}.tmp-{os.getpid()}-{threading.get_ident()}"
    try:
        pq.write_table(table, tmp, compression="lz4", use_dictionary=_string_columns(table))
        os.replace(tmp, final)
    finally:
        if tmp.exists():
            tmp.unlink()


def _string_columns(table_or_schema) -> list[str]:
    schema = table_or_schema.schema if isinstance(table_or_schema, pa.Table) else table_or_schema
    return [f.name for f in schema if pa.types.is_string(f.type)]
