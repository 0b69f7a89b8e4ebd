"""The dynamic center: the reference point that removes acceleration coupling.

Partition the 6x6 mass matrix about the CG (see :mod:`mass_matrix`) as
``[[M_t, C], [C^T, J]]`` (translation, coupling, rotation). With

    T = M_t^-1 C,   v_DC = v + T omega,   moments about the DC: G_DC = G - T^T F,

the equations of motion become ``M_t dv_DC/dt = F`` and
``J_DC domega/dt = G_DC`` with ``J_DC = J - C^T M_t^-1 C``: no acceleration
coupling is left (paper Eqs. 4-7). Because ``M_t`` differs per axis the rows of
``T`` place a different point for each translational equation: the
longitudinal DC (u and w rows, paper Eq. 4) and the lateral-directional DC (v
row, Eq. 5). In the paper's magnitudes: ``X_DC = T[w, q]`` (aft),
``Z_DC = -T[u, q]`` (up), ``X*_DC = -T[v, r]`` (aft), ``Z*_DC = T[v, p]`` (up);
the corresponding body-axis positions are ``(-X_DC, 0, -Z_DC)`` and
``(-X*_DC, 0, -Z*_DC)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

U, V, W = range(3)  # rows of T (translation)
P, Q, R = range(3)  # columns of T (rotation)


@dataclass(frozen=True)
class DynamicCenter:
    """Dynamic-center transformation of a 6x6 mass matrix.

    Attributes
    ----------
    transform : numpy.ndarray, shape (..., 3, 3)
        ``T`` in ``v_DC = v + T omega`` [m].
    translational_mass : numpy.ndarray, shape (..., 3, 3)
        ``M_t`` (diagonal ``M'_x, M'_y, M'_z`` for a symmetric vehicle) [kg].
    inertia : numpy.ndarray, shape (..., 3, 3)
        Rotational inertia about the dynamic centers ``J_DC`` [kg m^2].
    residual_coupling : numpy.ndarray, shape (..., 3, 3)
        Translation-rotation coupling left after the transformation [kg m];
        zero to rounding for the consistent transformation.
    X_DC, Z_DC : numpy.ndarray
        Longitudinal DC: distance aft of and height above the CG [m].
    X_DC_lateral, Z_DC_lateral : numpy.ndarray
        Lateral-directional DC (the paper's X*_DC, Z*_DC) [m].
    """

    transform: NDArray[np.float64]
    translational_mass: NDArray[np.float64]
    inertia: NDArray[np.float64]
    residual_coupling: NDArray[np.float64]

    @property
    def X_DC(self) -> NDArray[np.float64]:
        """Longitudinal DC distance aft of the CG, ``T[w, q]`` [m] (paper Eq. 4).

        Positive aft; the body-axis x of the DC is ``-X_DC`` (Eq. 6:
        ``w_dot_DC = w_dot + X_DC q_dot``).
        """
        return self.transform[..., W, Q]

    @property
    def Z_DC(self) -> NDArray[np.float64]:
        """Longitudinal DC height above the CG, ``-T[u, q]`` [m] (paper Eq. 4).

        Positive up; the body-axis z (down) of the DC is ``-Z_DC`` (Eq. 6:
        ``u_dot_DC = u_dot - Z_DC q_dot``).
        """
        return -self.transform[..., U, Q]

    @property
    def X_DC_lateral(self) -> NDArray[np.float64]:
        """Lateral-directional DC distance aft of the CG, X*_DC = ``-T[v, r]`` [m] (paper Eq. 5).

        Positive aft; the body-axis x of the DC is ``-X_DC_lateral`` (Eq. 6:
        ``v_dot_DC = v_dot - X*_DC r_dot + Z*_DC p_dot``).
        """
        return -self.transform[..., V, R]

    @property
    def Z_DC_lateral(self) -> NDArray[np.float64]:
        """Lateral-directional DC height above the CG, Z*_DC = ``T[v, p]`` [m] (paper Eq. 5).

        Positive up; the body-axis z (down) of the DC is ``-Z_DC_lateral`` (Eq. 6).
        """
        return self.transform[..., V, P]

    @property
    def longitudinal_position(self) -> NDArray[np.float64]:
        """Body-axis position of the longitudinal DC from the CG [m], shape (..., 3)."""
        zero = np.zeros_like(self.X_DC)
        return np.stack([-self.X_DC, zero, -self.Z_DC], axis=-1)

    @property
    def lateral_position(self) -> NDArray[np.float64]:
        """Body-axis position of the lateral DC from the CG [m], shape (..., 3)."""
        zero = np.zeros_like(self.X_DC_lateral)
        return np.stack([-self.X_DC_lateral, zero, -self.Z_DC_lateral], axis=-1)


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
    p_inv = np.broadcast_to(np.eye(6), batch + (6, 6)).copy()
    p_inv[..., :3, 3:] = -transform
    return np.swapaxes(p_inv, -1, -2) @ mass_matrix @ p_inv


def dynamic_center(
    mass_matrix: NDArray, position_mass_matrix: NDArray | None = None
) -> DynamicCenter:
    """Dynamic centers of a vehicle from its 6x6 mass matrix (paper Eqs. 4-6).

    Parameters
    ----------
    mass_matrix : numpy.ndarray, shape (..., 6, 6)
        Rigid plus added mass matrix about the CG [kg, kg m, kg m^2].
    position_mass_matrix : numpy.ndarray, optional
        Mass matrix used to *place* the DC. ``None`` (default, the consistent
        model) uses ``mass_matrix``. The paper's numbers are matched better by
        placing the DC with the empty vehicle's matrix while keeping the loaded
        masses and inertias; then ``J_DC`` is the parallel-axis inertia about
        that point and the coupling the placement leaves is reported in
        ``residual_coupling`` (the paper's model drops it).

    Returns
    -------
    DynamicCenter
    """
    m = np.asarray(mass_matrix, dtype=float)
    mp = m if position_mass_matrix is None else np.asarray(position_mass_matrix, dtype=float)
    t = np.linalg.solve(mp[..., :3, :3], mp[..., :3, 3:])
    mt = m[..., :3, :3]
    c = m[..., :3, 3:]
    j = m[..., 3:, 3:]
    tt = np.swapaxes(t, -1, -2)
    ct = np.swapaxes(c, -1, -2)
    # the inertia about the DC point(s): the rotational block of P^-T M P^-1, i.e.
    # the parallel-axis transfer of every mass; equals J - C^T M_t^-1 C for the
    # consistent DC, and is J - T^T C - C^T T + T^T M_t T for a DC placed otherwise
    j_dc = j - tt @ c - ct @ t + tt @ mt @ t
    return DynamicCenter(
        transform=t, translational_mass=mt, inertia=j_dc, residual_coupling=c - mt @ t
    )
