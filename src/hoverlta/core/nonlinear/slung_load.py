"""A slung load: a point mass on an elastic cable from a hook on the vehicle.

The load is a point mass ``m_L`` at earth position ``p_L`` (NED) with velocity
``v_L``. The cable from the hook ``p_h = p + R r_h`` has unstretched length ``L``,
stiffness ``k`` and damping ``c``; it pulls only when taut:

    tension = max(0, k (l - L) + c l'),   l = |p_L - p_h|,

along ``e = (p_L - p_h) / l``. The load feels ``-tension e``, gravity and its own
quadratic drag ``-rho C_D A |v_r| v_r / 2``; the vehicle feels ``+tension e`` at the
hook. A stiff cable (a stretch of a per cent under the static load) makes it a
spherical pendulum of length ``L`` with a fast bounce mode of frequency
``sqrt(k / m_L)``. :func:`cable_forces` calls the compiled kernel (:func:`.kernel.cable`),
where the state derivative computes it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear import kernel

__all__ = ["SlungLoad", "cable_forces"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SlungLoad:
    """Slung-load constants of a batch (SI), arrays ``(B,)`` unless noted.

    Attributes
    ----------
    mass : numpy.ndarray
        ``m_L`` [kg].
    hook : numpy.ndarray, shape (B, 3)
        Hook from the body origin, body axes [m].
    length : numpy.ndarray
        Unstretched cable length ``L`` [m].
    stiffness : numpy.ndarray
        ``k`` [N/m].
    damping : numpy.ndarray
        ``c`` [N s/m].
    drag_area : numpy.ndarray
        The load's ``C_D A`` [m^2].
    """

    mass: FloatArray
    hook: FloatArray
    length: FloatArray
    stiffness: FloatArray
    damping: FloatArray
    drag_area: FloatArray

    @property
    def static_stretch(self) -> FloatArray:
        """Stretch under the load's weight at 1 g, ``m_L g / k`` per unit g [m s^2/m]."""
        return self.mass / self.stiffness


def cable_forces(
    load: SlungLoad,
    hook_position: FloatArray,
    hook_velocity: FloatArray,
    load_position: FloatArray,
    load_velocity: FloatArray,
) -> tuple[FloatArray, FloatArray]:
    """Cable tension and the force of the cable on the vehicle (earth axes), batch last.

    Parameters
    ----------
    load : SlungLoad
    hook_position, hook_velocity : numpy.ndarray, shape (3, B)
        Hook position [m] and velocity [m/s], earth axes.
    load_position, load_velocity : numpy.ndarray, shape (3, B)
        Load position [m] and velocity [m/s], earth axes.

    Returns
    -------
    tension : numpy.ndarray, shape (B,)
        [N], >= 0.
    force_on_vehicle : numpy.ndarray, shape (3, B)
        ``tension e`` at the hook [N] (the load feels its negative).
    """
    nb = np.asarray(hook_position).shape[-1]

    def rows(a):
        return kernel.arg(np.broadcast_to(np.asarray(a, dtype=float).T, (nb, 3)))

    def per(a):
        return kernel.arg(np.broadcast_to(np.asarray(a, dtype=float), (nb,)))

    tension, force = np.empty(nb), np.empty((nb, 3))
    kernel.cable_batch(per(load.stiffness), per(load.damping), per(load.length),
                       rows(hook_position), rows(hook_velocity), rows(load_position),
                       rows(load_velocity), tension, force)  # fmt: skip
    return tension, force.T
