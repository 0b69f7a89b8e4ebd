"""Buoyancy and gravity restoring terms in hover (paper Eq. 2 and Eq. 7).

For small attitude perturbations ``(phi, theta)`` from a level hover the body
axes see gravity ``M g (-theta, phi, 1)`` at the CG and buoyancy
``F_B (theta, -phi, -1)`` at the CB (position ``r_B``). The perturbation force
is ``Z_A (theta, -phi, 0)`` with ``Z_A = F_B - M g`` and the perturbation
moment about the CG is ``r_B x F_B (theta, -phi, 0)`` (Eq. 2 for ``r_B =
(0, 0, -Z_B)``). About the dynamic center the moments are ``G - T^T F``, which
adds the pendulum term of the resultant aerodynamic force: ``-dM/dtheta|DC =
F_B Z_B - Z_A Z_DC`` (model-notes; the paper prints only ``F_B (Z_B - Z_DC)``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.mass_matrix import cross_matrix


def restoring_stiffness(Z_A: ArrayLike, F_B: ArrayLike, r_B: ArrayLike) -> NDArray[np.float64]:
    """Derivatives of force and CG moment with respect to ``phi, theta, psi``.

    Parameters
    ----------
    Z_A : array_like
        Resultant aerodynamic force in trim, ``F_B - M g`` [N] (negative when
        the rotors carry load).
    F_B : array_like
        Buoyant force [N].
    r_B : array_like, shape (..., 3)
        Centre of buoyancy in body axes from the CG [m].

    Returns
    -------
    numpy.ndarray, shape (..., 6, 3)
        ``d[X, Y, Z, L, M, N] / d[phi, theta, psi]`` [N/rad, N m/rad].
    """
    za = np.asarray(Z_A, dtype=float)
    fb = np.asarray(F_B, dtype=float)
    s = cross_matrix(r_B)
    batch = np.broadcast_shapes(za.shape, fb.shape, s.shape[:-2])
    k = np.zeros(batch + (6, 3))
    k[..., 1, 0] = -za  # dY/dphi
    k[..., 0, 1] = za  # dX/dtheta
    # buoyancy perturbation force: dfb/dphi = (0, -F_B, 0), dfb/dtheta = (F_B, 0, 0)
    k[..., 3:, 0] = -fb[..., None] * s[..., :, 1]
    k[..., 3:, 1] = fb[..., None] * s[..., :, 0]
    return k


def moments_about_dc(generalized_force: NDArray, transform: NDArray) -> NDArray[np.float64]:
    """Express CG forces and moments as forces and moments about the DC.

    Parameters
    ----------
    generalized_force : numpy.ndarray, shape (..., 6, k)
        Columns of ``[X, Y, Z, L, M, N]`` about the CG [N, N m].
    transform : numpy.ndarray, shape (..., 3, 3)
        DC transform ``T`` [m].

    Returns
    -------
    numpy.ndarray, shape (..., 6, k)
        ``[F; G - T^T F]``.
    """
    f = generalized_force[..., :3, :]
    g = generalized_force[..., 3:, :] - np.swapaxes(transform, -1, -2) @ f
    return np.concatenate([f, g], axis=-2)
