"""What a per-rotor control vector does: its initial accelerations about the DC.

With the 8-state hover model in DC coordinates (:mod:`hoverlta.core.linear_model`)
the initial accelerations produced by a per-rotor control vector ``delta`` (3 n
controls, rotor by rotor: collective, longitudinal cyclic, lateral cyclic
[rad]) are ``a = [u_dot_DC, v_dot_DC, w_dot_DC, p_dot, q_dot, r_dot] = B6
delta``, ``B6 = B[:6]``, the rows of Table 2. This module names those six
accelerations and the pure directions, turns mixing and input names into
control vectors, evaluates ``B6 delta`` and gives the yaw rotation point
``x = -v_dot_DC / r_dot``. SI and radians (``docs/conventions.md``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.core.linear_model import ACCELERATIONS, CONTROLS

__all__ = ["DIRECTIONS", "mix_accelerations", "named_control_vector", "rotation_point"]

_ANGULAR = np.array([False, False, False, True, True, True])

#: Named pure accelerations: direction -> (row, sign). "vertical" is upward
#: (w_dot < 0, z down); the others positive along the body axes (side: right,
#: roll: right wing down, pitch: nose up, yaw: nose right).
DIRECTIONS: dict[str, tuple[str, float]] = {
    "longitudinal": ("u_dot", 1.0),
    "side": ("v_dot", 1.0),
    "vertical": ("w_dot", -1.0),
    "roll": ("p_dot", 1.0),
    "pitch": ("q_dot", 1.0),
    "yaw": ("r_dot", 1.0),
}


def _b6(analysis: HoverAnalysis, model: str) -> NDArray[np.float64]:
    if model not in ("paper", "coupled"):
        raise ValueError(f"model must be 'paper' or 'coupled', got {model!r}")
    _, b = analysis.state_space("coupled", model)
    return np.asarray(b[:6], dtype=float)


def _as_flat(analysis: HoverAnalysis, value: ArrayLike, what: str) -> NDArray[np.float64]:
    """A per-rotor control vector (n, 3) or (3 n,) as a flat (3 n,) array [rad]."""
    n = analysis.n
    arr = np.asarray(value, dtype=float)
    if arr.shape == (n, 3):
        arr = arr.reshape(-1)
    if arr.shape != (3 * n,):
        raise ValueError(f"{what} must have shape ({n}, 3) or ({3 * n},), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what} must be finite")
    return arr


def named_control_vector(analysis: HoverAnalysis, name: str) -> NDArray[np.float64]:
    """Flat per-rotor control vector (3 n,) [rad per unit] of a mixing or one input.

    Parameters
    ----------
    analysis : HoverAnalysis
    name : str
        A mixing name (Table 2's or the vehicle file's, see
        :meth:`HoverAnalysis.mixing_weights`) or a per-rotor input
        ``"<rotor>_<control>"`` (:attr:`HoverAnalysis.input_names`).

    Raises
    ------
    ValueError
        Unknown name, or a mixing this vehicle cannot form.
    """
    names = analysis.input_names
    if name in names:
        out = np.zeros(len(names))
        out[names.index(name)] = 1.0
        return out
    weights = analysis.mixing_weights()
    if name in weights:
        w = weights[name]
        if w is None:
            raise ValueError(
                f"{analysis.vehicle.name}: mixing {name!r} cannot be formed for this rotor layout"
            )
        return np.asarray(w, dtype=float).reshape(-1)
    dotted = name.replace(".", "_")
    if dotted != name and (dotted in names or dotted in weights):
        raise ValueError(f"unknown control {name!r}: inputs are named with '_', write {dotted!r}")
    raise ValueError(
        f"unknown control {name!r}: give a mixing ({', '.join(weights)}) or a per-rotor "
        f"input such as {names[0]!r} (rotors: {', '.join(analysis.vehicle.rotor_names)}; "
        f"controls: {', '.join(CONTROLS)})"
    )


def rotation_point(v_dot: float, r_dot: float) -> float | None:
    """Point ahead of the lateral DC with zero initial lateral acceleration [m].

    A point ``x`` ahead of the DC accelerates laterally at ``v_dot + x r_dot``
    at the first instant, so the vehicle starts to turn about
    ``x = -v_dot / r_dot``.

    Parameters
    ----------
    v_dot : float
        Initial lateral acceleration of the DC [m/s^2].
    r_dot : float
        Initial yaw acceleration [rad/s^2].

    Returns
    -------
    float or None
        ``x`` [m] (positive ahead of the DC); None without yaw acceleration.
    """
    if r_dot == 0.0 or not np.isfinite(r_dot):
        return None
    x = -float(v_dot) / float(r_dot)
    return 0.0 if abs(x) < 1e-9 else x  # rounding noise of a zero side force


def mix_accelerations(
    analysis: HoverAnalysis, mix: str | ArrayLike, model: str = "paper"
) -> dict[str, float]:
    """Initial accelerations of a mix (Table 2 row) [m/s^2, rad/s^2 per unit].

    Parameters
    ----------
    analysis : HoverAnalysis
    mix : str or array_like, shape (n, 3) or (3 n,)
        Mixing or input name, or per-rotor deflections [rad].
    model : {"paper", "coupled"}
    """
    vec = (
        named_control_vector(analysis, mix)
        if isinstance(mix, str)
        else _as_flat(analysis, mix, "mix")
    )
    a = _b6(analysis, model) @ vec
    return {k: float(a[i]) for i, k in enumerate(ACCELERATIONS)}
