"""Values against one parameter: curves (or points, median and band) per group of variants."""

from __future__ import annotations

import numpy as np

from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.plotting.style import COLORS as CONFIG_COLORS
from hoverlta.plotting.sweep.layout import note_missing, tidy_ticks
from hoverlta.sweeps.results import SweepResults

__all__ = ["PALETTE", "curve", "curve_groups", "draw_groups"]

PALETTE = (
    "#1f77b4",
    "#d62728",
    "#2ca02c",
    "#9467bd",
    "#ff7f0e",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
)


def curve_groups(d: SweepResults, color: str | None):
    """(label, row mask, colour) per curve: one per value of ``color``, or all rows.

    Vehicle names get hoverlta's colours of the configurations (birotor blue,
    trirotor red, quadrotor green), as in the other figures.

    Parameters
    ----------
    d : SweepResults
    color : str or None
        Column whose values give the curves (``--color``); None: one curve.

    Returns
    -------
    list of (str or None, numpy.ndarray or slice, str)
        Legend label (value in display units), rows, colour.

    Raises
    ------
    InputError
        More values than :data:`PALETTE` has colours.
    """
    if color is None:
        return [(None, slice(None), PALETTE[0])]
    v = d.column(color, "--color")
    values = np.unique(v[~_isnull(v)]) if v.dtype != object else np.unique(v.astype(str))
    if values.size > len(PALETTE):
        raise InputError(
            [
                FieldProblem(
                    "--color",
                    f"{color!r} has {values.size} values; at most "
                    f"{len(PALETTE)} curves (use --where to select)",
                )
            ]
        )
    if v.dtype == object:  # text: in the order of the sweep file (birotor, trirotor, ...)
        order = next(
            (p.get("values") for p in d.sweep.get("parameters", []) if p.get("name") == color),
            None,
        )
        if order:
            rank = {str(x): i for i, x in enumerate(order)}
            values = sorted(values, key=lambda x: (rank.get(x, len(rank)), x))
    out = []
    free = [c for c in PALETTE if v.dtype != object or c not in CONFIG_COLORS.values()]
    for gi, val in enumerate(values):
        if v.dtype == object and val in CONFIG_COLORS:
            c = CONFIG_COLORS[val]
        else:
            c = free[gi % len(free)]
        out.append((f"{color} = {d.value_text(color, val)}", v == val, c))
    return out


def _isnull(v):
    return np.array([x is None for x in v]) if v.dtype == object else ~np.isfinite(v)


def curve(ax, x, v, label, color, marker=None, scattered=False):
    """A line through the values; where one x has several values (other parameters, random
    draws), or x itself is random (``scattered``), the points, their median and the
    10-90 % band.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    x, v : numpy.ndarray of float
        Abscissae and values [display units]; non-finite pairs are left out.
    label : str or None
        Legend label.
    color : str
    marker : str, optional
    scattered : bool
        Whether x takes random values.

    Returns
    -------
    bool
        Whether anything was drawn.
    """
    ok = np.isfinite(x) & np.isfinite(v)
    x, v = x[ok], v[ok]
    if x.size == 0:
        return False
    ux, inv = np.unique(x, return_inverse=True)
    if ux.size == x.size and not (scattered and x.size > 30):  # one value per x: a curve
        order = np.argsort(x)
        ax.plot(x[order], v[order], color=color, lw=1.8, label=label, marker=marker, ms=3)
        return True
    if ux.size > 0.5 * x.size or ux.size > 400:  # scattered x: bin it
        edges = np.linspace(x.min(), x.max(), 31)
        inv = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, 29)
        ux = 0.5 * (edges[:-1] + edges[1:])
    ax.scatter(x, v, s=4, color=color, alpha=0.15, lw=0, rasterized=True)
    order = np.argsort(inv, kind="stable")
    bounds = np.searchsorted(inv[order], np.arange(ux.size + 1))
    med, lo, hi, xs = [], [], [], []
    for k in range(ux.size):
        seg = v[order[bounds[k] : bounds[k + 1]]]
        if seg.size:
            xs.append(ux[k])
            med.append(np.median(seg))
            lo.append(np.percentile(seg, 10))
            hi.append(np.percentile(seg, 90))
    ax.fill_between(xs, lo, hi, color=color, alpha=0.18, lw=0)
    ax.plot(xs, med, color=color, lw=1.8, label=f"{label + ': ' if label else ''}median, 10-90 %")
    return True


def draw_groups(ax, xs, v, groups, label, scattered, why) -> bool:
    """One curve per group; a note names the groups without values. True if any was drawn.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    xs, v : numpy.ndarray of float
        Abscissae and values of every variant [display units].
    groups : list
        As :func:`curve_groups` gives them.
    label : str or None
        Legend label of a curve whose group has none.
    scattered : bool
        Whether x takes random values.
    why : str
        Why values may be missing, for the note.

    Returns
    -------
    bool
    """
    missing = []
    for glabel, rows, color in groups:
        if not curve(ax, xs[rows], v[rows], glabel or label, color, scattered=scattered):
            missing.append(glabel)
    if len(missing) < len(groups):
        note_missing(ax, missing, why)
    else:
        note_missing(ax, [None], why)
        ax.set_yticks([])  # no scale for nothing
    tidy_ticks(ax)
    return len(missing) < len(groups)
