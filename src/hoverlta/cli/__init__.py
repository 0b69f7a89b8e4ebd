"""hoverlta.cli: the ``hoverlta`` command line (the commands are in :mod:`hoverlta.cli.main`)."""

from __future__ import annotations

import sys


def main() -> None:
    """Console-script entry point of ``hoverlta``.

    The command line is imported inside the guard, so Ctrl-C at any moment,
    even while the commands are still being imported, ends with one line
    (``interrupted``) and exit status 130, never a traceback.
    """
    try:
        from hoverlta.cli.main import main as run

        run()
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        raise SystemExit(130) from None
