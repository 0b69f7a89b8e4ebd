"""Fig. 4: steady vertical and lateral velocities vs collective and cyclic.

Draws a :class:`hoverlta.analysis.steady_states.SteadyStateCurves`: on the
left the steady climb rate against collective on all rotors, with and without
hull cross-flow drag; on the right the steady lateral gust that lateral
cyclic on all rotors balances, against cyclic for several payloads (top) and
against payload at one cyclic (bottom). The drag area's origin (calibrated
from the paper's gust claim, or given) is printed under the figure. Paper
units by default (ft/s, deg, knots, lb), or SI (m/s, deg, m/s, kg).
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from hoverlta.analysis.steady_states import SteadyStateCurves
from hoverlta.model.units import from_si
from hoverlta.plotting.style import display_factor, new_figure, plain_text, write_figure

__all__ = ["steady_figure", "write_steady_figure"]

_PAYLOAD_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#7f7f7f")


def _wrap(text: str, width: int = 150) -> str:
    words, lines, line = text.split(), [], ""
    for w in words:
        if len(line) + len(w) + 1 > width:
            lines.append(line)
            line = w
        else:
            line = f"{line} {w}".strip()
    return "\n".join([*lines, line])


def steady_figure(curves: SteadyStateCurves, units: str = "us") -> Figure:
    """The Fig. 4 figure (does not write it).

    Parameters
    ----------
    curves : SteadyStateCurves
    units : {"us", "si"}
        ft/s, knots, lb (the paper's) or m/s, m/s, kg.
    """
    if units not in ("us", "si"):
        raise ValueError(f"units must be 'us' or 'si', got {units!r}")
    v, g = curves.vertical, curves.gust
    speed, speed_unit = display_factor("speed", units)
    deg = float(np.degrees(1.0))
    if units == "us":
        gust_f, gust_unit = from_si(1.0, "knot"), "knots"
        pay_f, pay_unit = 1.0 / 0.45359237, "lb"
    else:
        gust_f, gust_unit = 1.0, "m/s"
        pay_f, pay_unit = 1.0, "kg"

    fig = new_figure(12.5, 6.4)
    grid = fig.add_gridspec(2, 2, width_ratios=(1.0, 1.0), hspace=0.85, wspace=0.28)
    ax = fig.add_subplot(grid[:, 0])
    x = deg * v.collective
    ax.plot(x, speed * v.climb_without_drag, color="#1f77b4", lw=2.0,
            label="without hull drag (linear: rotor damping only)")  # fmt: skip
    ax.plot(x, speed * v.climb_with_drag, color="#d62728", lw=2.0, ls="--",
            label=f"with hull cross-flow drag (C_D = {v.drag.drag_coefficient:.2f})")  # fmt: skip
    ax.set_xlabel("collective pitch on all rotors [deg]")
    ax.set_ylabel(f"steady climb rate [{speed_unit}] (up +)")
    ax.set_title(f"Vertical: {plain_text(v.vehicle)}, heave time constant "
                 f"{v.heave_time_constant:.0f} s", fontsize=10.5)  # fmt: skip
    ax.grid(True, color="0.9")
    ax.set_xlim(float(x.min()), float(x.max()))
    ax.set_ylim(bottom=0.0)
    ax.legend(loc="upper left", fontsize=9, frameon=False)
    per_deg = speed * v.climb_per_radian / deg
    ax.annotate(f"{per_deg:.1f} {speed_unit} per deg without drag", xy=(0.97, 0.05),
                xycoords="axes fraction", ha="right", fontsize=9, color="#1f77b4")  # fmt: skip

    ax1 = fig.add_subplot(grid[0, 1])
    c = deg * g.lateral_cyclic
    for i, (m, b) in enumerate(zip(g.payloads, g.beta, strict=True)):
        ax1.plot(c, gust_f * g.gust_vs_cyclic[i], color=_PAYLOAD_COLORS[i % 6], lw=1.8,
                 label=f"payload {pay_f * m:,.0f} {pay_unit} (beta = {b:.3f})")  # fmt: skip
    cal = g.drag
    if cal.source == "calibrated" and cal.gust_speed is not None and cal.lateral_cyclic is not None:
        ax1.plot(deg * cal.lateral_cyclic, gust_f * cal.gust_speed, "o", mfc="none", mec="k",
                 ms=8, label="calibration point (paper's claim)")  # fmt: skip
    ax1.set_xlabel("lateral cyclic on all rotors [deg]")
    ax1.set_ylabel(f"balanced gust [{gust_unit}]")
    ax1.set_title("Lateral: steady gust balanced by lateral cyclic", fontsize=10.5)
    ax1.set_xlim(float(c.min()), float(c.max()))
    ax1.grid(True, color="0.9")
    ax1.set_ylim(0.0, 1.55 * gust_f * float(np.max(g.gust_vs_cyclic)))  # room for the legend
    ax1.legend(loc="upper left", fontsize=7.8, frameon=False, ncol=2, columnspacing=1.0)

    ax2 = fig.add_subplot(grid[1, 1])
    p = pay_f * g.payload_sweep
    ax2.plot(p, gust_f * g.gust_vs_payload, color="k", lw=1.8)
    ax2.set_xlabel(f"payload [{pay_unit}]")
    ax2.set_ylabel(f"balanced gust [{gust_unit}]")
    ax2.set_title(f"Balanced gust vs payload at {deg * g.sweep_cyclic:g} deg lateral cyclic",
                  fontsize=10.5, pad=34)  # fmt: skip
    ax2.set_xlim(float(p.min()), float(p.max()))
    ax2.set_ylim(bottom=0.0)
    ax2.grid(True, color="0.9")
    top = ax2.secondary_xaxis(
        "top",
        functions=(
            lambda q: _beta_of(q / pay_f, g),
            lambda b: pay_f * _payload_of(b, g),
        ),
    )
    top.set_xlabel("buoyancy ratio beta [-]", fontsize=9, labelpad=2)
    lo, hi = float(np.min(g.beta_sweep)), float(np.max(g.beta_sweep))
    ticks = [b for b in np.arange(1.0, 0.0, -0.02) if lo - 1e-9 <= b <= hi + 1e-9]
    top.set_ticks(ticks[:: max(1, len(ticks) // 5)])
    top.tick_params(labelsize=8.5)
    fig.suptitle("Fig. 4: steady-state vertical and lateral velocities vs collective and cyclic",
                 fontsize=12)  # fmt: skip
    fig.text(0.5, -0.02, _wrap("Drag: " + curves.calibration_note), ha="center", va="top",
             fontsize=8, color="0.25")  # fmt: skip
    return fig


def _beta_of(payload, g) -> np.ndarray:
    """beta at payloads [kg], interpolated on the sweep (monotonic)."""
    return np.interp(payload, g.payload_sweep, g.beta_sweep)


def _payload_of(beta, g) -> np.ndarray:
    order = np.argsort(g.beta_sweep)
    return np.interp(beta, g.beta_sweep[order], g.payload_sweep[order])


def write_steady_figure(
    curves: SteadyStateCurves,
    path: str | os.PathLike,
    formats: Iterable[str] | None = None,
    units: str = "us",
) -> list[Path]:
    """Draw Fig. 4 and write it atomically; return the written paths.

    Parameters
    ----------
    curves : SteadyStateCurves
        From :func:`hoverlta.analysis.steady_states.figure4_steady_states`.
    path : path-like
    formats : iterable of {"png", "svg"}, optional
    units : {"us", "si"}
    """
    return write_figure(steady_figure(curves, units), path, formats)
