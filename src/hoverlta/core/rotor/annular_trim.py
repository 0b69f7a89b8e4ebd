"""The annular rotor's hover trim, rotor by rotor: Newton on the quadrature model (a loop kernel).

In hover (no shaft inflow, no root cut-out) the trimmed state of an annular
(Eq. 11 model) rotor depends on its blade and its thrust coefficient alone.
:func:`annular_hover_trim` finds the collective giving each rotor's ``C_T`` by
safeguarded Newton iterations on ``C_T(theta0)`` and evaluates the
:data:`.coefficients.QUANTITIES` there, one rotor after the other, in the loop
kernel :func:`_hover_trim_kernel` (:mod:`hoverlta.core.jit`: in Python for one
vehicle's few rotors, compiled for a sweep's many). Per rotor and iteration the
kernel evaluates the quadrature of :mod:`.bemt` (``docs/rotor.md`` sections
1.3-1.5): the span split where the local loading changes sign (and at a twist
table's stations), 32 Gauss-Legendre nodes per piece after the map
``x = 3 s^2 - 2 s^3``, and per node the closed-form inflow of the blade-element /
annular-momentum balance (``docs/rotor.md`` section 1.3, hover: ``lambda_c = 0``)

    lambda = 2 k phi / (k + D),   D = sqrt(k^2 + 4 k |phi|),   k = sigma a / 8,

with ``g = dC_T/dx = 4 x |lambda| lambda`` and the derivative integrands of
section 1.4. It is :class:`.bemt.AnnularBlade` at ``wbar = 0``, ``x0 = 0`` (the
tests check the two against each other), written as scalar loops: at one
vehicle the Python loop over a few rotors is faster than numpy's passes over
the (rotor, piece, node) arrays, and compiled it trims millions of rotors.
"""

from __future__ import annotations

from functools import lru_cache
from math import isfinite, sqrt

import numpy as np
from numpy.typing import NDArray

from ..jit import run_kernel
from .bemt import DEFAULT_NODES, _unit_rule
from .checks import check_positive
from .twist import make_twist

__all__ = ["TRIM_ROWS", "annular_hover_trim"]

TRIM_ROWS = ("theta0", "C_T_theta0", "C_T_wbar", "C_Qi", "C_Q_theta0", "C_Q_wbar", "C_T")
"""Rows of the kernel's output: :data:`.coefficients.QUANTITIES`, then ``C_T`` [-]."""

_LAWS = {"linear": 0, "hyperbolic": 1, "tabulated": 2}
NEWTON_XTOL = 1e-13
"""A rotor has converged when its Newton step is below this [rad]."""
NEWTON_MAXITER = 12
"""Newton iterations per rotor before it is left to the bracketed root finder [-]."""

FloatArray = NDArray[np.float64]


@lru_cache(maxsize=8)
def _rule_tuples(nodes: int) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """The quadrature rule of :func:`.bemt._unit_rule` as tuples of Python floats."""
    s, w = _unit_rule(nodes)
    return tuple(float(v) for v in s), tuple(float(v) for v in w)


def annular_hover_trim(
    C_T: FloatArray,
    *,
    solidity: FloatArray | float,
    lift_slope: FloatArray | float,
    twist_law: str,
    twist: FloatArray | float | None = 0.0,
    twist_table_x: FloatArray | None = None,
    twist_table: FloatArray | None = None,
    guess: FloatArray,
    collective_limits: tuple[float, float],
) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Hover trim of annular-model rotors at their thrust coefficients (Newton per rotor).

    From ``guess`` (clipped to the limits) each rotor iterates
    ``theta0 <- theta0 - (C_T(theta0) - C_T*) / C_T_theta0`` inside a bracket
    that every iterate narrows (``C_T`` increases with ``theta0``, ``docs/rotor.md``
    section 5); a step leaving the bracket, or a vanishing slope, is replaced by
    bisection. A rotor has converged when its step is below :data:`NEWTON_XTOL`:
    its collective is the last iterate minus that step (quadratic convergence:
    exact to rounding), and the coefficients are evaluated there. A rotor equal
    to the one before it (same target and blade) is copied.

    Parameters
    ----------
    C_T : numpy.ndarray, shape (n,)
        Target thrust coefficients ``T / (rho A (Omega R)^2)`` [-].
    solidity, lift_slope : numpy.ndarray or float
        ``sigma`` [-] and ``a`` [1/rad], scalars or shape (n,).
    twist_law : {"linear", "hyperbolic", "tabulated"}
    twist : numpy.ndarray or float or None
        ``theta_tw`` or ``theta_h`` [rad], scalar or (n,) (0 or None: tabulated).
    twist_table_x, twist_table : numpy.ndarray, optional
        Tabulated twist: stations ``(m,)`` [-], twist ``(m,)`` or ``(n, m)`` [rad].
    guess : numpy.ndarray, shape (n,)
        Starting collectives [rad] (the uniform-inflow closed form).
    collective_limits : tuple of float
        The bracket [rad].

    Returns
    -------
    values : numpy.ndarray, shape (7, n)
        :data:`TRIM_ROWS`: ``theta0`` [rad], ``C_T_theta0``, ``C_Q_theta0``
        [1/rad], ``C_T_wbar``, ``C_Qi``, ``C_Q_wbar``, ``C_T`` [-] (the induced
        torque: no profile drag); only ``theta0`` is set (the last iterate)
        where not converged.
    converged : numpy.ndarray of bool, shape (n,)
        False for targets outside the reachable range and for the square-root
        branch of an untwisted blade at zero thrust: trim those by the bracketed
        root finder (:func:`.trim.collective_for_thrust_coefficient`).
    """
    c = np.ascontiguousarray(C_T, dtype=float).reshape(-1)
    n = c.size
    law = make_twist(twist_law, twist, twist_table_x, twist_table)
    sigma = check_positive("solidity", solidity)
    a = check_positive("lift_slope", lift_slope)

    def per_rotor(v: object) -> FloatArray:
        return np.ascontiguousarray(np.broadcast_to(np.asarray(v, dtype=float), (n,)))

    sigma_a = per_rotor(sigma * a)
    if law.law == "tabulated":
        table_x = np.ascontiguousarray(law.table_x)
        table = np.ascontiguousarray(np.broadcast_to(law.table, (n, table_x.size)))
        tw = np.zeros(n)
        work = np.empty(2 * table_x.size + 1)
    else:
        table_x, table = np.zeros(2), np.zeros((1, 2))
        tw = per_rotor(law.twist)
        work = np.empty(3)
    s_rule, w_rule = _rule_tuples(DEFAULT_NODES)
    lo, hi = (float(v) for v in collective_limits)
    out = np.empty((len(TRIM_ROWS), n))
    done = np.empty(n, dtype=np.bool_)
    run_kernel(_hover_trim_kernel, n, c, sigma_a, _LAWS[law.law], tw, table_x, table,
               per_rotor(guess), s_rule, w_rule, lo, hi, NEWTON_XTOL, NEWTON_MAXITER, work,
               out, done)  # fmt: skip
    return out, done


def _hover_trim_kernel(
    c: FloatArray,
    sigma_a: FloatArray,
    law: int,
    twist: FloatArray,
    table_x: FloatArray,
    table: FloatArray,
    guess: FloatArray,
    s_rule: tuple[float, ...],
    w_rule: tuple[float, ...],
    lo: float,
    hi: float,
    xtol: float,
    maxiter: int,
    work: FloatArray,
    out: FloatArray,
    done: NDArray[np.bool_],
) -> None:
    """Loop kernel of :func:`annular_hover_trim` (arguments as there, arrays contiguous).

    Parameters
    ----------
    c, sigma_a, twist, guess : numpy.ndarray, shape (n,)
        ``C_T`` [-], ``sigma a`` [1/rad], twist [rad], start [rad].
    law : int
        0 linear, 1 hyperbolic, 2 tabulated.
    table_x, table : numpy.ndarray, shapes (m,) and (n, m)
        A tabulated twist's stations [-] and values [rad] (unused otherwise).
    s_rule, w_rule : tuple of float
        Nodes and weights on [0, 1] (:func:`.bemt._unit_rule`), as Python floats:
        in Python mode arithmetic on them is faster than on numpy scalars (the
        per-rotor inputs are converted with ``float`` once per rotor for the same
        reason).
    lo, hi, xtol : float
        Collective limits and the Newton convergence step [rad].
    maxiter : int
        Newton iterations [-].
    work : numpy.ndarray
        Scratch for the span's breakpoints, 3 (2 m + 1 tabulated).
    out : numpy.ndarray, shape (7, n)
        Output, :data:`TRIM_ROWS`.
    done : numpy.ndarray of bool, shape (n,)
        Output: converged.
    """
    m = table_x.shape[0]
    for i in range(c.shape[0]):
        if (
            i > 0
            and c[i] == c[i - 1]
            and sigma_a[i] == sigma_a[i - 1]
            and twist[i] == twist[i - 1]
            and guess[i] == guess[i - 1]
        ):
            same = True
            if law == 2:
                for j in range(m):
                    if table[i, j] != table[i - 1, j]:
                        same = False
            if same:
                for r in range(out.shape[0]):
                    out[r, i] = out[r, i - 1]
                done[i] = done[i - 1]
                continue
        target = float(c[i])
        sa = float(sigma_a[i])
        k = sa / 8.0
        k2, k4, kk = 2.0 * k, 4.0 * k, k * k
        half_sa = 0.5 * sa
        tw = float(twist[i])
        th = min(max(float(guess[i]), lo), hi)
        a_lo, b_hi = lo, hi
        conv = False
        # Newton iterations (it < maxiter), then one full evaluation at the root (it == maxiter)
        it = 0
        while it <= maxiter:
            full = it == maxiter
            # ---- the span's breakpoints: where phi changes sign, and the table's stations
            if law == 2:
                n_edges = 0
                work[n_edges] = 0.0
                n_edges += 1
                for j in range(m - 1):
                    d = table[i, j + 1] - table[i, j]
                    p = 1.0
                    if d != 0.0:
                        frac = -(th + table[i, j]) / d
                        if frac >= 0.0 and frac <= 1.0:
                            p = table_x[j] + frac * (table_x[j + 1] - table_x[j])
                    work[n_edges] = p
                    n_edges += 1
                for j in range(m):
                    work[n_edges] = table_x[j]
                    n_edges += 1
                work[n_edges] = 1.0
                n_edges += 1
                for j in range(1, n_edges):  # clip to [0, 1], insertion sort
                    v = min(max(work[j], 0.0), 1.0) if isfinite(work[j]) else 1.0
                    q = j
                    while q > 0 and work[q - 1] > v:
                        work[q] = work[q - 1]
                        q -= 1
                    work[q] = v
            else:
                p = 1.0
                if law == 0 and tw != 0.0:
                    p = -th / tw
                elif law == 1 and th != 0.0:
                    p = -tw / th
                if not isfinite(p):
                    p = 1.0
                work[0] = 0.0
                work[1] = min(max(p, 0.0), 1.0)
                work[2] = 1.0
                n_edges = 3
            # ---- quadrature over the pieces
            i_g = 0.0
            i_gt = 0.0
            i_lg = 0.0
            i_glc = 0.0
            i_qt = 0.0
            i_qlc = 0.0
            for e in range(n_edges - 1):
                start = work[e]
                length = work[e + 1] - start
                if length == 0.0:
                    continue
                x_q = dx_q = t_q = dt_q = 0.0
                if law == 2:  # the piece lies in one segment of the table (split at stations)
                    q = 0
                    while q < m - 2 and table_x[q + 1] <= start + 0.5 * length:
                        q += 1
                    x_q, dx_q = table_x[q], table_x[q + 1] - table_x[q]
                    t_q, dt_q = table[i, q], table[i, q + 1] - table[i, q]
                for s_j, w_j in zip(s_rule, w_rule):  # noqa: B905 (numba: no strict=)
                    x = start + length * s_j
                    wx = length * w_j
                    if law == 1:
                        phi = th * x + tw
                    elif law == 0:
                        phi = x * (th + tw * x)
                    else:  # linear interpolation, constant outside the table (numpy.interp)
                        f = (x - x_q) / dx_q
                        if f < 0.0:
                            f = 0.0
                        elif f > 1.0:
                            f = 1.0
                        phi = x * (th + (t_q + f * dt_q))
                    # lambda has the sign of phi (docs/rotor.md 1.3): |phi|, |lambda| by it
                    if phi >= 0.0:
                        D = sqrt(kk + k4 * phi)
                        lam = k2 * phi / (k + D)
                        alam = lam
                    else:
                        D = sqrt(kk + k4 * -phi)
                        lam = k2 * phi / (k + D)
                        alam = -lam
                    lam_phi = k / D
                    g = 4.0 * x * alam * lam
                    g_theta = half_sa * x * x * (1.0 - lam_phi)
                    i_g += wx * g
                    i_gt += wx * g_theta
                    if full:
                        lam_lc = alam / D
                        g_lc = -half_sa * x * lam_lc
                        i_lg += wx * (lam * g)
                        i_glc += wx * g_lc
                        i_qt += wx * (lam_phi * x * g + lam * g_theta)
                        i_qlc += wx * (lam_lc * g + lam * g_lc)
            if full:
                out[1, i] = i_gt
                out[2, i] = -i_glc
                out[3, i] = i_lg
                out[4, i] = i_qt
                out[5, i] = -i_qlc
                out[6, i] = i_g
                break
            # ---- one safeguarded Newton step
            f = i_g - target
            if f < 0.0:
                a_lo = th
            if f > 0.0:
                b_hi = th
            slope = i_gt > 0.0
            step = f / i_gt if slope else 0.0
            new = th - step
            conv = f == 0.0 or (slope and abs(step) <= xtol)
            if f != 0.0:
                if conv or (slope and new > a_lo and new < b_hi):
                    th = new
                else:
                    th = 0.5 * (a_lo + b_hi)
            it += 1
            if conv:
                it = maxiter  # evaluate the coefficients at the root
            elif it == maxiter:
                break
        out[0, i] = th
        done[i] = conv
