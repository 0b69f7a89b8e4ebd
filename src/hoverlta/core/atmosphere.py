"""International Standard Atmosphere (ISA, ICAO 1993) density, 0 to 20 km.

Below the 11 km tropopause the temperature falls linearly, T = T0 + L h; the
hydrostatic equation with the perfect-gas law then gives

    rho = rho0 (T / T0) ** (-g0 / (L R) - 1).

From 11 to 20 km the temperature is constant and rho decays exponentially.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.constants import G0

T0 = 288.15  #: sea-level temperature [K]
P0 = 101_325.0  #: sea-level pressure [Pa]
R_AIR = 287.05287  #: specific gas constant of dry air [J/(kg K)]
LAPSE = -0.0065  #: troposphere lapse rate [K/m]
H_TROPOPAUSE = 11_000.0  #: tropopause geopotential altitude [m]
H_MAX = 20_000.0  #: top of the model [m]
H_MIN = -610.0  #: lowest altitude of the ISA tables [m]
RHO0 = P0 / (R_AIR * T0)  #: sea-level density, 1.225 [kg/m^3]


def isa_density(altitude: ArrayLike) -> NDArray[np.float64]:
    """Air density of the standard atmosphere.

    Parameters
    ----------
    altitude : array_like
        Geopotential pressure altitude [m], between -610 m and 20 km.

    Returns
    -------
    numpy.ndarray
        Density [kg/m^3].

    Raises
    ------
    ValueError
        If an altitude is not finite or lies outside the model's range.
    """
    h = np.asarray(altitude, dtype=float)
    if not np.all(np.isfinite(h)) or np.any((h < H_MIN) | (h > H_MAX)):
        raise ValueError(f"altitude must be finite and within {H_MIN:g} m to {H_MAX:g} m")
    t_trop = T0 + LAPSE * np.minimum(h, H_TROPOPAUSE)
    exponent = -G0 / (LAPSE * R_AIR) - 1.0
    rho_trop = RHO0 * (t_trop / T0) ** exponent
    t11 = T0 + LAPSE * H_TROPOPAUSE
    strat = np.exp(-G0 * np.maximum(h - H_TROPOPAUSE, 0.0) / (R_AIR * t11))
    return rho_trop * strat
