"""The 6x6 rigid-body plus added-mass matrix about the centre of gravity.

Generalised velocities are ``nu = [u, v, w, p, q, r]`` (body axes at the CG).
An added-mass element acting at a point ``r`` moves with the point velocity
``v + omega x r = H nu`` with ``H = [[I, -S(r)], [0, I]]`` and ``S(r)`` the
cross-product matrix, so its kinetic energy ``nu^T H^T A H nu / 2`` adds
``H^T A H`` to the mass matrix (A: its 6x6 added-mass matrix about the point).
The paper's Eq. 3 coefficients (``M'_x``, ``I'_yy = I_yy + I_A + M_Ax Z_B^2 +
M_AT l_T^2`` ...) are entries of this matrix; building it from the components is
the reliable way to get all of them, also for geometries the paper does not
treat (CB off the CG longitudinally, products of inertia).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def cross_matrix(r: ArrayLike) -> NDArray[np.float64]:
    """Cross-product matrix ``S(r)`` with ``S(r) @ w == cross(r, w)``.

    Parameters
    ----------
    r : array_like, shape (..., 3)
        Position [m].

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
    """
    r = np.asarray(r, dtype=float)
    x, y, z = r[..., 0], r[..., 1], r[..., 2]
    zero = np.zeros_like(x)
    return np.stack(
        [
            np.stack([zero, -z, y], axis=-1),
            np.stack([z, zero, -x], axis=-1),
            np.stack([-y, x, zero], axis=-1),
        ],
        axis=-2,
    )


def point_transfer(r: ArrayLike) -> NDArray[np.float64]:
    """Velocity transfer ``H`` from the CG to a point at ``r``: ``nu_r = H nu``.

    Parameters
    ----------
    r : array_like, shape (..., 3)
        Point position in body axes from the CG [m].

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
    """
    s = cross_matrix(r)
    batch = s.shape[:-2]
    h = np.broadcast_to(np.eye(6), batch + (6, 6)).copy()
    h[..., :3, 3:] = -s
    return h


def added_mass_at(r: ArrayLike, translational: ArrayLike, rotational: ArrayLike):
    """6x6 contribution of a diagonal added-mass element acting at ``r``.

    Parameters
    ----------
    r : array_like, shape (..., 3)
        Position of the element's centre from the CG, body axes [m].
    translational : array_like, shape (..., 3)
        Added masses along x, y, z at that point [kg].
    rotational : array_like, shape (..., 3)
        Added moments of inertia about axes through that point [kg m^2].

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
        ``H^T A H`` about the CG [kg, kg m, kg m^2].
    """
    diag = np.concatenate(
        [np.asarray(translational, dtype=float), np.asarray(rotational, dtype=float)], axis=-1
    )
    a = diag[..., :, None] * np.eye(6)
    h = point_transfer(r)
    return np.swapaxes(h, -1, -2) @ a @ h


def rigid_body_matrix(mass: ArrayLike, I_xx, I_yy, I_zz, I_xz) -> NDArray[np.float64]:
    """Rigid-body 6x6 mass matrix about the CG (paper Eq. 1).

    Parameters
    ----------
    mass : array_like
        Vehicle mass including payload [kg].
    I_xx, I_yy, I_zz : array_like
        Moments of inertia about the CG [kg m^2].
    I_xz : array_like
        Product of inertia ``int x z dm`` [kg m^2] (enters as ``-I_xz``).

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
    """
    m, ixx, iyy, izz, ixz = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (mass, I_xx, I_yy, I_zz, I_xz))
    )
    out = np.zeros(m.shape + (6, 6))
    out[..., 0, 0] = out[..., 1, 1] = out[..., 2, 2] = m
    out[..., 3, 3], out[..., 4, 4], out[..., 5, 5] = ixx, iyy, izz
    out[..., 3, 5] = out[..., 5, 3] = -ixz
    return out


def mass_matrix(
    *,
    mass: ArrayLike,
    I_xx: ArrayLike,
    I_yy: ArrayLike,
    I_zz: ArrayLike,
    I_xz: ArrayLike,
    r_A: ArrayLike,
    hull_added_mass: ArrayLike,
    hull_added_inertia: ArrayLike,
    r_T: ArrayLike,
    tail_added_mass: ArrayLike,
    tail_added_inertia: ArrayLike,
) -> NDArray[np.float64]:
    """The 6x6 rigid plus added mass matrix about the CG (paper Eq. 3, general form).

    The rigid body (:func:`rigid_body_matrix`) plus the hull's added masses at
    ``r_A`` and the tail's at ``r_T`` (:func:`added_mass_at`). The coupled model
    is built on it; :func:`hoverlta.core.mass_properties.mass_properties` gives its
    entries (and the dynamic centers) in closed form.

    Parameters
    ----------
    mass : array_like
        Total mass with payload [kg].
    I_xx, I_yy, I_zz, I_xz : array_like
        Rigid-body inertias about the CG [kg m^2].
    r_A, r_T : array_like, shape (..., 3)
        Centres of the hull's and the tail's added masses from the CG, body axes [m]:
        ``r_A`` is the hull's lateral added-mass centre, the CB for a spheroid
        (:attr:`hoverlta.core.vehicle_arrays.VehicleArrays.hull_added_mass_centre`).
    hull_added_mass, tail_added_mass : array_like, shape (..., 3)
        Added masses along x, y, z [kg].
    hull_added_inertia, tail_added_inertia : array_like, shape (..., 3)
        Added inertias in roll, pitch, yaw about the element's centre [kg m^2].

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
        [kg, kg m, kg m^2].
    """
    return (
        rigid_body_matrix(mass, I_xx, I_yy, I_zz, I_xz)
        + added_mass_at(r_A, hull_added_mass, hull_added_inertia)
        + added_mass_at(r_T, tail_added_mass, tail_added_inertia)
    )
