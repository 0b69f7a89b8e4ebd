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


#: Set once the process has received SIGINT (Ctrl-C), whatever exception it then became.
interrupt_received = False


def _on_sigint(signum, frame) -> None:
    """Python's own SIGINT behaviour (raise KeyboardInterrupt), remembering that it came: a
    C extension interrupted while a module initialises reports it as another exception
    (seen: ``ImportError: initialization failed`` from numba's import under Ctrl-C), which
    the command guard then reports as the interruption it was."""
    global interrupt_received
    interrupt_received = True
    import signal

    signal.default_int_handler(signum, frame)


def main() -> None:
    """Console-script entry point of ``hoverlta``.

    The command line is imported inside the guard, so Ctrl-C at any moment,
    even while the commands are still being imported, ends with one line
    (``interrupted``) and exit status 130, never a traceback.
    """
    sys.unraisablehook = _redeliver_interrupt
    import signal  # a small module over the built-in _signal

    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, _on_sigint)
    try:
        from hoverlta.cli.main import main as run

        run()
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        raise SystemExit(130) from None
