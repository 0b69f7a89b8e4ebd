"""Write a report directory atomically, and never over anything hoverlta did not write.

One reason: a report directory is replaced only by a complete new one, and only
if it is a report of ours. The rules (docs/report.md, "The output directory"):

- The directory named by ``--out`` may be new, empty, or a previous hoverlta
  report: it holds the marker file :data:`MARKER` (written last, listing every
  file of the report) and nothing the marker does not list. Anything else (a
  directory with the user's files, a report the user added files to, the
  current directory or one holding it, an empty path, a symbolic link to
  nothing) is refused with an :class:`~hoverlta.model.errors.InputError` naming
  the path, before anything is computed. A symbolic link to a directory is
  followed: the directory it points to is held to the same rules and replaced
  in place; the link stays.
- The new report is built in a hidden sibling ``.NAME.hoverlta-XXXXXXXX`` and
  swapped with the old one in one step (Linux ``renameat2(RENAME_EXCHANGE)``):
  at every moment the path holds the old report or the new one, whole. Where
  the system cannot exchange two directories, the old one is moved aside and
  the new one moved in (two renames), and a run killed between them is
  repaired by the next run, which moves the complete copy back.
- Each run first removes the hidden siblings its killed predecessors left (a
  sibling is in use while a live process holds a lock on it; the lock dies
  with the process, so only leftovers are removed).
"""

from __future__ import annotations

import ctypes
import datetime as _dt
import errno
import json
import os
import re
import shutil
import stat
import sys
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from hoverlta import __version__
from hoverlta.model.errors import problem

try:
    import fcntl
except ImportError:  # not POSIX: no locks, so leftovers are never taken for abandoned ones
    fcntl = None  # type: ignore[assignment]

__all__ = ["MARKER", "output_directory", "write_directory_atomically"]

#: the file that makes a directory a hoverlta report (JSON: kind, version, files)
MARKER = ".hoverlta-report"

_TAG = ".hoverlta-"  # hidden siblings: "." + report name + _TAG + mkdtemp's random part
_SHOWN = 4  # entries named in a refusal


def _refuse(text: str, reason: str) -> Exception:
    return problem("--out", f"{text!r} {reason}")


def _entries(directory: Path) -> set[str]:
    """Every entry below ``directory`` (relative, ``/``-separated; directories end in ``/``)."""
    found: set[str] = set()
    for root, dirs, files in os.walk(directory):
        rel = Path(root).relative_to(directory)
        found.update(f"{(rel / d).as_posix()}/" for d in dirs)
        found.update((rel / f).as_posix() for f in files)
    found.discard(MARKER)
    return found


def _read_marker(directory: Path) -> dict | None:
    """The marker of a hoverlta report in ``directory``, or None (no marker, or not ours)."""
    try:
        data = json.loads((directory / MARKER).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    ok = (isinstance(data, dict) and data.get("written_by") == "hoverlta"
          and isinstance(data.get("files"), list))  # fmt: skip
    return data if ok else None


def _foreign(directory: Path) -> tuple[str, list[str]] | None:
    """Why ``directory`` must not be replaced (a reason and the entries), or None."""
    entries = _entries(directory)
    marker = _read_marker(directory)
    if marker is None:
        entries |= {MARKER} if os.path.lexists(directory / MARKER) else set()
        return ("not ours", sorted(entries)) if entries else None
    extra = entries - {str(f) for f in marker["files"]}
    return ("extra", sorted(extra)) if extra else None


def _sample(entries: list[str]) -> str:
    shown = ", ".join(repr(e) for e in entries[:_SHOWN])
    return shown + (f" and {len(entries) - _SHOWN} more" if len(entries) > _SHOWN else "")


def output_directory(out: str | os.PathLike) -> Path:
    """Check that a report may be written at ``out``; return the directory to write.

    Parameters
    ----------
    out : str or path-like
        The report directory as the user named it.

    Returns
    -------
    pathlib.Path
        The absolute directory the report goes to (a symbolic link resolved).

    Raises
    ------
    hoverlta.model.errors.InputError
        ``out`` is empty, the current directory or one holding it, a link to
        nothing, a file, in a directory that does not exist, or a non-empty
        directory that is not a hoverlta report (or holds files the report did
        not write).
    """
    text = os.fspath(out)
    text = text.decode(errors="replace") if isinstance(text, bytes) else text
    if not text.strip():
        raise problem("--out", "an empty path: name the report directory, e.g. --out my-report")
    path = Path(text)
    real = Path(os.path.realpath(path))
    if path.is_symlink() and not real.exists():
        raise _refuse(text, f"is a symbolic link to {str(real)!r}, which does not exist")
    cwd = Path(os.path.realpath(Path.cwd()))
    if real == cwd or real in cwd.parents:
        where = "the current directory" if real == cwd else "a directory holding the current one"
        raise _refuse(
            text,
            f"is {where}: a report needs a directory of its own (hoverlta "
            "replaces the whole directory); name a new one, e.g. --out my-report",
        )
    if not real.parent.is_dir():
        parent = str(path.parent) if str(path.parent) else "."
        raise _refuse(text, f"cannot be made: the directory {parent!r} does not exist")
    if real.exists() and not real.is_dir():
        raise _refuse(text, "exists and is not a directory")
    why = _foreign(real) if real.is_dir() else None
    if why is not None and why[0] == "not ours":
        raise _refuse(
            text,
            f"is not empty and is not a hoverlta report (no {MARKER} file; it "
            f"holds {_sample(why[1])}): hoverlta replaces only a report it wrote. "
            "Name a new directory, or empty this one yourself",
        )
    if why is not None:
        raise _refuse(
            text,
            f"is a hoverlta report that also holds files hoverlta did not write "
            f"({_sample(why[1])}): move them out of it, or name another directory",
        )
    return real


@contextmanager
def _locked(path: Path, wait: bool = True) -> Iterator[bool]:
    """Hold an exclusive lock on the directory ``path`` (True), or not (False: in use).

    The lock belongs to the open file, so forked workers share it and it ends
    when the last process holding it ends, however it ends.
    """
    if fcntl is None:  # no locks: go ahead when asked to wait, else count it as in use
        yield wait
        return
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        yield False
        return
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except OSError:
            yield False
            return
        yield True
    finally:
        os.close(fd)


def _hold(path: Path) -> int | None:
    """Lock the directory ``path`` until the returned descriptor is closed."""
    if fcntl is None:
        return None
    fd = os.open(path, os.O_RDONLY)
    fcntl.flock(fd, fcntl.LOCK_EX)
    return fd


def _tidy(target: Path) -> None:
    """Remove the hidden siblings killed runs left beside ``target``.

    If ``target`` itself is gone (a run killed between the two renames of the
    fallback swap), the most recently written complete report among them is
    moved back to ``target`` first.
    """
    pattern = re.compile(rf"^\.{re.escape(target.name)}{re.escape(_TAG)}[A-Za-z0-9_]+$")
    left: list[Path] = []
    for name in os.listdir(target.parent):
        p = target.parent / name
        if not pattern.match(name):
            continue
        try:
            if not stat.S_ISDIR(os.lstat(p).st_mode):  # a real directory, never a link
                continue
        except FileNotFoundError:  # removed meanwhile
            continue
        with _locked(p, wait=False) as free:
            if free:
                left.append(p)
    if not os.path.lexists(target):
        complete = [(str(m.get("written", "")), p) for p in left
                    if (m := _read_marker(p)) is not None and _foreign(p) is None]  # fmt: skip
        if complete:
            best = max(complete)[1]
            os.rename(best, target)
            left.remove(best)
    for p in left:
        shutil.rmtree(p, ignore_errors=True)


def _exchange(a: Path, b: Path) -> bool:
    """Swap the directories ``a`` and ``b`` in one step; False where the system cannot."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        fn = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):  # C library without renameat2 (glibc < 2.28)
        return False
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    fn.restype = ctypes.c_int
    at_fdcwd, rename_exchange = -100, 2
    if fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP):  # the file system cannot
        return False
    raise OSError(err, os.strerror(err), str(b))


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _write_marker(directory: Path, kind: str) -> None:
    files = sorted(_entries(directory))
    stamp = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%S.%fZ")
    data = {"written_by": "hoverlta", "kind": kind, "hoverlta_version": __version__,
            "written": stamp, "files": files}  # fmt: skip
    (directory / MARKER).write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")


def _swap(tmp: Path, target: Path) -> None:
    """Put the complete report ``tmp`` at ``target``; remove what was there (ours)."""
    if not os.path.lexists(target):
        os.rename(tmp, target)
        return
    if _exchange(tmp, target):  # one step: tmp now holds the old report
        shutil.rmtree(tmp, ignore_errors=True)
        return
    old = Path(tempfile.mkdtemp(prefix=f".{target.name}{_TAG}", dir=target.parent))
    old.rmdir()
    fd = _hold(target)  # the old copy stays locked while it is aside
    try:
        os.rename(target, old)
        os.rename(tmp, target)  # killed just before this: the next run moves a copy back
    finally:
        if fd is not None:
            os.close(fd)
    shutil.rmtree(old, ignore_errors=True)


def write_directory_atomically(out: str | os.PathLike, fill: Callable[[Path], None],
                               kind: str = "report") -> Path:  # fmt: skip
    """Build a report directory in a hidden sibling, then swap it into place.

    Parameters
    ----------
    out : str or path-like
        Final directory: new, empty, or a previous hoverlta report
        (:func:`output_directory`). It is replaced only once the new report is
        complete; if ``fill`` fails or the run is killed, ``out`` is left as it
        was.
    fill : callable
        Writes the report's files into the directory it is given.
    kind : str, optional
        What the report is (recorded in the marker file).

    Returns
    -------
    pathlib.Path
        The absolute report directory.
    """
    target = output_directory(out)
    fd = None
    with _locked(target.parent):  # one run at a time tidies and starts beside target
        _tidy(target)
        target = output_directory(out)  # a copy moved back is checked like any report
        tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}{_TAG}", dir=target.parent))
        try:
            fd = _hold(tmp)  # in use while this run (or a worker of it) lives
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
    try:
        fill(tmp)
        _write_marker(tmp, kind)  # last: a directory with a marker is a complete report
        os.chmod(tmp, 0o777 & ~_umask())  # mkdtemp makes it private; a report is not
        output_directory(out)  # still ours now that the report is complete
        _swap(tmp, target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    finally:
        if fd is not None:
            os.close(fd)
    return target
