"""Hover power from momentum theory with a figure of merit, and the thrust an installed power buys.

P_installed = |T|^(3/2) / (sqrt(2 rho A) FM eta) = c |T|^(3/2), so
T_max = (FM eta P sqrt(2 rho A))^(2/3). The untrimmed configuration maximum is the
sum over rotors (Table 1, first column). Trimmed maxima: :mod:`.trimmed_thrust`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float, check_positive

__all__ = [
    "check_efficiency",
    "hover_thrust_limit",
    "installed_power_required",
    "max_thrust_from_power",
    "power_coefficient",
    "untrimmed_max_thrust",
]

FloatArray = NDArray[np.float64]


def check_efficiency(name: str, value: ArrayLike) -> FloatArray:
    """Return ``value`` as floats; raise ``ValueError`` unless 0 < value <= 1."""
    v = as_float(value)
    if not np.all((v > 0.0) & (v <= 1.0)):
        raise ValueError(f"{name} must satisfy 0 < {name} <= 1, got {v.ravel().tolist()[:4]}")
    return v


def power_coefficient(
    *,
    rho: ArrayLike,
    disk_area: ArrayLike,
    figure_of_merit: ArrayLike = 1.0,
    transmission_efficiency: ArrayLike = 1.0,
) -> FloatArray:
    """c = 1 / (sqrt(2 rho A) FM eta), so that installed power P = c |T|^(3/2) [W/N^1.5].

    Parameters
    ----------
    rho : float or array_like
        Air density [kg/m^3].
    disk_area : float or array_like
        Rotor disc area A = pi R^2 [m^2].
    figure_of_merit : float or array_like
        Hover figure of merit FM [-].
    transmission_efficiency : float or array_like
        Transmission efficiency eta [-].
    """
    rho = check_positive("rho", rho, " kg/m^3")
    area = check_positive("disk_area", disk_area, " m^2")
    fm = check_efficiency("figure_of_merit", figure_of_merit)
    eta = check_efficiency("transmission_efficiency", transmission_efficiency)
    return 1.0 / (np.sqrt(2.0 * rho * area) * fm * eta)


def installed_power_required(
    thrust: ArrayLike,
    *,
    rho: ArrayLike,
    disk_area: ArrayLike,
    figure_of_merit: ArrayLike = 1.0,
    transmission_efficiency: ArrayLike = 1.0,
) -> FloatArray:
    """Installed power a rotor draws in hover, |T|^(3/2) / (sqrt(2 rho A) FM eta) [W].

    Parameters
    ----------
    thrust : float or array_like
        Rotor thrust [N] (negative thrust costs the same power as positive).
    rho, disk_area, figure_of_merit, transmission_efficiency
        See :func:`power_coefficient` ([kg/m^3], [m^2], [-], [-]).
    """
    c = power_coefficient(
        rho=rho,
        disk_area=disk_area,
        figure_of_merit=figure_of_merit,
        transmission_efficiency=transmission_efficiency,
    )
    return c * np.abs(as_float(thrust)) ** 1.5


def hover_thrust_limit(
    installed_power: ArrayLike,
    rho: ArrayLike,
    disk_area: ArrayLike,
    figure_of_merit: ArrayLike,
    transmission_efficiency: ArrayLike,
) -> FloatArray:
    """``T_max = (P sqrt(2 rho A) FM eta)^(2/3)`` [N], unchecked (batches whose invalid
    rows are flagged elsewhere); :func:`max_thrust_from_power` checks its arguments.

    Parameters
    ----------
    installed_power : array_like
        Installed power available to the rotor [W], >= 0.
    rho, disk_area, figure_of_merit, transmission_efficiency : array_like
        [kg/m^3], [m^2], [-], [-].
    """
    return (
        as_float(installed_power)
        * np.sqrt(2.0 * as_float(rho) * as_float(disk_area))
        * as_float(figure_of_merit)
        * as_float(transmission_efficiency)
    ) ** (2.0 / 3.0)


def max_thrust_from_power(
    installed_power: ArrayLike,
    *,
    rho: ArrayLike,
    disk_area: ArrayLike,
    figure_of_merit: ArrayLike = 1.0,
    transmission_efficiency: ArrayLike = 1.0,
) -> FloatArray:
    """Hover thrust bought by an installed power, T_max = (FM eta P sqrt(2 rho A))^(2/3) [N].

    Parameters
    ----------
    installed_power : float or array_like
        Installed power available to the rotor [W], >= 0.
    rho, disk_area, figure_of_merit, transmission_efficiency
        See :func:`power_coefficient` ([kg/m^3], [m^2], [-], [-]).
    """
    power = as_float(installed_power)
    if np.any(power < 0.0):
        raise ValueError("installed_power must be >= 0 W")
    return hover_thrust_limit(
        power,
        check_positive("rho", rho, " kg/m^3"),
        check_positive("disk_area", disk_area, " m^2"),
        check_efficiency("figure_of_merit", figure_of_merit),
        check_efficiency("transmission_efficiency", transmission_efficiency),
    )


def untrimmed_max_thrust(thrust_max: ArrayLike) -> FloatArray:
    """Configuration maximum without moment trim: the sum over rotors (last axis) [N].

    Parameters
    ----------
    thrust_max : array_like, shape (..., n_rotors)
        Per-rotor maximum thrust [N].
    """
    return np.sum(as_float(thrust_max), axis=-1)
