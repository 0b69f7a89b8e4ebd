"""hoverlta.cli: the ``hoverlta`` command line (the commands are in :mod:`hoverlta.cli.main`)."""

from __future__ import annotations

import sys  # already loaded by the interpreter: no window for Ctrl-C before main()


def _redeliver_interrupt(info) -> None:
    """An interrupt that Python could only report as "Exception ignored in ..." (Ctrl-C while
    importlib ran a module-lock callback) is delivered again, where it can end the command
    cleanly; every other unraisable exception goes to Python's own hook."""
    if info.exc_type is not None and issubclass(info.exc_type, KeyboardInterrupt):
        import signal

        signal.raise_signal(signal.SIGINT)
        return
    sys.__unraisablehook__(info)


def main() -> None:
    """Console-script entry point of ``hoverlta``.

    The command line is imported inside the guard, so Ctrl-C at any moment,
    even while the commands are still being imported, ends with one line
    (``interrupted``) and exit status 130, never a traceback.
    """
    sys.unraisablehook = _redeliver_interrupt
    try:
        from hoverlta.cli.main import main as run

        run()
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        raise SystemExit(130) from None
