"""Instant center of an oscillatory mode: the point without horizontal velocity.

One reason: the height above the dynamic center about which a mode rotates,
from the component ratio of its eigenvector, and how pure that rotation is;
``docs/modes.md`` section 9.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "InstantCenter",
    "instant_center_height",
]


@dataclass(frozen=True)
class InstantCenter:
    """Instant center of an oscillatory mode.

    Attributes
    ----------
    height : numpy.ndarray
        Height of the point about which the mode rotates, above the dynamic
        center [m] (negative: below).
    imaginary_ratio : numpy.ndarray
        ``Im(r) / Re(r)`` of the component ratio ``r`` [-]: 0 for a rotation
        about a fixed point, growing with damping (about ``-2 zeta`` for the
        hover models) or with translation out of phase with the rotation.
    """

    height: NDArray[np.float64]
    imaginary_ratio: NDArray[np.float64]


def instant_center_height(
    eigenvector: ArrayLike, translational_index: int, rate_index: int, sign: float
) -> InstantCenter:
    """Height above the DC of the point that has no horizontal velocity in a mode.

    Longitudinal (states ``u_DC, w_DC, q, theta``): with z down, a point at
    height h above the DC moves forward at ``u_DC - h q``, so
    ``h = Re(u_DC / q)``: ``instant_center_height(v, 0, 2, +1.0)``. Lateral
    (``v_DC, p, r, phi``): sideways velocity ``v_DC + h p``, so
    ``h = -Re(v_DC / p)``: ``instant_center_height(v, 0, 1, -1.0)``.

    Parameters
    ----------
    eigenvector : array_like of complex, shape (..., n)
        Right eigenvector(s) of the oscillatory mode [state units].
    translational_index : int
        Index of the DC velocity [m/s].
    rate_index : int
        Index of the body rate [rad/s].
    sign : float
        ``+1.0`` when the velocity at height h is ``v_t - h omega``, ``-1.0``
        when it is ``v_t + h omega``.

    Returns
    -------
    InstantCenter
        ``height = sign Re(v_t / omega)`` [m] and the purity measure.
    """
    v = np.asarray(eigenvector, dtype=np.complex128)
    rate = v[..., rate_index]
    with np.errstate(divide="ignore", invalid="ignore"):
        r = v[..., translational_index] / rate
        imag_ratio = r.imag / r.real
    return InstantCenter(sign * r.real, imag_ratio)
