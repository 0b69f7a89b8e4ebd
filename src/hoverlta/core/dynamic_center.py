"""The dynamic center in the general 6x6 form: the change of coordinates that removes coupling.

Partition the 6x6 mass matrix about the CG (:mod:`hoverlta.core.mass_matrix`) as
``[[M_t, C], [C^T, J]]`` (translation, coupling, rotation). With

    T = M_t^-1 C,   v_DC = v + T omega,   moments about the DC: G_DC = G - T^T F,

the equations of motion become ``M_t dv_DC/dt = F`` and
``J_DC domega/dt = G_DC`` with ``J_DC = J - C^T M_t^-1 C``: no acceleration
coupling is left (paper Eqs. 4-7). In DC coordinates ``nu_DC = P nu``,
``P = [[I, T], [0, I]]``, the mass matrix is ``P^-T M P^-1``.

This is the general formulation, for any mass matrix: the coupled model
(:func:`hoverlta.core.linear_model.hover_model`) transforms with it, ``hoverlta
mass`` checks with it that no coupling is left, and the tests compare the closed
forms of :func:`hoverlta.core.mass_properties.mass_properties` (the one
implementation of the DCs and their inertias) with :func:`dynamic_center_transform`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["dc_coordinates", "dynamic_center_transform", "transformed_mass_matrix"]


def dc_coordinates(transform: NDArray) -> NDArray[np.float64]:
    """``P^-1 = [[I, -T], [0, I]]``: generalised velocities about the CG from DC coordinates.

    Parameters
    ----------
    transform : numpy.ndarray, shape (..., 3, 3)
        DC transform ``T`` [m].

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
    """
    batch = transform.shape[:-2]
    p_inv = np.broadcast_to(np.eye(6), batch + (6, 6)).copy()
    p_inv[..., :3, 3:] = -transform
    return p_inv


def transformed_mass_matrix(mass_matrix: NDArray, transform: NDArray) -> NDArray[np.float64]:
    """Mass matrix in DC coordinates, ``P^-T M P^-1`` with ``P = [[I, T], [0, I]]``.

    Parameters
    ----------
    mass_matrix : numpy.ndarray, shape (..., 6, 6)
        Mass matrix about the CG [kg, kg m, kg m^2].
    transform : numpy.ndarray, shape (..., 3, 3)
        ``T`` [m].

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
    """
    batch = np.broadcast_shapes(mass_matrix.shape[:-2], transform.shape[:-2])
    p_inv = dc_coordinates(np.broadcast_to(transform, batch + (3, 3)))
    return np.swapaxes(p_inv, -1, -2) @ mass_matrix @ p_inv


def dynamic_center_transform(
    mass_matrix: NDArray, position_mass_matrix: NDArray | None = None
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """DC transform and inertia about the DCs of any 6x6 mass matrix.

    Parameters
    ----------
    mass_matrix : numpy.ndarray, shape (..., 6, 6)
        Rigid plus added mass matrix about the CG [kg, kg m, kg m^2].
    position_mass_matrix : numpy.ndarray, optional
        Mass matrix used to *place* the DC (default ``mass_matrix``, the
        consistent convention; the paper's numbers follow the empty vehicle's).

    Returns
    -------
    transform : numpy.ndarray, shape (..., 3, 3)
        ``T`` [m].
    inertia : numpy.ndarray, shape (..., 3, 3)
        Rotational block of ``P^-T M P^-1``, the inertia about the DC point(s):
        ``J - T^T C - C^T T + T^T M_t T`` [kg m^2].
    """
    m = np.asarray(mass_matrix, dtype=float)
    mp = m if position_mass_matrix is None else np.asarray(position_mass_matrix, dtype=float)
    t = np.linalg.solve(mp[..., :3, :3], mp[..., :3, 3:])
    mt, c, j = m[..., :3, :3], m[..., :3, 3:], m[..., 3:, 3:]
    tt, ct = np.swapaxes(t, -1, -2), np.swapaxes(c, -1, -2)
    return t, j - tt @ c - ct @ t + tt @ mt @ t
