"""The three projections of the vehicle drawings and their page scale.

One reason: how body axes (x forward, y right, z down, from the CG) map onto
a panel of the page. The side view looks at the vehicle's right side (nose
to the right, height -z up), the top view looks down on it (nose to the
right, its right side +y at the bottom) and the front view looks aft at the
nose (its right side +y on the viewer's left). Also the page margins shared
by the vehicle figures, the display unit system and the side names.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from matplotlib.axes import Axes

from hoverlta.drawing.layout import VehicleLayout

__all__ = ["GAP", "LEFT", "RIGHT", "Scale", "View", "resolve_units", "side_marks", "views"]

GAP = 0.75  # between the panels of a row [inch]
LEFT, RIGHT = 0.75, 0.25  # figure margins [inch]


@dataclass(frozen=True)
class View:
    """One projection: data axes and their direction on the page (+1 / -1).

    Attributes
    ----------
    name : {"side", "top", "front"}
    title, xlabel, ylabel : str
        Panel title and axis labels (with the display unit).
    sx : int
        +1: data x grows to the right of the page.
    sy : int
        +1: data y grows up the page.
    """

    name: str
    title: str
    xlabel: str
    ylabel: str
    sx: int
    sy: int

    def project(self, p: Sequence[float]) -> tuple[float, float]:
        """Body point (x, y, z) -> the view's data coordinates (same unit).

        Parameters
        ----------
        p : sequence of float, length 3
            Body axes from the CG [any length unit].

        Returns
        -------
        tuple of float
            Horizontal and vertical data coordinates [the same unit].
        """
        x, y, z = float(p[0]), float(p[1]), float(p[2])
        if self.name == "side":
            return x, -z
        if self.name == "top":
            return x, y
        return y, -z


def views(unit: str) -> tuple[View, View, View]:
    """The side, top and front views with axis labels in ``unit``.

    Parameters
    ----------
    unit : str
        Display length unit of the labels, e.g. ``"ft"`` or ``"m"``.

    Returns
    -------
    tuple of View
        Side, top, front.
    """
    return (
        View(
            "side",
            "side view (from the right side)",
            f"x [{unit}]  (forward \u2192)",
            f"height above CG, \u2212z [{unit}]",
            1,
            1,
        ),
        View(
            "top",
            "top view (from above)",
            f"x [{unit}]  (forward \u2192)",
            f"y [{unit}]  (right side +y down)",
            1,
            -1,
        ),
        View(
            "front",
            "front view (looking aft at the nose)",
            f"y [{unit}]  (right side +y on the left)",
            f"height above CG, \u2212z [{unit}]",
            -1,
            1,
        ),
    )


def resolve_units(layout: VehicleLayout, units: str | None) -> str:
    """The display unit system of a drawing.

    Parameters
    ----------
    layout : VehicleLayout
    units : {"us", "si"}, optional
        None: the vehicle's display units (else ``"us"``).

    Returns
    -------
    str
        ``"us"`` or ``"si"``.

    Raises
    ------
    ValueError
        For any other ``units``.
    """
    system = units or layout.vehicle.display_units or "us"
    if system not in ("us", "si"):
        raise ValueError(f"units must be 'us' or 'si', got {units!r}")
    return system


class Scale:
    """Inches per data unit of a panel and page-direction helpers.

    Parameters
    ----------
    inch_per_unit : float
        Page length of one data unit [inch / display unit].
    view : View
    """

    def __init__(self, inch_per_unit: float, view: View):
        self.k = inch_per_unit
        self.view = view

    def dx(self, inch: float) -> float:
        """Data x offset of ``inch`` [inch] to the right on the page [display unit]."""
        return self.view.sx * inch / self.k

    def dy(self, inch: float) -> float:
        """Data y offset of ``inch`` [inch] up the page [display unit]."""
        return self.view.sy * inch / self.k

    def pt(self, points: float) -> float:
        """A length of ``points`` [pt] on the page in data units (unsigned) [display unit]."""
        return points / 72.0 / self.k


def side_marks(ax: Axes, view: View) -> None:
    """Name the vehicle's left and right sides at the panel edges (top and front views).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    view : View
        Nothing is drawn for the side view.
    """
    style = {
        "fontsize": 7,
        "color": "0.4",
        "style": "italic",
        "transform": ax.transAxes,
        "zorder": 12,
    }
    if view.name == "top":
        ax.text(0.01, 0.985, "left side (\u2212y)", ha="left", va="top", **style)
        ax.text(0.01, 0.015, "right side (+y)", ha="left", va="bottom", **style)
    elif view.name == "front":
        ax.text(0.015, 0.985, "right side (+y)", ha="left", va="top", **style)
        ax.text(0.985, 0.985, "left side (\u2212y)", ha="right", va="top", **style)
