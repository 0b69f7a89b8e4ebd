"""Which sweep picture to draw from the options of ``hoverlta sweep-plot``, and writing it."""

from __future__ import annotations

import difflib
from pathlib import Path

from hoverlta.model.display import UNIT_SYSTEMS
from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.model.files import safe_file_name
from hoverlta.plotting.style import literal_texts, write_figure
from hoverlta.plotting.sweep.column import column_figure
from hoverlta.plotting.sweep.control import control_figure
from hoverlta.plotting.sweep.curves import curve_groups
from hoverlta.plotting.sweep.feasible import feasible_figure
from hoverlta.plotting.sweep.modes import modes_1d, modes_2d
from hoverlta.sweeps.results import SweepResults, numeric_column

__all__ = ["PLOT_KINDS", "sweep_figure", "sweep_plot"]

PLOT_KINDS = ("modes", "control", "feasible")


def _default_out(results: Path, kind: str, x: str, y: str | None, fmt: str) -> Path:
    """``<results>-<kind>-<x>[-<y>].<fmt>`` next to the results (column names made safe)."""
    tag = "-".join(safe_file_name(t.replace(".", "_")) for t in (kind, x, y) if t)
    return results.with_name(f"{results.stem}-{tag}.{fmt}")


def sweep_figure(
    results: str | Path,
    *,
    x: str,
    y: str | None = None,
    kind: str = "modes",
    modes: tuple[str, ...] = ("pitch", "roll"),
    color: str | None = None,
    limits: list[str] | None = None,
    where: list[str] | None = None,
    title: str | None = None,
    units: str | None = None,
):
    """The figure of :func:`sweep_plot` (a :class:`matplotlib.figure.Figure`), not written.

    Parameters
    ----------
    results, x, y, kind, modes, color, limits, where, title, units
        As for :func:`sweep_plot`.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        Unknown columns, bad limits or selections, nothing to plot.
    """
    if units is not None and units not in UNIT_SYSTEMS:
        raise InputError([FieldProblem("--units", f"{units!r}: use si or us")])
    d = SweepResults(Path(results), units)
    d.select([d.limit(w, "--where") for w in (where or [])])
    lims = [d.limit(t, "--limit") for t in (limits or [])]
    for m in modes:
        if m not in ("pitch", "roll"):
            raise InputError([FieldProblem("--mode", f"{m!r}: use pitch or roll")])
    if kind not in PLOT_KINDS and kind not in d.units:
        close = difflib.get_close_matches(kind, [*PLOT_KINDS, *d.units], n=2, cutoff=0.6)
        hint = f" (did you mean {' or '.join(repr(c) for c in close)}?)" if close else ""
        raise InputError(
            [
                FieldProblem(
                    "--kind",
                    f"{kind!r}: must be one of {', '.join(PLOT_KINDS)} or a column name{hint}",
                )
            ]
        )
    for name, option in ((x, "--x"), (y, "--y")):
        if name is not None:
            numeric_column(d, name, option)  # an unknown or text column is named by its option
    groups = curve_groups(d, color)
    if kind == "modes":
        fig = modes_1d(d, x, modes, groups, title) if y is None else modes_2d(d, x, y, modes, title)
    elif kind == "control":
        fig = control_figure(d, x, y, groups, title)
    elif kind == "feasible":
        fig = feasible_figure(d, x, y, lims, groups, title)
    else:
        fig = column_figure(d, x, y, kind, groups, title)
    # column and sweep names, titles, selections and text values are the user's: no mathtext
    return literal_texts(fig)


def sweep_plot(
    results: str | Path,
    *,
    x: str,
    y: str | None = None,
    kind: str = "modes",
    modes: tuple[str, ...] = ("pitch", "roll"),
    color: str | None = None,
    limits: list[str] | None = None,
    where: list[str] | None = None,
    out: str | Path | None = None,
    fmt: str = "png",
    title: str | None = None,
    units: str | None = None,
) -> list[Path]:
    """Draw a picture of sweep results and write it.

    Parameters
    ----------
    results : str or pathlib.Path
        A results file of ``hoverlta sweep`` (.parquet or .csv).
    x, y : str
        Columns (usually parameters) on the axes; with ``y`` the figure is a map.
    kind : str
        ``"modes"``, ``"control"``, ``"feasible"`` or a column name.
    modes : tuple of str
        Oscillatory mode slots for ``"modes"``: ``"pitch"``, ``"roll"``.
    color : str, optional
        Column whose values give separate curves (1-D plots).
    limits : list of str
        Requirements for ``"feasible"``, e.g. ``"pitch_damping_ratio>=0.05"``.
    where : list of str
        Selections applied first, same syntax (``"Z_B==24 ft"``, ``"payload==5000 lbf"``).
    out : str or pathlib.Path, optional
        Output file; default next to ``results``.
    fmt : {"png", "svg"}
    title : str, optional
    units : {"si", "us"}, optional
        Display units; default the base vehicle's (stored in the results).

    Returns
    -------
    list of pathlib.Path

    Raises
    ------
    InputError
        Unknown columns, bad limits, nothing to plot.
    """
    path = Path(results)
    fig = sweep_figure(
        path,
        x=x,
        y=y,
        kind=kind,
        modes=modes,
        color=color,
        limits=limits,
        where=where,
        title=title,
        units=units,
    )
    target = Path(out) if out is not None else _default_out(path, kind, x, y, fmt)
    if target.suffix.lower() not in (".png", ".svg"):
        target = target.with_suffix("." + fmt)
    if not target.parent.is_dir():
        raise InputError([FieldProblem("--out", f"no such directory {target.parent}")])
    return write_figure(fig, target)
