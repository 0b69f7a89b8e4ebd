"""The ``control`` picture: control power of the Table 2 mixings and the heave thrust margin.

With results of a base vehicle that has its own ``[[mixings]]``, each of them
(up to :data:`MAX_FILE_MIXINGS`) gets a panel of its largest response.
"""

from __future__ import annotations

import math

import numpy as np

from hoverlta.plotting.sweep.curves import draw_groups
from hoverlta.plotting.sweep.layout import figure_title, new_figure, tidy_ticks
from hoverlta.plotting.sweep.maps import draw_map
from hoverlta.sweeps.results import SweepResults, numeric_column

__all__ = ["CONTROL_PANELS", "MAX_FILE_MIXINGS", "control_figure", "control_panels"]

CONTROL_PANELS = (
    ("collective_w_dot", "heave: collective"),
    ("differential_longitudinal_collective_q_dot", "pitch: differential longitudinal collective"),
    ("differential_lateral_collective_p_dot", "roll: differential lateral collective"),
    ("differential_cyclic_r_dot", "yaw: differential cyclic"),
    ("thrust_margin", "heave thrust margin (trimmed max thrust - load)"),
)


MAX_FILE_MIXINGS = 4
_PREFIX = "mixing."


def control_panels(d: SweepResults) -> list[tuple[str, str]]:
    """The panels: :data:`CONTROL_PANELS` with the vehicle file's mixings before the margin.

    Each file mixing (columns ``mixing.<name>.<acceleration>``) is shown by the
    response with the largest median magnitude over the selected variants.

    Parameters
    ----------
    d : SweepResults

    Returns
    -------
    list of (str, str)
        (column, description) per panel.
    """
    names = [f.name for f in d.schema]
    mixes = list(dict.fromkeys(n[len(_PREFIX):n.rindex(".")] for n in names
                               if n.startswith(_PREFIX) and n.count(".") >= 2))  # fmt: skip
    extra = []
    for mix in mixes[:MAX_FILE_MIXINGS]:
        cols = [n for n in names if n.startswith(f"{_PREFIX}{mix}.")]
        sizes = []
        for c in cols:
            v = np.abs(numeric_column(d, c, "--kind"))
            sizes.append(float(np.nanmedian(v)) if np.any(np.isfinite(v)) else -1.0)
        best = cols[int(np.argmax(sizes))]
        extra.append((best, f"{mix} (vehicle file mixing)"))
    return [*CONTROL_PANELS[:-1], *extra, CONTROL_PANELS[-1]]


def control_figure(d: SweepResults, x: str, y: str | None, groups, title: str | None):
    """The panels of :data:`CONTROL_PANELS` against one parameter, or maps over two.

    Control power is the initial acceleration per degree of control [ft/s² per deg,
    deg/s² per deg in US units; m/s² per deg, deg/s² per deg in SI], the thrust
    margin a force [lbf or N].

    Parameters
    ----------
    d : SweepResults
        The results, with the ``--where`` selection applied.
    x : str
        Column on the horizontal axis.
    y : str or None
        Column on the vertical axis (maps), or None (curves).
    groups : list
        Curves (:func:`hoverlta.plotting.sweep.curves.curve_groups`).
    title : str or None

    Returns
    -------
    matplotlib.figure.Figure
    """
    panels = control_panels(d)
    if y is not None:
        rows = math.ceil(len(panels) / 2)
        fig = new_figure(11.0, 3.2 * rows)
        axes = fig.subplots(rows, 2).ravel()
        xs, ys = numeric_column(d, x, "--x"), numeric_column(d, y, "--y")
        for ax, (col, what) in zip(axes, panels, strict=False):
            v = numeric_column(d, col, "--kind")
            why = "cannot hover" if col == "thrust_margin" else "the layout cannot form this mixing"
            draw_map(fig, ax, xs, ys, v, f"[{d.display(col)[1]}]", why=why)
            ax.set_title(f"{what}\n{col}", fontsize=8)
            tidy_ticks(ax)
            ax.set_xlabel(d.label(x))
            ax.set_ylabel(d.label(y))
        for ax in axes[len(panels) :]:
            ax.axis("off")
        fig.suptitle(
            figure_title(
                d, "control power per degree of control (blank: not defined or cannot hover)", title
            ),
            fontsize=11,
        )
        return fig
    fig = new_figure(8.0, 2.1 * len(panels))
    axes = fig.subplots(len(panels), 1, sharex=True)
    xs = numeric_column(d, x, "--x")
    scattered = d.scattered(x)
    for ax, (col, what) in zip(axes, panels, strict=True):
        v = numeric_column(d, col, "--kind")
        why = "cannot hover" if col == "thrust_margin" else "the layout cannot form this mixing"
        draw_groups(ax, xs, v, groups, what, scattered, why)
        unit = d.display(col)[1]
        ax.set_ylabel(f"[{unit}]", fontsize=9)
        ax.set_title(f"{what}: {col}", fontsize=9, loc="left")
        ax.grid(True, alpha=0.3)
        if col == "thrust_margin":
            ax.axhline(0.0, color="0.3", lw=0.8)
    if any(g[0] for g in groups) or any(len(ax.collections) for ax in axes):
        axes[0].legend(fontsize=8, loc="best")
    axes[-1].set_xlabel(d.label(x))
    fig.suptitle(
        figure_title(d, "control power: initial acceleration per degree of control", title),
        fontsize=11,
    )
    return fig
