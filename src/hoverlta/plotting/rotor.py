"""Paper Fig. 3: thrust derivatives against trim thrust coefficient, to PNG or SVG.

Draws a :class:`hoverlta.analysis.rotor_curve.RotorCurve`: the normalised
collective derivative (2 / (a sigma)) dC_T/dtheta0 of the annular-momentum rotor
for each hyperbolic twist, the uniform-inflow result of Eq. 10, a line at zero
thrust and the trim points of the bundled configurations; beside it the same
for the shaft-velocity derivative dC_T/dwbar (the paper's "similar approach").
Matplotlib's object API with the Agg canvas: no pyplot, no global state.
Files are written atomically by :func:`hoverlta.plotting.style.save_atomically`
(temporary file in the target directory, then :func:`os.replace`).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from hoverlta.analysis.rotor_curve import RotorCurve
from hoverlta.plotting.style import FORMATS, save_atomically

__all__ = ["FORMATS", "fig3_figure", "save_figure", "write_fig3"]

PANELS = ("theta0", "wbar")
_MARKERS = {"birotor": "o", "trirotor": "s", "quadrotor": "^"}
_EXTRA_MARKERS = ("D", "v", "P", "X", "*")
_ZERO_COLOR = "0.35"


def _twist_label(twist: float) -> str:
    deg = float(np.rad2deg(twist))
    return rf"annular, $\theta_h$ = {deg:g}$^\circ$" + (" (untwisted)" if deg == 0.0 else "")


def _rotor_group(names: tuple[str, ...]) -> str:
    """ "front" for front_left/front_right, "left/right" otherwise."""
    heads = {n.split("_", 1)[0] for n in names}
    return heads.pop() if len(heads) == 1 and len(names) > 1 else "/".join(names)


def _panel(ax, curve: RotorCurve, which: str) -> None:
    """Draw one panel of the figure."""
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
    extra = iter(_EXTRA_MARKERS)
    groups: dict[tuple[str, float], list] = {}
    for p in curve.trim_points:
        groups.setdefault((p.configuration, p.payload_mass), []).append(p)
    for (config, _), points in groups.items():
        marker = _MARKERS.get(config) or next(extra, "o")
        xs = [p.C_T for p in points]
        ys_p = [p.normalised_theta0 if which == "theta0" else p.normalised_wbar for p in points]
        where = ", ".join(f"{p.C_T:.4f} ({_rotor_group(p.rotors)})" for p in points)
        ax.plot(
            xs,
            ys_p,
            ls="none",
            marker=marker,
            ms=8,
            mfc="white",
            mec="black",
            mew=1.5,
            zorder=5,
            label=f"{config} trim: {where}",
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
    ax.legend(
        loc="upper center",
        ncol=2,
        fontsize=8,
        framealpha=0.95,
        title=_legend_title(curve),
        title_fontsize=8,
    )


def _legend_title(curve: RotorCurve) -> str:
    return rf"blade: $\sigma$ = {curve.solidity:g}, a = {curve.lift_slope:g}/rad"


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
    fig = Figure(figsize=(6.4 * len(panels) + 0.6, 5.6), dpi=150, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, which in zip(axes, panels, strict=True):
        _panel(ax, curve, which)
    fig.suptitle(
        "Influence of blade twist on the rotor thrust derivatives vs trim thrust coefficient",
        fontsize=12.5,
        fontweight="bold",
    )
    fig.supxlabel(
        f"Blade of {curve.rotor}; annular momentum (Eq. 11 model) in hover; hyperbolic twist "
        r"$\theta = \theta_0 + \theta_h/x$, wash-out $\theta_h > 0$ "
        r"(paper: $\theta_I = -\theta_h$)."
        "\nMarkers: rotor trim points of each configuration at its file's payload (bundled"
        " vehicles: full payload), each with its own blade.",
        fontsize=8,
        color="0.25",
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
