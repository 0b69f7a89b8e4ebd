"""Quadratic hull drag: cross-flow drag by strips along the hull axis, and axial drag.

Cross flow: each strip of the hull at ``xi`` from the CB, of width ``d(xi)`` (the
spheroid's ``D sqrt(1 - (2 xi / L)^2)``), feels

    dF = -rho C_D d(xi) dxi |v_c| v_c / 2,

``v_c`` the (y, z) components of its velocity relative to the air (the hull's
relative velocity plus ``omega x r``). The strips are the nodes of Gauss-Chebyshev
quadrature of the second kind, so their areas sum to the planform ``pi L D / 4``
exactly and a uniform cross flow gives ``C_D S |v| v / 2`` with ``S`` the planform:
the drag area of the Fig. 4 calibration (:mod:`hoverlta.analysis.drag_calibration`).
A yaw or pitch rate gives the quadratic rotary damping of the same strips.

Axial: ``X = -rho C_Dx A |u_r| u_r / 2`` at the CB, ``A`` the frontal area.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = ["HullDrag", "hull_drag", "strip_rule"]

FloatArray = NDArray[np.float64]


def strip_rule(count: int) -> tuple[FloatArray, FloatArray]:
    """Nodes ``s`` in (-1, 1) and weights of ``int sqrt(1 - s^2) f(s) ds`` (Gauss-Chebyshev,
    second kind, exact for polynomials of degree ``2 count - 1``; weights sum to pi / 2)."""
    i = np.arange(1, count + 1)
    angle = i * np.pi / (count + 1)
    return np.cos(angle), np.pi / (count + 1) * np.sin(angle) ** 2


@dataclass(frozen=True)
class HullDrag:
    """Drag constants of a batch of hulls (SI).

    Attributes
    ----------
    strip_position : numpy.ndarray, shape (B, K, 3)
        Strip centres from the body origin, body axes [m] (on the hull axis).
    strip_area : numpy.ndarray, shape (B, K)
        ``C_D d(xi) dxi`` per strip [m^2]: the cross-flow drag areas.
    axial_drag_area : numpy.ndarray, shape (B,)
        ``C_Dx A`` [m^2].
    centre : numpy.ndarray, shape (B, 3)
        Where the axial drag acts (the CB) [m].
    """

    strip_position: FloatArray
    strip_area: FloatArray
    axial_drag_area: FloatArray
    centre: FloatArray

    @classmethod
    def spheroid(cls, *, length, diameter, centre, cross_flow_drag_area, axial_drag_area,
                 strips: int = 12) -> HullDrag:  # fmt: skip
        """Strips along a spheroid's axis.

        Parameters
        ----------
        length, diameter : numpy.ndarray, shape (B,)
            ``L``, ``D`` [m].
        centre : numpy.ndarray, shape (B, 3)
            Hull centre (the CB) from the body origin [m].
        cross_flow_drag_area : numpy.ndarray, shape (B,)
            ``C_D S`` on the planform ``S = pi L D / 4`` [m^2].
        axial_drag_area : numpy.ndarray, shape (B,)
            ``C_Dx A`` [m^2].
        strips : int
            Number of strips K [-].
        """
        s, w = strip_rule(int(strips))
        length, diameter = np.asarray(length, float), np.asarray(diameter, float)
        centre = np.asarray(centre, float)
        pos = np.repeat(centre[:, None, :], s.size, axis=1)
        pos[..., 0] += 0.5 * length[:, None] * s
        # int_{-L/2}^{L/2} D sqrt(1 - (2 xi / L)^2) dxi = (L D / 2) sum w, scaled to C_D S
        frac = w / w.sum()
        area = np.asarray(cross_flow_drag_area, float)[:, None] * frac
        return cls(pos, area, np.asarray(axial_drag_area, float), centre)


def hull_drag(drag: HullDrag, rho: FloatArray, nu_r: FloatArray) -> FloatArray:
    """Generalised drag force about the body origin, shape (B, 6) [N, N m].

    Parameters
    ----------
    drag : HullDrag
    rho : numpy.ndarray, shape (B,)
        [kg/m^3].
    nu_r : numpy.ndarray, shape (B, 6)
        Velocity relative to the air ``[u, v, w, p, q, r]`` [m/s, rad/s].
    """
    v, w = nu_r[:, None, :3], nu_r[:, None, 3:]
    vel = v + np.cross(w, drag.strip_position)  # (B, K, 3)
    cross = vel[..., 1:]
    speed = np.sqrt(np.sum(cross * cross, axis=-1))
    half_rho = 0.5 * rho[:, None]
    f = np.zeros_like(vel)
    f[..., 1:] = -(half_rho * drag.strip_area * speed)[..., None] * cross
    u = nu_r[:, 0]
    fx = -0.5 * rho * drag.axial_drag_area * np.abs(u) * u
    force = np.sum(f, axis=1)
    force[:, 0] += fx
    moment = np.sum(np.cross(drag.strip_position, f), axis=1)
    moment += np.cross(drag.centre, np.stack([fx, 0.0 * fx, 0.0 * fx], axis=-1))
    return np.concatenate([force, moment], axis=-1)
