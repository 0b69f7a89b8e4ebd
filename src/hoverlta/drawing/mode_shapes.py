"""Mode shapes of the oscillatory modes, as motions a drawing can show.

One reason: for each oscillatory mode of the paper's models (Eqs. 8-9), the
free response started in that mode over one period, exaggerated so that its
largest attitude angle has a stated amplitude, with the eigenvector table
(amplitude and phase of every state) and the instant center the vehicle
rotates about (docs/drawings.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.core.linear_model import LATERAL, LONGITUDINAL
from hoverlta.core.mode_motion import ModalMotion, modal_motion, move_points
from hoverlta.drawing.layout import VehicleLayout, vehicle_layout

__all__ = ["ModeShape", "ModeShapeRow", "mode_shapes"]

#: axis -> (velocity_index, angle_index, rate_index) for modal_motion
_MAPS = {
    "longitudinal": ({0: 0, 2: 1}, {4: 3}, {}),  # u_DC, w_DC, q, theta
    "lateral": ({1: 0}, {3: 3}, {5: 2}),  # v_DC, p, r, phi (yaw from r)
}
_KIND = {"u_DC": "speed", "v_DC": "speed", "w_DC": "speed", "p": "angular_velocity",
         "q": "angular_velocity", "r": "angular_velocity", "phi": "angle",
         "theta": "angle"}  # fmt: skip
_MEANING = {"u_DC": "surge velocity of the DC", "v_DC": "sway velocity of the DC",
            "w_DC": "heave velocity of the DC", "p": "roll rate", "q": "pitch rate",
            "r": "yaw rate", "phi": "roll angle", "theta": "pitch angle"}  # fmt: skip
_VIEW = {3: "front", 4: "side", 5: "top"}
_ANGLE = {3: "phi", 4: "theta", 5: "psi"}
_DISPLACEMENT = (("x", "DC displacement x", "length"), ("y", "DC displacement y", "length"),
                 ("z", "DC displacement z", "length"), ("phi", "roll angle phi", "angle"),
                 ("theta", "pitch angle theta", "angle"),
                 ("psi", "yaw angle psi", "angle"))  # fmt: skip


@dataclass(frozen=True)
class ModeShapeRow:
    """One entry of a mode's eigenvector table.

    Attributes
    ----------
    name : str
        State (``"u_DC"``, ``"theta"``...) or displacement (``"x"``, ``"psi"``).
    description : str
    kind : str
        Kind of quantity for display units (``"speed"``, ``"angle"``...).
    amplitude : float
        Amplitude, scaled to the mode's reference amplitude [SI, rad].
    phase : float
        Phase relative to the reference angle [rad], in (-pi, pi].
    """

    name: str
    description: str
    kind: str
    amplitude: float
    phase: float


@dataclass(frozen=True)
class ModeShape:
    """One oscillatory mode as a motion over one period.

    Attributes
    ----------
    layout : VehicleLayout
        The vehicle drawn (body axes from the CG).
    axis : str
        ``"longitudinal"`` or ``"lateral"``.
    name : str
        Mode name (``"pitch"``, ``"roll-sway"``...).
    eigenvalue : complex
        [1/s], ``Im > 0``.
    period : float
        Damped period ``2 pi / Im(lambda)`` [s].
    damping_ratio : float
        [-].
    reference : str
        The angle scaled to ``amplitude``: ``"theta"``, ``"phi"`` or ``"psi"``.
    view : str
        The view that shows the motion: ``"side"``, ``"front"`` or ``"top"``.
    amplitude : float
        Amplitude of the reference angle at ``t = 0`` [rad] (exaggeration).
    pivot : numpy.ndarray, shape (3,)
        The dynamic center of the mode's axis [m].
    instant_center : numpy.ndarray or None, shape (3,)
        Point without horizontal motion, from the eigenvector [m].
    motion : ModalMotion
        Displacements at the snapshot times ``k T / (n - 1)``.
    decay_per_period : float
        Amplitude ratio over one period, ``exp(Re(lambda) T)`` [-].
    decayed : bool
        Whether the snapshots include the decay (the true free response).
    rows : tuple of ModeShapeRow
        Eigenvector states, then the displacements they integrate to (the DC
        translations and, lateral, the yaw angle; the other angle is a state).
    """

    layout: VehicleLayout
    axis: str
    name: str
    eigenvalue: complex
    period: float
    damping_ratio: float
    reference: str
    view: str
    amplitude: float
    pivot: NDArray[np.float64]
    instant_center: NDArray[np.float64] | None
    motion: ModalMotion
    decay_per_period: float
    decayed: bool
    rows: tuple[ModeShapeRow, ...]

    @property
    def times(self) -> NDArray[np.float64]:
        """Snapshot times [s]."""
        return self.motion.times

    def moved(self, points: ArrayLike, k: int) -> NDArray[np.float64]:
        """Body points (..., 3) at snapshot ``k``, in earth axes from the trim CG [m]."""
        return move_points(points, self.pivot, self.motion.displacement[k],
                           self.motion.attitude[k])  # fmt: skip

    def to_dict(self) -> dict:
        """JSON-ready mode shape (SI, rad)."""
        return {
            "axis": self.axis,
            "name": self.name,
            "eigenvalue": [self.eigenvalue.real, self.eigenvalue.imag],
            "period": self.period,
            "damping_ratio": self.damping_ratio,
            "reference": self.reference,
            "amplitude": self.amplitude,
            "pivot": self.pivot.tolist(),
            "instant_center": None if self.instant_center is None else
            self.instant_center.tolist(),
            "decay_per_period": self.decay_per_period,
            "times": self.motion.times.tolist(),
            "displacement": self.motion.displacement.tolist(),
            "attitude": self.motion.attitude.tolist(),
            "rows": [{"name": r.name, "kind": r.kind, "amplitude": r.amplitude,
                      "phase": r.phase} for r in self.rows],
        }  # fmt: skip


def _phase(z: complex) -> float:
    return float(np.angle(z)) if abs(z) > 0 else 0.0


def mode_shapes(
    analysis: HoverAnalysis,
    amplitude: float = math.radians(10.0),
    snapshots: int = 5,
    decay: bool = True,
    layout: VehicleLayout | None = None,
) -> list[ModeShape]:
    """Every oscillatory mode of the paper's models as a motion over one period.

    Parameters
    ----------
    analysis : HoverAnalysis
    amplitude : float, optional
        Amplitude of the mode's largest attitude angle at ``t = 0`` [rad]
        (default 10 deg): an exaggeration for the drawing, the model is linear.
    snapshots : int, optional
        Number of snapshots at ``t = k T / (snapshots - 1)`` (default 5: 0,
        T/4, T/2, 3T/4, T), >= 2.
    decay : bool, optional
        Include the mode's decay (default) or draw the undamped shape.
    layout : VehicleLayout, optional
        The layout drawn; computed from ``analysis`` when omitted.

    Returns
    -------
    list of ModeShape
        Longitudinal modes first; empty when no mode oscillates.

    Raises
    ------
    ValueError
        ``amplitude`` not in (0, 90 deg) or ``snapshots < 2``.
    """
    if not (0.0 < amplitude < 0.5 * math.pi) or not math.isfinite(amplitude):
        raise ValueError(f"amplitude must be between 0 and 90 deg, got {math.degrees(amplitude):g}")
    if snapshots < 2:
        raise ValueError(f"snapshots must be at least 2, got {snapshots}")
    lay = layout if layout is not None else vehicle_layout(analysis)
    out = []
    for mr in analysis.modes:
        m = mr.mode
        if not m.is_oscillatory:
            continue
        states = LONGITUDINAL if mr.axis == "longitudinal" else LATERAL
        vel, ang, rate = _MAPS[mr.axis]
        lam = complex(m.eigenvalue)
        period = 2.0 * math.pi / abs(lam.imag)
        first = 4 if mr.axis == "longitudinal" else 3
        probe = modal_motion(lam, m.eigenvector, vel, ang, rate, first, 1.0, [0.0])
        ref = 3 + int(np.argmax(np.abs(probe.phasor[3:])))
        t = np.linspace(0.0, period, snapshots)
        motion = modal_motion(lam, m.eigenvector, vel, ang, rate, ref, amplitude, t, decay)
        vref = m.eigenvector[states.index(_ANGLE[ref])] if _ANGLE[ref] in states else (
            m.eigenvector[states.index("r")] / lam)  # fmt: skip
        scale = amplitude / vref  # the same scaling as motion.phasor
        rows = [ModeShapeRow(s, _MEANING[s], _KIND[s], float(abs(c * scale)), _phase(c * scale))
                for s, c in zip(states, m.eigenvector, strict=True)]  # fmt: skip
        moving = [0, 2] if mr.axis == "longitudinal" else [1, 5]  # the angle is a state
        rows += [ModeShapeRow(_DISPLACEMENT[i][0], _DISPLACEMENT[i][1], _DISPLACEMENT[i][2],
                              float(abs(motion.phasor[i])), _phase(motion.phasor[i]))
                 for i in moving]  # fmt: skip
        pivot_key = "DC_longitudinal" if mr.axis == "longitudinal" else "DC_lateral"
        ic = lay.point(f"IC_{mr.axis}")
        out.append(
            ModeShape(
                layout=lay, axis=mr.axis, name=m.name, eigenvalue=lam, period=period,
                damping_ratio=float(m.damping_ratio), reference=_ANGLE[ref], view=_VIEW[ref],
                amplitude=float(amplitude), pivot=lay.point(pivot_key).position,
                instant_center=None if ic is None else ic.position, motion=motion,
                decay_per_period=float(math.exp(lam.real * period)), decayed=bool(decay),
                rows=tuple(rows),
            )
        )  # fmt: skip
    return out
