"""The ``feasible`` picture: where the variants meet the limits, or the share that does."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.patches import Patch

from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.plotting.sweep.curves import PALETTE
from hoverlta.plotting.sweep.layout import figure_title, new_figure, tidy_colorbar, tidy_ticks
from hoverlta.plotting.sweep.maps import grid_mean, on_grid
from hoverlta.sweeps.limits import Limit, limit_status
from hoverlta.sweeps.results import SweepResults, numeric_column

__all__ = ["feasible_figure"]


def feasible_figure(
    d: SweepResults, x: str, y: str | None, limits: list[Limit], groups, title: str | None
):
    """Over two parameters, which variants meet the limits (else the first limit missed, or
    with several variants per point the fraction meeting them all); over one, that fraction.

    Parameters
    ----------
    d : SweepResults
        The results, with the ``--where`` selection applied.
    x : str
        Column on the horizontal axis.
    y : str or None
        Column on the vertical axis (a map), or None (curves).
    limits : list of Limit
        The ``--limit`` requirements.
    groups : list
        Curves (:func:`hoverlta.plotting.sweep.curves.curve_groups`).
    title : str or None

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        No limit given.
    """
    if not limits:
        raise InputError([FieldProblem("--limit", "the feasible plot needs at least one limit")])
    cat, labels = limit_status(d, limits)
    xs = numeric_column(d, x, "--x")
    shown = ", ".join(lim.shown(d.system) for lim in limits)
    what = "feasible region for " + shown
    if y is None:
        what = "share of variants meeting " + shown
    if y is not None:
        ys = numeric_column(d, y, "--y")
        fig = new_figure(8.5, 6.2)
        ax = fig.subplots()
        colors = ["#2ca02c"] + [PALETTE[(3 + k) % len(PALETTE)] for k in range(len(limits))]
        colors.append("#7f7f7f")
        cmap = ListedColormap(colors)
        norm = BoundaryNorm(np.arange(len(colors) + 1) - 0.5, len(colors))
        g = on_grid(xs, ys, cat.astype(float))
        if g is not None and g[3] > 1:  # several variants per point: fraction meeting limits
            ux, uy, V, n = grid_mean(xs, ys, (cat == 0).astype(float))
            im = ax.pcolormesh(ux, uy, V, shading="nearest", cmap="RdYlGn", vmin=0, vmax=1)
            bar = fig.colorbar(im, ax=ax)
            bar.set_label(f"fraction of variants meeting all limits ({n} per point)")
            tidy_colorbar(bar)
        else:
            if len(limits) > 1:
                what += " (colour: first limit missed)"
            if g is not None:
                ux, uy, V, _ = g
                ax.pcolormesh(
                    ux, uy, np.ma.masked_invalid(V), shading="nearest", cmap=cmap, norm=norm
                )
            else:
                ax.scatter(xs, ys, c=cat, s=6, cmap=cmap, norm=norm, lw=0, rasterized=True)
            present = set(np.unique(cat).tolist())
            handles = [
                Patch(color=colors[k], label=labels[k]) for k in range(len(labels)) if k in present
            ]
            # below the map, never over it
            fig.legend(
                handles=handles, fontsize=8, loc="outside lower center",
                ncols=min(len(handles), 2), frameon=False,
            )  # fmt: skip
        tidy_ticks(ax)
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(y))
        ax.set_title(figure_title(d, what, title), fontsize=10)
        return fig
    fig = new_figure(7.5, 4.6)
    ax = fig.subplots()
    scattered = d.scattered(x)
    for glabel, rows, color in groups:
        ok = (cat[rows] == 0).astype(float)
        xr = xs[rows]
        if xr.size == 0:
            continue
        ux, inv = np.unique(xr, return_inverse=True)
        if ux.size == xr.size and (ux.size > 60 or (scattered and ux.size > 30)):  # random x
            edges = np.linspace(xr.min(), xr.max(), 31)
            inv = np.clip(np.searchsorted(edges, xr, side="right") - 1, 0, 29)
            ux = 0.5 * (edges[:-1] + edges[1:])
        frac = np.bincount(inv, weights=ok, minlength=ux.size)
        cnt = np.bincount(inv, minlength=ux.size)
        has = cnt > 0
        ax.plot(
            ux[has],
            frac[has] / cnt[has],
            color=color,
            lw=1.8,
            marker="o",
            ms=3,
            label=glabel or "all variants",
        )
    ax.set_ylim(-0.03, 1.03)
    tidy_ticks(ax)
    ax.set_ylabel("fraction meeting all limits [-]")
    ax.set_xlabel(d.label(x))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    ax.set_title(figure_title(d, what, title), fontsize=10)
    return fig
