"""Figs. 6-9: time responses of the configurations, one panel per output.

Draws a :class:`hoverlta.analysis.response_results.ResponseSet`: one panel per
output (the paper's Figs. 6-9: DC velocities and attitudes), every series
(configuration) in each panel, one legend, axes in the paper's units (ft/s,
deg/s, deg) or SI, and the figure's title naming the paper's figure and the
input. Written atomically as PNG and/or SVG (:mod:`hoverlta.plotting.style`).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from hoverlta.analysis.response_results import OUTPUT_KINDS, ResponseSet
from hoverlta.plotting.style import (
    display_factor,
    new_figure,
    plain_text,
    series_style,
    write_figure,
)

__all__ = ["LABELS", "response_figure", "write_response_figure"]

#: Axis label of each output (sign conventions: z down, so w_DC > 0 is descent).
LABELS = {
    "u_DC": r"$u_{DC}$ (forward)",
    "v_DC": r"$v_{DC}$ (right)",
    "w_DC": r"$w_{DC}$ (down +)",
    "p": r"roll rate $p$",
    "q": r"pitch rate $q$",
    "r": r"yaw rate $r$",
    "phi": r"roll angle $\phi$",
    "theta": r"pitch angle $\theta$",
    "psi": r"heading $\psi$",
    "x": r"CG north $x$",
    "y": r"CG east $y$",
    "h": r"CG height $h$",
}
#: Kinds of the outputs drawn (the responses' and the design model's positions).
_KINDS = {**OUTPUT_KINDS, "x": "length", "y": "length", "h": "length"}


def _moving(rs: ResponseSet) -> tuple[str, ...]:
    """Outputs that any series moves (for sets that list all outputs)."""
    keep = []
    for o in rs.outputs:
        peak = max(float(np.max(np.abs(r.outputs[o]))) for r in rs.responses)
        if peak > 1e-9:
            keep.append(o)
    return tuple(keep) or rs.outputs


def response_figure(
    rs: ResponseSet,
    units: str = "us",
    outputs: Sequence[str] | None = None,
    overlay: ResponseSet | None = None,
    labels: tuple[str, str] = ("linear (solid)", "nonlinear 6-DOF (dashed)"),
) -> Figure:
    """The figure of a response set (does not write it).

    Parameters
    ----------
    rs : ResponseSet
    units : {"us", "si"}
        Display units: the paper's (ft/s, deg/s, deg) or SI (m/s, deg/s, deg).
    outputs : sequence of str, optional
        Panels; default the set's outputs (for a set of all outputs, those
        that move).
    overlay : ResponseSet, optional
        The same series another way (e.g. the nonlinear model's,
        :func:`hoverlta.analysis.nonlinear_comparison.nonlinear_response_set`), drawn
        dashed in each series' colour; the legend then says which is which (``labels``).
    labels : tuple of str
        Legend entries of the solid and the dashed lines.
    """
    if units not in ("us", "si"):
        raise ValueError(f"units must be 'us' or 'si', got {units!r}")
    panels = tuple(outputs) if outputs is not None else rs.outputs
    if outputs is None and len(panels) > 4:
        panels = _moving(rs)
    ncols = 2 if len(panels) <= 4 else 3
    nrows = int(np.ceil(len(panels) / ncols))
    fig = new_figure(5.2 * ncols, 3.3 * nrows + 0.9)
    axes = fig.subplots(nrows, ncols, squeeze=False, sharex=True)
    handles = []
    for k, o in enumerate(panels):
        ax = axes.flat[k]
        factor, unit = display_factor(_KINDS[o], units)
        for i, r in enumerate(rs.responses):
            style = series_style(r.label, i)
            if overlay is not None:  # the series by colour; solid and dashed: which model
                variant = style["linestyle"] == ":"  # a configuration's variant: its own colour
                style = {**style, "linestyle": "-", **({"color": "#7b3294"} if variant else {})}
            (h,) = ax.plot(r.t, factor * r.outputs[o], label=plain_text(r.label), **style)
            if k == 0:
                handles.append(h)
            if overlay is not None and o in overlay.responses[i].outputs:
                s = overlay.responses[i]
                ax.plot(s.t, factor * s.outputs[o], color=h.get_color(), linestyle="--",
                        linewidth=1.3, dashes=(4, 2))  # fmt: skip
        ax.axhline(0.0, color="0.6", linewidth=0.7, zorder=0)
        ax.set_ylabel(f"{LABELS.get(o, o)} [{unit}]")
        ax.grid(True, color="0.9", linewidth=0.6)
        ax.set_xlim(float(rs.responses[0].t[0]), float(rs.responses[0].t[-1]))
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useMathText=True)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    for ax in axes.flat[len(panels) :]:
        ax.set_visible(False)
    if nrows > 1:  # panels above an empty slot carry their own time axis
        for j in range(ncols):
            if not axes[-1, j].get_visible() and axes[-2, j].get_visible():
                axes[-2, j].tick_params(labelbottom=True)
                axes[-2, j].set_xlabel("time [s]")
    fig.suptitle(plain_text(rs.title), fontsize=11.5)
    if overlay is not None:
        from matplotlib.lines import Line2D

        if len(rs.responses) == 1:  # one series: the legend says only which line is which
            handles = []
        handles += [Line2D([], [], color="0.3", linestyle="-", label=plain_text(labels[0])),
                    Line2D([], [], color="0.3", linestyle="--", label=plain_text(labels[1]))]
    fig.legend(
        handles=handles,
        loc="lower center",
        ncol=min(len(handles), 4),
        frameon=False,
        bbox_to_anchor=(0.5, 0.0),
        fontsize=9.5,
    )
    fig.tight_layout(rect=(0.0, 0.06 if len(handles) <= 4 else 0.1, 1.0, 0.97))
    return fig


def write_response_figure(
    rs: ResponseSet,
    path: str | os.PathLike,
    formats: Iterable[str] | None = None,
    units: str = "us",
    outputs: Sequence[str] | None = None,
    overlay: ResponseSet | None = None,
    labels: tuple[str, str] = ("linear (solid)", "nonlinear 6-DOF (dashed)"),
) -> list[Path]:
    """Draw a response set and write it atomically; return the written paths.

    Parameters
    ----------
    rs : ResponseSet
        E.g. :func:`hoverlta.paper.figures.paper_figure_responses` (Figs. 6-9).
    path : path-like
        ``.png`` or ``.svg`` (or any stem with ``formats``).
    formats : iterable of {"png", "svg"}, optional
    units : {"us", "si"}
    outputs : sequence of str, optional
    overlay : ResponseSet, optional
        Drawn dashed over ``rs`` (:func:`response_figure`).
    labels : tuple of str
    """
    fig = response_figure(rs, units=units, outputs=outputs, overlay=overlay, labels=labels)
    return write_figure(fig, path, formats)
