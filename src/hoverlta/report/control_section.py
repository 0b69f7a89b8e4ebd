"""The station-keeping section of a vehicle's design-review report (``hoverlta report``).

The default design of ``hoverlta control`` (:func:`hoverlta.analysis.control.
design_station_keeping`: an LQR with integral action on position and heading over the
mixings that act about the DC, Bryson weights from the default limits) as HTML tables:
closed-loop modes, loop margins, the steady gust each axis holds. ``docs/control.md``.
"""

from __future__ import annotations

import math

import numpy as np

from hoverlta.analysis.control import AXES, design_station_keeping
from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.core.control_design import ControlDesignError
from hoverlta.model.display import to_display
from hoverlta.model.vehicle import Vehicle
from hoverlta.report.html import esc, num, table

__all__ = ["station_keeping"]

_AXIS_NAMES = {"x": "north (along the hull)", "y": "east (lateral)", "z": "down"}


def _speed(value: float | None, system: str) -> str:
    if value is None or not math.isfinite(value):
        return "&ndash;"
    return num(to_display(value, "speed", system)[0], 4)


def station_keeping(
    a: HoverAnalysis, system: str, calibration_vehicle: Vehicle | None = None
) -> str:
    """The station-keeping section: the default design's modes, margins and gust hold.

    Parameters
    ----------
    a : HoverAnalysis
    system : {"si", "us"}
        Display units.
    calibration_vehicle : Vehicle, optional
        The vehicle at the payload the hull-drag calibration refers to (default ``a``'s).
    """
    head = "<h2>Station keeping</h2>"
    try:
        d = design_station_keeping(a, calibration_vehicle=calibration_vehicle)
    except (ControlDesignError, ValueError) as exc:
        return head + f"<p>No station-keeping design: {esc(exc)}.</p>"
    su = to_display(1.0, "speed", system)[1]
    intro = (
        "<p>An LQR with integral action on the CG position and the heading over the mixings "
        f"that act about the dynamic center ({esc(', '.join(d.inputs.names))}), Bryson "
        "weights from the default limits of <code>hoverlta control</code> (5 m, 5 deg, "
        "10 deg of cyclic, the installed-power margin of the collective); the coupled "
        "model. Hull drag: " + esc(d.drag_note) + ".</p>"
    )
    notes = "".join(f'<p class="note">{esc(n)}</p>' for n in d.inputs.notes)
    if d.uncontrollable:
        notes += (
            f'<p class="note">Not controlled: {esc(", ".join(s for s, _ in d.uncontrollable))} '
            f"({esc(d.uncontrollable[0][1])}); their gains are zero and their poles stay at 0: "
            "height, heading and attitude are held, the horizontal position drifts with the "
            "air.</p>"
        )
    rows = []
    for m in d.modes():
        re_, im = m["eigenvalue"]
        rows.append([
            num(re_, 4) + (f" &plusmn; {num(im, 4)}j" if im > 0 else "")
            + (f" (&times;{m['multiplicity']})" if m["multiplicity"] > 1 else ""),
            num(m["natural_frequency"], 4),
            num(m["damping_ratio"], 3),
            "&ndash;" if m["period"] is None else num(m["period"], 4),
            esc(m["dominant_state"]) + ("" if m["controlled"] else " (not controlled)"),
        ])  # fmt: skip
    modes = "<h3>Closed-loop modes</h3>" + table(
        ["eigenvalue [1/s]", "omega_n [rad/s]", "zeta", "period [s]", "dominant state"], rows
    )
    rows = []
    for m in d.margins_dict():
        low = m["gain_margin_lower"]
        rows.append([
            esc(m["input"]),
            "any" if low == 0 else num(low, 3),
            "&infin;" if m["gain_margin_upper"] is None else num(m["gain_margin_upper"], 3),
            num(m["phase_margin_deg"], 3),
            num(m["crossover_frequency"], 3),
        ])  # fmt: skip
    margins = "<h3>Loop margins (each input broken, the others closed)</h3>" + table(
        ["input", "gain reduction to", "gain increase to", "phase margin [deg]",
         "crossover [rad/s]"], rows,
    )  # fmt: skip
    rows = []
    for ax in AXES:
        g = d.gust_hold[ax]
        rows.append([esc(_AXIS_NAMES[ax]), _speed(g["speed"], system), esc(g["limited_by"] or "")])
    steady = d.steady_gust(1, d.spec.gust_speed)
    gust = f"{_speed(d.spec.gust_speed, system)} {esc(su)} (the paper's 6.5 knots)"
    if steady["held"]:
        check = (
            f"<p>In the steady lateral gust of {gust} the largest share of a limit is "
            f"{num(steady['largest_limit_fraction'], 3)}, with "
            f"{num(float(np.degrees(steady['phi'])), 3)} deg of roll.</p>"
        )
    else:
        check = f"<p>The steady lateral gust of {gust} is {esc(steady['reason'])}.</p>"
    dg = d.discrete_gust(1)
    back = "is back within 10 % of that " + (
        "not within the time simulated" if dg["return_time"] is None
        else f"after {num(dg['return_time'], 4)} s")  # fmt: skip
    if dg["drift"] is not None:
        back = "comes to rest there (the horizontal position is not controlled)"
    length_unit = to_display(1.0, "length", system)[1]
    check += (
        f"<p>In the discrete lateral gust (1-cosine up and back down over "
        f"{num(dg['duration'], 3)} s to {gust}; linear closed loop) the largest share of a "
        f"limit is {num(dg['peak_limit_fraction'], 3)}, the CG moves up to "
        f"{num(to_display(dg['peak_position_error'], 'length', system)[0], 3)} "
        f"{esc(length_unit)} from the station and {back} "
        "(<code>hoverlta control --gust-limited</code>: the largest bandwidth keeping it "
        "within the limits).</p>"
    )
    hold = (
        f"<h3>Steady gust held within the limits [{esc(su)}]</h3>"
        + table(["gust along", "held", "limited by"], rows)
        + check
    )
    return head + intro + notes + modes + margins + hold
