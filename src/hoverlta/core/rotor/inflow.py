"""Blade-element/momentum balance of one annulus (or of the whole disc), in closed form.

Blade element and momentum (allowing negative local loading) give, per annulus,

    k (phi - lambda) = |lambda| (lambda - lambda_c),     k = sigma a / 8,

with phi = theta(x) x, lambda the total inflow ratio (positive down through the
disc), lambda_c = -wbar the climb inflow ratio. For |lambda_c| < k the root is
unique, sign(lambda) = sign(phi), and

    lambda = 2 k phi / (B + D),   B = k - sign(phi) lambda_c,   D = sqrt(B^2 + 4 k |phi|),

with d lambda / d phi = k / D and d lambda / d lambda_c = |lambda| / D. This form
has no cancellation as phi -> 0. Derivation: ``docs/rotor.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
from math import sqrt

import numpy as np
from numpy.typing import NDArray

from ..jit import python_seconds, run_kernel

__all__ = ["RotorCoefficients", "check_climb_inflow", "inflow_ratio", "solve_inflow"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class RotorCoefficients:
    """Non-dimensional rotor thrust, torque and their first derivatives.

    Attributes
    ----------
    C_T : ndarray
        Thrust coefficient T / (rho pi R^2 (Omega R)^2) [-].
    C_Q : ndarray
        Torque coefficient Q / (rho pi R^2 (Omega R)^2 R), induced + profile [-].
    C_T_theta0, C_Q_theta0 : ndarray
        Derivatives with respect to the collective theta0 [1/rad].
    C_T_wbar, C_Q_wbar : ndarray
        Derivatives with respect to wbar = w_s / (Omega R), w_s positive down
        along the shaft (descent) [-].
    lambda_mean : ndarray
        Uniform model: the inflow ratio; annular model: the thrust-weighted
        mean inflow ratio (C_Q_induced / C_T, 0 at zero thrust) [-].
    """

    C_T: FloatArray
    C_Q: FloatArray
    C_T_theta0: FloatArray
    C_T_wbar: FloatArray
    C_Q_theta0: FloatArray
    C_Q_wbar: FloatArray
    lambda_mean: FloatArray


def inflow_ratio(phi: float, lambda_c: float, k: float) -> tuple[float, float, float]:
    """The inflow of one annulus (or disc): the closed form of the module's docstring.

    The one implementation of the balance ``k (phi - lambda) = |lambda| (lambda - lambda_c)``:
    a scalar helper of the loop kernels (:mod:`hoverlta.core.jit`), called per
    quadrature node by :func:`hoverlta.core.rotor.bemt.annulus_integrals` and per element
    by :func:`solve_inflow`.

    Parameters
    ----------
    phi : float
        Local pitch times radius theta(x) x [rad] (uniform model: its disc mean).
    lambda_c : float
        Climb inflow ratio, -w_s / (Omega R) [-]; requires |lambda_c| < k.
    k : float
        sigma a / 8 (annulus) [-].

    Returns
    -------
    lam : float
        Inflow ratio lambda, of the sign of phi [-].
    dlam_dphi : float
        d lambda / d phi = k / D [1/rad].
    dlam_dlc : float
        d lambda / d lambda_c = |lambda| / D [-].
    """
    if phi >= 0.0:
        b = k - lambda_c
        d = sqrt(b * b + 4.0 * k * phi)
        lam = 2.0 * k * phi / (b + d)
        return lam, k / d, lam / d
    b = k + lambda_c
    d = sqrt(b * b + 4.0 * k * -phi)
    lam = 2.0 * k * phi / (b + d)
    return lam, k / d, -lam / d


@python_seconds(2e-6)
def _inflow_kernel(phi, lambda_c, k, lam, dlam_dphi, dlam_dlc):  # noqa: ANN001
    """Loop kernel of :func:`solve_inflow` over flat arrays (outputs the last three)."""
    for i in range(phi.shape[0]):
        lam[i], dlam_dphi[i], dlam_dlc[i] = inflow_ratio(phi[i], lambda_c[i], k[i])


def solve_inflow(
    phi: FloatArray, lambda_c: FloatArray, k: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Solve k (phi - lambda) = |lambda| (lambda - lambda_c) for lambda, over arrays.

    :func:`inflow_ratio` per element of the broadcast arrays.

    Parameters
    ----------
    phi : ndarray
        Local pitch times radius theta(x) x [rad] (uniform model: its disc mean).
    lambda_c : ndarray
        Climb inflow ratio, -w_s / (Omega R) [-]; requires |lambda_c| < k.
    k : ndarray
        sigma a / 8 (annulus) [-].

    Returns
    -------
    lam : ndarray
        Inflow ratio lambda [-].
    dlam_dphi : ndarray
        d lambda / d phi = k / D [1/rad].
    dlam_dlc : ndarray
        d lambda / d lambda_c = |lambda| / D [-].
    """
    arrays = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (phi, lambda_c, k)))
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(x).reshape(-1) for x in arrays]
    out = [np.empty(flat[0].size) for _ in range(3)]
    run_kernel(_inflow_kernel, flat[0].size, *flat, *out)
    lam, dlam_dphi, dlam_dlc = (x.reshape(shape) for x in out)
    return lam, dlam_dphi, dlam_dlc


def check_climb_inflow(lambda_c: FloatArray, k: FloatArray) -> None:
    """Raise ``ValueError`` when |lambda_c| >= k (momentum root not unique).

    Parameters
    ----------
    lambda_c : ndarray
        Climb inflow ratio [-].
    k : ndarray
        sigma a / 8 [-] (uniform model with root cut-out: sigma a (1 - x0^2) / 8).
    """
    bad = np.abs(lambda_c) >= k
    if np.any(bad):
        i = np.unravel_index(np.argmax(bad), np.shape(bad))
        lc = np.broadcast_to(lambda_c, bad.shape)[i]
        kk = np.broadcast_to(k, bad.shape)[i]
        raise ValueError(
            f"shaft inflow ratio |w_s/(Omega R)| = {abs(lc):.4g} at index {i} is not below "
            f"sigma a / 8 = {kk:.4g}: annular momentum with climb has no unique solution there"
        )
