"""Collective pitch for a given thrust coefficient: a vectorised bracketed root finder.

C_T increases monotonically with theta0 in both inflow models (dC_T/dtheta0 >= 0,
zero only at isolated points), so the root inside the collective limits is unique
when it exists. The solver is Chandrupatla's method (inverse quadratic
interpolation safeguarded by bisection) run on whole arrays: converged elements
are frozen, and a bisection is forced whenever the bracket has not halved in
three steps, so the bracket always shrinks to ``xtol``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float
from .models import thrust_coefficient

__all__ = [
    "TrimError",
    "bracketed_root",
    "collective_for_thrust_coefficient",
]

FloatArray = NDArray[np.float64]


class TrimError(ValueError):
    """No collective within the limits gives the requested thrust.

    Attributes
    ----------
    index : tuple of int
        Index of the first failing element in the broadcast batch.
    """

    def __init__(self, message: str, index: tuple[int, ...]) -> None:
        super().__init__(message)
        self.index = index


def bracketed_root(
    f: Callable[[FloatArray, NDArray[np.intp]], FloatArray],
    lo: ArrayLike,
    hi: ArrayLike,
    *,
    xtol: float = 1e-12,
    maxiter: int = 200,
) -> FloatArray:
    """Roots of ``f`` elementwise in [lo, hi], given f(lo) and f(hi) of opposite sign (or 0).

    Parameters
    ----------
    f : callable
        ``f(x, idx)``: the function at the 1-D abscissae ``x`` for the elements
        ``idx`` (flat indices into the broadcast batch of ``lo`` and ``hi``).
        Only unconverged elements are evaluated after the first two calls.
    lo, hi : array_like
        Bracket ends; their broadcast shape is the batch shape.
    xtol : float
        Absolute tolerance on the root: the returned point is within ``xtol`` of
        a sign change of ``f``.
    maxiter : int
        Iteration limit (``RuntimeError`` if exceeded; 1e-12 from a unit
        bracket takes at most about 45).

    Returns
    -------
    ndarray
        The roots, batch shape.
    """
    lo_b, hi_b = np.broadcast_arrays(as_float(lo), as_float(hi))
    shape = lo_b.shape
    every = np.arange(lo_b.size)
    b, a = lo_b.ravel().copy(), hi_b.ravel().copy()
    fb, fa = np.array(f(b, every), dtype=float), np.array(f(a, every), dtype=float)
    if np.any(np.sign(fa) * np.sign(fb) > 0.0):
        raise ValueError("bracketed_root: f(lo) and f(hi) have the same sign")
    c, fc = a.copy(), fa.copy()
    t = np.full(a.shape, 0.5)
    width_old = np.stack([np.abs(b - a)] * 3)
    done = (fa == 0.0) | (fb == 0.0)
    for _ in range(maxiter):
        i = np.flatnonzero(~done)
        if i.size == 0:
            break
        xt = a[i] + t[i] * (b[i] - a[i])
        ft = np.asarray(f(xt, i), dtype=float)
        same = np.sign(ft) == np.sign(fa[i])
        c[i], fc[i] = np.where(same, a[i], b[i]), np.where(same, fa[i], fb[i])
        b[i], fb[i] = np.where(same, b[i], a[i]), np.where(same, fb[i], fa[i])
        a[i], fa[i] = xt, ft
        width = np.abs(b[i] - a[i])
        done[i] = (fa[i] == 0.0) | (fb[i] == 0.0) | (width <= xtol)
        xm = np.where(np.abs(fa[i]) < np.abs(fb[i]), a[i], b[i])
        tol = 2.0 * np.finfo(float).eps * np.abs(xm) + 0.25 * xtol
        ai, bi, ci, fai, fbi, fci = a[i], b[i], c[i], fa[i], fb[i], fc[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            tlim = tol / width
            xi = (ai - bi) / (ci - bi)
            ph = (fai - fbi) / (fci - fbi)
            iqi = fai / (fbi - fai) * fci / (fbi - fci) + (ci - ai) / (bi - ai) * fai / (
                fci - fai
            ) * fbi / (fci - fbi)
        use_iqi = (ph**2 < xi) & ((1.0 - ph) ** 2 < 1.0 - xi) & np.isfinite(iqi)
        stalled = width > 0.5 * width_old[0, i]
        width_old[:, i] = np.concatenate([width_old[1:, i], width[None]])
        ti = np.where(use_iqi & ~stalled, iqi, 0.5)
        t[i] = np.where(tlim > 0.5, 0.5, np.clip(ti, tlim, 1.0 - tlim))
    if not np.all(done):
        raise RuntimeError(f"bracketed_root did not converge in {maxiter} iterations")
    return np.where(np.abs(fa) <= np.abs(fb), a, b).reshape(shape)


def collective_for_thrust_coefficient(
    C_T: ArrayLike,
    *,
    model: str = "annular",
    collective_limits: tuple[float, float] = (-0.5, 0.5),
    xtol: float = 1e-12,
    **blade: object,
) -> FloatArray:
    """Trim collective theta0 [rad] giving thrust coefficient ``C_T`` (any sign, zero included).

    Parameters
    ----------
    C_T : float or array_like
        Target thrust coefficient [-].
    model : str
        ``"annular"`` or ``"uniform"`` (see :func:`.models.rotor_coefficients`).
    collective_limits : tuple of float
        (lowest, highest) collective searched [rad].
    xtol : float
        Tolerance on theta0 [rad].
    **blade
        Blade and inflow arguments of the model: solidity, lift_slope, twist_law,
        twist, twist_table_x, twist_table, wbar, root_cutout (broadcast with C_T).

    Returns
    -------
    ndarray
        theta0 [rad], shape of the broadcast batch.

    Raises
    ------
    TrimError
        (a ``ValueError``) when a target lies outside the thrust range reachable
        within the limits.
    """
    lo, hi = (float(v) for v in collective_limits)
    if not lo < hi:
        raise ValueError(f"collective_limits must be increasing, got {collective_limits}")
    blade = {k: v for k, v in blade.items() if k != "profile_drag_coefficient"}
    target = as_float(C_T)
    ct_lo = thrust_coefficient(np.asarray(lo), model=model, **blade)
    ct_hi = thrust_coefficient(np.asarray(hi), model=model, **blade)
    target, ct_lo, ct_hi = np.broadcast_arrays(target, ct_lo, ct_hi)
    bad = ~((target >= ct_lo) & (target <= ct_hi))
    if np.any(bad):
        i = np.unravel_index(np.argmax(bad), bad.shape)
        raise TrimError(
            f"no collective within limits [{lo:g}, {hi:g}] rad gives C_T = {target[i]:.6g} "
            f"(element {tuple(int(j) for j in i)}, {model} inflow): the reachable range there "
            f"is [{ct_lo[i]:.6g}, {ct_hi[i]:.6g}]",
            tuple(int(j) for j in i),
        )
    flat = _flatten_blade(blade, target.shape)
    goal = target.ravel()

    def residual(theta0: FloatArray, idx: NDArray[np.intp]) -> FloatArray:
        sub = {
            k: (v[idx] if isinstance(v, np.ndarray) and k != "twist_table_x" else v)
            for k, v in flat.items()
        }  # the table's stations are shared, not per element
        return thrust_coefficient(theta0, model=model, **sub) - goal[idx]

    return bracketed_root(residual, np.full(target.shape, lo), np.full(target.shape, hi), xtol=xtol)


_PER_ELEMENT = ("solidity", "lift_slope", "twist", "wbar", "root_cutout")


def _flatten_blade(blade: dict[str, object], shape: tuple[int, ...]) -> dict[str, object]:
    """Blade arguments broadcast to the batch ``shape`` and flattened (tables keep last axis)."""
    out = dict(blade)
    for key in _PER_ELEMENT:
        if key in out and out[key] is not None:
            out[key] = np.broadcast_to(as_float(out[key]), shape).ravel()
    if out.get("twist_table") is not None:
        table = as_float(out["twist_table"])
        out["twist_table"] = np.broadcast_to(table, shape + table.shape[-1:]).reshape(
            -1, table.shape[-1]
        )
    return out
