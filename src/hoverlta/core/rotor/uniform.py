"""Uniform-inflow rotor: blade element over the disc with simple momentum (paper Eq. 10).

C_T = (sigma a / 2) (int theta x^2 dx - lambda int x dx) = 2 |lambda| (lambda - lambda_c);
at hover lambda = sign(C_T) sqrt(|C_T| / 2). Derivatives follow by implicit
differentiation and reduce to Eq. 10 (``docs/rotor.md``, section 3).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float, check_positive, check_root_cutout
from .inflow import RotorCoefficients, check_climb_inflow, solve_inflow
from .twist import make_twist

__all__ = [
    "eq10_derivatives",
    "uniform_induced_inflow",
    "uniform_rotor",
    "uniform_rotor_trimmed",
]

FloatArray = NDArray[np.float64]


def uniform_induced_inflow(C_T: ArrayLike) -> FloatArray:
    """Hover induced inflow ratio lambda_i = sign(C_T) sqrt(|C_T| / 2) [-].

    Parameters
    ----------
    C_T : float or array_like
        Thrust coefficient [-]; negative thrust gives upward induced flow.
    """
    C_T = as_float(C_T)
    return np.sign(C_T) * np.sqrt(0.5 * np.abs(C_T))


def eq10_derivatives(
    C_T: ArrayLike, *, solidity: ArrayLike, lift_slope: ArrayLike
) -> tuple[FloatArray, FloatArray]:
    """Hover thrust derivatives with uniform inflow, paper Eq. 10 (no root cut-out).

    (2 / (a sigma)) dC_T/dtheta0 = (1/3) / (1 + (a sigma / 16) sqrt(2 / |C_T|)), written
    as (a sigma / 6) 2 lambda / (2 lambda + a sigma / 8) with lambda = sqrt(|C_T| / 2)
    so that C_T = 0 gives exactly 0 (no 0/0); dC_T/dwbar = (3/4) dC_T/dtheta0.

    Parameters
    ----------
    C_T : float or array_like
        Trim thrust coefficient [-] (any sign).
    solidity : float or array_like
        Rotor solidity sigma [-].
    lift_slope : float or array_like
        Blade lift-curve slope a [1/rad].

    Returns
    -------
    C_T_theta0 : ndarray
        dC_T/dtheta0 [1/rad].
    C_T_wbar : ndarray
        dC_T/dwbar, wbar = w_s / (Omega R), w_s positive down [-].
    """
    sa = check_positive("solidity", solidity) * check_positive("lift_slope", lift_slope)
    lam = np.abs(uniform_induced_inflow(C_T))
    C_T_theta0 = (sa / 6.0) * 2.0 * lam / (2.0 * lam + sa / 8.0)
    return C_T_theta0, 0.75 * C_T_theta0


def _disc_balance(
    theta0: ArrayLike,
    solidity: ArrayLike,
    lift_slope: ArrayLike,
    twist_law: str,
    twist: ArrayLike | None,
    twist_table_x: ArrayLike | None,
    twist_table: ArrayLike | None,
    wbar: ArrayLike,
    root_cutout: ArrayLike,
    profile_drag_coefficient: ArrayLike,
) -> tuple[FloatArray, ...]:
    """The disc-mean balance at ``theta0``: lambda, lambda_c, k_u, dphi/dtheta0, profile C_Q.

    The blade plumbing shared by :func:`uniform_rotor` and
    :func:`uniform_rotor_trimmed`; the profile torque is sigma Cd0 (1 - x0^4) / 8.
    """
    tw = make_twist(twist_law, twist, twist_table_x, twist_table)
    sa = check_positive("solidity", solidity) * check_positive("lift_slope", lift_slope)
    x0 = check_root_cutout(root_cutout)
    m1 = 0.5 * (1.0 - x0**2)  # int x dx
    k = sa * m1 / 4.0
    lambda_c = -as_float(wbar)
    check_climb_inflow(lambda_c, k)
    phi = tw.pitch_moment(as_float(theta0), x0) / m1
    lam = solve_inflow(phi, lambda_c, k)[0]
    profile = as_float(solidity) * as_float(profile_drag_coefficient) * (1.0 - x0**4) / 8.0
    return lam, lambda_c, k, (1.0 - x0**3) / 3.0 / m1, profile


def _coefficients(
    lam: FloatArray,
    lambda_c: FloatArray,
    k: FloatArray,
    phi_theta: FloatArray,
    profile: FloatArray,
) -> RotorCoefficients:
    """All coefficients from the inflow ratio lambda (derivatives by implicit differentiation)."""
    s = np.where(lam >= 0.0, 1.0, -1.0)
    D = k - s * lambda_c + 2.0 * np.abs(lam)  # sqrt(B^2 + 4 k |phi|)
    lam_phi, lam_lc = k / D, np.abs(lam) / D
    C_T = 2.0 * np.abs(lam) * (lam - lambda_c)
    C_T_theta0 = 2.0 * k * phi_theta * (2.0 * np.abs(lam) - s * lambda_c) / D
    C_T_wbar = 2.0 * k * lam_lc
    C_Q = lam * C_T + profile
    C_Q_theta0 = lam_phi * phi_theta * C_T + lam * C_T_theta0
    C_Q_wbar = -lam_lc * C_T + lam * C_T_wbar
    out = np.broadcast_arrays(C_T, C_Q, C_T_theta0, C_T_wbar, C_Q_theta0, C_Q_wbar, lam)
    return RotorCoefficients(*(np.array(a, dtype=float) for a in out))


def uniform_rotor(
    theta0: ArrayLike,
    *,
    solidity: ArrayLike,
    lift_slope: ArrayLike,
    twist_law: str = "linear",
    twist: ArrayLike | None = 0.0,
    twist_table_x: ArrayLike | None = None,
    twist_table: ArrayLike | None = None,
    wbar: ArrayLike = 0.0,
    root_cutout: ArrayLike = 0.0,
    profile_drag_coefficient: ArrayLike = 0.01,
) -> RotorCoefficients:
    """Thrust, torque and derivatives of a rotor with uniform inflow (Eq. 10 model).

    Parameters
    ----------
    theta0 : float or array_like
        Collective pitch [rad].
    solidity : float or array_like
        Solidity sigma [-].
    lift_slope : float or array_like
        Lift-curve slope a [1/rad].
    twist_law : str
        ``"linear"``, ``"hyperbolic"`` or ``"tabulated"`` (see :mod:`.twist`).
    twist : float or array_like or None
        theta_tw or theta_h [rad] (0 / None for tabulated).
    twist_table_x, twist_table : array_like, optional
        Tabulated twist: stations x [-], shape (m,), and twist [rad], shape (..., m).
    wbar : float or array_like
        Shaft inflow w_s / (Omega R), positive down (descent) [-]; |wbar| < k_u
        with k_u = sigma a (1 - x0^2) / 8.
    root_cutout : float or array_like
        x0 = r0 / R [-]; the blade integrals start at x0, momentum uses the full disc.
    profile_drag_coefficient : float or array_like
        Blade profile drag coefficient Cd0 [-]; profile torque sigma Cd0 (1 - x0^4) / 8.

    Returns
    -------
    RotorCoefficients
        C_T, C_Q, their theta0 and wbar derivatives, and the inflow ratio lambda.
    """
    lam, lambda_c, k, phi_theta, profile = _disc_balance(
        theta0,
        solidity,
        lift_slope,
        twist_law,
        twist,
        twist_table_x,
        twist_table,
        wbar,
        root_cutout,
        profile_drag_coefficient,
    )
    return _coefficients(lam, lambda_c, k, phi_theta, profile)


def uniform_rotor_trimmed(
    C_T: ArrayLike,
    theta0: ArrayLike,
    *,
    solidity: ArrayLike,
    lift_slope: ArrayLike,
    twist_law: str = "linear",
    twist: ArrayLike | None = 0.0,
    twist_table_x: ArrayLike | None = None,
    twist_table: ArrayLike | None = None,
    wbar: ArrayLike = 0.0,
    root_cutout: ArrayLike = 0.0,
    profile_drag_coefficient: ArrayLike = 0.01,
) -> RotorCoefficients:
    """Uniform-inflow coefficients at a trim point, with lambda exact from the target ``C_T``.

    Evaluated at a trimmed theta0 (accurate to about 1e-12 rad) the derivatives
    at C_T = 0 come out near 1e-12 instead of 0. Here lambda solves the momentum
    relation 2 |lambda| (lambda - lambda_c) = C_T exactly, on the branch (sign of
    lambda, nearest root) of the inflow at ``theta0``, so C_T = 0 in hover gives
    exactly zero dC_T/dtheta0 and dC_T/dwbar (the paper's point about Eq. 10).

    Parameters
    ----------
    C_T : float or array_like
        Target thrust coefficient [-].
    theta0 : float or array_like
        Trim collective from :func:`.trim.collective_for_thrust_coefficient` [rad].
    solidity, lift_slope, twist_law, twist, twist_table_x, twist_table, wbar, root_cutout,
    profile_drag_coefficient
        As for :func:`uniform_rotor`.
    """
    guess, lambda_c, k, phi_theta, profile = _disc_balance(
        theta0,
        solidity,
        lift_slope,
        twist_law,
        twist,
        twist_table_x,
        twist_table,
        wbar,
        root_cutout,
        profile_drag_coefficient,
    )
    s = np.where(guess >= 0.0, 1.0, -1.0)
    # lambda^2 - lambda_c lambda - s C_T / 2 = 0, roots without cancellation
    half = 0.5 * lambda_c
    disc = np.sqrt(np.maximum(half**2 + 0.5 * s * as_float(C_T), 0.0))
    big = half + np.where(half >= 0.0, 1.0, -1.0) * disc
    with np.errstate(divide="ignore", invalid="ignore"):
        small = np.where(big != 0.0, -0.5 * s * as_float(C_T) / big, 0.0)
    lam = np.where(np.abs(big - guess) < np.abs(small - guess), big, small)
    return _coefficients(lam, lambda_c, k, phi_theta, profile)
