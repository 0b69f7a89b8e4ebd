"""Steady translation with quadratic hull drag (Fig. 4 of the paper).

Two force balances of the hovering airship, both with hull cross-flow drag
``0.5 rho C_D S V |V|``:

- vertical: a collective change on all rotors gives a steady climb or descent
  where the change in rotor thrust, including its damping with shaft velocity,
  is balanced by hull drag;
- lateral: lateral cyclic tilts the rotor thrust; the side force holds the
  vehicle against a steady lateral gust (the paper: 10 deg of lateral cyclic
  balances a 6.5-knot gust at full payload), which calibrates ``C_D S``.

Signs follow ``docs/conventions.md`` (z down, thrust along -z, w > 0 down).
Derivations are in ``docs/responses.md``.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "balanced_gust_speed",
    "cyclic_side_force",
    "drag_area_from_gust",
    "spheroid_frontal_area",
    "spheroid_planform_area",
    "steady_vertical_velocity",
]


def _finite(name: str, value: ArrayLike) -> NDArray[np.float64]:
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def _non_negative(name: str, value: ArrayLike) -> NDArray[np.float64]:
    arr = _finite(name, value)
    if np.any(arr < 0.0):
        raise ValueError(f"{name} must be non-negative, got a minimum of {arr.min():g}")
    return arr


def _positive(name: str, value: ArrayLike) -> NDArray[np.float64]:
    arr = _finite(name, value)
    if np.any(arr <= 0.0):
        raise ValueError(f"{name} must be positive, got a minimum of {arr.min():g}")
    return arr


def spheroid_planform_area(length: ArrayLike, diameter: ArrayLike) -> NDArray[np.float64]:
    """Planform (side-view) area of a prolate spheroid, ``pi/4 L D``.

    The reference area for cross-flow drag in lateral and vertical motion of
    the hull (an ellipse of axes L and D).

    Parameters
    ----------
    length : float or array_like
        Hull length L [m].
    diameter : float or array_like
        Maximum hull diameter D [m].

    Returns
    -------
    ndarray
        Planform area [m^2].
    """
    return 0.25 * np.pi * _non_negative("length", length) * _non_negative("diameter", diameter)


def spheroid_frontal_area(diameter: ArrayLike) -> NDArray[np.float64]:
    """Frontal (cross-section) area of a body of revolution, ``pi/4 D^2``.

    Parameters
    ----------
    diameter : float or array_like
        Maximum hull diameter D [m].

    Returns
    -------
    ndarray
        Frontal area [m^2].
    """
    return 0.25 * np.pi * _non_negative("diameter", diameter) ** 2


def steady_vertical_velocity(
    T_theta_total: ArrayLike,
    T_w_total: ArrayLike,
    delta_theta0: ArrayLike,
    rho: ArrayLike,
    drag_coefficient: ArrayLike,
    reference_area: ArrayLike,
) -> NDArray[np.float64]:
    """Steady vertical velocity after a collective change on all rotors (Fig. 4).

    The rotor thrust change ``sum T_theta dtheta0 + sum T_w w`` acts along -z
    and hull drag ``0.5 rho C_D S |w| w`` opposes the motion, so the z-force
    balance is ``sum T_w w + 0.5 rho C_D S |w| w = -sum T_theta dtheta0``.
    Its left side increases monotonically in w, so the root is unique, with
    the sign of the right side; the closed form is
    ``w = sign(F) 2 |F| / (T_w + sqrt(T_w^2 + 2 rho C_D S |F|))``,
    ``F = -sum T_theta dtheta0``, which tends to ``F / T_w`` without drag
    (the paper's ~14 ft/s per deg, Eq. 10's 3/4 ratio) and to
    ``sqrt(|F| / (0.5 rho C_D S))`` without rotor damping.

    Parameters
    ----------
    T_theta_total : float or array_like
        Sum over rotors of dT/dtheta0 [N/rad] (> 0: more collective, more thrust).
    T_w_total : float or array_like
        Sum over rotors of dT/dw_s [N s/m], >= 0 (descending raises thrust).
    delta_theta0 : float or array_like
        Collective change on all rotors [rad] (> 0: up).
    rho : float or array_like
        Air density [kg/m^3], > 0.
    drag_coefficient : float or array_like
        Hull cross-flow drag coefficient C_D [-], >= 0.
    reference_area : float or array_like
        Area on which C_D is based [m^2], >= 0 (the planform area for a hull
        moving vertically, `spheroid_planform_area`).

    Returns
    -------
    ndarray
        Steady vertical velocity w [m/s], positive down (w < 0: climb).

    Raises
    ------
    ValueError
        For non-finite input, negative T_w, density, drag coefficient or area,
        or where neither rotor damping nor drag is present (no steady state).
    """
    F = -_finite("T_theta_total", T_theta_total) * _finite("delta_theta0", delta_theta0)
    a = _non_negative("T_w_total", T_w_total)
    k = 0.5 * _positive("rho", rho) * _non_negative("drag_coefficient", drag_coefficient)
    k = k * _non_negative("reference_area", reference_area)
    a, k, F = np.broadcast_arrays(a, k, F)
    if np.any((a == 0.0) & (k == 0.0)):
        raise ValueError("no steady vertical velocity: T_w_total and the drag area are both zero")
    denominator = a + np.sqrt(a * a + 4.0 * k * np.abs(F))  # 0 only where F = 0 = a
    magnitude = 2.0 * np.abs(F) / np.where(denominator > 0.0, denominator, 1.0)
    return np.sign(F) * magnitude


def cyclic_side_force(
    thrust: ArrayLike,
    delta_A1: ArrayLike,
    form: Literal["small_angle", "sin", "tan"] = "small_angle",
) -> NDArray[np.float64]:
    """In-plane (side) force of rotors with lateral cyclic, per element.

    ``"small_angle"``: ``T delta_A1``, the linear model's force (Table 2
    footnote a; the default, consistent with Eqs. 8-9). ``"sin"``: ``T
    sin(delta_A1)``, the exact tilt of a thrust vector of fixed magnitude.
    ``"tan"``: ``T tan(delta_A1)``, the side force when collective is raised to
    keep the vertical component T (payload still carried). At 10 deg these
    differ from the default by -0.5 % and +1.0 %. Sum over the rotor axis
    yourself for the total.

    Parameters
    ----------
    thrust : float or array_like, shape (..., n_rotors)
        Trim rotor thrust T [N] (its vertical component for ``"tan"``).
    delta_A1 : float or array_like
        Lateral cyclic [rad] (> 0 tilts the thrust right, +y).
    form : {"small_angle", "sin", "tan"}
        Which relation to use.

    Returns
    -------
    ndarray
        Side force along +y [N], broadcast shape of the inputs.
    """
    T = _finite("thrust", thrust)
    delta = _finite("delta_A1", delta_A1)
    if form == "small_angle":
        return T * delta
    if form == "sin":
        return T * np.sin(delta)
    if form == "tan":
        if np.any(np.abs(delta) >= 0.5 * np.pi):
            raise ValueError("delta_A1 must be below 90 deg in magnitude for form='tan'")
        return T * np.tan(delta)
    raise ValueError(f"form must be 'small_angle', 'sin' or 'tan', got {form!r}")


def balanced_gust_speed(
    side_force: ArrayLike,
    rho: ArrayLike,
    drag_coefficient: ArrayLike,
    reference_area: ArrayLike,
) -> NDArray[np.float64]:
    """Steady lateral speed at which hull cross-flow drag balances a side force (Fig. 4).

    ``Y = 0.5 rho C_D S V |V|``, so ``V = sign(Y) sqrt(2 |Y| / (rho C_D S))``.
    V is the vehicle's steady lateral velocity relative to the air: in still
    air it drifts at V; equivalently it holds station in a gust of speed |V|
    blowing toward -sign(Y) (a side force to the right holds against a wind
    from the right).

    Parameters
    ----------
    side_force : float or array_like
        Total side force Y [N], e.g. the sum of `cyclic_side_force` over rotors.
    rho : float or array_like
        Air density [kg/m^3], > 0.
    drag_coefficient : float or array_like
        Hull cross-flow drag coefficient C_D [-], >= 0.
    reference_area : float or array_like
        Area on which C_D is based [m^2], >= 0 (planform area for the hull).

    Returns
    -------
    ndarray
        Lateral velocity V [m/s], with the sign of the side force.

    Raises
    ------
    ValueError
        For non-finite or negative parameters, or a nonzero side force with
        zero drag area (no steady speed).
    """
    Y = _finite("side_force", side_force)
    drag_area = _non_negative("drag_coefficient", drag_coefficient) * _non_negative(
        "reference_area", reference_area
    )
    k = 0.5 * _positive("rho", rho) * drag_area
    Y, k = np.broadcast_arrays(Y, k)
    if np.any((k == 0.0) & (Y != 0.0)):
        raise ValueError("zero drag area: no steady lateral speed balances a nonzero side force")
    with np.errstate(invalid="ignore", divide="ignore"):
        speed = np.where(Y == 0.0, 0.0, np.sqrt(np.abs(Y) / np.where(k > 0.0, k, 1.0)))
    return np.sign(Y) * speed


def drag_area_from_gust(
    side_force: ArrayLike, gust_speed: ArrayLike, rho: ArrayLike
) -> NDArray[np.float64]:
    """Cross-flow drag area ``C_D S`` implied by a side force holding a gust.

    Inverse of `balanced_gust_speed`: ``C_D S = 2 |Y| / (rho V^2)``. With the
    paper's claim (10 deg of lateral cyclic on 10,000 lb of total thrust holds
    a 6.5-knot gust) and the small-angle side force this gives about
    1.13e3 m^2 (1.22e4 ft^2), i.e. C_D ~ 0.65 on the hull planform area.

    Parameters
    ----------
    side_force : float or array_like
        Side force Y [N] (magnitude used).
    gust_speed : float or array_like
        Steady lateral gust speed V [m/s] (magnitude used), nonzero.
    rho : float or array_like
        Air density [kg/m^3], > 0.

    Returns
    -------
    ndarray
        Drag area C_D S [m^2].
    """
    Y = _finite("side_force", side_force)
    V = _finite("gust_speed", gust_speed)
    if np.any(V == 0.0):
        raise ValueError("gust_speed must be nonzero to infer a drag area")
    return 2.0 * np.abs(Y) / (_positive("rho", rho) * V * V)
