"""Closed-form thrust of the annular-momentum rotor with hyperbolic twist (paper Eq. 11).

With theta = theta0 + theta_h / x, the local pitch times radius phi = theta0 x + theta_h
is linear in x, so each annulus' inflow is a square root of a linear function of x
and the thrust integral is elementary on each side of X_c = -theta_h / theta0. The
derivation, step by step, is in ``docs/rotor.md`` (section 2).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float, check_positive, check_root_cutout
from .inflow import check_climb_inflow

__all__ = ["annular_hyperbolic_thrust_coefficient", "eq11_thrust_coefficient"]

FloatArray = NDArray[np.float64]
_SERIES_TERMS = 20
_SERIES_LIMIT = 0.1


def eq11_thrust_coefficient(
    theta0: ArrayLike, theta_h: ArrayLike, *, solidity: ArrayLike, lift_slope: ArrayLike
) -> FloatArray:
    """Paper Eq. 11 as corrected in the model notes (regime theta0 < 0 < theta_h, 0 < X_c < 1).

    C_T* = (th/6)(1 - 3 X_c/2) + (X_c^2 - 1/2) - I,
    I = (2/th^2) {-4/15 + (2/15)(1 - th X_c)^(5/2) - (1/5)[1 + th (X_c - 1)]^(5/2)
                  + (1/3)(1 + th X_c)[1 + th (X_c - 1)]^(3/2)},
    with C_T* = 32 C_T / (a sigma)^2, th = 32 theta0 / (a sigma), X_c = -theta_h / theta0.

    Parameters
    ----------
    theta0 : float or array_like
        Collective pitch [rad], negative.
    theta_h : float or array_like
        Hyperbolic twist (wash-out positive; paper's -theta_I) [rad], positive.
    solidity : float or array_like
        Solidity sigma [-].
    lift_slope : float or array_like
        Lift-curve slope a [1/rad].

    Returns
    -------
    ndarray
        C_T [-].

    Raises
    ------
    ValueError
        Outside the regime; use :func:`annular_hyperbolic_thrust_coefficient`.
    """
    sa = check_positive("solidity", solidity) * check_positive("lift_slope", lift_slope)
    theta0, theta_h = as_float(theta0), as_float(theta_h)
    if not np.all((theta0 < 0.0) & (theta_h > 0.0) & (theta_h < -theta0)):
        raise ValueError("Eq. 11 needs theta0 < 0 < theta_h < -theta0 (0 < X_c < 1)")
    th = 32.0 * theta0 / sa
    xc = -theta_h / theta0
    outer = 1.0 + th * (xc - 1.0)
    inner = (
        -4.0 / 15.0
        + (2.0 / 15.0) * (1.0 - th * xc) ** 2.5
        - 0.2 * outer**2.5
        + (1.0 + th * xc) * outer**1.5 / 3.0
    )
    ct_star = th / 6.0 * (1.0 - 1.5 * xc) + (xc**2 - 0.5) - 2.0 / th**2 * inner
    return ct_star * sa**2 / 32.0


def _x_sqrt_integral(a: FloatArray, b: FloatArray, c: FloatArray, d: FloatArray) -> FloatArray:
    """int_a^b x sqrt(c + d x) dx for c + d x > 0 on [a, b], without cancellation as d -> 0.

    Closed form (1/d^2) [(2/5) v^(5/2) - (2/3) c v^(3/2)] with v = c + d x, or, when
    |d| h / v_m <= 0.1 (h the half-width, v_m the value at the midpoint m), the
    binomial series of sqrt(1 + eps y), eps = d / v_m, about m, integrated term by term.
    """
    m, h = 0.5 * (a + b), 0.5 * (b - a)
    vm = c + d * m
    eps = d / vm
    small = np.abs(eps) * h <= _SERIES_LIMIT
    series = np.zeros(np.broadcast(a, b, c, d).shape)
    coef, hn = 1.0, h.copy()  # hn = h^(n+1)
    for n in range(_SERIES_TERMS):
        odd = n % 2 == 1  # int_-h^h y^n dy vanishes for odd n, int y^(n+1) for even n
        term = (2.0 * hn * h / (n + 2)) if odd else (2.0 * m * hn / (n + 1))
        series = series + coef * eps**n * term
        coef *= (0.5 - n) / (n + 1)
        hn = hn * h
    series = np.sqrt(vm) * series
    with np.errstate(divide="ignore", invalid="ignore"):
        va, vb = c + d * a, c + d * b
        closed = (0.4 * (vb**2.5 - va**2.5) - (2.0 / 3.0) * c * (vb**1.5 - va**1.5)) / d**2
    return np.where(small, series, closed)


def annular_hyperbolic_thrust_coefficient(
    theta0: ArrayLike,
    theta_h: ArrayLike,
    *,
    solidity: ArrayLike,
    lift_slope: ArrayLike,
    wbar: ArrayLike = 0.0,
    root_cutout: ArrayLike = 0.0,
) -> FloatArray:
    """Closed-form C_T of the annular model with hyperbolic twist, all signs (generalised Eq. 11).

    With k = sigma a / 8, u(x) = (theta0 x + theta_h) / k and Lambda_c = -wbar / k, on
    each piece of [x0, 1] where s = sign(u) is constant

        C_T = 4 k^2 int (u - Lambda) x dx,   Lambda = s (sqrt(B^2 + 4 s u) - B) / 2,
        B = 1 - s Lambda_c,

    which integrates in closed form. Reduces to :func:`eq11_thrust_coefficient` in
    its regime (wbar = 0, x0 = 0).

    Parameters
    ----------
    theta0 : float or array_like
        Collective pitch [rad].
    theta_h : float or array_like
        Hyperbolic twist, wash-out positive [rad].
    solidity : float or array_like
        Solidity sigma [-].
    lift_slope : float or array_like
        Lift-curve slope a [1/rad].
    wbar : float or array_like
        Shaft inflow w_s / (Omega R), positive down [-]; |wbar| < sigma a / 8.
    root_cutout : float or array_like
        x0 = r0 / R [-].

    Returns
    -------
    ndarray
        C_T [-].
    """
    k = check_positive("solidity", solidity) * check_positive("lift_slope", lift_slope) / 8.0
    x0 = check_root_cutout(root_cutout)
    lambda_c = -as_float(wbar)
    check_climb_inflow(lambda_c, k)
    alpha, beta = as_float(theta0) / k, as_float(theta_h) / k
    alpha, beta, x0, lc = np.broadcast_arrays(alpha, beta, x0, lambda_c / k)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = np.where(alpha != 0.0, -beta / alpha, 1.0)
    xc = np.clip(np.where(np.isfinite(xc), xc, 1.0), x0, 1.0)
    total = np.zeros(alpha.shape)
    for lo, hi in ((x0, xc), (xc, np.ones_like(xc))):
        s = np.where(alpha * 0.5 * (lo + hi) + beta >= 0.0, 1.0, -1.0)
        B = 1.0 - s * lc
        poly = alpha * (hi**3 - lo**3) / 3.0 + (beta + 0.5 * s * B) * (hi**2 - lo**2) / 2.0
        total = (
            total + poly - 0.5 * s * _x_sqrt_integral(lo, hi, B * B + 4 * s * beta, 4 * s * alpha)
        )
    return 4.0 * k**2 * total
