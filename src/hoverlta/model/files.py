"""File names and text files: what hoverlta writes, and under which name.

Two reasons, both about writing files safely:

- :func:`write_text_atomically`: write a text file into a temporary file beside
  its target and move it into place with :func:`os.replace` (vehicle files
  written by hoverlta, sweep manifests and unit sidecars), with the usual
  permissions (``0o666`` less the umask) and no temporary file left behind on
  an error. The reader sees the old file or the whole new one.
- :func:`safe_file_name`: the one way a name from an input file (vehicle,
  rotor, mixing, sweep names) becomes part of a file name. A name is text, never
  a path: no separators, no leading dot, bounded length, unique in its directory.
"""

from __future__ import annotations

import hashlib
import os
import re
import tempfile
import unicodedata
from collections.abc import Collection
from pathlib import Path

__all__ = ["MAX_NAME_LENGTH", "safe_file_name", "write_text_atomically"]

#: longest file-name part made from a name [characters]; far below every file system's limit
MAX_NAME_LENGTH = 64

#: names Windows reserves whatever the extension (a report copied there must still open)
_RESERVED = {"con", "prn", "aux", "nul", *(f"com{i}" for i in range(10)),
             *(f"lpt{i}" for i in range(10))}  # fmt: skip

_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")


def _digest(name: str) -> str:
    return hashlib.sha256(name.encode("utf-8", "surrogatepass")).hexdigest()[:8]


def safe_file_name(
    name: str, taken: Collection[str] = (), max_length: int = MAX_NAME_LENGTH
) -> str:
    """A file name made from ``name``: text only, never a path.

    Letters with accents lose them (``"Zeppelin Ü"`` -> ``"Zeppelin-U"``); every
    run of characters other than ASCII letters, digits, ``.``, ``_`` and ``-``
    becomes one ``-`` (so ``/``, ``\\``, ``:``, spaces, ``<`` and control characters
    never reach the file system); leading dots, dashes and underscores and
    trailing dots go (no hidden files, no ``..``, nothing read as an option). A
    name with nothing left becomes ``name-<hash>``, one longer than
    ``max_length`` is cut and ends in ``-<hash>`` of the whole name, so distinct
    long names stay distinct. Names Windows reserves (``CON``, ``NUL`` ...) get
    a trailing ``_``.

    Parameters
    ----------
    name : str
        The name as written in the input file.
    taken : collection of str, optional
        File names already used in the same directory; the result is not one
        of them, compared without case (``-2``, ``-3`` ... appended), because
        some file systems ignore case.
    max_length : int, optional
        Longest result without a ``-N`` suffix [characters] (at least 16).

    Returns
    -------
    str
        A non-empty file name of ``[A-Za-z0-9._-]`` characters.
    """
    if max_length < 16:
        raise ValueError(f"max_length must be at least 16, got {max_length}")
    ascii_ = unicodedata.normalize("NFKD", str(name)).encode("ascii", "ignore").decode("ascii")
    slug = _UNSAFE.sub("-", ascii_).lstrip("._-").rstrip(".-")
    if not slug:
        slug = f"name-{_digest(name)}"
    elif len(slug) > max_length:
        slug = slug[: max_length - 9].rstrip(".-") + "-" + _digest(name)
    stem = slug.split(".")[0]
    if stem.lower() in _RESERVED:
        slug = stem + "_" + slug[len(stem) :]
    used = {t.lower() for t in taken}
    candidate, n = slug, 1
    while candidate.lower() in used:
        n += 1
        candidate = f"{slug}-{n}"
    return candidate


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_text_atomically(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically.

    Parameters
    ----------
    path : path-like
        Target file; its directory must exist.
    text : str

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    target = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp creates 0600; use the usual mode
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return target
