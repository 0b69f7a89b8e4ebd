"""Added mass of a prolate-spheroid hull from Lamb's inertia coefficients.

For a prolate spheroid with semi-axes ``a`` (along the axis) and ``b`` and
eccentricity ``e = sqrt(1 - b**2 / a**2)``, Lamb (Hydrodynamics, Art. 373) gives

    alpha0 = 2 (1 - e^2) / e^3 * (atanh(e) - e)
    beta0  = 1 / e^2 - (1 - e^2) / e^3 * atanh(e)
    k1 = alpha0 / (2 - alpha0)                      (axial translation)
    k2 = beta0 / (2 - beta0)                        (transverse translation)
    k' = e^4 (beta0 - alpha0) /
         ((2 - e^2) [2 e^2 - (2 - e^2)(beta0 - alpha0)])   (transverse rotation)

The added masses are ``k`` times the mass of the displaced air and the added
moment of inertia is ``k'`` times the displaced air's moment of inertia about a
transverse axis, ``rho V (a^2 + b^2) / 5``. Near the sphere (e -> 0) the closed
forms cancel catastrophically; there the same quantities are evaluated from
their power series in e^2 (derived in docs/mass-properties.md), which join the
closed forms to rounding at e = 0.3.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

_SERIES_BELOW = 0.3
_N_TERMS = 40


@dataclass(frozen=True)
class LambCoefficients:
    """Lamb's inertia coefficients of a prolate spheroid [-].

    Attributes
    ----------
    k1 : numpy.ndarray
        Axial (longitudinal) translation coefficient [-].
    k2 : numpy.ndarray
        Transverse translation coefficient [-].
    k_prime : numpy.ndarray
        Rotational coefficient about a transverse axis [-].
    """

    k1: NDArray[np.float64]
    k2: NDArray[np.float64]
    k_prime: NDArray[np.float64]


def _series(e2: NDArray[np.float64]) -> tuple[NDArray, NDArray, NDArray]:
    """alpha0, beta0 and (beta0 - alpha0) / e^2 from their series in e^2."""
    n = np.arange(1, _N_TERMS + 1, dtype=float)
    powers = e2[..., None] ** (n - 1)  # e^(2(n-1))
    t_sum = np.sum(powers / (2 * n + 1), axis=-1)  # sum_{n>=1} e^(2n-2)/(2n+1)
    alpha0 = 2.0 * (1.0 - e2) * t_sum
    s_sum = 1.0 + e2 * t_sum  # atanh(e)/e
    beta0 = s_sum - t_sum
    d_over_e2 = 6.0 * np.sum(powers / ((2 * n + 1) * (2 * n + 3)), axis=-1)
    return alpha0, beta0, d_over_e2


def _closed(e: NDArray[np.float64]) -> tuple[NDArray, NDArray, NDArray]:
    """alpha0, beta0 and (beta0 - alpha0) / e^2 from the closed forms."""
    e2 = e * e
    at = np.arctanh(e)
    e3, one = e**3, 1.0 - e2  # (each once: the same values in both)
    alpha0 = 2.0 * one / e3 * (at - e)
    beta0 = 1.0 / e2 - one / e3 * at
    return alpha0, beta0, (beta0 - alpha0) / e2


def lamb_coefficients(fineness_ratio: ArrayLike) -> LambCoefficients:
    """Lamb's inertia coefficients k1, k2, k' of a prolate spheroid.

    Parameters
    ----------
    fineness_ratio : array_like
        Length over maximum diameter, ``L / D`` [-], at least 1 (1 is a sphere).

    Returns
    -------
    LambCoefficients
        ``k1``, ``k2`` and ``k_prime`` with the shape of ``fineness_ratio``.

    Raises
    ------
    ValueError
        If a fineness ratio is below 1 or not finite.
    """
    f = np.asarray(fineness_ratio, dtype=float)
    if not ((f >= 1.0) & (f < np.inf)).all():  # (NaN fails both)
        raise ValueError("fineness ratio must be finite and >= 1 (prolate spheroid)")
    e = np.sqrt(1.0 - 1.0 / f**2)
    e2 = e * e
    # each form only where it is used (a batch of slender hulls never sums the series);
    # on 1-D arrays (numpy's scalar paths of ** and sums round differently)
    small = np.array(e < _SERIES_BELOW, ndmin=1, copy=None)
    e1, e21 = np.array(e, ndmin=1, copy=None), np.array(e2, ndmin=1, copy=None)
    if small.all():  # every hull near the sphere (one vehicle: one form or the other)
        alpha0, beta0, d_over_e2 = _series(e21)
    elif not small.any():
        alpha0, beta0, d_over_e2 = _closed(e1)
    else:
        alpha0, beta0, d_over_e2 = (np.empty(e1.shape) for _ in range(3))
        alpha0[small], beta0[small], d_over_e2[small] = _series(e21[small])
        alpha0[~small], beta0[~small], d_over_e2[~small] = _closed(e1[~small])
    alpha0, beta0, d_over_e2 = (x.reshape(e.shape) for x in (alpha0, beta0, d_over_e2))
    k1 = alpha0 / (2.0 - alpha0)
    k2 = beta0 / (2.0 - beta0)
    k_prime = e2 * e2 * d_over_e2 / ((2.0 - e2) * (2.0 - (2.0 - e2) * d_over_e2))
    return LambCoefficients(k1=k1, k2=k2, k_prime=k_prime)


@dataclass(frozen=True)
class HullAddedMass:
    """Added masses and inertia of a spheroidal hull about its centre.

    Attributes
    ----------
    M_Ax, M_Ay, M_Az : numpy.ndarray
        Added masses along the body axes [kg].
    I_A : numpy.ndarray
        Added moment of inertia in pitch and in yaw about the hull centre
        [kg m^2] (zero in roll for a body of revolution).
    displaced_air_mass : numpy.ndarray
        ``rho * V`` [kg].
    coefficients : LambCoefficients
        The coefficients used [-].
    """

    M_Ax: NDArray[np.float64]
    M_Ay: NDArray[np.float64]
    M_Az: NDArray[np.float64]
    I_A: NDArray[np.float64]
    displaced_air_mass: NDArray[np.float64]
    coefficients: LambCoefficients


def spheroid_added_mass(
    length: ArrayLike, diameter: ArrayLike, volume: ArrayLike, rho: ArrayLike
) -> HullAddedMass:
    """Added masses of a prolate-spheroid hull (Lamb; paper Appendix).

    Parameters
    ----------
    length : array_like
        Hull length ``L`` [m].
    diameter : array_like
        Maximum hull diameter ``D`` [m].
    volume : array_like
        Hull volume ``V`` [m^3]; the displaced air's mass is ``rho V`` (the
        given volume is used, not the spheroid's ``pi L D^2 / 6``).
    rho : array_like
        Air density [kg/m^3].

    Returns
    -------
    HullAddedMass
    """
    length = np.asarray(length, dtype=float)
    diameter = np.asarray(diameter, dtype=float)
    k = lamb_coefficients(length / diameter)
    m_air = np.asarray(rho, dtype=float) * np.asarray(volume, dtype=float)
    a, b = length / 2.0, diameter / 2.0
    i_air = m_air * (a**2 + b**2) / 5.0
    return HullAddedMass(
        M_Ax=k.k1 * m_air,
        M_Ay=k.k2 * m_air,
        M_Az=k.k2 * m_air,
        I_A=k.k_prime * i_air,
        displaced_air_mass=m_air,
        coefficients=k,
    )
