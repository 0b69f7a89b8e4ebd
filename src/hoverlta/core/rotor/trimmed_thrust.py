"""Maximum total thrust with the rotor moments trimmed about the CG (Table 1, second column).

Maximise sum T_i subject to sum x_i T_i = M and -sum y_i T_i = L (the pitching and
rolling moments the thrusts must supply about the CG; both 0 when the CB is
above the CG), with one of two power models:

- ``"independent"``: each rotor is limited by its own installed power,
  T_min <= T_i <= T_max,i: a linear program, solved exactly by enumerating its
  vertices (at most 2 rotors off their bounds), vectorised over the batch, for up
  to 12 rotors; beyond (the vertices grow as 2^n) by the HiGHS simplex solver,
  one configuration at a time.
- ``"shared"``: cross-shafted rotors draw on one pool, sum c_i T_i^(3/2) <= P,
  T_i >= 0: a convex program, solved exactly through its 2-D concave dual
  (Lagrange: sqrt(T_i) proportional to max(0, 1 + mu x_i + nu y_i) / c_i) by
  damped Newton iterations on (mu, nu), vectorised over the batch.

Derivations: ``docs/rotor.md``, section 7.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations, product

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float
from .power import max_thrust_from_power, power_coefficient

__all__ = [
    "POWER_MODELS",
    "TrimmedMaxThrust",
    "max_thrust_trimmed",
    "max_thrust_trimmed_independent",
    "max_thrust_trimmed_shared",
]

POWER_MODELS = ("independent", "shared")
MAX_ROTORS_ENUMERATED = 12
FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class TrimmedMaxThrust:
    """Trimmed maximum thrust of a batch of configurations.

    Attributes
    ----------
    total : ndarray, shape (...)
        Maximum total thrust with the moments trimmed [N].
    thrust : ndarray, shape (..., n_rotors)
        The rotor thrusts that achieve it [N].
    """

    total: FloatArray
    thrust: FloatArray


def _moment_rows(x, y, pitching_moment, rolling_moment):
    x, y = np.broadcast_arrays(as_float(x), as_float(y))
    A = np.stack([x, y], axis=-2)  # (..., 2, n): rows sum x T and sum y T
    b = np.stack(np.broadcast_arrays(as_float(pitching_moment), -as_float(rolling_moment)), -1)
    return A, b


def max_thrust_trimmed_independent(
    x: ArrayLike,
    y: ArrayLike,
    thrust_max: ArrayLike,
    *,
    pitching_moment: ArrayLike = 0.0,
    rolling_moment: ArrayLike = 0.0,
    thrust_min: ArrayLike = 0.0,
) -> TrimmedMaxThrust:
    """Trimmed maximum thrust when each rotor is limited by its own power (a linear program).

    Parameters
    ----------
    x, y : array_like, shape (..., n_rotors)
        Hub positions from the CG, body axes (x forward, y right) [m].
    thrust_max : array_like, shape (..., n_rotors)
        Per-rotor maximum thrust [N] (e.g. :func:`.power.max_thrust_from_power`).
    pitching_moment : float or array_like, shape (...)
        Moment the thrusts must give about the CG, nose up positive: sum x_i T_i [N m].
    rolling_moment : float or array_like, shape (...)
        Rolling moment the thrusts must give, right side down positive: -sum y_i T_i [N m].
    thrust_min : float or array_like, shape (..., n_rotors)
        Per-rotor lower thrust bound [N] (default 0: no negative thrust).

    Returns
    -------
    TrimmedMaxThrust

    Raises
    ------
    ValueError
        No thrust distribution within the bounds balances the moments.

    Notes
    -----
    Up to :data:`MAX_ROTORS_ENUMERATED` rotors the vertices are enumerated
    (exact, vectorised); with more, whose vertices grow as 2^n, each
    configuration is solved by the HiGHS dual simplex (``scipy.optimize.linprog``).
    """
    A, b = _moment_rows(x, y, pitching_moment, rolling_moment)
    hi = as_float(thrust_max)
    shape = np.broadcast_shapes(A.shape[:-2] + A.shape[-1:], hi.shape, np.shape(thrust_min))
    shape = np.broadcast_shapes(shape, b.shape[:-1] + shape[-1:])
    n = shape[-1]
    A = np.broadcast_to(A, shape[:-1] + (2, n))
    b = np.broadcast_to(b, shape[:-1] + (2,))
    hi = np.broadcast_to(hi, shape)
    lo = np.broadcast_to(as_float(thrust_min), shape)
    if np.any(lo > hi):
        raise ValueError("thrust_min must not exceed thrust_max")
    if n > MAX_ROTORS_ENUMERATED:
        return _independent_by_simplex(A, b, lo, hi)
    bound = np.maximum(np.abs(lo), np.abs(hi))
    tol_b = 1e-9 * (np.sum(np.abs(A) * bound[..., None, :], axis=-1) + np.abs(b) + 1e-300)
    tol_t = 1e-9 * (np.max(bound, axis=-1, keepdims=True) + 1e-300)
    best = np.full(shape[:-1], -np.inf)
    best_t = np.zeros(shape)
    for m in (0, 1, 2):
        for free in combinations(range(n), m):
            fixed = [j for j in range(n) if j not in free]
            pattern = np.array(list(product((0, 1), repeat=n - m)), dtype=bool)
            pattern = pattern.reshape(2 ** (n - m), n - m)
            T = np.zeros(shape[:-1] + (pattern.shape[0], n))
            T[..., fixed] = np.where(pattern, hi[..., None, fixed], lo[..., None, fixed])
            r = b[..., None, :] - np.einsum("...kn,...pn->...pk", A, T)
            T[..., list(free)] = _solve_free(A[..., :, list(free)], r)
            res = np.abs(b[..., None, :] - np.einsum("...kn,...pn->...pk", A, T))
            ok = np.all(res <= tol_b[..., None, :], axis=-1)
            ok &= np.all((T >= lo[..., None, :] - tol_t[..., None]), axis=-1)
            ok &= np.all((T <= hi[..., None, :] + tol_t[..., None]), axis=-1)
            val = np.where(ok, T.sum(axis=-1), -np.inf)
            j = np.argmax(val, axis=-1)
            v = np.take_along_axis(val, j[..., None], -1)[..., 0]
            better = v > best
            best = np.where(better, v, best)
            pick = np.take_along_axis(T, j[..., None, None], -2)[..., 0, :]
            best_t = np.where(better[..., None], pick, best_t)
    if np.any(~np.isfinite(best)):
        i = np.unravel_index(np.argmax(~np.isfinite(best)), best.shape)
        raise ValueError(
            f"no rotor thrusts within their limits balance the required moments (element {i})"
        )
    thrust = np.clip(best_t, lo, hi)
    return TrimmedMaxThrust(total=thrust.sum(axis=-1), thrust=thrust)


def _independent_by_simplex(A: FloatArray, b: FloatArray, lo: FloatArray,
                            hi: FloatArray) -> TrimmedMaxThrust:  # fmt: skip
    """The independent-power linear program by the HiGHS solver, element by element.

    Parameters
    ----------
    A : ndarray, shape (..., 2, n)
        Moment rows ``[x; y]`` [m].
    b : ndarray, shape (..., 2)
        Their right-hand sides [N m].
    lo, hi : ndarray, shape (..., n)
        Thrust bounds [N].
    """
    from scipy.optimize import linprog  # only for more than 12 rotors

    n = hi.shape[-1]
    flat = int(np.prod(hi.shape[:-1], dtype=int))
    A2, b2 = A.reshape(flat, 2, n), b.reshape(flat, 2)
    lo2, hi2 = lo.reshape(flat, n), hi.reshape(flat, n)
    thrust = np.zeros((flat, n))
    for k in range(flat):
        # scale rows and thrusts to order one so that HiGHS' absolute tolerances are relative
        t_scale = max(float(np.max(np.abs(hi2[k]))), float(np.max(np.abs(lo2[k]))), 1e-300)
        row = np.maximum(np.max(np.abs(A2[k]), axis=-1), 1e-300)
        keep = np.max(np.abs(A2[k]), axis=-1) > 0.0  # the birotor's x row is zero
        if np.any(~keep & (np.abs(b2[k]) > 1e-9 * t_scale * row)):
            raise ValueError(f"no rotor thrusts within their limits balance the required "
                             f"moments (element {np.unravel_index(k, hi.shape[:-1])})")  # fmt: skip
        lp = linprog(
            -np.ones(n),
            A_eq=(A2[k] / row[:, None])[keep],
            b_eq=(b2[k] / (row * t_scale))[keep],
            bounds=np.column_stack([lo2[k], hi2[k]]) / t_scale,
            method="highs",
        )
        if lp.status != 0:
            raise ValueError(f"no rotor thrusts within their limits balance the required "
                             f"moments (element {np.unravel_index(k, hi.shape[:-1])})")  # fmt: skip
        thrust[k] = lp.x * t_scale
    thrust = np.clip(thrust.reshape(hi.shape), lo, hi)
    return TrimmedMaxThrust(total=thrust.sum(axis=-1), thrust=thrust)


def _solve_free(Af: FloatArray, r: FloatArray) -> FloatArray:
    """Least-squares values of the 0, 1 or 2 free thrusts: Af (..., 2, m), r (..., P, 2)."""
    m = Af.shape[-1]
    if m == 0:
        return np.zeros(r.shape[:-1] + (0,))
    if m == 1:
        a = Af[..., None, :, 0]
        aa = np.sum(a * a, axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(aa > 0.0, np.sum(a * r, axis=-1) / aa, np.nan)
        return t[..., None]
    a00, a01, a10, a11 = (Af[..., None, i, j] for i, j in ((0, 0), (0, 1), (1, 0), (1, 1)))
    det = a00 * a11 - a01 * a10
    size = np.maximum(np.abs(a00 * a11), np.abs(a01 * a10))
    with np.errstate(divide="ignore", invalid="ignore"):
        good = np.abs(det) > 1e-12 * size
        t0 = np.where(good, (r[..., 0] * a11 - r[..., 1] * a01) / det, np.nan)
        t1 = np.where(good, (a00 * r[..., 1] - a10 * r[..., 0]) / det, np.nan)
    return np.stack([t0, t1], axis=-1)


def max_thrust_trimmed_shared(
    x: ArrayLike,
    y: ArrayLike,
    power_coefficient: ArrayLike,
    power_total: ArrayLike,
    *,
    pitching_moment: ArrayLike = 0.0,
    rolling_moment: ArrayLike = 0.0,
    maxiter: int = 100,
) -> TrimmedMaxThrust:
    """Trimmed maximum thrust of cross-shafted rotors sharing one power pool (convex program).

    Parameters
    ----------
    x, y : array_like, shape (..., n_rotors)
        Hub positions from the CG, body axes [m].
    power_coefficient : array_like, shape (..., n_rotors)
        c_i with P_i = c_i T_i^(3/2) [W/N^1.5] (:func:`.power.power_coefficient`).
    power_total : float or array_like, shape (...)
        Total installed power [W].
    pitching_moment, rolling_moment : float or array_like, shape (...)
        Required sum x_i T_i and -sum y_i T_i about the CG [N m].
    maxiter : int
        Newton iteration limit.

    Returns
    -------
    TrimmedMaxThrust

    Raises
    ------
    ValueError
        The moments cannot be trimmed with non-negative thrusts within the power.
    """
    A, b = _moment_rows(x, y, pitching_moment, rolling_moment)
    c = as_float(power_coefficient)
    P = as_float(power_total)
    shape = np.broadcast_shapes(A.shape[:-2] + A.shape[-1:], c.shape, P.shape + (1,))
    shape = np.broadcast_shapes(shape, b.shape[:-1] + shape[-1:])
    A = np.broadcast_to(A, shape[:-1] + (2, shape[-1]))
    ell = np.maximum(np.max(np.abs(A), axis=(-2, -1)), 1e-300)
    X = A / ell[..., None, None]
    m = np.broadcast_to(b, shape[:-1] + (2,)) / ell[..., None]
    w = np.broadcast_to(c, shape) ** -2.0
    p23 = np.broadcast_to(P, shape[:-1]) ** (2.0 / 3.0)

    def dual(z: FloatArray):
        g = np.maximum(1.0 + np.einsum("...k,...kn->...n", z, X), 0.0)
        H = np.maximum(np.sum(w * g**3, axis=-1), 1e-300)
        return g, H, p23 * np.cbrt(H) - np.sum(z * m, axis=-1)

    z = np.zeros(shape[:-1] + (2,))
    eye = np.eye(2)
    radius = np.ones(shape[:-1])  # trust radius on the Newton step (|X| <= 1: O(1) in g)
    for _ in range(maxiter):
        g, H, d = dual(z)
        Hz = np.einsum("...n,...kn->...k", 3.0 * w * g**2, X)
        Hzz = np.einsum("...n,...kn,...ln->...kl", 6.0 * w * g, X, X)
        s2 = p23 * H ** (-2.0 / 3.0)
        grad = s2[..., None] * Hz / 3.0 - m
        done = np.all(np.abs(grad) <= 1e-13 * (p23 * np.cbrt(H))[..., None], axis=-1)
        if np.all(done):
            break
        hess = s2[..., None, None] * (
            Hzz / 3.0 - (2.0 / 9.0) * Hz[..., :, None] * Hz[..., None, :] / H[..., None, None]
        )
        ridge = 1e-12 * np.trace(hess, axis1=-2, axis2=-1) + 1e-300
        step = -np.linalg.solve(hess + ridge[..., None, None] * eye, grad[..., None])[..., 0]
        # the dual is flat along a direction in which rotors drop out (g_i <= 0): keep the
        # step within a trust radius that grows while full steps succeed
        norm = np.linalg.norm(step, axis=-1)
        capped = norm > radius
        step = step * np.where(capped, radius / np.maximum(norm, 1e-300), 1.0)[..., None]
        slope = np.sum(grad * step, axis=-1)
        alpha = np.ones(shape[:-1])
        for _ in range(60):  # backtracking (Armijo) on the convex dual
            trial = dual(z + alpha[..., None] * step)[2]
            bad = (trial > d + 1e-4 * alpha * slope + 1e-15 * np.abs(d)) & ~done
            if not np.any(bad):
                break
            alpha = np.where(bad, 0.5 * alpha, alpha)
        z = np.where(done[..., None], z, z + alpha[..., None] * step)  # converged: frozen
        radius = np.where(alpha == 1.0, np.where(capped, 4.0 * radius, radius), 0.5 * radius)
        radius = np.maximum(radius, 1e-3)
    else:
        raise ValueError(
            "shared-power trim did not converge: the required moments cannot be balanced "
            "with non-negative thrusts within the installed power"
        )
    g, H, _ = dual(z)
    thrust = (p23 * H ** (-2.0 / 3.0))[..., None] * w * g**2
    return TrimmedMaxThrust(total=thrust.sum(axis=-1), thrust=thrust)


def max_thrust_trimmed(
    x: ArrayLike,
    y: ArrayLike,
    *,
    power_model: str,
    installed_power: ArrayLike,
    rho: ArrayLike,
    disk_area: ArrayLike,
    figure_of_merit: ArrayLike = 1.0,
    transmission_efficiency: ArrayLike = 1.0,
    pitching_moment: ArrayLike = 0.0,
    rolling_moment: ArrayLike = 0.0,
) -> TrimmedMaxThrust:
    """Trimmed maximum thrust with the named power model, from per-rotor installed power.

    Parameters
    ----------
    x, y : array_like, shape (..., n_rotors)
        Hub positions from the CG, body axes [m].
    power_model : str
        ``"independent"`` (each rotor its own installed power) or ``"shared"``
        (cross-shafted: the sum of the installed powers is one pool).
    installed_power : array_like, shape (..., n_rotors)
        Installed power per rotor [W].
    rho : float or array_like
        Air density [kg/m^3].
    disk_area : array_like
        Disc area per rotor [m^2].
    figure_of_merit, transmission_efficiency : array_like
        Per rotor [-].
    pitching_moment, rolling_moment : float or array_like, shape (...)
        Required sum x_i T_i and -sum y_i T_i about the CG [N m].

    Returns
    -------
    TrimmedMaxThrust
    """
    kw = dict(
        rho=rho,
        disk_area=disk_area,
        figure_of_merit=figure_of_merit,
        transmission_efficiency=transmission_efficiency,
    )
    moments = dict(pitching_moment=pitching_moment, rolling_moment=rolling_moment)
    if power_model == "independent":
        t_max = max_thrust_from_power(installed_power, **kw)
        return max_thrust_trimmed_independent(x, y, t_max, **moments)
    if power_model == "shared":
        c = power_coefficient(**kw)
        total = np.sum(as_float(installed_power), axis=-1)
        return max_thrust_trimmed_shared(x, y, c, total, **moments)
    raise ValueError(f"unknown power model {power_model!r}; expected one of {POWER_MODELS}")
