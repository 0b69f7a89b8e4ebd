"""Time responses of linear hover models by exact zero-order hold (Figs. 6-9).

The linear hover models (Eqs. 8-9) are ``x' = A x + B u`` with states such as
``[u_DC, w_DC, q, theta]`` and per-rotor controls. This module integrates them
exactly for inputs held constant over each sample interval (zero-order hold);
their steady states are in :mod:`hoverlta.core.steady_state`. Everything is batched
over leading dimensions:
``A`` is ``(..., n, n)``, ``B`` is ``(..., n, m)``.

The discretisation uses the matrix exponential of a block matrix, never an
eigendecomposition: hover models have repeated poles at the origin (u_DC and
v_DC are pure integrators) where eigenvectors are defective. See
``docs/responses.md`` for the derivations.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.system_checks import as_matrix, check_system

__all__ = [
    "TimeResponse",
    "forced_response",
    "step_response",
    "zoh_discretize",
]

#: Relative tolerance on the spacing of the time vector.
_UNIFORM_RTOL = 1e-9


class TimeResponse(NamedTuple):
    """Sampled response of ``x' = A x + B u``, ``y = C x + D u``.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times [s].
    states : ndarray, shape (..., N, n)
        States at the sample times [state units].
    outputs : ndarray, shape (..., N, p) or None
        Outputs ``C x + D u`` at the sample times; None when no ``C`` is given.
    """

    t: NDArray[np.float64]
    states: NDArray[np.float64]
    outputs: NDArray[np.float64] | None


def _check_time(t: ArrayLike) -> tuple[NDArray[np.float64], float]:
    """Validate a uniform, strictly increasing time vector; return it and its step [s]."""
    t = np.asarray(t, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"time vector t must be 1-D, got shape {t.shape}")
    if t.size < 2:
        raise ValueError("time vector t needs at least two samples")
    if not np.all(np.isfinite(t)):
        raise ValueError("time vector t contains NaN or infinite values")
    steps = np.diff(t)
    if np.any(steps <= 0.0):
        raise ValueError("time vector t must be strictly increasing")
    dt = (t[-1] - t[0]) / (t.size - 1)
    slack = _UNIFORM_RTOL * dt + 8.0 * np.finfo(float).eps * np.max(np.abs(t))
    if np.max(np.abs(steps - dt)) > slack:
        raise ValueError(
            "time vector t must be uniformly spaced (steps differ from their mean "
            f"{dt:g} s by up to {np.max(np.abs(steps - dt)):.3g} s)"
        )
    return t, float(dt)


def zoh_discretize(
    A: ArrayLike, B: ArrayLike, dt: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Exact zero-order-hold discretisation by the block matrix exponential.

    ``expm([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]]``, so that
    ``x[k+1] = Ad x[k] + Bd u[k]`` is exact for ``u`` constant on each step.
    Valid for singular ``A`` and repeated (defective) poles.

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        State matrix [1/s].
    B : array_like, shape (..., n, m)
        Input matrix [state units / (s input unit)].
    dt : float or array_like, shape (...)
        Sample interval [s], > 0; broadcasts with the batch.

    Returns
    -------
    Ad : ndarray, shape (..., n, n)
        Discrete state matrix ``exp(A dt)`` [-].
    Bd : ndarray, shape (..., n, m)
        Discrete input matrix ``integral_0^dt exp(A s) ds B`` [state units / input unit].
    """
    A, B = check_system(A, B)
    dt = np.asarray(dt, dtype=float)
    if not np.all(np.isfinite(dt)) or np.any(dt <= 0.0):
        raise ValueError("sample interval dt must be finite and positive")
    n, m = B.shape[-2], B.shape[-1]
    batch = np.broadcast_shapes(A.shape[:-2], B.shape[:-2], dt.shape)
    block = np.zeros((*batch, n + m, n + m))
    block[..., :n, :n] = A
    block[..., :n, n:] = B
    block *= dt[..., None, None]
    E = scipy.linalg.expm(block)
    return E[..., :n, :n], E[..., :n, n:]


def forced_response(
    A: ArrayLike,
    B: ArrayLike,
    t: ArrayLike,
    u: ArrayLike,
    x0: ArrayLike | None = None,
    C: ArrayLike | None = None,
    D: ArrayLike | None = None,
) -> TimeResponse:
    """Response to a sampled input history held constant over each interval (ZOH).

    Integrates ``x' = A x + B u`` exactly by ``x[k+1] = Ad x[k] + Bd u[k]``
    (see `zoh_discretize`), vectorised over the batch. ``u[k]`` acts over
    ``[t[k], t[k+1])``; the last sample enters only the output.

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        State matrix [1/s].
    B : array_like, shape (..., n, m)
        Input matrix.
    t : array_like, shape (N,)
        Sample times [s]: finite, strictly increasing, uniformly spaced (N >= 2).
    u : array_like, shape (..., N, m) or (N, m)
        Input history [input units]; leading dimensions broadcast with the batch.
        A 1-D array of shape (N,) is accepted when m == 1.
    x0 : array_like, shape (..., n), optional
        State at ``t[0]`` [state units]; default zero (trim).
    C : array_like, shape (..., p, n), optional
        Output matrix; outputs are computed only if given.
    D : array_like, shape (..., p, m), optional
        Feedthrough matrix (requires ``C``); default zero.

    Returns
    -------
    TimeResponse
        ``t`` (N,) [s], ``states`` (..., N, n), ``outputs`` (..., N, p) or None.

    Raises
    ------
    ValueError
        For non-finite or inconsistently shaped matrices, or a time vector that
        is not 1-D, finite, strictly increasing and uniform (relative 1e-9).
    """
    A, B = check_system(A, B)
    t, dt = _check_time(t)
    n, m = B.shape[-2], B.shape[-1]
    u = np.asarray(u, dtype=float)
    if u.ndim == 1 and m == 1:
        u = u[:, None]
    if u.ndim < 2 or u.shape[-2:] != (t.size, m):
        raise ValueError(f"u must have shape (..., {t.size}, {m}) for this t and B, got {u.shape}")
    if not np.all(np.isfinite(u)):
        raise ValueError("u contains NaN or infinite values")
    x0 = np.zeros(n) if x0 is None else np.asarray(x0, dtype=float)
    if x0.ndim < 1 or x0.shape[-1] != n or not np.all(np.isfinite(x0)):
        raise ValueError(f"x0 must be finite with shape (..., {n}), got shape {x0.shape}")
    if D is not None and C is None:
        raise ValueError("D was given without C; give C as well to compute outputs")

    Ad, Bd = zoh_discretize(A, B, dt)
    batch = np.broadcast_shapes(Ad.shape[:-2], u.shape[:-2], x0.shape[:-1])
    N = t.size
    # Time-major, state-major, batch-last layout: each step is n vector
    # updates over the whole batch (columns of Ad times states), which beats
    # a batched (n x n) matvec call for small n.
    Bu = u @ np.swapaxes(Bd, -1, -2)  # (..., N, n)
    Ad_c = np.ascontiguousarray(np.moveaxis(np.broadcast_to(Ad, (*batch, n, n)), (-2, -1), (0, 1)))
    xt = np.empty((N, n, *batch))
    xt[1:] = np.moveaxis(np.broadcast_to(Bu[..., :-1, :], (*batch, N - 1, n)), (-2, -1), (0, 1))
    xt[0] = np.moveaxis(np.broadcast_to(x0, (*batch, n)), -1, 0)
    for k in range(N - 1):
        step = xt[k + 1]  # holds Bd u[k]; add Ad x[k] column by column
        for j in range(n):
            step += Ad_c[:, j] * xt[k, j]
    x = np.ascontiguousarray(np.moveaxis(xt, (0, 1), (-2, -1)))

    y = None
    if C is not None:
        C = as_matrix("C", C)
        if C.shape[-1] != n:
            raise ValueError(f"C must have {n} columns to match A, got shape {C.shape}")
        y = x @ np.swapaxes(C, -1, -2)
        if D is not None:
            D = as_matrix("D", D, rows=C.shape[-2])
            if D.shape[-1] != m:
                raise ValueError(f"D must have {m} columns to match B, got shape {D.shape}")
            y = y + u @ np.swapaxes(D, -1, -2)
    return TimeResponse(t, x, y)


def step_response(
    A: ArrayLike,
    B: ArrayLike,
    t: ArrayLike,
    input_vector: ArrayLike,
    amplitude: ArrayLike = 1.0,
    x0: ArrayLike | None = None,
    C: ArrayLike | None = None,
    D: ArrayLike | None = None,
) -> TimeResponse:
    """Response to a step of an input combination applied at t = 0.

    ``u(t) = amplitude * input_vector`` for ``t >= 0`` and zero before; e.g.
    a 1-deg collective step on all rotors (Fig. 6) is
    ``input_vector = ones(n_rotors)``, ``amplitude = radians(1)``. The step
    is exact when t = 0 is a sample (normally ``t[0] == 0``); otherwise it
    starts at the first sample after 0.

    Parameters
    ----------
    A, B, t, x0, C, D
        As in `forced_response`.
    input_vector : array_like, shape (..., m)
        Input weights, e.g. a control mixing's per-rotor weights [-].
    amplitude : float or array_like, shape (...)
        Step size [input units, e.g. rad]; broadcasts with the batch.

    Returns
    -------
    TimeResponse
        As in `forced_response`.
    """
    t_arr, _ = _check_time(t)
    vec = np.asarray(input_vector, dtype=float)
    if vec.ndim < 1:
        raise ValueError("input_vector must have shape (..., m)")
    level = np.asarray(amplitude, dtype=float)[..., None] * vec  # (..., m)
    on = (t_arr >= 0.0).astype(float)[:, None]  # (N, 1)
    u = level[..., None, :] * on
    return forced_response(A, B, t_arr, u, x0=x0, C=C, D=D)
