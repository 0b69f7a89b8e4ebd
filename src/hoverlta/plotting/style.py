"""Shared look and file handling of hoverlta's figures (Agg canvas, no pyplot).

Colours, markers and line styles per configuration, display-unit factors for
the paper's units (ft/s, deg/s, deg, knots) or SI, and an atomic writer:
every file is drawn into a temporary file in the target directory and moved
into place with :func:`os.replace`, so a reader never sees a half-written
figure.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from hoverlta.model.display import to_display

__all__ = [
    "COLORS",
    "FORMATS",
    "LINESTYLES",
    "MARKERS",
    "display_factor",
    "new_figure",
    "save_atomically",
    "series_style",
    "write_figure",
]

FORMATS = ("png", "svg")
COLORS = {"birotor": "#1f77b4", "trirotor": "#d62728", "quadrotor": "#2ca02c"}
MARKERS = {"birotor": "o", "trirotor": "s", "quadrotor": "^"}
LINESTYLES = {"birotor": "-", "trirotor": "--", "quadrotor": "-."}
_EXTRA_COLORS = ("#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")
DPI = 130


def series_style(label: str, index: int) -> dict:
    """Line properties for a series: by configuration name, else by position."""
    for name in COLORS:
        if label == name:
            return {"color": COLORS[name], "linestyle": LINESTYLES[name], "linewidth": 1.8}
    for name in COLORS:
        if label.startswith(name):  # a variant of a configuration: same colour, dotted
            return {"color": COLORS[name], "linestyle": ":", "linewidth": 2.0}
    return {"color": _EXTRA_COLORS[index % len(_EXTRA_COLORS)], "linestyle": "-", "linewidth": 1.6}


def display_factor(kind: str, system: str) -> tuple[float, str]:
    """Factor from SI to the display unit of ``kind`` in ``system`` and the unit.

    ``system`` is ``"us"`` (the paper's ft, ft/s, deg) or ``"si"`` (m/s,
    deg); angles are shown in degrees in both.
    """
    if kind == "angular_velocity":
        return to_display(1.0, "angle", system)[0], "deg/s"
    value, unit = to_display(1.0, kind, system)
    return value, unit


def new_figure(width: float, height: float) -> Figure:
    """A figure on an Agg canvas [inches]."""
    fig = Figure(figsize=(width, height), dpi=DPI)
    FigureCanvasAgg(fig)
    return fig


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _formats(path: Path, formats: Iterable[str] | None) -> list[str]:
    if formats is None:
        ext = path.suffix.lower().lstrip(".")
        if ext not in FORMATS:
            raise ValueError(f"{path}: the file name must end in .png or .svg (or give formats)")
        return [ext]
    out = [f.lower().lstrip(".") for f in formats]
    bad = [f for f in out if f not in FORMATS]
    if bad or not out:
        raise ValueError(f"formats must be among {', '.join(FORMATS)}, got {list(formats)}")
    return out


def write_figure(
    fig: Figure, path: str | os.PathLike, formats: Iterable[str] | None = None
) -> list[Path]:
    """Write ``fig`` atomically; return the written paths.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : path-like
        Target file. With ``formats=None`` its suffix (``.png`` / ``.svg``)
        chooses the format; otherwise one file per format is written with the
        suffix replaced.
    formats : iterable of {"png", "svg"}, optional

    Raises
    ------
    ValueError
        Unknown format, or a directory that does not exist.
    """
    path = Path(path)
    fmts = _formats(path, formats)
    directory = path.parent if str(path.parent) else Path(".")
    if not directory.is_dir():
        raise ValueError(f"{path}: the directory {directory} does not exist")
    written = []
    for fmt in fmts:
        target = path if formats is None else path.with_suffix("." + fmt)
        written.append(save_atomically(fig, target, fmt, dpi=DPI, bbox_inches="tight"))
    return written


def save_atomically(fig: Figure, target: Path, fmt: str, **savefig_kwargs: object) -> Path:
    """Draw ``fig`` into a temporary file beside ``target``, then move it into place.

    The one atomic writer of hoverlta's figures (:func:`write_figure`,
    :func:`hoverlta.plotting.rotor.save_figure`): the temporary file gets the
    usual permissions (``0o666`` less the umask) and is removed on any error,
    so ``target`` is either the complete new figure or untouched.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    target : pathlib.Path
        Final file; its directory must exist (the callers check it).
    fmt : {"png", "svg"}
    **savefig_kwargs
        Passed to :meth:`matplotlib.figure.Figure.savefig` (dpi, bbox_inches,
        metadata).

    Returns
    -------
    pathlib.Path
        ``target``.
    """
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fig.savefig(fh, format=fmt, **savefig_kwargs)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp creates 0600; use the usual mode
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return target
