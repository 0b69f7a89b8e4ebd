"""A rotor's trimmed hover coefficients from its thrust coefficient: the direct computation.

In hover the trimmed state of a rotor depends on its blade (solidity, lift
slope, twist law and twist) and its thrust coefficient ``C_T`` alone; radius,
rotor speed and density only scale it (:func:`hoverlta.core.rotor.state.hover_state`).
The quantities of :data:`QUANTITIES` are the collective and the coefficient
derivatives the linear model needs; the profile torque ``sigma Cd0 / 8`` is
added by the dimensional state, so that they do not depend on ``Cd0``.

:func:`direct_coefficients` computes them for any model and twist law: the
collective by the bracketed root finder (:func:`.trim.collective_for_thrust_coefficient`)
and the model at that collective. :func:`uniform_hover_coefficients` is the
same for the uniform-inflow model in closed form (no root finder), and
:class:`hoverlta.core.rotor.table.RotorTable` interpolates the annular model's
for sweeps; :func:`hoverlta.core.rotor.hover.hover_coefficients` chooses.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .annular_trim import TRIM_ROWS, annular_hover_trim
from .models import rotor_coefficients, trimmed_coefficients
from .trim import collective_for_thrust_coefficient
from .twist import make_twist

__all__ = [
    "COLLECTIVE_LIMITS",
    "QUANTITIES",
    "coefficients_at",
    "direct_coefficients",
    "direct_trim",
    "reachable_thrust_coefficients",
    "uniform_hover_coefficients",
]

QUANTITIES = ("theta0", "C_T_theta0", "C_T_wbar", "C_Qi", "C_Q_theta0", "C_Q_wbar")
"""Hover quantities: collective [rad], dC_T/dtheta0 [1/rad], dC_T/dwbar [-], induced
torque coefficient C_Q - sigma Cd0 / 8 [-], dC_Q/dtheta0 [1/rad], dC_Q/dwbar [-]."""

COLLECTIVE_LIMITS = (-0.5, 0.5)
"""Collective range searched by the trim [rad]."""

FloatArray = NDArray[np.float64]
Coefficients = dict[str, FloatArray]


def _quantities(theta0: FloatArray, c) -> Coefficients:
    return {
        "C_T": c.C_T,
        "theta0": np.asarray(theta0, dtype=float),
        "C_T_theta0": c.C_T_theta0,
        "C_T_wbar": c.C_T_wbar,
        "C_Qi": c.C_Q,
        "C_Q_theta0": c.C_Q_theta0,
        "C_Q_wbar": c.C_Q_wbar,
    }


def coefficients_at(theta0: FloatArray, *, model: str, **blade: object) -> Coefficients:
    """:data:`QUANTITIES` (and ``"C_T"``) of the model at the collective ``theta0`` [rad].

    Parameters
    ----------
    theta0 : numpy.ndarray
        Collective [rad].
    model : {"annular", "uniform"}
    **blade
        ``solidity`` [-], ``lift_slope`` [1/rad], ``twist_law``, ``twist`` [rad],
        ``twist_table_x`` [-], ``twist_table`` [rad] (broadcast with ``theta0``).
    """
    c = rotor_coefficients(theta0, model=model, profile_drag_coefficient=0.0, **blade)
    return _quantities(theta0, c)


def direct_coefficients(C_T: FloatArray, *, model: str, **blade: object) -> Coefficients:
    """:data:`QUANTITIES` (and ``"C_T"``) at thrust coefficients the blade can reach.

    As :func:`direct_trim`, for targets known to be reachable.

    Parameters
    ----------
    C_T : numpy.ndarray
        Thrust coefficients inside the reachable range [-].
    model : {"annular", "uniform"}
    **blade
        As :func:`coefficients_at`.
    """
    c = np.asarray(C_T, dtype=float)
    if c.size == 0:
        return {q: np.zeros(c.shape) for q in ("C_T", *QUANTITIES)}
    if model == "annular" and c.ndim == 1 and not {"wbar", "root_cutout"} & set(blade):
        vals, inside = _newton_annular(c, blade, check=False)
        return vals
    theta = collective_for_thrust_coefficient(
        c, model=model, collective_limits=COLLECTIVE_LIMITS, **blade
    )
    coef = trimmed_coefficients(c, theta, model=model, profile_drag_coefficient=0.0, **blade)
    return _quantities(theta, coef)


def _newton_annular(c: FloatArray, blade: dict, check: bool) -> tuple[Coefficients, NDArray]:
    """The annular rotor's hover trim by Newton per rotor (1-D ``c``,
    :func:`.annular_trim.annular_hover_trim`); the targets Newton does not settle are
    solved by the bracketed root finder, with ``check`` after checking them against
    the reachable range (outside: 0)."""
    with np.errstate(all="ignore"):  # a bad blade is reported by the trim's checks
        guess = _uniform_collective(
            c, blade["solidity"] * blade["lift_slope"] / 8.0, **_twist(blade)
        )[0]
    rows, done = annular_hover_trim(c, **blade, guess=guess, collective_limits=COLLECTIVE_LIMITS)
    vals = dict(zip(TRIM_ROWS, rows, strict=True))
    inside = np.ones(c.shape, dtype=bool)
    if not done.all():
        rest = np.flatnonzero(~done)
        sub = {k: _take(k, v, rest) for k, v in blade.items()}
        theta = np.zeros(rest.size)
        solve = np.ones(rest.size, dtype=bool)
        if check:
            c_lo, c_hi = reachable_thrust_coefficients(model="annular", **sub)
            solve = (c[rest] >= c_lo) & (c[rest] <= c_hi)
            inside[rest[~solve]] = False
        if np.any(solve):
            part = {k: _take(k, v, solve) for k, v in sub.items()}
            theta[solve] = collective_for_thrust_coefficient(
                c[rest[solve]], model="annular", collective_limits=COLLECTIVE_LIMITS, **part
            )
        at = coefficients_at(theta, model="annular", **sub)
        for q in TRIM_ROWS:
            vals[q][rest] = at[q]
        if not np.all(inside):
            for q in QUANTITIES:
                vals[q] = np.where(inside, vals[q], 0.0)
    return vals, inside


def _twist(blade: dict) -> dict:
    keys = ("twist_law", "twist", "twist_table_x", "twist_table")
    return {k: blade.get(k) for k in keys}


def reachable_thrust_coefficients(*, model: str, **blade: object) -> tuple[FloatArray, FloatArray]:
    """``C_T`` at the lowest and highest collective of :data:`COLLECTIVE_LIMITS` [-].

    Parameters
    ----------
    model : {"annular", "uniform"}
    **blade
        As :func:`coefficients_at`.
    """
    lo, hi = (
        rotor_coefficients(np.asarray(t), model=model, profile_drag_coefficient=0.0, **blade).C_T
        for t in COLLECTIVE_LIMITS
    )
    return lo, hi


def direct_trim(C_T: FloatArray, *, model: str, **blade: object) -> tuple[Coefficients, NDArray]:
    """The hover state of rotors at their thrust coefficients, computed directly.

    The annular model in hover: safeguarded Newton iterations per rotor on the
    quadrature model from the uniform-inflow collective, converged to rounding,
    then the model at the collective (the loop kernel of
    :func:`.annular_trim.annular_hover_trim`); a target Newton does not settle
    is checked against the reachable range and, inside it, solved by the
    bracketed root finder (:func:`.trim.collective_for_thrust_coefficient`,
    tolerance 1e-12 rad). The uniform model (and a tabulated twist with it): the
    root finder, with the inflow exact from ``C_T`` (:func:`.models.trimmed_coefficients`).

    Parameters
    ----------
    C_T : numpy.ndarray, 1-D
        Thrust coefficients [-].
    model : {"annular", "uniform"}
    **blade
        As :func:`coefficients_at`, scalars or 1-D like ``C_T`` (a tabulated
        twist ``(len(C_T), m)``).

    Returns
    -------
    coefficients : dict of str to numpy.ndarray
        :data:`QUANTITIES`, 0 where not reachable.
    inside : numpy.ndarray of bool
        Where a collective within :data:`COLLECTIVE_LIMITS` gives ``C_T``.
    """
    c = np.asarray(C_T, dtype=float)
    if model == "annular" and c.size and not {"wbar", "root_cutout"} & set(blade):
        return _newton_annular(c, blade, check=True)
    c_lo, c_hi = reachable_thrust_coefficients(model=model, **blade)
    inside = (c >= c_lo) & (c <= c_hi)
    vals = {q: np.zeros(c.shape) for q in QUANTITIES}
    if np.any(inside):
        sub = {k: _take(k, v, inside) for k, v in blade.items()}
        d = direct_coefficients(c[inside], model=model, **sub)
        for q in QUANTITIES:
            vals[q][inside] = d[q]
    return vals, inside


def _take(key: str, value: object, rows: NDArray) -> object:
    """Per-rotor blade values at ``rows`` (scalars, laws, the table's stations and a twist
    table of one row are shared)."""
    shared = key == "twist_table_x" or (key == "twist_table" and value.ndim == 1)
    if not isinstance(value, np.ndarray) or value.ndim == 0 or shared:
        return value
    return value[rows]


def uniform_hover_coefficients(
    C_T: FloatArray,
    solidity: FloatArray,
    lift_slope: FloatArray,
    twist_law: str,
    twist: FloatArray | None = None,
    twist_table_x: FloatArray | None = None,
    twist_table: FloatArray | None = None,
) -> Coefficients:
    """Uniform-inflow (Eq. 10 model) hover state in closed form from ``C_T``.

    With ``lambda = sign(C_T) sqrt(|C_T| / 2)`` (momentum, as
    :func:`.uniform.uniform_rotor_trimmed`) the disc-mean balance ``k (phi -
    lambda) = |lambda| lambda``, ``k = sigma a / 8``, gives ``phi``, and the pitch
    moment ``phi / 2 = theta0 / 3 + int twist(x) x^2 dx`` (``theta_tw / 4``
    linear, ``theta_h / 2`` hyperbolic, the table's integral) the collective.
    Equal to :func:`direct_coefficients` with the uniform model, whose collective
    is root-found to 1e-12 rad (tested).

    Parameters
    ----------
    C_T : numpy.ndarray
        Thrust coefficients [-].
    solidity, lift_slope : numpy.ndarray
        ``sigma`` [-], ``a`` [1/rad].
    twist_law : {"hyperbolic", "linear", "tabulated"}
    twist : numpy.ndarray, optional
        ``theta_h`` or ``theta_tw`` [rad].
    twist_table_x, twist_table : numpy.ndarray, optional
        A tabulated twist: stations ``(m,)`` [-], twist ``C_T.shape + (m,)`` [rad].

    Returns
    -------
    dict of str to numpy.ndarray
        :data:`QUANTITIES`.
    """
    k = solidity * lift_slope / 8.0
    theta0, lam, alam = _uniform_collective(C_T, k, twist_law, twist, twist_table_x, twist_table)
    phi_theta = 2.0 / 3.0
    D = k + 2.0 * alam
    ct = 2.0 * alam * lam
    ct_theta = 2.0 * k * phi_theta * (2.0 * alam) / D
    ct_w = 2.0 * k * (alam / D)
    return {
        "theta0": theta0,
        "C_T_theta0": ct_theta,
        "C_T_wbar": ct_w,
        "C_Qi": lam * ct,
        "C_Q_theta0": (k / D) * phi_theta * ct + lam * ct_theta,
        "C_Q_wbar": -(alam / D) * ct + lam * ct_w,
    }


def _uniform_collective(
    C_T: FloatArray,
    k: FloatArray,
    twist_law: str,
    twist: FloatArray | None = None,
    twist_table_x: FloatArray | None = None,
    twist_table: FloatArray | None = None,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The collective of :func:`uniform_hover_coefficients` [rad], with ``lambda`` and
    ``|lambda|`` [-] (``k = sigma a / 8`` [1/rad]; the other arguments as there)."""
    lam = np.sign(C_T) * np.sqrt(0.5 * np.abs(C_T))
    alam = np.abs(lam)
    phi = lam + alam * lam / k
    if twist_law == "hyperbolic":
        tw = 0.5 * twist
    elif twist_law == "linear":
        tw = 0.25 * twist
    else:
        tw = make_twist(twist_law, None, twist_table_x, twist_table).pitch_moment(
            np.zeros(np.shape(C_T)), np.zeros(np.shape(C_T))
        )
    return 3.0 * (0.5 * phi - tw), lam, alam
