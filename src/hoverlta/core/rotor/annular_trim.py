"""The annular rotor's hover trim, rotor by rotor: Newton on the quadrature model (a loop kernel).

In hover (no shaft inflow, no root cut-out) the trimmed state of an annular
(Eq. 11 model) rotor depends on its blade and its thrust coefficient alone.
:func:`annular_hover_trim` finds the collective giving each rotor's ``C_T`` by
safeguarded Newton iterations on ``C_T(theta0)`` and evaluates the
:data:`.coefficients.QUANTITIES` there, one rotor after the other, in the loop
kernel :func:`_hover_trim_kernel` (:mod:`hoverlta.core.jit`: in Python for one
vehicle's few rotors, compiled for a sweep's many). Each iteration evaluates the
model by :func:`.bemt.annulus_integrals`, the one implementation of the Eq. 11
quadrature (``docs/rotor.md`` sections 1.3-1.5), at ``wbar = 0`` and ``x0 = 0``;
only ``C_T`` and ``dC_T/dtheta0`` while iterating, all six at the root. At one
vehicle the Python loop over a few rotors is faster than numpy's passes over
(rotor, piece, node) arrays would be, and compiled it trims millions of rotors.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..jit import python_seconds, run_kernel
from .bemt import DEFAULT_NODES, LAW_CODES, _unit_rule, annulus_integrals
from .checks import check_positive
from .twist import make_twist

__all__ = ["TRIM_ROWS", "annular_hover_trim"]

TRIM_ROWS = ("theta0", "C_T_theta0", "C_T_wbar", "C_Qi", "C_Q_theta0", "C_Q_wbar", "C_T")
"""Rows of the kernel's output: :data:`.coefficients.QUANTITIES`, then ``C_T`` [-]."""

NEWTON_XTOL = 1e-13
"""A rotor has converged when its Newton step is below this [rad]."""
NEWTON_MAXITER = 12
"""Newton iterations per rotor before it is left to the bracketed root finder [-]."""

FloatArray = NDArray[np.float64]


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
        """``v`` as a writeable C-contiguous ``(n,)`` array: the kernel only reads it, so
        one that is already is passed as it is, others are copied (always the same array
        type: one compiled signature)."""
        v = np.asarray(v, dtype=float)
        if v.shape != (n,):
            return np.array(np.broadcast_to(v, (n,)), order="C")
        return v if v.flags.c_contiguous and v.flags.writeable else v.copy()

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
    s_rule, w_rule = _unit_rule(DEFAULT_NODES)
    lo, hi = (float(v) for v in collective_limits)
    out = np.empty((len(TRIM_ROWS), n))
    done = np.empty(n, dtype=np.bool_)
    run_kernel(_hover_trim_kernel, n, c, sigma_a, LAW_CODES[law.law], tw, table_x, table,
               per_rotor(guess), s_rule, w_rule, lo, hi, NEWTON_XTOL, NEWTON_MAXITER, work,
               out, done)  # fmt: skip
    return out, done


@python_seconds(130e-6)  # measured per rotor in Python at C_T 0.004-0.012 (a 4-station table: 4x)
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
        :data:`.bemt.LAW_CODES`: 0 linear, 1 hyperbolic, 2 tabulated.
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
        Scratch for the span's breakpoints (:func:`.bemt.annulus_integrals`): 3
        (2 m + 1 tabulated).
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
        tw = float(twist[i])
        th = min(max(float(guess[i]), lo), hi)
        a_lo, b_hi = lo, hi
        conv = False
        # Newton iterations (it < maxiter), then one full evaluation at the root (it == maxiter)
        it = 0
        while it <= maxiter:
            full = it == maxiter
            i_g, i_gt, c_t_w, c_qi, c_q_th, c_q_w = annulus_integrals(
                law, th, tw, table_x, table, i, 0.0, 0.0, sa, s_rule, w_rule, work, full
            )
            if full:
                out[1, i] = i_gt
                out[2, i] = c_t_w
                out[3, i] = c_qi
                out[4, i] = c_q_th
                out[5, i] = c_q_w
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
