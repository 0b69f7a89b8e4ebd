"""Steady states of linear hover models ``x' = A x + B u`` with singular A.

After a step from trim, which states settle and to what value, which ramp
(driven integrators: u_DC, v_DC) and how fast, and the slowest time constant
of the non-integrator poles; batched over leading dimensions (``A`` is
``(..., n, n)``). The generalised-null-space split is derived in
``docs/responses.md``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.system_checks import check_system

__all__ = ["SteadyState", "steady_state"]

#: Drift coefficients below this many times ``rtol`` (relative) count as zero.
_DRIFT_FACTOR = 100.0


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
    A, B = check_system(A, B)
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
