"""What an oscillatory mode's eigenvector means as rigid-body motion.

The instant centre (:func:`instant_center_height`: the height above the dynamic
center of the point without horizontal velocity, ``docs/modes.md`` section 9), and
the displacement history of the dynamic center and the attitude in a free response
in one mode, with body points moved by it (:func:`modal_motion`,
:func:`move_points`; docs/drawings.md).

In a free response started in one mode, ``x(t) = Re(v e^(lambda t))``. The
paper's states are the DC velocities, the body rates and the attitude angle; a
velocity ``v_k`` integrates to the displacement phasor ``v_k / lambda``
(``lambda != 0`` for an oscillatory mode), so the DC moves by
``Re(v_u / lambda e^(lambda t))`` and the vehicle turns by
``Re(v_theta e^(lambda t))`` about the DC. A point at height ``h`` above the
DC has no horizontal motion when ``v_u / lambda = h v_theta``, i.e.
``h = Re(v_u / v_q)`` since ``v_q = lambda v_theta``: the instant center.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "InstantCenter",
    "ModalMotion",
    "instant_center_height",
    "modal_motion",
    "move_points",
    "rotation_matrix",
]


@dataclass(frozen=True)
class InstantCenter:
    """Instant center of an oscillatory mode.

    Attributes
    ----------
    height : numpy.ndarray
        Height of the point about which the mode rotates, above the dynamic
        center [m] (negative: below).
    imaginary_ratio : numpy.ndarray
        ``Im(r) / Re(r)`` of the component ratio ``r`` [-]: 0 for a rotation
        about a fixed point, growing with damping (about ``-2 zeta`` for the
        hover models) or with translation out of phase with the rotation.
    """

    height: NDArray[np.float64]
    imaginary_ratio: NDArray[np.float64]


def instant_center_height(
    eigenvector: ArrayLike, translational_index: int, rate_index: int, sign: float
) -> InstantCenter:
    """Height above the DC of the point that has no horizontal velocity in a mode.

    Longitudinal (states ``u_DC, w_DC, q, theta``): with z down, a point at
    height h above the DC moves forward at ``u_DC - h q``, so
    ``h = Re(u_DC / q)``: ``instant_center_height(v, 0, 2, +1.0)``. Lateral
    (``v_DC, p, r, phi``): sideways velocity ``v_DC + h p``, so
    ``h = -Re(v_DC / p)``: ``instant_center_height(v, 0, 1, -1.0)``.

    Parameters
    ----------
    eigenvector : array_like of complex, shape (..., n)
        Right eigenvector(s) of the oscillatory mode [state units].
    translational_index : int
        Index of the DC velocity [m/s].
    rate_index : int
        Index of the body rate [rad/s].
    sign : float
        ``+1.0`` when the velocity at height h is ``v_t - h omega``, ``-1.0``
        when it is ``v_t + h omega``.

    Returns
    -------
    InstantCenter
        ``height = sign Re(v_t / omega)`` [m] and the purity measure.
    """
    v = np.asarray(eigenvector, dtype=np.complex128)
    rate = v[..., rate_index]
    with np.errstate(divide="ignore", invalid="ignore"):
        r = v[..., translational_index] / rate
        imag_ratio = r.imag / r.real
    return InstantCenter(sign * r.real, imag_ratio)


@dataclass(frozen=True)
class ModalMotion:
    """Displacement history of a mode (earth axes aligned with the trim body axes).

    Attributes
    ----------
    times : numpy.ndarray, shape (n,)
        Sample times [s].
    displacement : numpy.ndarray, shape (n, 3)
        Displacement of the dynamic center (x, y, z; z down) [m].
    attitude : numpy.ndarray, shape (n, 3)
        Euler angles (roll, pitch, yaw) [rad].
    phasor : numpy.ndarray of complex, shape (6,)
        Displacement phasors ``(x, y, z, phi, theta, psi)`` scaled so that the
        reference angle has the requested amplitude and zero phase [m, rad].
    """

    times: NDArray[np.float64]
    displacement: NDArray[np.float64]
    attitude: NDArray[np.float64]
    phasor: NDArray[np.complex128]


def modal_motion(
    eigenvalue: complex,
    eigenvector: ArrayLike,
    velocity_index: dict[int, int],
    angle_index: dict[int, int],
    rate_index: dict[int, int],
    reference: int,
    amplitude: float,
    times: ArrayLike,
    decay: bool = True,
) -> ModalMotion:
    """Displacements and attitudes of the free response in one oscillatory mode.

    Parameters
    ----------
    eigenvalue : complex
        ``lambda`` of the mode [1/s], nonzero.
    eigenvector : array_like of complex, shape (m,)
        Right eigenvector in the model's state units (velocities [m/s], rates
        [rad/s], angles [rad]).
    velocity_index : dict of int to int
        Displacement axis (0 x, 1 y, 2 z) -> index of the DC velocity state.
    angle_index : dict of int to int
        Attitude axis (3 roll, 4 pitch, 5 yaw) -> index of an angle state.
    rate_index : dict of int to int
        Attitude axis -> index of a body-rate state, used for the axes that
        have no angle state (integrated: ``v_rate / lambda``).
    reference : int
        Attitude axis (3, 4 or 5) whose amplitude is ``amplitude`` and whose
        phase is zero at ``t = 0``.
    amplitude : float
        Amplitude of the reference angle [rad], > 0.
    times : array_like, shape (n,)
        Sample times [s].
    decay : bool, optional
        Include ``e^(Re(lambda) t)`` (the true free response, default) or
        draw the undamped shape ``Re(v e^(i omega t))``.

    Returns
    -------
    ModalMotion

    Raises
    ------
    ValueError
        Zero eigenvalue, or a reference angle the mode does not move.
    """
    lam = complex(eigenvalue)
    if lam == 0.0:
        raise ValueError("a mode at the origin has no oscillation to draw")
    v = np.asarray(eigenvector, dtype=np.complex128)
    ph = np.zeros(6, dtype=np.complex128)
    for axis, k in velocity_index.items():
        ph[axis] = v[k] / lam
    for axis, k in rate_index.items():
        ph[axis] = v[k] / lam
    for axis, k in angle_index.items():
        ph[axis] = v[k]
    ref = ph[reference]
    if abs(ref) <= 1e-300:
        raise ValueError("the mode does not move its reference angle")
    ph = ph * (amplitude / abs(ref)) * (abs(ref) / ref)  # reference: real, = amplitude
    t = np.asarray(times, dtype=float)
    rate = lam if decay else complex(0.0, lam.imag)
    series = np.real(ph[None, :] * np.exp(rate * t)[:, None])
    return ModalMotion(t, series[:, :3], series[:, 3:], ph)


def rotation_matrix(attitude: ArrayLike) -> NDArray[np.float64]:
    """Body-to-earth rotation of Euler angles ``(phi, theta, psi)`` [rad], shape (..., 3, 3).

    The aerospace 3-2-1 sequence: a point fixed in the body at ``r`` is at
    ``R r`` in earth axes; pitch up (``theta > 0``) lifts the nose (z down).
    """
    a = np.asarray(attitude, dtype=float)
    cf, sf = np.cos(a[..., 0]), np.sin(a[..., 0])
    ct, st = np.cos(a[..., 1]), np.sin(a[..., 1])
    cp, sp = np.cos(a[..., 2]), np.sin(a[..., 2])
    r = np.empty(a.shape[:-1] + (3, 3))
    r[..., 0, 0] = ct * cp
    r[..., 0, 1] = sf * st * cp - cf * sp
    r[..., 0, 2] = cf * st * cp + sf * sp
    r[..., 1, 0] = ct * sp
    r[..., 1, 1] = sf * st * sp + cf * cp
    r[..., 1, 2] = cf * st * sp - sf * cp
    r[..., 2, 0] = -st
    r[..., 2, 1] = sf * ct
    r[..., 2, 2] = cf * ct
    return r


def move_points(
    points: ArrayLike, pivot: ArrayLike, displacement: ArrayLike, attitude: ArrayLike
) -> NDArray[np.float64]:
    """Body points after the vehicle moved by ``displacement`` and turned about ``pivot``.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Body-axis positions from the CG [m].
    pivot : array_like, shape (3,)
        The dynamic center whose displacement is given [m].
    displacement : array_like, shape (3,)
        Displacement of ``pivot`` [m].
    attitude : array_like, shape (3,)
        Euler angles (roll, pitch, yaw) [rad].

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Earth-axis positions (axes aligned with the trim body axes, origin at
        the trim CG) [m].
    """
    p = np.asarray(points, dtype=float)
    c = np.asarray(pivot, dtype=float)
    r = rotation_matrix(attitude)
    return c + np.asarray(displacement, dtype=float) + (p - c) @ r.T
