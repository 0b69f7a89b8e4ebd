"""Quadratic hull drag: cross-flow drag by strips along the hull axis, and axial drag.

Cross flow: each strip of the hull at ``xi`` from the CB, of width ``d(xi)`` (the
spheroid's ``D sqrt(1 - (2 xi / L)^2)``), feels

    dF = -rho C_D d(xi) dxi |v_c| v_c / 2,

``v_c`` the (y, z) components of its velocity relative to the air (the hull's
relative velocity plus ``omega x r``). The strips are the nodes of Gauss-Chebyshev
quadrature of the second kind, so their areas sum to the planform ``pi L D / 4``
exactly and a uniform cross flow gives ``C_D S |v| v / 2`` with ``S`` the planform:
the drag area of the Fig. 4 calibration (:mod:`hoverlta.analysis.drag_calibration`).
A yaw or pitch rate gives the quadratic rotary damping of the same strips. The hull
axis lies in the plane of symmetry (``y = 0``) at the CB's height.

Axial: ``X = -rho C_Dx A |u_r| u_r / 2`` at the CB, ``A`` the frontal area.
:func:`hull_drag` calls the compiled kernel (:func:`.kernel.hull_drag`), where the
state derivative computes it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear import kernel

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
    strip_x : numpy.ndarray, shape (B, K)
        Strip centres along the hull axis from the body origin [m].
    axis_z : numpy.ndarray, shape (B,)
        Height of the hull axis (the CB) in body axes [m].
    strip_area : numpy.ndarray, shape (B, K)
        ``C_D d(xi) dxi`` per strip [m^2]: the cross-flow drag areas.
    axial_drag_area : numpy.ndarray, shape (B,)
        ``C_Dx A`` [m^2], acting on the hull axis.
    """

    strip_x: FloatArray
    axis_z: FloatArray
    strip_area: FloatArray
    axial_drag_area: FloatArray

    @classmethod
    def spheroid(cls, *, length, centre, cross_flow_drag_area, axial_drag_area,
                 strips: int = 8) -> HullDrag:  # fmt: skip
        """Strips along a spheroid's axis.

        Parameters
        ----------
        length : numpy.ndarray, shape (B,)
            ``L`` [m].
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
        length, centre = np.asarray(length, float), np.asarray(centre, float)
        x = centre[:, 0:1] + 0.5 * length[:, None] * s
        # int D sqrt(1 - (2 xi / L)^2) dxi = (L D / 2) sum w: each strip's share w / sum w
        area = np.asarray(cross_flow_drag_area, float)[:, None] * (w / w.sum())
        return cls(x, centre[:, 2].copy(), area, np.asarray(axial_drag_area, float))


def hull_drag(
    strip_x: FloatArray,
    axis_z: FloatArray,
    strip_area: FloatArray,
    axial_drag_area: FloatArray,
    rho: FloatArray,
    nu_r: FloatArray,
) -> FloatArray:
    """Generalised drag force about the body origin, batch last: shape (6, B) [N, N m].

    Parameters
    ----------
    strip_x, strip_area : numpy.ndarray, shape (K, B)
        :class:`HullDrag`'s strips, batch last [m], [m^2].
    axis_z, axial_drag_area : numpy.ndarray, shape (B,)
        [m], [m^2].
    rho : numpy.ndarray, shape (B,)
        [kg/m^3].
    nu_r : numpy.ndarray, shape (6, B)
        Velocity relative to the air ``[u, v, w, p, q, r]`` [m/s, rad/s].
    """
    nb = nu_r.shape[-1]

    def c(a, shape):
        return kernel.arg(np.broadcast_to(np.asarray(a, dtype=float), shape))

    k = np.asarray(strip_x).shape[0]
    out = np.empty((nb, 6))
    kernel.hull_drag_batch(c(np.asarray(strip_x).T, (nb, k)), c(np.asarray(strip_area).T, (nb, k)),
                           c(axis_z, (nb,)), c(axial_drag_area, (nb,)), c(rho, (nb,)),
                           c(np.asarray(nu_r).T, (nb, 6)), out)  # fmt: skip
    return out.T
