"""Time responses and steady states of linear hover models (Figs. 6-9).

The linear hover models (Eqs. 8-9) are ``x' = A x + B u`` with states such as
``[u_DC, w_DC, q, theta]`` and per-rotor controls. This module integrates them
exactly for inputs held constant over each sample interval (zero-order hold)
and finds their steady states. Everything is batched over leading dimensions:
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

__all__ = [
    "SteadyState",
    "TimeResponse",
    "forced_response",
    "steady_state",
    "step_response",
    "zoh_discretize",
]

#: Relative tolerance on the spacing of the time vector.
_UNIFORM_RTOL = 1e-9
#: Drift coefficients below this many times ``rtol`` (relative) count as zero.
_DRIFT_FACTOR = 100.0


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


def _as_matrix(name: str, value: ArrayLike, rows: int | None = None) -> NDArray[np.float64]:
    """Return ``value`` as a finite real float array of shape (..., r, c)."""
    arr = np.asarray(value)
    if np.iscomplexobj(arr):
        raise ValueError(f"{name} must be real, got a complex array")
    arr = arr.astype(float)
    if arr.ndim < 2:
        raise ValueError(f"{name} must have shape (..., rows, columns), got shape {arr.shape}")
    if rows is not None and arr.shape[-2] != rows:
        raise ValueError(f"{name} must have {rows} rows to match A, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or infinite entries")
    return arr


def _check_system(A: ArrayLike, B: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Validate ``A`` (..., n, n) and ``B`` (..., n, m); return float arrays."""
    A = _as_matrix("A", A)
    if A.shape[-1] != A.shape[-2]:
        raise ValueError(f"A must be square (..., n, n), got shape {A.shape}")
    B = _as_matrix("B", B, rows=A.shape[-1])
    np.broadcast_shapes(A.shape[:-2], B.shape[:-2])
    return A, B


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
    A, B = _check_system(A, B)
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
    A, B = _check_system(A, B)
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
        C = _as_matrix("C", C)
        if C.shape[-1] != n:
            raise ValueError(f"C must have {n} columns to match A, got shape {C.shape}")
        y = x @ np.swapaxes(C, -1, -2)
        if D is not None:
            D = _as_matrix("D", D, rows=C.shape[-2])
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


class SteadyState(NamedTuple):
    """Long-time behaviour of ``x' = A x + B u`` after a step from trim (x = 0).

    Attributes
    ----------
    x : ndarray, shape (..., n)
        Final value of each state that reaches one [state units]; NaN otherwise.
    reaches_steady_state : ndarray of bool, shape (..., n)
        True where the state converges to ``x`` from trim.
    rate : ndarray, shape (..., n)
        Coefficient of ``t`` in the state's secular drift [state units/s]: the
        ramp rate of a pure integrator driven by a nonzero input (e.g. the
        steady acceleration of u_DC under cyclic). Zero for settling states.
    growth_order : ndarray of int, shape (..., n)
        0 for settling states, 1 for a ramp, 2 for a parabola (double
        integrator), ...; -1 where the system is not stable apart from its
        integrators and nothing is claimed.
    unique : ndarray of bool, shape (..., n)
        True where ``A x + B u = 0`` alone fixes the final value (no null
        vector of ``A`` moves this state); False for integrator states whose
        final value depends on the transient or the initial state.
    rank : ndarray of int, shape (...)
        Numerical rank of ``A``.
    stable : ndarray of bool, shape (...)
        True when every pole other than the integrator poles at the origin has
        a negative real part (False also if the integrator subspace could not
        be separated numerically); otherwise nothing is claimed.
    time_constant : ndarray, shape (...)
        Slowest time constant among those poles, 1/min|Re(lambda)| [s]
        (inf if not stable, 0 if every pole is an integrator): the time scale
        on which ``x`` is approached.
    """

    x: NDArray[np.float64]
    reaches_steady_state: NDArray[np.bool_]
    rate: NDArray[np.float64]
    growth_order: NDArray[np.int_]
    unique: NDArray[np.bool_]
    rank: NDArray[np.int_]
    stable: NDArray[np.bool_]
    time_constant: NDArray[np.float64]


def _null_projector(M: NDArray[np.float64], tol: NDArray[np.float64]) -> NDArray[np.float64]:
    """Orthogonal projector onto the numerical null space of M (..., n, n)."""
    _, s, vh = np.linalg.svd(M)
    mask = (s <= tol[..., None]).astype(float)
    return np.einsum("...ki,...k,...kj->...ij", vh, mask, vh)


def _generalised_null_projector(
    A: NDArray[np.float64], tol: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Orthogonal projector onto null(A^n), built chain by chain without powers of A.

    ``N_j = {x : A x in N_(j-1)} = null((I - P_(j-1)) A)``; every step is an
    SVD of A times an orthogonal projector, so small nonzero eigenvalues are
    not squared away as they would be in ``A^n``.
    """
    n = A.shape[-1]
    eye = np.eye(n)
    P = np.zeros_like(A)
    for _ in range(n):
        P = _null_projector((eye - P) @ A, tol)
    return P


def steady_state(A: ArrayLike, B: ArrayLike, u: ArrayLike, rtol: float = 1e-10) -> SteadyState:
    """Steady state of ``x' = A x + B u`` for a constant input, with A possibly singular.

    Hover models have integrator poles at the origin (u_DC, v_DC; r when yaw
    damping is neglected), so ``A x + B u = 0`` may have no solution (a driven
    integrator ramps) or many (an undriven one keeps whatever the transient
    left). Let ``b = B u``. The state space splits into the generalised null
    space ``N0`` of ``A`` (the integrator chains) and the range ``R0`` of
    ``A^n`` (all other poles); ``b = b_N + b_R`` accordingly. From trim the
    response is ``x(t) = x_R(t) + sum_j A^j b_N t^(j+1)/(j+1)!``, where
    ``x_R -> x_R* = -(I - E) A^+ b_R`` (least squares with a rank check,
    projected back into ``R0``; E is the projector onto N0 along R0). State i
    settles iff every ``e_i . A^j b_N`` vanishes and the non-integrator poles
    are stable. See ``docs/responses.md``.

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        State matrix [1/s].
    B : array_like, shape (..., n, m)
        Input matrix.
    u : array_like, shape (..., m)
        Constant input [input units], applied from trim.
    rtol : float, optional
        Relative tolerance [-]: singular values below ``rtol * max singular
        value`` count as zero, and drift coefficients ``e_i . A^j b_N`` below
        ``100 rtol |b| |A|^j`` count as no drift. Raise it to treat near
        integrators (very slow poles) as integrators.

    Returns
    -------
    SteadyState
        Final values, per-state flags, drift rates, rank, stability and the
        slowest time constant.
    """
    A, B = _check_system(A, B)
    u = np.asarray(u, dtype=float)
    if u.ndim < 1 or u.shape[-1] != B.shape[-1] or not np.all(np.isfinite(u)):
        raise ValueError(f"u must be finite with shape (..., {B.shape[-1]}), got {u.shape}")
    if not (np.isfinite(rtol) and 0.0 < rtol < 1.0):
        raise ValueError("rtol must lie in (0, 1)")
    b = np.einsum("...ij,...j->...i", B, u)
    n = A.shape[-1]
    A = np.broadcast_to(A, (*np.broadcast_shapes(A.shape[:-2], b.shape[:-1]), n, n))
    b = np.broadcast_to(b, (*A.shape[:-2], n))
    eye = np.eye(n)

    s = np.linalg.svd(A, compute_uv=False)
    scale = s[..., 0]
    tol = rtol * np.where(scale > 0.0, scale, 1.0)
    rank = np.sum(s > tol[..., None], axis=-1)
    Pn = _generalised_null_projector(A, tol)  # orthogonal, onto N0
    Pr = eye - _generalised_null_projector(np.swapaxes(A, -1, -2), tol)  # onto R0
    # Oblique projector onto N0 along R0: E = Pn [(I - Pr) Pn]^+ (I - Pr).
    E = Pn @ np.linalg.pinv((eye - Pr) @ Pn, rcond=1e-8) @ (eye - Pr)
    b_N = np.einsum("...ij,...j->...i", E, b)
    b_R = b - b_N
    x_mn = -np.einsum("...ij,...j->...i", np.linalg.pinv(A, rcond=rtol), b_R)
    x_star = np.einsum("...ij,...j->...i", eye - E, x_mn)

    # Secular terms: coefficients A^j b_N of t^(j+1)/(j+1)!, nilpotent on N0.
    AE = A @ E
    b_scale = np.linalg.norm(b, axis=-1)
    order = np.zeros(b.shape, dtype=int)
    coeff = b_N
    for j in range(n):
        drift_tol = _DRIFT_FACTOR * rtol * b_scale * scale**j + np.finfo(float).tiny
        order = np.where(np.abs(coeff) > drift_tol[..., None], j + 1, order)
        coeff = np.einsum("...ij,...j->...i", AE, coeff)
    rate = np.where(order >= 1, b_N, 0.0)

    # Stability of the non-integrator poles: spectrum of A (I - E) without the
    # dim(N0) eigenvalues nearest the origin (on N0 that matrix is exactly 0,
    # so those zeros are not split like the eigenvalues of a Jordan block).
    n_null = np.trace(Pn, axis1=-2, axis2=-1)
    split_ok = np.abs(n_null + np.trace(Pr, axis1=-2, axis2=-1) - n) < 0.5
    lam = np.linalg.eigvals(A @ (eye - E))
    lam = np.take_along_axis(lam, np.argsort(np.abs(lam), axis=-1), axis=-1)
    keep = np.arange(n) >= np.rint(n_null)[..., None]
    re = np.where(keep, lam.real, -np.inf)
    stable = np.all(re < -tol[..., None], axis=-1) & split_ok
    slowest = np.max(re, axis=-1)
    with np.errstate(divide="ignore"):
        time_constant = np.where(stable, -1.0 / np.where(stable, slowest, -1.0), np.inf)

    null_A = _null_projector(A, tol)
    unique = np.diagonal(null_A, axis1=-2, axis2=-1) <= rtol
    reaches = (order == 0) & stable[..., None]
    order = np.where(stable[..., None], order, -1)
    return SteadyState(
        x=np.where(reaches, x_star, np.nan),
        reaches_steady_state=reaches,
        rate=np.where(stable[..., None], rate, np.nan),
        growth_order=order,
        unique=unique,
        rank=rank,
        stable=stable,
        time_constant=time_constant,
    )
