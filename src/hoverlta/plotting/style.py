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
import warnings
from collections.abc import Iterable
from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text

from hoverlta.model.display import to_display

__all__ = [
    "COLORS",
    "FORMATS",
    "LINESTYLES",
    "MARKERS",
    "display_factor",
    "ignore_missing_glyphs",
    "literal_texts",
    "new_figure",
    "plain_text",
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


def ignore_missing_glyphs() -> None:
    """Draw a character the font lacks (in a user's name) as the box matplotlib shows,
    without a warning and its source line on the terminal; set when plotting is imported."""
    warnings.filterwarnings("ignore", r"Glyph \d+ .* missing from font", UserWarning)


ignore_missing_glyphs()


def plain_text(text: object) -> str:
    """Text from a file (a vehicle, rotor or mixing name, a description, a note) for a
    matplotlib string, shown literally: every ``$`` is escaped, so it never starts
    mathtext, alone or beside hoverlta's own ``$...$`` in the same string.

    Parameters
    ----------
    text : object
        The user's text (converted with ``str``).

    Returns
    -------
    str
        ``text`` with ``$`` written ``\\$`` (matplotlib draws ``$``); a trailing
        backslash gets a space after it, so that it cannot escape a ``$`` that
        follows in hoverlta's format.
    """
    out = str(text).replace("$", r"\$")
    return out + " " if out.endswith("\\") else out


def literal_texts(fig: Figure) -> Figure:
    """Every text now in ``fig`` made literal with :func:`plain_text`, for a figure whose
    texts are all the user's or plain (the sweep plots): no ``$`` starts mathtext. Tick
    labels, set when the figure is drawn, keep their own formatting.

    Returns
    -------
    matplotlib.figure.Figure
        ``fig``.
    """
    for t in fig.findobj(Text):
        text = t.get_text()
        if "$" in text:
            t.set_text(plain_text(text))
    return fig


def _literal_if_unparsable(fig: Figure) -> None:
    """The safety net of :func:`save_atomically`: a text whose mathtext does not parse
    (user text that reached a figure unescaped) is drawn literally instead of failing."""
    from matplotlib.cbook import is_math_text
    from matplotlib.mathtext import MathTextParser

    parser = MathTextParser("path")
    for t in fig.findobj(Text):
        text = t.get_text()
        if not (t.get_parse_math() and is_math_text(text)):
            continue
        try:
            parser.parse(text, 72, t.get_fontproperties())
        except Exception:  # noqa: BLE001 - pyparsing's and matplotlib's parse errors alike
            t.set_parse_math(False)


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
    _literal_if_unparsable(fig)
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
