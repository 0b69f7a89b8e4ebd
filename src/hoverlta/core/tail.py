"""Strip-theory estimate of the added mass and inertia of tail fins.

A fin strip of chord ``c`` moving normal to its plane carries the added mass of
a flat plate, ``pi rho c^2 / 4`` per unit span (the circumscribed cylinder).
Integrating along the exposed span and applying an empirical three-dimensional
factor (0.8 in the paper, after its Ref. 10) gives the fin's added mass; the
same strips at radius ``r`` from the hull axis give the added moment of inertia
in roll, ``int pi rho c^2 / 4 * r^2 dr``. Fins with a linear taper from root
chord ``c_r`` (at the hull surface, radius ``r0``) to tip chord ``c_t`` over an
exposed span ``s`` integrate in closed form (docs/mass-properties.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray


@dataclass(frozen=True)
class FinAddedMass:
    """Added mass of one fin normal to its plane and its roll added inertia.

    Attributes
    ----------
    added_mass : numpy.ndarray
        Added mass normal to the fin plane [kg].
    roll_inertia : numpy.ndarray
        Added moment of inertia about the hull axis [kg m^2].
    """

    added_mass: NDArray[np.float64]
    roll_inertia: NDArray[np.float64]


def fin_added_mass(
    root_chord: ArrayLike,
    tip_chord: ArrayLike,
    span: ArrayLike,
    root_radius: ArrayLike,
    rho: ArrayLike,
    factor_3d: ArrayLike = 0.8,
) -> FinAddedMass:
    """Strip-theory added mass of one trapezoidal fin.

    Parameters
    ----------
    root_chord : array_like
        Chord at the hull surface [m].
    tip_chord : array_like
        Chord at the fin tip [m].
    span : array_like
        Exposed span from the hull surface to the tip [m].
    root_radius : array_like
        Radius of the hull at the fin root (distance of the root from the hull
        axis) [m].
    rho : array_like
        Air density [kg/m^3].
    factor_3d : array_like, optional
        Empirical three-dimensional reduction factor [-] (paper: 0.8).

    Returns
    -------
    FinAddedMass
    """
    cr = np.asarray(root_chord, dtype=float)
    dc = np.asarray(tip_chord, dtype=float) - cr
    s = np.asarray(span, dtype=float)
    r0 = np.asarray(root_radius, dtype=float)
    k = np.pi * np.asarray(rho, dtype=float) / 4.0 * np.asarray(factor_3d, dtype=float)
    # c(eta) = cr + dc * eta, eta in [0, 1], radius r = r0 + s * eta
    c2 = cr**2 + cr * dc + dc**2 / 3.0  # int_0^1 c^2 d eta
    # int_0^1 c^2 (r0 + s eta)^2 d eta, expanded in powers of eta
    p = [cr**2, 2 * cr * dc, dc**2]  # c^2 coefficients of eta^0..2
    q = [r0**2, 2 * r0 * s, s**2]  # r^2 coefficients of eta^0..2
    moment = sum(p[i] * q[j] / (i + j + 1) for i in range(3) for j in range(3))
    return FinAddedMass(added_mass=k * s * c2, roll_inertia=k * s * moment)
