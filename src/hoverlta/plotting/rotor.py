"""Paper Fig. 3: thrust derivatives against trim thrust coefficient, to PNG or SVG.

Draws a :class:`hoverlta.analysis.rotor_curve.RotorCurve`: the normalised
collective derivative (2 / (a sigma)) dC_T/dtheta0 of the annular-momentum rotor
for each hyperbolic twist (the paper's reference family), the vehicle's own
blade with its file's twist law (linear, hyperbolic or tabulated; red dash-dot,
its trim points filled in red), the uniform-inflow result of Eq. 10, a line at
zero thrust and the trim points of the bundled configurations; beside it the
same for the shaft-velocity derivative dC_T/dwbar (the paper's "similar
approach"). One legend for both panels, below them in room reserved by the
constrained layout, so it covers no data. Matplotlib's object API with the Agg
canvas: no pyplot, no global state. Files are written atomically by
:func:`hoverlta.plotting.style.save_atomically` (temporary file in the target
directory, then :func:`os.replace`).
"""

from __future__ import annotations

import os
import textwrap
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from hoverlta.analysis.rotor_curve import BladeCurve, RotorCurve
from hoverlta.plotting.style import FORMATS, plain_text, save_atomically

__all__ = ["fig3_figure", "save_figure", "write_fig3"]

PANELS = ("theta0", "wbar")
_MARKERS = {"birotor": "o", "trirotor": "s", "quadrotor": "^"}
_EXTRA_MARKERS = ("D", "v", "P", "X", "*")
_ZERO_COLOR = "0.35"
_BLADE_COLOR = "#d62728"


def _twist_label(twist: float) -> str:
    deg = float(np.rad2deg(twist))
    return rf"annular, $\theta_h$ = {deg:g}$^\circ$" + (" (untwisted)" if deg == 0.0 else "")


def _blade_twist_label(blade: BladeCurve) -> str:
    """The file's twist law as mathtext, e.g. linear twist theta_tw = -10 deg."""
    if blade.twist_law == "tabulated":
        table = blade.twist_table or ()
        cells = [rf"{x:g}: {np.rad2deg(t):+.3g}$^\circ$" for x, t in table]
        if len(cells) > 4:
            cells = [*cells[:2], "...", cells[-1]]
        return r"tabulated twist $\Delta\theta(x)$ = " + ", ".join(cells)
    symbol = r"\theta_{tw}" if blade.twist_law == "linear" else r"\theta_h"
    return rf"{blade.twist_law} twist ${symbol}$ = {np.rad2deg(blade.twist):g}$^\circ$"


def _blade_label(blade: BladeCurve) -> str:
    heads = dict.fromkeys(n.split("_", 1)[0] for n in blade.rotors)  # front/rear, in order
    rotors = plain_text("/".join(heads))
    label = f"file's blade, {plain_text(blade.configuration)} {rotors}: {_blade_twist_label(blade)}"
    if not np.all(blade.reachable):
        lo, hi = blade.reachable_C_T
        label += f"\n(trimmable within $\\pm$0.5 rad only for {lo:.4f} $\\leq C_T \\leq$ {hi:.4f})"
    return label


def _rotor_group(names: tuple[str, ...]) -> str:
    """ "front" for front_left/front_right, "left/right" otherwise."""
    heads = {n.split("_", 1)[0] for n in names}
    return heads.pop() if len(heads) == 1 and len(names) > 1 else "/".join(names)


def _marker_groups(curve: RotorCurve) -> list[tuple[str, list, bool]]:
    """(configuration, points, on the file's blade) per configuration and payload."""
    own = () if curve.blade is None else curve.blade.trim_points
    groups: dict[tuple[str, float, bool], list] = {}
    for p in curve.trim_points:
        groups.setdefault((p.configuration, p.payload_mass, p in own), []).append(p)
    return [(config, points, mine) for (config, _, mine), points in groups.items()]


def _panel(ax, curve: RotorCurve, which: str) -> None:
    """Draw one panel of the figure (its legend entries are the figure legend's)."""
    sa2 = 0.5 * curve.solidity * curve.lift_slope
    if which == "theta0":
        ys, eq10 = curve.normalised_theta0, curve.eq10_normalised_theta0
        ylabel = r"$\dfrac{2}{a\sigma}\,\dfrac{\partial C_T}{\partial\theta_0}$  [1/rad]"
        right = r"$\partial C_T/\partial\theta_0$  [1/rad]"
        title = r"Collective pitch, $\partial C_T/\partial\theta_0$ (paper Fig. 3)"
        limit = 1.0 / 3.0
    else:
        ys, eq10 = curve.normalised_wbar, curve.eq10_normalised_wbar
        ylabel = r"$\dfrac{2}{a\sigma}\,\dfrac{\partial C_T}{\partial\bar w}$  [-]"
        right = r"$\partial C_T/\partial\bar w$  [-]"
        title = (
            r"Shaft velocity, $\partial C_T/\partial\bar w$, $\bar w = w_s/(\Omega R)$, descent > 0"
        )
        limit = 0.25
    x = curve.C_T
    ax.axvspan(x.min(), 0.0, color="0.93", zorder=0)
    ax.text(
        0.5 * x.min(),
        0.015 * limit,
        "negative\nthrust",
        ha="center",
        va="bottom",
        fontsize=8,
        color="0.4",
    )
    colors = _colors(len(curve.twists))
    for j, tw in enumerate(curve.twists):
        ax.plot(x, ys[j], color=colors[j], lw=2.0, label=_twist_label(tw))
    ax.plot(x, eq10, color="black", lw=1.6, ls="--", label="Eq. 10 (uniform inflow)")
    ax.axvline(0.0, color=_ZERO_COLOR, lw=1.0, ls=":", label=r"zero thrust, $C_T = 0$")
    blade = curve.blade
    if blade is not None:
        own = blade.normalised_theta0 if which == "theta0" else blade.normalised_wbar
        ax.plot(
            blade.C_T, own, color=_BLADE_COLOR, lw=2.0, ls="-.", zorder=4, label=_blade_label(blade)
        )
    extra = iter(_EXTRA_MARKERS)
    on_blade = " (file's blade)"
    for config, points, mine in _marker_groups(curve):
        marker = _MARKERS.get(config) or next(extra, "o")
        xs = [p.C_T for p in points]
        ys_p = [p.normalised_theta0 if which == "theta0" else p.normalised_wbar for p in points]
        where = ", ".join(f"{p.C_T:.4f} ({plain_text(_rotor_group(p.rotors))})" for p in points)
        ax.plot(
            xs,
            ys_p,
            ls="none",
            marker=marker,
            ms=8,
            mfc=_BLADE_COLOR if mine else "white",
            mec="black",
            mew=1.5,
            zorder=5,
            label=f"{plain_text(config)} trim{on_blade if mine else ''}: {where}",
        )
    ax.set_xlim(x.min(), x.max())
    ax.set_ylim(0.0, 1.08 * limit)
    ax.set_xlabel(r"trim thrust coefficient $C_T = T/(\rho\pi R^2(\Omega R)^2)$  [-]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10.5)
    ax.grid(True, color="0.85", lw=0.6)
    ax.ticklabel_format(axis="x", style="plain")
    sec = ax.secondary_yaxis("right", functions=(lambda v: v * sa2, lambda v: v / sa2))
    sec.set_ylabel(right + rf"  (= left $\times\ a\sigma/2$ = left $\times$ {sa2:.4g})")


def _blade_parameters(curve: RotorCurve) -> str:
    return rf"$\sigma$ = {curve.solidity:g}, a = {curve.lift_slope:g}/rad"


def _colors(n: int) -> list:
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    return [cmap(v) for v in np.linspace(0.0, 0.85, max(n, 2))][:n] if n > 1 else [cmap(0.35)]


def fig3_figure(curve: RotorCurve, *, panels: Sequence[str] = PANELS) -> Figure:
    """Build the Fig. 3 figure (Agg canvas attached).

    Parameters
    ----------
    curve : RotorCurve
        From :func:`hoverlta.analysis.rotor_curve.rotor_curve` or
        :func:`~hoverlta.analysis.rotor_curve.rotor_curve_for_vehicle`.
    panels : sequence of {"theta0", "wbar"}
        Panels from left to right: the collective derivative (paper Fig. 3)
        and the shaft-velocity derivative.

    Returns
    -------
    matplotlib.figure.Figure
    """
    panels = tuple(panels)
    if not panels or any(p not in PANELS for p in panels):
        raise ValueError(f"panels must be a non-empty selection of {PANELS}, got {panels}")
    width, height = (6.4 * len(panels) + 0.6, 7.0) if len(panels) > 1 else (9.0, 9.0)
    fig = Figure(figsize=(width, height), dpi=150, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, which in zip(axes, panels, strict=True):
        _panel(ax, curve, which)
    fig.suptitle(
        textwrap.fill(
            "Influence of blade twist on the rotor thrust derivatives vs trim thrust coefficient",
            int(8 * width),  # 12.5-pt bold: about 8 characters per inch
        ),
        fontsize=12.5,
        fontweight="bold",
    )
    own = (
        ""
        if curve.blade is None
        else "; red dash-dot: the file's own blade with its twist law, its trim points filled"
    )
    note = (
        f"Blade of {plain_text(curve.rotor)} ({_blade_parameters(curve)}); annular momentum "
        "(Eq. 11 model) in hover.\nReference family: hyperbolic twist "
        r"$\theta=\theta_0+\theta_h/x$, wash-out $\theta_h>0$ (paper: $\theta_I=-\theta_h$)"
        + own
        + ".\nMarkers: rotor trim points of each configuration at its file's payload (bundled "
        "vehicles: full payload), each with its own blade."
    )  # no spaces inside $...$: the lines are wrapped at spaces (8-pt: ~16 characters/inch)
    note = "\n".join(textwrap.fill(line, int(16 * width)) for line in note.split("\n"))
    # one legend for both panels (the entries are the same), below them in room the
    # constrained layout reserves ("outside"), so it hides no curve or marker
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(
        handles,
        labels,
        loc="outside lower center",
        ncol=3 if len(panels) > 1 else 1,
        fontsize=8,
        title=note,
        title_fontsize=8,
        alignment="left",
        handlelength=3.0,
        frameon=False,
    )
    return fig


def save_figure(fig: Figure, path: str | os.PathLike, fmt: str | None = None) -> Path:
    """Write a figure atomically: a temporary file in the target directory, then rename.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str or path-like
        Target file; its directory must exist.
    fmt : {"png", "svg"}, optional
        Default: from the suffix of ``path``.

    Returns
    -------
    pathlib.Path
        The written file.
    """
    target = Path(path)
    fmt = (fmt or target.suffix.lstrip(".")).lower()
    if fmt not in FORMATS:
        raise ValueError(f"figure format must be one of {FORMATS}, got {fmt!r} ({target})")
    if not target.parent.is_dir():
        raise ValueError(f"directory {str(target.parent)!r} does not exist ({target})")
    metadata = {"Date": None} if fmt == "svg" else None
    return save_atomically(fig, target, fmt, metadata=metadata)


def write_fig3(
    curve: RotorCurve,
    path: str | os.PathLike,
    *,
    svg: bool = False,
    panels: Sequence[str] = PANELS,
) -> list[Path]:
    """Draw Fig. 3 and write it to ``path`` (PNG or SVG by suffix), optionally also as SVG.

    Parameters
    ----------
    curve : RotorCurve
    path : str or path-like
        ``.png`` or ``.svg`` file.
    svg : bool
        Also write ``path`` with the suffix ``.svg`` (when ``path`` is a PNG).
    panels : sequence of {"theta0", "wbar"}
        See :func:`fig3_figure`.

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    fig = fig3_figure(curve, panels=panels)
    target = Path(path)
    out = [save_figure(fig, target)]
    if svg and target.suffix.lower() != ".svg":
        out.append(save_figure(fig, target.with_suffix(".svg"), "svg"))
    return out
