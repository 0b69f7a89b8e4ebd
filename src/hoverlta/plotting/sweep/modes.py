"""The ``modes`` picture: damping ratio and period of the oscillatory modes (pitch, roll)."""

from __future__ import annotations

import numpy as np

from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.plotting.sweep.curves import draw_groups
from hoverlta.plotting.sweep.layout import figure_title, new_figure, tidy_ticks
from hoverlta.plotting.sweep.maps import draw_map
from hoverlta.sweeps.results import SweepResults, numeric_column

__all__ = ["modes_1d", "modes_2d"]


def modes_1d(d: SweepResults, x: str, modes, groups, title: str | None):
    """Damping ratio [-] and period [s] of the modes against one parameter, a column per mode.

    Parameters
    ----------
    d : SweepResults
        The results, with the ``--where`` selection applied.
    x : str
        Column on the horizontal axis.
    modes : tuple of str
        ``"pitch"``, ``"roll"``.
    groups : list
        Curves (:func:`hoverlta.plotting.sweep.curves.curve_groups`).
    title : str or None

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        No variant has these modes.
    """
    fig = new_figure(5.0 * len(modes) + 1.0, 6.4)
    axes = np.atleast_2d(fig.subplots(2, len(modes), sharex=True, squeeze=False))
    xs = numeric_column(d, x, "--x")
    drew = False
    scattered = d.scattered(x)
    for mi, mode in enumerate(modes):
        ax_z, ax_t = axes[0, mi], axes[1, mi]
        z = d.column(f"{mode}_damping_ratio", "--mode")
        t = d.column(f"{mode}_period", "--mode")
        drew |= draw_groups(
            ax_z, xs, z, groups, None, scattered, "not oscillatory, or cannot hover"
        )
        draw_groups(ax_t, xs, t, groups, None, scattered, "not oscillatory, or cannot hover")
        ax_z.set_title(f"{mode} mode", fontsize=10)
        ax_z.set_ylabel("damping ratio ζ [-]")
        ax_t.set_ylabel("period [s]")
        ax_t.set_xlabel(d.label(x))
        for ax in (ax_z, ax_t):
            ax.grid(True, alpha=0.3)
    if not drew:
        raise InputError([FieldProblem("--x", "no feasible variant has these modes")])
    if any(g[0] for g in groups) or any(len(ax.collections) for ax in axes.ravel()):
        axes[0, -1].legend(fontsize=8, loc="best")
    fig.suptitle(
        figure_title(d, "damping ratio and period of the oscillatory modes", title), fontsize=11
    )
    return fig


def modes_2d(d: SweepResults, x: str, y: str, modes, title: str | None):
    """Maps of damping ratio [-] and period [s] of the modes over two parameters, a row per mode.

    Parameters
    ----------
    d : SweepResults
        The results, with the ``--where`` selection applied.
    x : str
        Column on the horizontal axis.
    y : str
        Column on the vertical axis.
    modes : tuple of str
        ``"pitch"``, ``"roll"``.
    title : str or None

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = new_figure(11.0, 4.4 * len(modes))
    axes = np.atleast_2d(fig.subplots(len(modes), 2))
    xs, ys = numeric_column(d, x, "--x"), numeric_column(d, y, "--y")
    for mi, mode in enumerate(modes):
        for ci, (prop, lab) in enumerate(
            (("damping_ratio", "damping ratio ζ [-]"), ("period", "period [s]"))
        ):
            ax = axes[mi, ci]
            v = d.column(f"{mode}_{prop}", "--mode")
            draw_map(fig, ax, xs, ys, v, f"{mode} {lab}", cmap="viridis" if ci == 0 else "magma")
            tidy_ticks(ax)
            ax.set_title(f"{mode} mode: {lab.split(' [')[0]}", fontsize=10)
            ax.set_xlabel(d.label(x))
            ax.set_ylabel(d.label(y))
    fig.suptitle(
        figure_title(d, "oscillatory modes (grey/blank: not oscillatory or infeasible)", title),
        fontsize=11,
    )
    return fig
