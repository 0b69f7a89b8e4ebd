"""Values over two parameters: a colour map on the grid of points, or coloured scattered points."""

from __future__ import annotations

import numpy as np

from hoverlta.plotting.sweep.layout import note_missing, tidy_colorbar

__all__ = ["draw_map", "grid_mean", "on_grid"]


def on_grid(x, y, v):
    """Values on the (x, y) grid if the points form one: (ux, uy, V, per-cell count) or None.

    Parameters
    ----------
    x, y : numpy.ndarray of float
        The two parameters of every variant [display units].
    v : numpy.ndarray of float
        Values [display unit]; several per cell give their median.

    Returns
    -------
    tuple of (numpy.ndarray, numpy.ndarray, numpy.ndarray, int) or None
        Grid values of x and y, the values (rows y, columns x; NaN where none), the
        largest number of variants in a cell; None if the points are scattered.
    """
    ux, ix = np.unique(x, return_inverse=True)
    uy, iy = np.unique(y, return_inverse=True)
    if ux.size * uy.size > 4_000_000 or ux.size > 2000 or uy.size > 2000:
        return None
    if ux.size * uy.size > 4 * x.size:  # scattered points, not a grid
        return None
    cell = ix * uy.size + iy
    count = np.bincount(cell, minlength=ux.size * uy.size)
    if count.max() == 1:
        V = np.full(ux.size * uy.size, np.nan)
        V[cell] = v
    else:  # several variants per cell: the median
        V = np.full(ux.size * uy.size, np.nan)
        order = np.argsort(cell, kind="stable")
        bounds = np.searchsorted(cell[order], np.arange(ux.size * uy.size + 1))
        for k in np.flatnonzero(count):
            seg = v[order[bounds[k] : bounds[k + 1]]]
            seg = seg[np.isfinite(seg)]
            V[k] = np.median(seg) if seg.size else np.nan
    return ux, uy, V.reshape(ux.size, uy.size).T, int(count.max())


def draw_map(
    fig, ax, x, y, v, label, cmap="viridis", norm=None, why="null for every variant shown"
):
    """A colour map of values over two parameters (a grid, or coloured points), with its bar.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    ax : matplotlib.axes.Axes
    x, y : numpy.ndarray of float
        The two parameters of every variant [display units].
    v : numpy.ndarray of float
        Values [display unit]; NaN for null.
    label : str
        Colour-bar label, with the unit.
    cmap : str or matplotlib.colors.Colormap
    norm : matplotlib.colors.Normalize, optional
        Given: no colour bar (the caller draws a legend).
    why : str
        Why every value may be null, for the note drawn instead of the map.

    Returns
    -------
    matplotlib.cm.ScalarMappable or None
        None if there is nothing to colour.
    """
    if not np.any(np.isfinite(v)):  # nothing to colour: say so, no meaningless colour bar
        ax.set_xlim(np.nanmin(x), np.nanmax(x))
        ax.set_ylim(np.nanmin(y), np.nanmax(y))
        note_missing(ax, [None], why)
        return None
    g = on_grid(x, y, v)
    if g is not None:
        ux, uy, V, per_cell = g
        im = ax.pcolormesh(ux, uy, np.ma.masked_invalid(V), shading="nearest", cmap=cmap, norm=norm)
    else:
        ok = np.isfinite(v)
        im = ax.scatter(x[ok], y[ok], c=v[ok], s=6, cmap=cmap, norm=norm, lw=0, rasterized=True)
        per_cell = 1
    if norm is None:
        bar = fig.colorbar(im, ax=ax)
        bar.set_label(label + (f" (median of {per_cell} per cell)" if per_cell > 1 else ""))
        tidy_colorbar(bar)
    null = ~np.isfinite(v)
    if np.any(null) and g is None:
        ax.scatter(x[null], y[null], s=6, color="0.8", lw=0, label="undefined")
    return im


def grid_mean(x, y, v):
    """The mean of the values in each cell of the (x, y) grid.

    Parameters
    ----------
    x, y : numpy.ndarray of float
        The two parameters of every variant [display units].
    v : numpy.ndarray of float
        Values, e.g. 1.0 where a variant meets the limits [-].

    Returns
    -------
    tuple of (numpy.ndarray, numpy.ndarray, numpy.ndarray, int)
        Grid values of x and y, the means (rows y, columns x), the largest count per cell.
    """
    ux, ix = np.unique(x, return_inverse=True)
    uy, iy = np.unique(y, return_inverse=True)
    cell = ix * uy.size + iy
    s = np.bincount(cell, weights=v, minlength=ux.size * uy.size)
    c = np.bincount(cell, minlength=ux.size * uy.size)
    with np.errstate(invalid="ignore"):
        V = (s / c).reshape(ux.size, uy.size).T
    return ux, uy, V, int(c.max())
