"""Rigid body with added mass: quaternion kinematics and Kirchhoff's equations.

Attitude is the unit quaternion ``q = (q0, q1, q2, q3)`` (scalar first) of the
rotation from body axes (x forward, y right, z down) to earth axes (north, east,
down): ``v_earth = R(q) v_body``. It has no singularity at any attitude; the
Euler angles are derived for output only.

The hull and the vehicle share one body frame whose origin is the reference point
of the vehicle file (its CG with the payload at its nominal place). With the
generalised velocity ``nu = [v; omega]`` and the velocity relative to the air
``nu_r = [v - w_b; omega]`` (``w_b`` the wind in body axes), the kinetic energy of
body plus air is ``nu^T M_RB nu / 2 + nu_r^T M_A nu_r / 2``, and Kirchhoff's
equations give (``docs/nonlinear.md`` section 2)

    M_RB nu' + M_A nu_r' = tau - [omega x p_RB; v x p_RB + omega x h_RB]
                                - [omega x p_A; v_r x p_A + omega x h_A],

``[p_RB; h_RB] = M_RB nu``, ``[p_A; h_A] = M_A nu_r``. The last bracket holds the
Munk moment ``v_r x p_A`` of a hull moving through the air. The quaternion
functions take the batch first (``(..., 4)``); :func:`kirchhoff_forces` takes it last
(components first, ``(6, B)``). :func:`rotation_matrix` and :func:`kirchhoff_forces`
call the compiled kernel (:mod:`.kernel`), where the state derivative computes them.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear import kernel

__all__ = [
    "euler_from_quaternion",
    "kirchhoff_forces",
    "kinetic_energy",
    "quaternion_from_euler",
    "quaternion_multiply",
    "quaternion_from_rotation_vector",
    "rotation_matrix",
]

FloatArray = NDArray[np.float64]


def rotation_matrix(q: FloatArray) -> FloatArray:
    """Body-to-earth rotation ``R(q)`` of unit quaternions.

    Parameters
    ----------
    q : numpy.ndarray, shape (..., 4)
        ``(q0, q1, q2, q3)``, scalar first [-].

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
        ``v_earth = R v_body`` [-].
    """
    q = np.asarray(q, dtype=float)
    flat = kernel.arg(q.reshape(-1, 4))
    r = np.empty((flat.shape[0], 3, 3))
    kernel.rotation_batch(flat, r)
    return r.reshape(q.shape[:-1] + (3, 3))


def quaternion_multiply(a: FloatArray, b: FloatArray) -> FloatArray:
    """Hamilton product ``a (x) b`` of quaternions, shapes (..., 4)."""
    a0, a1, a2, a3 = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    b0, b1, b2, b3 = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return np.stack(
        [
            a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
        ],
        axis=-1,
    )


def quaternion_from_rotation_vector(v: FloatArray) -> FloatArray:
    """``exp(v / 2)``: the rotation by ``|v|`` [rad] about ``v``, shape (..., 3) -> (..., 4)."""
    v = np.asarray(v, dtype=float)
    angle = np.sqrt(np.sum(v * v, axis=-1))
    half = 0.5 * angle
    # sin(half) / angle without 0/0: its series below 1e-4 rad
    small = angle < 1e-4
    safe = np.where(small, 1.0, angle)
    k = np.where(small, 0.5 - angle * angle / 48.0, np.sin(half) / safe)
    return np.concatenate([np.cos(half)[..., None], k[..., None] * v], axis=-1)


def quaternion_from_euler(phi, theta, psi) -> FloatArray:
    """Quaternion of the 3-2-1 Euler angles roll ``phi``, pitch ``theta``, heading ``psi`` [rad]."""
    phi, theta, psi = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (phi, theta, psi)))
    cr, sr = np.cos(0.5 * phi), np.sin(0.5 * phi)
    cp, sp = np.cos(0.5 * theta), np.sin(0.5 * theta)
    cy, sy = np.cos(0.5 * psi), np.sin(0.5 * psi)
    return np.stack(
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ],
        axis=-1,
    )


def euler_from_quaternion(q: FloatArray) -> FloatArray:
    """3-2-1 Euler angles ``(phi, theta, psi)`` [rad] of quaternions, shape (..., 4) -> (..., 3)."""
    q = np.asarray(q, dtype=float)
    flat = kernel.arg(q.reshape(-1, 4))
    out = np.empty((flat.shape[0], 3))
    kernel.euler_batch(flat, out)
    return out.reshape(q.shape[:-1] + (3,))


def _matvec(m: FloatArray, v: FloatArray) -> FloatArray:
    return np.einsum("...ij,...j->...i", m, v)


def kirchhoff_forces(
    mass_matrix: FloatArray,
    added_mass: FloatArray,
    nu: FloatArray,
    wind_body: FloatArray | None = None,
) -> FloatArray:
    """The velocity-dependent terms of Kirchhoff's equations, on the right-hand side.

    Batch last. With the total momentum ``P = M nu - M_A [w_b; 0]`` (``= M_RB nu +
    M_A nu_r``) and ``v x p_RB + v_r x p_A = v x P_lin - w_b x p_A``:

        -[omega x p_RB; v x p_RB + omega x h_RB] - [omega x p_A; v_r x p_A + omega x h_A]

    Parameters
    ----------
    mass_matrix, added_mass : numpy.ndarray, shape (6, 6, B)
        ``M = M_RB + M_A`` and ``M_A`` about the body origin [kg, kg m, kg m^2].
    nu : numpy.ndarray, shape (6, B)
        Velocity ``[u, v, w, p, q, r]`` [m/s, rad/s].
    wind_body : numpy.ndarray, shape (3, B), optional
        Wind in body axes ``w_b`` [m/s] (None: calm, ``nu_r = nu``).

    Returns
    -------
    numpy.ndarray, shape (6, B)
        [N, N m]: centripetal and Coriolis forces, and the Munk moment ``v_r x p_A``.
    """
    nb = nu.shape[-1]

    def rows(a):
        return kernel.arg(np.moveaxis(np.asarray(a, dtype=float), -1, 0))

    has_wind = wind_body is not None
    out = np.empty((nb, 6))
    kernel.kirchhoff_batch(rows(mass_matrix), rows(added_mass), rows(nu), has_wind,
                           rows(wind_body) if has_wind else np.zeros((nb, 3)), out)  # fmt: skip
    return out.T


def kinetic_energy(
    rigid_mass: FloatArray, added_mass: FloatArray, nu: FloatArray, nu_r: FloatArray
) -> FloatArray:
    """Kinetic energy of the body and the air it moves, ``(nu M_RB nu + nu_r M_A nu_r) / 2`` [J]."""
    return 0.5 * (
        np.einsum("...i,...i->...", nu, _matvec(rigid_mass, nu))
        + np.einsum("...i,...i->...", nu_r, _matvec(added_mass, nu_r))
    )
