"""Write a report directory atomically: all of it or nothing."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path


def write_directory_atomically(out: Path, fill: Callable[[Path], None]) -> Path:
    """Build a directory in a temporary sibling, then move it into place.

    Parameters
    ----------
    out : pathlib.Path
        Final directory. An existing one is replaced only once the new one is
        complete; if ``fill`` fails, ``out`` is left as it was.
    fill : callable
        Writes the report's files into the directory it is given.

    Returns
    -------
    pathlib.Path
        ``out``.
    """
    out = Path(out).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        fill(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes it private; a report is not
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old.", dir=out.parent))
            old.rmdir()
            os.replace(out, old)
            os.replace(tmp, out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out
