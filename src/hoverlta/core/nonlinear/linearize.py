"""Numerical linearization of the nonlinear model about a trim.

The attitude is perturbed by a small rotation ``delta`` in body axes, ``q = q0 (x)
exp(delta / 2)``, so the linear model has the error states ``phi, theta, psi``
(``delta``'s components, the Euler angles to first order about a level trim) in
place of the four quaternion components; their rates are ``2 vec(q* (x) q')``, the
body rates to first order. Every other state is perturbed directly. Each column is
a central difference with Richardson extrapolation, ``(4 D(h/2) - D(h)) / 3``
(truncation error of order ``h^4``).

:func:`force_jacobians` differentiates the generalised force ``tau`` itself, giving
the CG-axis ``D``, ``K`` and ``G`` of the linear model's ``M nu' = D nu + K
[phi, theta] + G delta`` (:func:`hoverlta.core.linear_model.hover_model`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear.equations import evaluate
from hoverlta.core.nonlinear.rigid_body import (
    quaternion_from_rotation_vector,
    quaternion_multiply,
)
from hoverlta.core.nonlinear.vehicle import BODY_STATES, NonlinearVehicle

__all__ = [
    "ERROR_STATES",
    "NonlinearLinearization",
    "force_jacobians",
    "linearize",
]

ERROR_STATES = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
"""The rigid-body states of the linear model [m, rad, m/s, rad/s]."""

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class NonlinearLinearization:
    """``x' = A x + B u`` of the nonlinear model about a trim, batch-major.

    Attributes
    ----------
    A : numpy.ndarray, shape (B, n_e, n_e)
    B : numpy.ndarray, shape (B, n_e, 3 n)
        [SI, rad].
    state_names : tuple of str
        :data:`ERROR_STATES` then the extra states of the vehicle.
    input_names : tuple of str
    x0 : numpy.ndarray, shape (B, n_x)
    u0 : numpy.ndarray, shape (B, 3 n)
    """

    A: FloatArray
    B: FloatArray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    x0: FloatArray
    u0: FloatArray

    def eigenvalues(self) -> NDArray[np.complex128]:
        """Eigenvalues of ``A`` [1/s], shape (B, n_e)."""
        return np.linalg.eigvals(self.A)


def _retract(x0: FloatArray, delta: FloatArray) -> FloatArray:
    """States at error ``delta`` (B, n_e) from ``x0`` (B, n_x)."""
    x = np.empty_like(x0)
    x[:, :3] = x0[:, :3] + delta[:, :3]
    x[:, 3:7] = quaternion_multiply(x0[:, 3:7], quaternion_from_rotation_vector(delta[:, 3:6]))
    x[:, 7:] = x0[:, 7:] + delta[:, 6:]
    return x


def _error_rate(x: FloatArray, xdot: FloatArray) -> FloatArray:
    q = x[:, 3:7]
    conj = q * np.array([1.0, -1.0, -1.0, -1.0])
    out = np.empty((x.shape[0], x.shape[1] - 1))
    out[:, :3] = xdot[:, :3]
    out[:, 3:6] = 2.0 * quaternion_multiply(conj, xdot[:, 3:7])[:, 1:]
    out[:, 6:] = xdot[:, 7:]
    return out


def _steps(veh: NonlinearVehicle, x0: FloatArray, h: float) -> FloatArray:
    """Per-error-state steps: ``h`` for the body states, ``h`` relative for the lags."""
    ne = veh.n_states - 1
    steps = np.full(ne, h)
    lag = veh.inflow_slice
    if lag.stop > lag.start:
        scale = np.maximum(np.max(np.abs(x0[:, lag]), axis=0), 1e-4)
        steps[lag.start - 1 : lag.stop - 1] = h * scale
    return steps


def _richardson(fn, n_cols: int, steps: FloatArray) -> FloatArray:
    cols = []
    for j in range(n_cols):
        h = steps[j]
        d1 = (fn(j, h) - fn(j, -h)) / (2.0 * h)
        d2 = (fn(j, 0.5 * h) - fn(j, -0.5 * h)) / h
        cols.append((4.0 * d2 - d1) / 3.0)
    return np.stack(cols, axis=-1)


def linearize(
    veh: NonlinearVehicle, x0: FloatArray, u0: FloatArray, *, step: float = 1e-4
) -> NonlinearLinearization:
    """``A`` and ``B`` of B vehicles about ``(x0, u0)``, by central differences.

    Parameters
    ----------
    veh : NonlinearVehicle
    x0 : numpy.ndarray, shape (B, n_x)
        Trim states (:func:`hoverlta.core.nonlinear.trim.hover_trim`).
    u0 : numpy.ndarray, shape (B, 3 n)
        Trim inputs [rad].
    step : float
        Difference step [m, rad, m/s, rad/s; relative for the inflow lags].

    Returns
    -------
    NonlinearLinearization
    """
    nb, ne, m = veh.size, veh.n_states - 1, veh.n_inputs

    def state_column(j, h):
        delta = np.zeros((nb, ne))
        delta[:, j] = h
        x = _retract(x0, delta)
        return _error_rate(x, evaluate(veh, x, u0).derivative)

    def input_column(j, h):
        u = u0.copy()
        u[:, j] += h
        return _error_rate(x0, evaluate(veh, x0, u).derivative)

    a = _richardson(state_column, ne, _steps(veh, x0, step))
    b = _richardson(input_column, m, np.full(m, step))
    names = ERROR_STATES + veh.state_names[BODY_STATES:]
    return NonlinearLinearization(a, b, names, veh.input_names, x0.copy(), u0.copy())


def force_jacobians(
    veh: NonlinearVehicle, x0: FloatArray, u0: FloatArray, *, step: float = 1e-4
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``d tau / d nu``, ``d tau / d(phi, theta, psi)`` and ``d tau / d u`` about a trim.

    Returns
    -------
    D : numpy.ndarray, shape (B, 6, 6)
    K : numpy.ndarray, shape (B, 6, 3)
    G : numpy.ndarray, shape (B, 6, 3 n)
        [N, N m per m/s, rad/s, rad].
    """
    nb, ne, m = veh.size, veh.n_states - 1, veh.n_inputs

    def state_column(j, h):
        delta = np.zeros((nb, ne))
        delta[:, j] = h
        return evaluate(veh, _retract(x0, delta), u0).force

    def input_column(j, h):
        u = u0.copy()
        u[:, j] += h
        return evaluate(veh, x0, u).force

    full = _richardson(state_column, ne, _steps(veh, x0, step))
    g = _richardson(input_column, m, np.full(m, step))
    return full[:, :, 6:12], full[:, :, 3:6], g
