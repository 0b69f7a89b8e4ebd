"""The key and the notes under the three-view figure.

One reason: say what the symbols of the drawings are (the legend of point
markers, rotor disks, struts and fins) and print the layouts' notes once,
each prefixed with the vehicles it applies to when not all of them.
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence

from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from hoverlta.drawing.layout import VehicleLayout
from hoverlta.plotting.style import plain_text
from hoverlta.plotting.vehicle.labels import POINT_STYLE
from hoverlta.plotting.vehicle.parts import (
    FIN_FACE,
    HULL_EDGE,
    ROTOR_COLOR,
    ROTOR_FACE,
    STRUT_COLOR,
)

__all__ = ["legend_handles", "notes_text"]

_NAMES = {
    "CG": "CG (center of gravity, origin)",
    "CB": "CB (center of buoyancy)",
    "DC_longitudinal": "DC lon (dynamic center, longitudinal)",
    "DC_lateral": "DC lat (dynamic center, lateral)",
    "IC_longitudinal": "IC lon (instant center, longitudinal oscillation)",
    "IC_lateral": "IC lat (instant center, lateral oscillation)",
    "tail": "tail l_T (tail added-mass centre)",
}
_CONVENTIONS = (
    "Body axes from the CG: x forward, y right, z down. Side and front views: height above "
    "the CG (-z) up; top view: the right side (+y) down; front view: the right side on the "
    "viewer's left. All panels are to one scale. Rotor struts are schematic."
)


def legend_handles(has_fins: bool, keys: set[str]) -> list:
    """Legend entries: the points present, rotor disks, struts and fins.

    Parameters
    ----------
    has_fins : bool
        Whether any drawn vehicle has fins.
    keys : set of str
        Keys of the points drawn.

    Returns
    -------
    list of (handle, str)
        A matplotlib artist (or a tuple of two for the CG) and its label.
    """
    handles = []
    for key, label in _NAMES.items():
        if key not in keys:
            continue
        h = Line2D([], [], ls="none", **POINT_STYLE[key])
        if key == "CG":
            h = (h, Line2D([], [], ls="none", marker="+", ms=5, mew=1.2, color="white"))
        handles.append((h, label))
    handles.append((Line2D([], [], color=ROTOR_COLOR, lw=2.4), "rotor disk (edge-on)"))
    handles.append((Patch(fc=ROTOR_FACE, ec=ROTOR_COLOR), "rotor disk from above, spin arrow"))
    handles.append((Line2D([], [], color=STRUT_COLOR, lw=1.0), "strut (schematic)"))
    if has_fins:
        handles.append((Patch(fc=FIN_FACE, ec=HULL_EDGE), "fin"))
    return handles


def notes_text(layouts: Sequence[VehicleLayout], width: int) -> str:
    """The layouts' notes as bullets, each once, and the drawing conventions.

    Parameters
    ----------
    layouts : sequence of VehicleLayout
    width : int
        Line width of the wrapped text [characters].

    Returns
    -------
    str
    """
    notes: dict[str, list[str]] = {}
    for lay in layouts:
        for n in (f"Hull: {lay.hull.description}.", *lay.notes):
            notes.setdefault(n, []).append(lay.vehicle.name)
    lines = []
    for n, who in notes.items():
        prefix = "" if len(layouts) == 1 or len(who) == len(layouts) else ", ".join(who) + ": "
        lines.append(
            textwrap.fill(prefix + n, width, initial_indent="\u2022 ", subsequent_indent="  ")
        )
    lines.append(
        textwrap.fill(_CONVENTIONS, width, initial_indent="\u2022 ", subsequent_indent="  ")
    )
    return plain_text("\n".join(lines))  # the file's notes and vehicle names are text
