"""Status codes of the sweep engine and the checks of physically invalid inputs.

One reason: why a variant gets no figures. :data:`REASONS` lists the reasons
by status code (0: feasible); :func:`validity` flags the variants whose inputs
are not physical (masses, air and added masses, rotor parameters, overlapping
disks), as the vehicle-file checks do. The later codes (no trim, not enough
power, no collective) are set by the engine's trim steps, and :data:`NOT_FINITE`
where the numbers of a variant overflow (inputs far outside any vehicle: a
figure would be infinite or NaN).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.sweep.engine_fields import VariantBlock

__all__ = [
    "BAD_AIR",
    "BAD_MASS",
    "BAD_ROTOR",
    "COLLECTIVE",
    "NOT_FINITE",
    "NO_TRIM",
    "OK",
    "OVERLAP",
    "POWER",
    "REASONS",
    "TRIM_FAILURES",
    "validity",
]

REASONS = (
    "",
    "invalid mass or inertia (must be positive)",
    "invalid buoyancy, density or added mass (must not be negative; density positive)",
    "invalid rotor (radius, speed, lift slope positive; solidity, figure of merit and "
    "transmission efficiency in (0, 1]; drag and power not negative)",
    "rotors overlap",
    "the rotors cannot balance the pitching moment about the CG",
    "a rotor needs more thrust than its installed power gives in hover",
    "no collective within the limits gives a rotor's thrust",
    "the numbers overflow: a figure is not finite for these inputs",
)
"""Reason of each status code (0: feasible)."""

(OK, BAD_MASS, BAD_AIR, BAD_ROTOR, OVERLAP, NO_TRIM, POWER, COLLECTIVE, NOT_FINITE) = range(
    len(REASONS)
)
TRIM_FAILURES = (NO_TRIM, POWER, COLLECTIVE)
"""Codes of variants whose inputs are valid but which cannot be trimmed (their mass
properties, dynamic centers and untrimmed maximum thrust are kept)."""


def validity(f: VariantBlock, act: NDArray[np.bool_]) -> NDArray[np.int8]:
    """Status codes of a block for physically invalid inputs.

    Parameters
    ----------
    f : VariantBlock
        The block's variants (SI: masses [kg], inertias [kg m^2], buoyancy [N],
        density [kg/m^3], lengths [m], rotor speeds [rad/s], powers [W]).
    act : numpy.ndarray of bool, shape (n, B)
        Which rotors are active.

    Returns
    -------
    numpy.ndarray of int8, shape (B,)
        0 where valid, else the first failing code among :data:`BAD_MASS`,
        :data:`BAD_AIR`, :data:`BAD_ROTOR`, :data:`OVERLAP`.
    """
    nb = act.shape[1]
    status = np.zeros(nb, dtype=np.int8)

    def flag(bad, code):
        bad = np.broadcast_to(bad, (nb,))
        status[(status == 0) & bad] = code

    mass_bad = ~(f.s("mass") > 0) | ~(f.s("empty_mass") > 0)
    for name in ("I_xx", "I_yy", "I_zz"):
        mass_bad = mass_bad | ~(f.s(name) > 0)
    flag(mass_bad, BAD_MASS)
    air_bad = ~(f.s("buoyancy") >= 0) | ~(f.s("rho") > 0)
    for name in ("hull_added_mass", "hull_added_inertia", "tail_added_mass", "tail_added_inertia"):
        air_bad = air_bad | ~np.all(f.v3(name) >= 0, axis=0)
    flag(air_bad, BAD_AIR)

    def frac(v):
        return (v > 0) & (v <= 1)

    good = (f.r("radius") > 0) & (f.r("rotor_speed") > 0) & (f.r("lift_slope") > 0)
    good = good & frac(f.r("solidity")) & frac(f.r("figure_of_merit"))
    good = good & frac(f.r("transmission_efficiency")) & np.isfinite(f.r("twist"))
    good = good & (f.r("profile_drag_coefficient") >= 0) & (f.r("installed_power") >= 0)
    x, y, z, rad = f.r("x"), f.r("y"), f.r("z"), f.r("radius")
    good = good & np.isfinite(x) & np.isfinite(y) & np.isfinite(z)
    flag(np.any(act & ~good, axis=0), BAD_ROTOR)
    over = np.zeros(1, dtype=bool)
    for i in range(f.n):  # overlapping disks, as the vehicle-file check
        for j in range(i + 1, f.n):
            gap = np.hypot(x[i] - x[j], y[i] - y[j])
            need = rad[i] + rad[j]
            close = act[i] & act[j] & (gap < need)
            if np.any(close):  # only then the heights matter
                over = over | (close & (np.abs(z[i] - z[j]) < need))
    flag(over, OVERLAP)
    return status
