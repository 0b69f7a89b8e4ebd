"""Figures of a nonlinear simulation (``hoverlta simulate``): states, controls, track.

Three figures of a :class:`hoverlta.analysis.simulation.SimulationResult`, each
with every run (a Monte Carlo batch: thin lines, at most :data:`MAX_LINES`, and
the median in black):

- ``states``: position, body velocities, rates and Euler angles against time (with,
  for control inputs alone in calm air, the coupled linear model's attitudes and
  rates for the same inputs, dashed);
- ``controls``: each rotor's applied collective, longitudinal and lateral cyclic,
  its thrust and shaft power (as fractions of its thrust limit and installed
  power), and the wind;
- ``track``: the ground track seen from above with the heading drawn along it,
  the height against time and the attitude against time (and, with a slung
  load, the load's horizontal offset from the vehicle).

Display units: SI (m, m/s, deg) or US customary (ft, ft/s, deg). Names from files
(the vehicle's, the scenario's, rotors') are drawn as literal text.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

from hoverlta.plotting.style import (
    COLORS,
    display_factor,
    new_figure,
    plain_text,
    write_figure,
)

__all__ = ["MAX_LINES", "FIGURES", "simulation_figures", "write_simulation_figures"]

#: Most runs drawn in one panel [-].
MAX_LINES = 60
#: The figures, in order: stem -> caption.
FIGURES = {
    "states": "Position, body velocities, rates and attitude",
    "controls": "Applied rotor controls, thrust, power and wind",
    "track": "Ground track, height and attitude",
}

_RUN_COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf")


def _readable(ax, floor: float) -> None:
    """Widen a panel's y range to at least ``floor`` (display units) about its middle, so
    that a constant or rounding-level signal shows as a flat line, not as 1e-11 ticks."""
    lo, hi = ax.get_ylim()
    if hi - lo < floor:
        mid = 0.5 * (lo + hi)
        ax.set_ylim(mid - 0.5 * floor, mid + 0.5 * floor)
    ax.ticklabel_format(axis="y", useOffset=False)


#: least y range of a panel of each kind, in display units
_FLOOR = {"length": 0.1, "speed": 0.01, "angular_velocity": 0.01, "angle": 0.1}


def _lines(ax, t, y, factor, runs_style):
    """Every run's line (or a sample of them and the median) on ``ax``."""
    B = y.shape[0]
    if B == 1:
        ax.plot(t, factor * y[0], color=runs_style, linewidth=1.6)
        return
    step = max(1, math.ceil(B / MAX_LINES))
    for b in range(0, B, step):
        ax.plot(t, factor * y[b], color="#1f77b4", linewidth=0.6, alpha=0.35)
    ax.plot(t, factor * np.median(y, axis=0), color="black", linewidth=1.4)


def _title(result, what: str, median: bool = True) -> str:
    p = result.plan
    name = p.name or "scenario"
    runs = "" if result.runs == 1 else (f", {result.runs} runs (median in black)" if median
                                        else f", {result.runs} runs")  # fmt: skip
    return f"{plain_text(p.vehicle_name)}: {plain_text(name)}, {what}{runs}"


def states_figure(result, units: str = "si"):
    """Position, body velocities, rates and Euler angles against time (4 x 3 panels)."""
    fig = new_figure(11.0, 10.0)
    rows = (("north", "east", "down"), ("u", "v", "w"), ("p", "q", "r"),
            ("roll", "pitch", "yaw"))  # fmt: skip
    labels = {"north": "north", "east": "east", "down": "down", "u": "u (forward)",
              "v": "v (right)", "w": "w (down)", "p": "roll rate p", "q": "pitch rate q",
              "r": "yaw rate r", "roll": "roll", "pitch": "pitch", "yaw": "yaw"}  # fmt: skip
    from hoverlta.analysis.simulation import OUTPUT_KINDS

    axes = fig.subplots(4, 3, sharex=True)
    for i, row in enumerate(rows):
        for j, o in enumerate(row):
            ax = axes[i, j]
            factor, unit = display_factor(OUTPUT_KINDS[o], units)
            _lines(ax, result.time, result.outputs[o], factor, COLORS["trirotor"])
            ax.axhline(factor * result.trim_outputs[o], color="0.6", linewidth=0.7,
                       linestyle=":")  # fmt: skip
            if result.linear is not None and o in result.linear:
                ax.plot(result.time, factor * (result.trim_outputs[o] + result.linear[o]),
                        color="black", linewidth=1.1, linestyle="--",
                        label="linear model (coupled), same inputs")  # fmt: skip
            ax.set_ylabel(f"{labels[o]} [{unit}]", fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.tick_params(labelsize=8)
            _readable(ax, _FLOOR[OUTPUT_KINDS[o]])
    for ax in axes[-1]:
        ax.set_xlabel("time [s]", fontsize=9)
    if result.linear is not None:
        handles, texts = axes[3, 0].get_legend_handles_labels()
        fig.legend(handles, texts, loc="lower center", frameon=False, fontsize=9)
        fig.suptitle(_title(result, "states (solid: nonlinear)"), fontsize=11)
        fig.tight_layout(rect=(0, 0.03, 1, 0.97))
        return fig
    fig.suptitle(_title(result, "states"), fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    return fig


def controls_figure(result, units: str = "si"):
    """Applied controls per rotor, thrust and power ratios per rotor, and the wind."""
    fig = new_figure(11.0, 7.5)
    axes = fig.subplots(2, 3, sharex=True)
    deg, _ = display_factor("angle", units)
    names = result.rotor_names
    controls = ("collective", "longitudinal_cyclic", "lateral_cyclic")
    thrust_limit, power_limit = result.thrust_limit, result.installed_power
    for j, c in enumerate(controls):
        ax = axes[0, j]
        for i, r in enumerate(names):
            k = result.input_names.index(f"{r}_{c}")
            color = _RUN_COLORS[i % len(_RUN_COLORS)]
            y = result.controls[:, :, k]
            for b in range(0, y.shape[0], max(1, math.ceil(y.shape[0] / MAX_LINES))):
                ax.plot(result.time, deg * y[b], color=color, linewidth=1.3 if y.shape[0] == 1
                        else 0.6, alpha=1.0 if y.shape[0] == 1 else 0.4,
                        label=plain_text(r) if b == 0 else None)  # fmt: skip
        ax.set_ylabel(f"{c.replace('_', ' ')} [deg]", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
        _readable(ax, 0.1)
    axes[0, 0].legend(fontsize=8, frameon=False)
    for j, (what, data, limit) in enumerate((("thrust / limit", result.thrust, thrust_limit),
                                             ("power / installed", result.power, power_limit))):
        ax = axes[1, j]
        for i in range(len(names)):
            color = _RUN_COLORS[i % len(_RUN_COLORS)]
            lim = np.asarray(limit)[..., i].reshape(-1, 1)  # per run (B, 1), or one for all
            if not np.all(np.isfinite(lim) & (lim > 0)):
                continue
            y = data[:, :, i] / lim
            for b in range(0, y.shape[0], max(1, math.ceil(y.shape[0] / MAX_LINES))):
                ax.plot(result.time, y[b], color=color, linewidth=1.3 if y.shape[0] == 1
                        else 0.6, alpha=1.0 if y.shape[0] == 1 else 0.4)  # fmt: skip
        ax.axhline(1.0, color="0.3", linewidth=0.8, linestyle="--")
        ax.set_ylabel(f"{what} [-]", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
        _readable(ax, 0.05)
    ax = axes[1, 2]
    f_speed, u_speed = display_factor("speed", units)
    for j, (c, color) in enumerate(zip(("north", "east", "down"), _RUN_COLORS, strict=False)):
        y = result.wind[:, :, j]
        for b in range(0, y.shape[0], max(1, math.ceil(y.shape[0] / MAX_LINES))):
            ax.plot(result.time, f_speed * y[b], color=color, linewidth=1.2 if y.shape[0] == 1
                    else 0.5, alpha=1.0 if y.shape[0] == 1 else 0.35,
                    label=c if b == 0 else None)  # fmt: skip
    ax.set_ylabel(f"wind [{u_speed}]", fontsize=9)
    ax.legend(fontsize=8, frameon=False)
    ax.grid(True, alpha=0.3)
    ax.tick_params(labelsize=8)
    _readable(ax, 0.1)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]", fontsize=9)
    fig.suptitle(_title(result, "controls and rotors", median=False), fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    return fig


def track_figure(result, units: str = "si"):
    """Ground track from above with headings, height against time, attitude against time."""
    load = "load_x" in result.state_names
    fig = new_figure(15.5 if load else 12.0, 4.8)
    axes = fig.subplots(1, 4 if load else 3,
                        gridspec_kw={"width_ratios": [1.2, 1, 1, 1] if load else [1.2, 1, 1]})
    ax_track, ax_height, ax_att = axes[:3]
    f_len, u_len = display_factor("length", units)
    deg, _ = display_factor("angle", units)
    north, east = result.outputs["north"], result.outputs["east"]
    B = north.shape[0]
    step = max(1, math.ceil(B / MAX_LINES))
    for b in range(0, B, step):
        ax_track.plot(f_len * east[b], f_len * north[b], color="#1f77b4",
                      linewidth=1.5 if B == 1 else 0.6, alpha=1.0 if B == 1 else 0.4)  # fmt: skip
    # heading marks along the first run (the median run of a batch): arrows along the nose
    first = int(np.argsort(np.abs(north[:, -1]) + np.abs(east[:, -1]))[B // 2]) if B > 1 else 0
    if B > 1:
        ax_track.plot(f_len * east[first], f_len * north[first], color="black", linewidth=1.3)
    e, n = f_len * east[first], f_len * north[first]
    span = max(float(np.ptp(e)), float(np.ptp(n)), 10.0 * f_len)
    idx = np.linspace(0, result.time.size - 1, 10).round().astype(int)
    yaw = result.outputs["yaw"][first][idx]
    ax_track.quiver(e[idx], n[idx], np.sin(yaw), np.cos(yaw), color="#d62728", angles="xy",
                    scale_units="xy", scale=1.0 / (0.08 * span), width=0.006, zorder=3)
    ax_track.plot(e[0], n[0], "o", color="black", markersize=5, zorder=4)
    ax_track.set_xlabel(f"east [{u_len}]", fontsize=9)
    ax_track.set_ylabel(f"north [{u_len}]", fontsize=9)
    ax_track.set_aspect("equal", adjustable="datalim")
    ax_track.set_title("track from above (dot: start; arrows: heading)", fontsize=9.5)
    ax_track.grid(True, alpha=0.3)
    _lines(ax_height, result.time, -result.outputs["down"], f_len, "#1f77b4")
    ax_height.set_ylabel(f"height above start [{u_len}]", fontsize=9)
    ax_height.set_xlabel("time [s]", fontsize=9)
    ax_height.grid(True, alpha=0.3)
    for o, color in zip(("roll", "pitch", "yaw"), _RUN_COLORS, strict=False):
        y = result.outputs[o]
        for b in range(0, B, step):
            ax_att.plot(result.time, deg * y[b], color=color, linewidth=1.4 if B == 1 else 0.5,
                        alpha=1.0 if B == 1 else 0.35, label=o if b == 0 else None)  # fmt: skip
    ax_att.set_ylabel("attitude [deg]", fontsize=9)
    ax_att.set_xlabel("time [s]", fontsize=9)
    ax_att.legend(fontsize=8, frameon=False)
    ax_att.grid(True, alpha=0.3)
    if load:
        ax_load = axes[3]
        names = result.state_names
        for c, (ls, vs), color in (("north", ("load_x", "x"), _RUN_COLORS[0]),
                                   ("east", ("load_y", "y"), _RUN_COLORS[1])):
            rel = (result.states[:, :, names.index(ls)] - result.states[:, :, names.index(vs)])
            for b in range(0, B, step):
                ax_load.plot(result.time, f_len * rel[b], color=color,
                             linewidth=1.4 if B == 1 else 0.5, alpha=1.0 if B == 1 else 0.35,
                             label=c if b == 0 else None)  # fmt: skip
        ax_load.set_ylabel(f"slung load from the vehicle [{u_len}]", fontsize=9)
        ax_load.set_xlabel("time [s]", fontsize=9)
        ax_load.legend(fontsize=8, frameon=False)
        ax_load.grid(True, alpha=0.3)
        ax_load.tick_params(labelsize=8)
        _readable(ax_load, 0.1)
    for ax in (ax_track, ax_height, ax_att):
        ax.tick_params(labelsize=8)
    _readable(ax_height, 0.1)
    _readable(ax_att, 0.1)
    ax_track.ticklabel_format(useOffset=False)
    if B > 1:
        ax_track.set_title("track from above (black: the run of median final distance)",
                           fontsize=9.5)  # fmt: skip
        ax_height.set_title("black: median", fontsize=9.5)
    fig.suptitle(_title(result, "track and attitude", median=False), fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return fig


def simulation_figures(result, units: str = "si") -> dict:
    """The three figures of :data:`FIGURES`, by stem."""
    return {"states": states_figure(result, units), "controls": controls_figure(result, units),
            "track": track_figure(result, units)}  # fmt: skip


def write_simulation_figures(result, directory: str | os.PathLike, units: str = "si",
                             formats: tuple[str, ...] = ("png",)) -> list[Path]:  # fmt: skip
    """Draw the figures and write them atomically into ``directory``; return the paths.

    Parameters
    ----------
    result : hoverlta.analysis.simulation.SimulationResult
    directory : path-like
        An existing directory (the names are fixed: ``states``, ``controls``, ``track``).
    units : {"si", "us"}
    formats : tuple of {"png", "svg"}
    """
    out = []
    for stem, fig in simulation_figures(result, units).items():
        out += write_figure(fig, Path(directory) / stem, formats)
    return out
