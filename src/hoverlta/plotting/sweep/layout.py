"""Figure furniture of the sweep pictures: the figure, tick labels, notes and titles."""

from __future__ import annotations

import textwrap

from hoverlta.plotting.style import new_figure as _new_figure
from hoverlta.sweeps.results import SweepResults

__all__ = ["figure_title", "new_figure", "note_missing", "tidy_colorbar", "tidy_ticks"]


def new_figure(width: float, height: float):
    """A figure with constrained layout (colour bars and titles never overlap).

    Parameters
    ----------
    width, height : float
        Figure size [in].

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = _new_figure(width, height)
    fig.set_layout_engine("constrained")
    return fig


def note_missing(ax, missing: list[str], why: str) -> None:
    """Say in a panel which curves have no values (instead of silently leaving them out).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    missing : list of str or None
        Labels of the curves without values; ``[None]``: the panel has none at all.
    why : str
        The reason, e.g. ``"cannot hover"``.
    """
    if not missing:
        return
    if missing == [None]:
        text = f"no values: {why}"
        ax.text(
            0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center",
            fontsize=9, color="0.3", wrap=True,
        )  # fmt: skip
        return
    text = f"no values for {', '.join(m for m in missing if m)} ({why})"
    ax.text(
        0.01, 0.97, text, transform=ax.transAxes, ha="left", va="top", fontsize=7.5,
        color="0.3", bbox={"facecolor": "white", "alpha": 0.8, "lw": 0, "pad": 1.5},
    )  # fmt: skip


def tidy_ticks(ax) -> None:
    """Tick labels without long runs of zeros: 2e-4 as 2 x 10^-4 (offset on the axis).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    """
    for axis in ("x", "y"):
        try:
            ax.ticklabel_format(axis=axis, style="sci", scilimits=(-3, 5), useMathText=True)
        except AttributeError:  # not a scalar formatter (log axis)
            pass


def tidy_colorbar(bar) -> None:
    """Colour-bar tick labels as :func:`tidy_ticks` gives the axes.

    Parameters
    ----------
    bar : matplotlib.colorbar.Colorbar
    """
    fmt = bar.formatter
    if hasattr(fmt, "set_powerlimits"):
        fmt.set_powerlimits((-3, 5))
        fmt.set_useMathText(True)
        bar.update_ticks()


def figure_title(d: SweepResults, what: str, title: str | None) -> str:
    """The title: the sweep's name, what is shown and the ``--where`` selection, wrapped.

    Parameters
    ----------
    d : SweepResults
    what : str
        What the figure shows.
    title : str or None
        The user's title, used as given.

    Returns
    -------
    str
    """
    if title:
        return title
    name = d.sweep.get("name") or d.path.stem
    head = textwrap.fill(f"{name}: {what}", 95)
    where = textwrap.fill(f"({', '.join(d.selection)})", 95) if d.selection else ""
    return head + (f"\n{where}" if where else "")
