"""The picture of one results column against one parameter (curves) or two (a map)."""

from __future__ import annotations

from hoverlta.plotting.sweep.curves import draw_groups
from hoverlta.plotting.sweep.layout import figure_title, new_figure, tidy_ticks
from hoverlta.plotting.sweep.maps import draw_map
from hoverlta.sweeps.results import SweepResults, numeric_column

__all__ = ["column_figure"]


def column_figure(d: SweepResults, x: str, y: str | None, col: str, groups, title: str | None):
    """A column against one parameter (a curve per group) or as a map over two.

    Parameters
    ----------
    d : SweepResults
        The results, with the ``--where`` selection applied.
    x : str
        Column on the horizontal axis.
    y : str or None
        Column on the vertical axis (a map), or None (curves).
    col : str
        The column shown [its display unit].
    groups : list
        Curves (:func:`hoverlta.plotting.sweep.curves.curve_groups`).
    title : str or None

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        An unknown or a text column.
    """
    v = numeric_column(d, col, "--kind")
    if y is not None:
        fig = new_figure(8.5, 6.2)
        ax = fig.subplots()
        draw_map(fig, ax, numeric_column(d, x, "--x"), numeric_column(d, y, "--y"), v, d.label(col))
        tidy_ticks(ax)
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(y))
    else:
        fig = new_figure(7.5, 4.6)
        ax = fig.subplots()
        xs = numeric_column(d, x, "--x")
        draw_groups(ax, xs, v, groups, col, d.scattered(x), "null for these variants")
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(col))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    ax.set_title(figure_title(d, col, title), fontsize=10)
    return fig
