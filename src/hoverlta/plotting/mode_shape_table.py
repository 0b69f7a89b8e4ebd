"""Texts of the mode-shape figure: the eigenvector table, block headers and panel titles.

One reason: what the mode-shape figure says in words and numbers — each
mode block's header (mode, view, period, damping, exaggeration, where the
instant center is), the snapshot titles (time and reference angle) and the
eigenvector table (amplitude in display units and phase relative to the
reference angle [deg]).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from hoverlta.drawing.mode_shape_geometry import PATH_SAMPLES, hidden, moved_at, project
from hoverlta.drawing.mode_shapes import ModeShape, ModeShapeRow
from hoverlta.plotting.style import display_factor, plain_text

__all__ = ["draw_table", "header", "snapshot_title", "table_rows", "time_label"]

SYMBOL = {"theta": "theta", "phi": "phi", "psi": "psi"}
ANGLE_INDEX = {"phi": 0, "theta": 1, "psi": 2}  # in ModalMotion.attitude
_STATE_TEXT = {
    "u_DC": "surge velocity of the DC",
    "v_DC": "sway velocity of the DC",
    "w_DC": "heave velocity of the DC",
    "p": "roll rate",
    "q": "pitch rate",
    "r": "yaw rate",
    "phi": "roll angle",
    "theta": "pitch angle",
}
_DC_KEY = {"longitudinal": "DC_longitudinal", "lateral": "DC_lateral"}


def time_label(k: int, n: int, period: float) -> str:
    """The time of snapshot ``k`` of ``n`` over one period, as a fraction of T and in seconds.

    ``t = 0``, ``t = T/4 = 5.9 s``, ``t = 3T/4 = 17.8 s``, ``t = T = 23.7 s``.

    Parameters
    ----------
    k : int
        Snapshot index, ``0 <= k < n`` [-].
    n : int
        Number of snapshots over the period, at least 2 [-].
    period : float
        The period T [s].

    Returns
    -------
    str
    """
    frac = Fraction(k, n - 1)
    if frac == 0:
        return "t = 0"
    num = "" if frac.numerator == 1 else str(frac.numerator)
    sym = f"{num}T" if frac.denominator == 1 else f"{num}T/{frac.denominator}"
    return f"t = {sym} = {float(frac) * period:.1f} s"


def snapshot_title(shape: ModeShape, k: int) -> str:
    """Two-line title of snapshot ``k``: its time and the reference angle then.

    Parameters
    ----------
    shape : ModeShape
    k : int
        Snapshot index, ``0 <= k < len(shape.times)`` [-].

    Returns
    -------
    str
        ``"t = T/4 = 5.9 s\ntheta = +7.1 deg"``: time [s] and angle [deg].
    """
    n = len(shape.times)
    ang = round(math.degrees(shape.motion.attitude[k][ANGLE_INDEX[shape.reference]]), 1) + 0.0
    return f"{time_label(k, n, shape.period)}\n{SYMBOL[shape.reference]} = {ang:+.1f} deg"


def _fmt(value: float) -> str:
    if value == 0.0 or not math.isfinite(value):
        return f"{value:g}"
    return f"{value:.3g}" if 1e-3 <= abs(value) < 1e4 else f"{value:.2e}"


def table_rows(shape: ModeShape, units: str) -> list[list[str]]:
    """Eigenvector table: state, what it is, amplitude, unit, phase.

    Parameters
    ----------
    shape : ModeShape
    units : {"si", "us"}
        Display units of the amplitudes (lengths [m or ft], speeds [m/s or
        ft/s], angles [deg], rates [deg/s]).

    Returns
    -------
    list of list of str
        One row per state (an angle state repeated among the displacements
        once only): name, meaning, amplitude [display unit], unit, phase
        relative to the reference angle [deg].
    """
    seen: set[str] = set()
    out = []
    for row in shape.rows:
        if row.name in seen:  # the angle state again among the displacements
            continue
        seen.add(row.name)
        out.append(_table_row(row, units))
    return out


def _table_row(row: ModeShapeRow, units: str) -> list[str]:
    factor, unit = display_factor(row.kind, units)
    what = _STATE_TEXT.get(row.name, row.description)
    phase = round(math.degrees(row.phase), 1) + 0.0  # no "-0.0"
    return [row.name, what, _fmt(row.amplitude * factor), unit, f"{phase:+.1f}"]


def _ic_drift(shape: ModeShape, view: str, factor: float) -> float:
    """Largest horizontal excursion of the body point at the IC over one period [display]."""
    if shape.instant_center is None:
        return float("nan")
    t = np.linspace(0.0, shape.period, PATH_SAMPLES)
    moved = moved_at(shape, shape.instant_center[None, :], t)[:, 0, :]
    h, _ = project(moved, view, factor)
    h0, _ = project(shape.instant_center, view, factor)
    return float(np.max(np.abs(h - h0)))


def header(shape: ModeShape, units: str) -> tuple[str, str]:
    """Bold first line and the lines under it of a mode block.

    Parameters
    ----------
    shape : ModeShape
    units : {"si", "us"}
        Display units of lengths [m or ft].

    Returns
    -------
    first, rest : str
        The vehicle, mode, axis and view (with the rotors behind the hull);
        then the period [s], damping and decay, the exaggeration [deg], and
        where the instant center is [display length] and how far the body
        point at it moves over the period [display length].
    """
    f, lu = display_factor("length", units)
    sym = SYMBOL[shape.reference]
    amp = math.degrees(shape.amplitude)
    view = {"side": "side view", "front": "front view, looking aft (right side +y on the left)",
            "top": "top view (right side +y down)"}[shape.view]  # fmt: skip
    behind = [plain_text(r.name) for r in shape.layout.rotors
              if hidden(shape.layout, r, shape.view)]  # fmt: skip
    if behind:
        word = "rotor" if len(behind) == 1 else "rotors"
        view += f"; dotted: behind the hull ({', '.join(behind)} {word})"
    first = f"{plain_text(shape.layout.vehicle.name)}: {shape.name} ({shape.axis}), {view}"
    decay = f"decay per period {shape.decay_per_period:.3g}, " + (
        "included in the snapshots" if shape.decayed else "not included (undamped shape)"
    )
    lines = [
        f"period T = {shape.period:.1f} s, damping ratio zeta = {shape.damping_ratio:.3g}; {decay}",
        f"exaggerated: reference angle {sym} {amp:.3g} deg at t = 0 (linear model, any "
        f"amplitude scales the picture)",
    ]
    ic = shape.instant_center
    if ic is None:
        lines.append("no instant center (no point without horizontal motion)")
    else:
        dc = shape.layout.point(_DC_KEY.get(shape.axis, ""))
        base = shape.pivot if dc is None else dc.position
        height = float(base[2] - ic[2]) * f
        where = "above" if height >= 0 else "below"
        drift = _ic_drift(shape, shape.view, f)
        lines.append(
            f"pivots about the instant center IC, {abs(height):.3g} {lu} {where} the DC "
            f"(fixed marker); the body point at the IC moves at most {drift:.2g} {lu} "
            f"horizontally over the period"
        )
    return first, "\n".join(lines)


def draw_table(ax, shape: ModeShape, units: str) -> None:
    """Draw the eigenvector table (:func:`table_rows`) and its title on ``ax``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Turned off; the table has the gid ``"eigenvector-table"``.
    shape : ModeShape
    units : {"si", "us"}
        Display units of the amplitudes.
    """
    ax.axis("off")
    rows = table_rows(shape, units)
    sym = SYMBOL[shape.reference]
    tab = ax.table(
        cellText=rows,
        colLabels=["state", "meaning", "amplitude", "unit", "phase [deg]"],
        colWidths=[0.13, 0.45, 0.16, 0.11, 0.17],
        cellLoc="left",
        loc="upper center",
    )
    tab.auto_set_font_size(False)
    tab.set_fontsize(7.5)
    tab.scale(1.0, 1.35)
    for (r, c), cell in tab.get_celld().items():
        cell.set_linewidth(0.4)
        if r == 0:
            cell.set_facecolor("0.9")
            cell.set_text_props(fontweight="bold")
        if c in (2, 4):
            cell.set_text_props(ha="right")
            cell._loc = "right"  # noqa: SLF001 - matplotlib has no public setter
    tab.set_gid("eigenvector-table")
    ax.set_title(
        f"eigenvector, scaled to {sym} = {math.degrees(shape.amplitude):.3g} deg;\n"
        f"phase relative to {sym} (states, then the DC displacements)",
        fontsize=7.5,
        loc="left",
    )
