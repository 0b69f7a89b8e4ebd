"""Station keeping: design models with position, heading and wind, LQR with integral action.

The numerics behind ``hoverlta control`` (derivations in ``docs/control.md``), for one
vehicle at a time (the Riccati solve is per system), SI units and radians.

Design model
    The 8-state hover model about the dynamic centers (:data:`STATES`, paper or coupled)
    with the CG position and the heading added, 12 states :data:`DESIGN_STATES`
    (:func:`station_keeping_model`). At a level hover with the nose north the body axes
    are the local NED axes, so small displacements obey ``x' = u``, ``y' = v``,
    ``h' = -w`` of the CG, whose velocity is ``v_CG = v_DC - T omega`` (``T`` the DC
    transform), and ``psi' = r``.

Disturbances (:data:`DISTURBANCES`)
    The wind ``V_w`` (air velocity, NED = body at trim) enters through the velocity of
    the hull and rotors relative to the air: every aerodynamic force of the model depends
    on ``nu - [V_w; 0]``, so its columns are the negated velocity columns of ``A``. An
    accelerating air mass adds the added-mass reaction and the Froude-Krylov (pressure
    gradient) force, ``M_A [a_w; 0] + rho Vol [a_w; r_B x a_w]`` about the CG. The hull's
    quadratic drag has no linear term about hover; it enters the steady gust balance as a
    force at the centre of buoyancy (:func:`hull_force_columns` ``[N]`` inputs).

Design (:func:`lqr`, :func:`integral_augment`, :func:`stabilizability`)
    Integral action on the CG position and heading: the augmented state is
    ``z = [x; int(C x) dt]`` and ``u = -K z`` minimises ``int z^T Q z + u^T R u dt``
    (continuous algebraic Riccati equation, :func:`scipy.linalg.solve_continuous_are`).

    :func:`driven_closure` gives the states a left-out set drives (a design without the
    states no input moves, e.g. horizontal position at zero rotor thrust).

Assessment
    :func:`loop_margins` (each input's loop broken with the others closed, frequency
    response on a grid refined at the crossings), :func:`steady_state` (a constant
    disturbance), :func:`first_limit` (the smallest gust at which a steady quantity,
    ``a V + b V |V|``, reaches its limit) and :func:`largest_feasible` (bisection for
    the largest bandwidth keeping a gust within the limits).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.optimize
from numpy.typing import NDArray

from hoverlta.core.linear_model import LAT_IDX, LON_IDX, STATES
from hoverlta.core.mass_matrix import cross_matrix
from hoverlta.core.restoring import moments_about_dc

__all__ = [
    "DESIGN_STATES",
    "DISTURBANCES",
    "INTEGRATED",
    "LATERAL_DESIGN",
    "LONGITUDINAL_DESIGN",
    "ControlDesignError",
    "LoopMargins",
    "StationKeepingModel",
    "closed_loop",
    "driven_closure",
    "first_limit",
    "hull_force_columns",
    "integral_augment",
    "largest_feasible",
    "loop_margins",
    "lqr",
    "simulate",
    "stabilizability",
    "station_keeping_model",
    "steady_state",
    "wind_acceleration_columns",
]

POSITION_STATES = ("x", "y", "h", "psi")
DESIGN_STATES = STATES + POSITION_STATES
"""States of the design model: the 8 hover states, CG north and east displacement and
height [m], heading [rad]."""
INTEGRATED = POSITION_STATES
"""States with integral action (their integrals are appended as ``int_x`` etc.)."""
LONGITUDINAL_DESIGN = ("u_DC", "w_DC", "q", "theta", "x", "h")
LATERAL_DESIGN = ("v_DC", "p", "r", "phi", "y", "psi")
DISTURBANCES = (
    "wind_x", "wind_y", "wind_z",
    "wind_x_dot", "wind_y_dot", "wind_z_dot",
    "hull_force_x", "hull_force_y", "hull_force_z",
)  # fmt: skip
"""Disturbance inputs: air velocity [m/s], air acceleration [m/s^2] (NED, body axes at
trim) and a force on the hull at the centre of buoyancy [N]."""
_LON_DIST = (0, 2, 3, 5, 6, 8)


class ControlDesignError(ValueError):
    """The design problem has no solution (e.g. a state no input can reach)."""


@dataclass(frozen=True)
class StationKeepingModel:
    """The linear station-keeping model of one vehicle.

    Attributes
    ----------
    A : numpy.ndarray, shape (12, 12)
        States :data:`DESIGN_STATES` [SI, rad].
    B : numpy.ndarray, shape (12, m)
        Control inputs [rad per unit input].
    E : numpy.ndarray, shape (12, 9)
        Disturbance inputs :data:`DISTURBANCES`.
    """

    A: NDArray[np.float64]
    B: NDArray[np.float64]
    E: NDArray[np.float64]


def _generalized_to_states(force_cg: NDArray, transform: NDArray, mass_dc: NDArray) -> NDArray:
    """Accelerations ``M_DC^-1 P^-T f`` (6, k) of generalized forces about the CG (6, k)."""
    return np.linalg.solve(mass_dc, moments_about_dc(force_cg, transform))


def hull_force_columns(transform: NDArray, mass_dc: NDArray, r_B: NDArray) -> NDArray[np.float64]:
    """Accelerations (6, 3) per unit force [N] along x, y, z applied at the CB.

    Parameters
    ----------
    transform : numpy.ndarray, shape (3, 3)
        DC transform ``T`` [m].
    mass_dc : numpy.ndarray, shape (6, 6)
        Mass matrix in DC coordinates (the model's: full, or the paper's diagonal)
        [kg, kg m, kg m^2].
    r_B : numpy.ndarray, shape (3,)
        Centre of buoyancy from the CG [m].
    """
    f = np.vstack([np.eye(3), cross_matrix(r_B)])  # [e; r_B x e]
    return _generalized_to_states(f, transform, mass_dc)


def wind_acceleration_columns(
    transform: NDArray,
    mass_dc: NDArray,
    added_mass_cg: NDArray,
    displaced_mass: float,
    r_B: NDArray,
) -> NDArray[np.float64]:
    """Accelerations (6, 3) per unit air acceleration [m/s^2] along x, y, z.

    The air accelerating at ``a_w`` pushes the body with the added-mass reaction
    ``M_A [a_w; 0]`` (the added mass sees ``nu' - [a_w; 0]``) and the Froude-Krylov
    force of the pressure gradient that accelerates the displaced air,
    ``rho Vol a_w`` at the CB.

    Parameters
    ----------
    transform, mass_dc, r_B
        As :func:`hull_force_columns`.
    added_mass_cg : numpy.ndarray, shape (6, 6)
        The added-mass part of the mass matrix about the CG [kg, kg m, kg m^2].
    displaced_mass : float
        ``rho Vol = F_B / g`` [kg].
    """
    f = added_mass_cg[:, :3] + displaced_mass * np.vstack([np.eye(3), cross_matrix(r_B)])
    return _generalized_to_states(f, transform, mass_dc)


def station_keeping_model(
    A8: NDArray,
    B8: NDArray,
    transform: NDArray,
    wind_acceleration: NDArray,
    hull_force: NDArray,
    decoupled: bool = False,
) -> StationKeepingModel:
    """The 12-state design model with wind and hull-force inputs.

    Parameters
    ----------
    A8, B8 : numpy.ndarray, shapes (8, 8), (8, m)
        The hover model about the DCs, states :data:`STATES`.
    transform : numpy.ndarray, shape (3, 3)
        DC transform ``T`` [m] (``v_CG = v_DC - T omega``).
    wind_acceleration, hull_force : numpy.ndarray, shape (6, 3)
        :func:`wind_acceleration_columns`, :func:`hull_force_columns`.
    decoupled : bool
        The paper's model: longitudinal disturbances (x, z) act on the longitudinal
        states only, lateral ones (y) on the lateral states.

    Returns
    -------
    StationKeepingModel
    """
    m = B8.shape[1]
    a = np.zeros((12, 12))
    a[:8, :8] = A8
    kin = np.zeros((3, 6))
    kin[:, :3] = np.eye(3)
    kin[:, 3:] = -transform
    a[8, :6] = kin[0]
    a[9, :6] = kin[1]
    a[10, :6] = -kin[2]
    a[11, 5] = 1.0
    b = np.zeros((12, m))
    b[:8] = B8
    e = np.zeros((12, 9))
    e[:8, 0:3] = -A8[:, 0:3]  # relative velocity: every aerodynamic term sees nu - V_w
    e[:6, 3:6] = wind_acceleration
    e[:6, 6:9] = hull_force
    if decoupled:
        lon = np.zeros(12, dtype=bool)
        lon[LON_IDX + [8, 10]] = True
        lat = np.zeros(12, dtype=bool)
        lat[LAT_IDX + [9, 11]] = True
        dist_lon = np.zeros(9, dtype=bool)
        dist_lon[list(_LON_DIST)] = True
        e[np.ix_(lat, dist_lon)] = 0.0
        e[np.ix_(lon, ~dist_lon)] = 0.0
    return StationKeepingModel(A=a, B=b, E=e)


def integral_augment(A: NDArray, B: NDArray, C: NDArray) -> tuple[NDArray, NDArray]:
    """``z = [x; int(C x) dt]``: ``z' = [[A, 0], [C, 0]] z + [B; 0] u``.

    Parameters
    ----------
    A, B : numpy.ndarray, shapes (n, n), (n, m)
    C : numpy.ndarray, shape (k, n)
        The integrated outputs.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Shapes (n + k, n + k), (n + k, m).
    """
    n, k = A.shape[0], C.shape[0]
    aa = np.zeros((n + k, n + k))
    aa[:n, :n] = A
    aa[n:, :n] = C
    ba = np.zeros((n + k, B.shape[1]))
    ba[:n] = B
    return aa, ba


def stabilizability(A: NDArray, B: NDArray, rtol: float = 1e-9) -> list[tuple[complex, NDArray]]:
    """Modes no input can move (PBH test at the eigenvalues with Re >= 0).

    A mode at ``lam`` is unstabilisable when ``[A - lam I, B]`` loses rank: a left
    vector ``w`` with ``w^H (A - lam I) = 0`` and ``w^H B = 0``. The input columns are
    scaled to the size of ``A`` first, so that a weak but real control counts.

    Returns
    -------
    list of (complex, numpy.ndarray)
        Each unstabilisable eigenvalue and ``|w|`` (n,) of each lost direction, whose
        large entries name the states concerned; empty if stabilisable.
    """
    n = A.shape[0]
    scale = max(float(np.linalg.norm(A, 2)), 1e-300)
    norms = np.linalg.norm(B, axis=0)
    bs = B * np.where(norms > 0.0, scale / np.where(norms > 0.0, norms, 1.0), 0.0)
    bad: list[tuple[complex, NDArray]] = []
    seen: list[complex] = []
    for ev in np.linalg.eigvals(A):
        if ev.real < -rtol * scale or any(abs(ev - s) <= 1e-6 * scale for s in seen):
            continue
        seen.append(complex(ev))
        u, sv, _ = np.linalg.svd(np.hstack([A - ev * np.eye(n), bs]), full_matrices=False)
        for i in np.flatnonzero(sv <= rtol * max(sv[0], scale)):
            bad.append((complex(ev), np.abs(u[:, i])))
    return bad


def driven_closure(A: NDArray, start: list[int]) -> list[int]:
    """The states ``start`` and every state they drive, directly or through others.

    State ``i`` is driven by ``j`` when ``A[i, j] != 0``. Leaving the closure out of a
    design (zero gains on it) leaves the rest of the model free of it: ``A[kept,
    closure] = 0``, so the closed loop is block triangular and its poles are those of the
    kept part and of ``A[closure, closure]``.

    Parameters
    ----------
    A : numpy.ndarray, shape (n, n)
    start : list of int
        Indices of the first states.

    Returns
    -------
    list of int
        The closure's indices, sorted.
    """
    out = set(start)
    todo = list(start)
    while todo:
        j = todo.pop()
        for i in np.flatnonzero(A[:, j] != 0.0).tolist():
            if i not in out:
                out.add(i)
                todo.append(i)
    return sorted(out)


def largest_feasible(
    measure: Callable[[float], float], low: float, high: float, ratio: float = 1.02
) -> tuple[float, float, int]:
    """Largest ``x`` in ``[low, high]`` with ``measure(x) <= 1``, by bisection in ``log x``.

    Assumes ``measure`` grows with ``x`` (checked only at the points evaluated): ``high``
    is returned if it is feasible, ``low`` (with its value above 1) if not even ``low``
    is; otherwise the bracket is halved in ``log x`` until ``hi / lo <= ratio``, and the
    feasible end is returned.

    Parameters
    ----------
    measure : callable
        ``measure(x) -> float`` [-]; feasible at most 1.
    low, high : float
        The search interval, ``0 < low < high`` [-].
    ratio : float
        Bracket width at which to stop [-].

    Returns
    -------
    (x, measure(x), evaluations) : (float, float, int)
    """
    f_hi = measure(high)
    if f_hi <= 1.0:
        return high, f_hi, 1
    f_lo = measure(low)
    if f_lo > 1.0:
        return low, f_lo, 2
    lo, hi, n = low, high, 2
    while hi / lo > ratio:
        mid = float(np.sqrt(lo * hi))
        f_mid = measure(mid)
        n += 1
        if f_mid <= 1.0:
            lo, f_lo = mid, f_mid
        else:
            hi = mid
    return lo, f_lo, n


def lqr(A: NDArray, B: NDArray, Q: NDArray, R: NDArray) -> tuple[NDArray, NDArray]:
    """Continuous LQR: ``K = R^-1 B^T P`` with ``P`` the stabilising ARE solution.

    Parameters
    ----------
    A, B : numpy.ndarray, shapes (n, n), (n, m)
    Q, R : numpy.ndarray, shapes (n, n), (m, m)
        State and input weights (symmetric, ``Q >= 0``, ``R > 0``).

    Returns
    -------
    (K, P) : numpy.ndarray, shapes (m, n), (n, n)

    Raises
    ------
    ControlDesignError
        If the Riccati equation has no stabilising solution.
    """
    try:
        p = scipy.linalg.solve_continuous_are(A, B, Q, R)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise ControlDesignError(
            f"the Riccati equation has no stabilising solution ({exc})"
        ) from None
    k = np.linalg.solve(R, B.T @ p)
    if np.any(np.linalg.eigvals(A - B @ k).real >= 0.0):
        raise ControlDesignError("the LQR solution does not stabilise the model")
    return k, p


def closed_loop(A: NDArray, B: NDArray, K: NDArray) -> NDArray[np.float64]:
    """``A - B K``."""
    return A - B @ K


@dataclass(frozen=True)
class LoopMargins:
    """Margins of one loop broken at an input with the other loops closed.

    Attributes
    ----------
    gain_margin_lower : float
        Largest factor < 1 by which the loop gain can be *reduced* before instability
        (0: no such crossing) [-].
    gain_margin_upper : float
        Smallest factor > 1 by which it can be *increased* (inf: none) [-].
    phase_margin : float
        Smallest phase margin over the gain crossovers [rad] (inf: no crossover).
    crossover_frequency : float
        Gain crossover of the smallest phase margin [rad/s] (nan: none).
    phase_crossovers : numpy.ndarray
        Frequencies where the loop's phase is -180 deg [rad/s].
    gain_margins : numpy.ndarray
        ``1 / |L|`` at those frequencies [-].
    phase_margins : numpy.ndarray
        ``angle(L) + 180 deg`` at every gain crossover [rad].
    gain_crossovers : numpy.ndarray
        Frequencies where ``|L| = 1`` [rad/s].
    """

    gain_margin_lower: float
    gain_margin_upper: float
    phase_margin: float
    crossover_frequency: float
    phase_crossovers: NDArray
    gain_margins: NDArray
    phase_margins: NDArray
    gain_crossovers: NDArray


def _loop_responses(a_cl: NDArray, b: NDArray, k: NDArray, s: NDArray) -> NDArray[np.complex128]:
    """Every input's loop ``L_j(s)`` (the others closed) at many s: shape (len(s), m).

    With ``t_j = K_j (sI - A_cl)^-1 B_j`` of the closed loop ``A_cl = A - B K``, opening
    loop ``j`` is the rank-one change ``A_cl + B_j K_j``, and the Sherman-Morrison formula
    gives ``L_j = t_j / (1 - t_j)``: one solve per frequency serves every loop, and the
    closed loop's resolvent is well conditioned on the imaginary axis.
    """
    n = a_cl.shape[0]
    m = s[:, None, None] * np.eye(n) - a_cl
    x = np.linalg.solve(m, np.broadcast_to(b.astype(complex), (s.size,) + b.shape))
    t = np.einsum("jn,snj->sj", k, x)
    return t / (1.0 - t)


def loop_margins(
    A: NDArray, B: NDArray, K: NDArray, omega: NDArray | None = None
) -> list[LoopMargins]:
    """Gain and phase margins of each input's loop, the other loops closed.

    Loop ``j`` broken at the actuator: ``L_j(s) = K_j (sI - A + B_-j K_-j)^-1 B_j``
    (negative feedback ``u_j = -L_j e``), evaluated from the closed loop's resolvent
    (:func:`_loop_responses`). The crossings of ``|L| = 1`` and ``Im L = 0, Re L < 0``
    are found on a logarithmic grid and refined by Brent's method.

    Parameters
    ----------
    A, B : numpy.ndarray, shapes (n, n), (n, m)
        The open-loop (augmented) model.
    K : numpy.ndarray, shape (m, n)
        The state feedback ``u = -K z``.
    omega : numpy.ndarray, optional
        Frequency grid [rad/s] (default 4000 points from 1e-5 to 1e2).

    Returns
    -------
    list of LoopMargins
        One per input.
    """
    w = np.logspace(-5, 2, 4000) if omega is None else np.asarray(omega, dtype=float)
    a_cl = A - B @ K
    grid = _loop_responses(a_cl, B, K, 1j * w)
    out = []
    for j in range(B.shape[1]):
        bj, kj = B[:, [j]], K[[j]]

        def resp(x, bj=bj, kj=kj):
            s = 1j * np.atleast_1d(np.asarray(x, dtype=float))
            return _loop_responses(a_cl, bj, kj, s)[:, 0]

        lw = grid[:, j]
        mag = np.abs(lw) - 1.0
        wc = [
            scipy.optimize.brentq(lambda x: float(np.abs(resp(x)[0]) - 1.0), w[i], w[i + 1])
            for i in np.flatnonzero(np.diff(np.sign(mag)) != 0)
        ]
        im = lw.imag
        w180 = [
            scipy.optimize.brentq(lambda x: float(resp(x)[0].imag), w[i], w[i + 1])
            for i in np.flatnonzero((np.diff(np.sign(im)) != 0) & (lw.real[:-1] < 0.0))
        ]
        w180 = [x for x in w180 if resp(x)[0].real < 0.0]
        l180 = resp(np.array(w180)) if w180 else np.zeros(0, complex)
        gm = 1.0 / np.abs(l180) if w180 else np.zeros(0)
        lc = resp(np.array(wc)) if wc else np.zeros(0, complex)
        pm = np.remainder(np.angle(lc), 2 * np.pi) - np.pi if wc else np.zeros(0)
        lower = gm[gm < 1.0]
        upper = gm[gm > 1.0]
        ipm = int(np.argmin(np.abs(pm))) if pm.size else -1
        out.append(
            LoopMargins(
                gain_margin_lower=float(lower.max()) if lower.size else 0.0,
                gain_margin_upper=float(upper.min()) if upper.size else float("inf"),
                phase_margin=float(pm[ipm]) if ipm >= 0 else float("inf"),
                crossover_frequency=float(wc[ipm]) if ipm >= 0 else float("nan"),
                phase_crossovers=np.array(w180),
                gain_margins=gm,
                phase_margins=pm,
                gain_crossovers=np.array(wc),
            )
        )
    return out


def steady_state(A_cl: NDArray, E: NDArray, d: NDArray) -> NDArray[np.float64]:
    """State of ``z' = A_cl z + E d`` held at a constant ``d``: ``-A_cl^-1 E d``.

    ``d`` may be (k,) or (k, j) (one steady state per column).
    """
    return -np.linalg.solve(A_cl, E @ d)


def first_limit(
    linear: NDArray, quadratic: NDArray, upper: NDArray, lower: NDArray, v_max: float = 100.0
) -> tuple[float, int]:
    """Smallest ``V >= 0`` at which a quantity ``q(V) = a V + b V^2`` leaves its limits.

    Parameters
    ----------
    linear, quadratic : numpy.ndarray, shape (k,)
        ``a``, ``b`` per quantity.
    upper, lower : numpy.ndarray, shape (k,)
        Limits with ``lower < 0 < upper`` (``inf`` for none).
    v_max : float
        Largest V looked at [m/s].

    Returns
    -------
    (float, int)
        The speed and the index of the quantity that reaches its limit first
        (``(inf, -1)``: none below ``v_max``).
    """
    best, which = float("inf"), -1
    for i, (a, b) in enumerate(zip(linear, quadratic, strict=True)):
        for lim in (upper[i], lower[i]):
            if not np.isfinite(lim):
                continue
            # b V^2 + a V - lim = 0, smallest positive root
            roots = (
                np.roots([b, a, -lim])
                if b != 0.0
                else (np.array([lim / a]) if a != 0.0 else np.zeros(0))
            )
            roots = roots[np.isreal(roots)].real if roots.size else roots
            roots = roots[roots > 0.0] if roots.size else roots
            if roots.size and roots.min() < best and roots.min() <= v_max:
                best, which = float(roots.min()), i
    return best, which


def simulate(
    A: NDArray,
    E: NDArray,
    d: NDArray,
    dt: float,
    extra: Callable[[NDArray, int], NDArray] | None = None,
    z0: NDArray | None = None,
) -> NDArray[np.float64]:
    """``z' = A z + E d(t)`` from ``z0`` (default 0), exact for ``d`` held over each step.

    Each step holds the mean of ``d`` at its two ends (the trapezoidal input) plus
    ``extra(z, i)`` evaluated at the step's start (e.g. a drag that depends on the
    state), with the step's transition from the matrix exponential of
    ``[[A, E], [0, 0]] dt``.

    Parameters
    ----------
    A, E : numpy.ndarray, shapes (n, n), (n, k)
    d : numpy.ndarray, shape (t, k)
        Disturbances at ``t`` instants ``dt`` apart.
    dt : float
        Step [s].
    extra : callable, optional
        ``extra(z_i, i) -> (k,)``: a state-dependent disturbance added over step ``i``.
    z0 : numpy.ndarray, shape (n,), optional
        Initial state.

    Returns
    -------
    numpy.ndarray, shape (t, n)
    """
    n, k = E.shape
    big = np.zeros((n + k, n + k))
    big[:n, :n] = A * dt
    big[:n, n:] = E * dt
    phi = scipy.linalg.expm(big)
    ad, ed = phi[:n, :n], phi[:n, n:]
    mid = 0.5 * (d[1:] + d[:-1])
    z = np.zeros((d.shape[0], n))
    if z0 is not None:
        z[0] = z0
    for i in range(d.shape[0] - 1):
        di = mid[i] if extra is None else mid[i] + extra(z[i], i)
        z[i + 1] = ad @ z[i] + ed @ di
    return z
