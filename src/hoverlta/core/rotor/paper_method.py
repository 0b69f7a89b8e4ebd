"""The paper's way to get rotor derivatives: trim, increment, difference (text after Eq. 11).

"Eq. (11) is solved for the value of collective pitch that produces zero thrust.
Incrementing the rotor collective pitch by a small value, the new value of thrust
is determined and the thrust variation with collective pitch is calculated. A
similar approach can be used to determine the thrust variation with vertical
velocity." Here the thrust comes from the annular model for any twist law; the
analytic derivatives of :func:`.bemt.annular_rotor` are the reference.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float
from .models import rotor_coefficients
from .trim import collective_for_thrust_coefficient

__all__ = ["paper_method_derivatives"]

FloatArray = NDArray[np.float64]


def paper_method_derivatives(
    C_T: ArrayLike,
    *,
    model: str = "annular",
    step: float = 1e-6,
    scheme: str = "forward",
    collective_limits: tuple[float, float] = (-0.5, 0.5),
    **blade: object,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Trim collective and finite-difference thrust derivatives at thrust coefficient ``C_T``.

    Parameters
    ----------
    C_T : float or array_like
        Trim thrust coefficient [-].
    model : str
        ``"annular"`` (the paper's Eq. 11 model) or ``"uniform"``.
    step : float
        Increment of theta0 [rad] and of wbar [-].
    scheme : str
        ``"forward"`` (the paper: one increment) or ``"central"``.
    collective_limits : tuple of float
        Collective search range of the trim [rad].
    **blade
        Blade arguments of the model (solidity, lift_slope, twist_law, twist, ...,
        wbar: the trim shaft inflow, positive down).

    Returns
    -------
    theta0 : ndarray
        Trim collective [rad].
    C_T_theta0 : ndarray
        Difference quotient of C_T in theta0 [1/rad].
    C_T_wbar : ndarray
        Difference quotient of C_T in wbar = w_s / (Omega R) [-].
    """
    if scheme not in ("forward", "central"):
        raise ValueError(f"scheme must be 'forward' or 'central', got {scheme!r}")
    theta0 = collective_for_thrust_coefficient(
        C_T, model=model, collective_limits=collective_limits, **blade
    )
    wbar = as_float(blade.pop("wbar", 0.0))

    def ct(th: FloatArray, wb: FloatArray) -> FloatArray:
        return rotor_coefficients(th, model=model, wbar=wb, **blade).C_T

    h = float(step)
    if scheme == "forward":
        base = ct(theta0, wbar)
        return theta0, (ct(theta0 + h, wbar) - base) / h, (ct(theta0, wbar + h) - base) / h
    d_theta = (ct(theta0 + h, wbar) - ct(theta0 - h, wbar)) / (2.0 * h)
    d_wbar = (ct(theta0, wbar + h) - ct(theta0, wbar - h)) / (2.0 * h)
    return theta0, d_theta, d_wbar
