"""Fig. 5: the characteristic modes of the configurations in the s-plane.

One panel per configuration and axis (rows: longitudinal, lateral-
directional): the poles of the paper's models (Eqs. 8-9), each labelled with
its mode name and period and damping ratio or time constant. The heave, yaw,
surge and sway roots lie within 0.03 1/s of the origin (the yaw root at
about -5e-5 1/s), which no linear axis can separate from the origin at the
scale of the oscillations, so every panel carries an inset strip: the real
axis near the origin on a symmetric-log scale, with those roots named.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from pathlib import Path

from matplotlib.figure import Figure

from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.plotting.style import COLORS, MARKERS, new_figure, plain_text, write_figure

__all__ = ["mode_figure", "write_mode_figure"]

_AXES = (("longitudinal", "longitudinal"), ("lateral", "lateral-directional"))
_LINTHRESH = 1e-6


def _label(mode) -> str:
    if mode.at_origin:
        return f"{mode.name}\n(origin)"
    if mode.is_oscillatory:
        return f"{mode.name}\nT = {mode.period:.1f} s, zeta = {mode.damping_ratio:.3g}"
    return f"{mode.name}\ntau = {mode.time_constant:.3g} s"


def _panel(fig, ax, analysis: HoverAnalysis, axis: str, title: str, color: str, marker: str):
    modes = [m.mode for m in analysis.modes if m.axis == axis]
    osc = [m for m in modes if m.is_oscillatory]
    real = [m for m in modes if not m.is_oscillatory]
    im_max = max([abs(m.eigenvalue.imag) for m in osc] + [0.1])
    re_min = min([m.eigenvalue.real for m in modes] + [-0.01])
    ax.axhline(0.0, color="0.55", lw=0.8, zorder=0)
    ax.axvline(0.0, color="0.55", lw=0.8, zorder=0)
    for m in modes:
        lam = complex(m.eigenvalue)
        pts = [lam, lam.conjugate()] if m.is_oscillatory else [lam]
        for p in pts:
            ax.plot(p.real, p.imag, marker="x", color=color, ms=9, mew=2.0, ls="none")
    x_lo, x_hi = 1.35 * re_min, 0.25 * abs(re_min)
    for m in osc:
        lam = complex(m.eigenvalue)
        right_half = (lam.real - x_lo) > 0.5 * (x_hi - x_lo)
        ax.annotate(_label(m), xy=(lam.real, lam.imag), xytext=(-9 if right_half else 9, -7),
                    textcoords="offset points", fontsize=8, va="top",
                    ha="right" if right_half else "left")  # fmt: skip
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(-1.25 * im_max, 1.25 * im_max)
    ax.set_xlabel("real part [1/s]")
    ax.set_ylabel("imaginary part [rad/s]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, color="0.92")
    ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 2), useMathText=True)
    # inset strip: the real roots on a symmetric-log real axis
    ins = ax.inset_axes((0.05, 0.25, 0.9, 0.13))
    ins.set_xscale("symlog", linthresh=_LINTHRESH, linscale=0.6)
    lo = min([m.eigenvalue.real for m in real] + [-1e-3])
    ins.set_xlim(10.0 * lo, 0.5 * _LINTHRESH)
    ins.set_ylim(-1.0, 1.6)
    ins.set_yticks([])
    ins.axhline(0.0, color="0.55", lw=0.8)
    ins.axvline(0.0, color="0.55", lw=0.6, ls=":")
    at_origin = [m.name for m in real if m.at_origin]  # one label for coincident roots
    marks = [(float(m.eigenvalue.real), _label(m).replace("\n", " "))
             for m in real if not m.at_origin]  # fmt: skip
    if at_origin:
        names = [n if at_origin.count(n) == 1 else f"{n} x{at_origin.count(n)}"
                 for n in dict.fromkeys(at_origin)]  # fmt: skip
        marks.append((0.0, f"{', '.join(names)} (origin)"))
    for x, text in sorted(marks):
        ins.plot(x, 0.0, marker=marker, color=color, ms=6, ls="none")
        ins.annotate(
            text,
            xy=(x, 0.0),
            xytext=(0, 6),
            textcoords="offset points",
            fontsize=7.2,
            ha="center",
            va="bottom",
        )
    ins.tick_params(axis="x", labelsize=7)
    ins.set_title("real roots near the origin (symlog Re axis, 1/s)", fontsize=7, pad=2)
    ins.set_facecolor("#fbfbf6")


_FIG5_TITLE = "Fig. 5: characteristic modes of the configurations with payload (paper's Eqs. 8-9)"


def mode_figure(analyses: Mapping[str, HoverAnalysis], title: str | None = None) -> Figure:
    """The Fig. 5 figure of several configurations (does not write it).

    Parameters
    ----------
    analyses : mapping of str to HoverAnalysis
        Label -> analysis, e.g. the bundled birotor, trirotor and quadrotor.
    title : str, optional
        Figure title (default: the paper's Fig. 5 caption).
    """
    if not analyses:
        raise ValueError("no configurations to plot")
    labels = list(analyses)
    fig = new_figure(5.3 * len(labels), 9.0)
    axes = fig.subplots(2, len(labels), squeeze=False)
    for j, label in enumerate(labels):
        a = analyses[label]
        beta = float(a.batch.props.beta[0])
        color = COLORS.get(label, "#333333")
        marker = MARKERS.get(label, "o")
        for i, (axis, name) in enumerate(_AXES):
            _panel(fig, axes[i, j], a, axis, f"{plain_text(label)}: {name} (beta = {beta:.3f})",
                   color, marker)  # fmt: skip
    fig.suptitle(plain_text(title) if title else _FIG5_TITLE, fontsize=12)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.965))
    return fig


def write_mode_figure(
    analyses: Mapping[str, HoverAnalysis],
    path: str | os.PathLike,
    formats: Iterable[str] | None = None,
    title: str | None = None,
) -> list[Path]:
    """Draw Fig. 5 and write it atomically; return the written paths.

    Parameters
    ----------
    analyses : mapping of str to HoverAnalysis
    path : path-like
    formats : iterable of {"png", "svg"}, optional
    title : str, optional
    """
    return write_figure(mode_figure(analyses, title), path, formats)
