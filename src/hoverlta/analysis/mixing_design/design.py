"""Control mixing design: solve for a per-rotor mix giving desired accelerations.

The paper's conclusion 5 ("controls should be mixed such that zero moment is
produced about the vehicle dynamic center") made into a tool. With the
8-state hover model in DC coordinates (:mod:`hoverlta.core.linear_model`) the
initial accelerations produced by a per-rotor control vector ``delta`` (3 n
controls, rotor by rotor: collective, longitudinal cyclic, lateral cyclic
[rad]) are

    a = [u_dot_DC, v_dot_DC, w_dot_DC, p_dot, q_dot, r_dot] = B6 delta,

``B6 = B[:6]``, the rows of Table 2. Designing a mix is solving ``B6 delta =
a*`` for a desired ``a*`` on the rows the user constrains, over a chosen set of
design variables (each a per-rotor control, or a tied group of them):

    delta = base + C c,    minimise  || W (B6 C c - (a* - B6 base)) ||_2

restricted to the constrained rows, with ``W`` weighting the angular rows by a
length (so that residuals in m/s^2 and rad/s^2 are comparable: an angular
acceleration times the length is the tangential acceleration at that radius).

- Exact where possible: the minimum-norm solution ``c = (W B6 C)^+ W r``
  (Moore-Penrose pseudo-inverse); exact when its residual vanishes to
  rounding.
- Otherwise, or when it violates the control limits, the bounded least-squares
  best mix by :func:`scipy.optimize.lsq_linear` with ``|c_j| <= limit``.

The result reports the mix, the achieved accelerations, the residual on every
constrained row, whether the mix is exact, and the yaw rotation point (the
point ahead of the lateral DC whose initial lateral acceleration is zero,
``x = -v_dot_DC / r_dot``); :mod:`hoverlta.paper.mixing_statements`
regenerates the paper's statements about mixing (Table 2 gearings, the
trirotor and quadrotor yaw mixes and rotation points) with this tool.
Everything is SI and radians (``docs/conventions.md``); the derivation is in
``docs/mixing-design.md``.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.analysis.mixing_design.accelerations import (
    _ANGULAR,
    DIRECTIONS,
    _as_flat,
    _b6,
    named_control_vector,
    rotation_point,
)
from hoverlta.analysis.rows import finite_or_none
from hoverlta.core.linear_model import ACCELERATIONS, CONTROLS

__all__ = ["MixDesign", "design_mix"]

_EXACT_RTOL = 1e-9


def _columns(
    analysis: HoverAnalysis, controls: Sequence[str | ArrayLike] | None
) -> tuple[NDArray[np.float64], list[str]]:
    """Design-variable columns (3 n, k), each normalised to a largest weight of 1."""
    names = analysis.input_names
    if controls is None:
        return np.eye(len(names)), list(names)
    if isinstance(controls, str):
        controls = [controls]
    cols: list[NDArray] = []
    labels: list[str] = []
    for item in controls:
        if isinstance(item, str):
            matched = [nm for nm in names if fnmatch.fnmatchcase(nm, item)]
            if matched and item not in analysis.mixing_weights():
                for nm in matched:
                    if nm not in labels:
                        cols.append(named_control_vector(analysis, nm))
                        labels.append(nm)
                continue
            vec = named_control_vector(analysis, item)
            label = item
        else:
            vec = _as_flat(analysis, item, "a control column")
            label = f"column {len(labels)}"
        peak = float(np.max(np.abs(vec)))
        if peak == 0.0:
            raise ValueError(f"control {label!r} moves no control")
        cols.append(vec / peak)
        labels.append(label)
    if not cols:
        raise ValueError("no design variables: 'controls' matched no input")
    return np.stack(cols, axis=-1), labels


def _target(want, free: Sequence[str]) -> tuple[NDArray[np.float64], NDArray[np.bool_], bool]:
    """Desired accelerations (6,), the constrained-row mask and whether it is a direction."""
    for f in free:
        if f not in ACCELERATIONS:
            raise ValueError(f"free: unknown acceleration {f!r} (use {', '.join(ACCELERATIONS)})")
    constrained = np.array([a not in free for a in ACCELERATIONS])
    target = np.zeros(6)
    if isinstance(want, str):
        key = want.strip()
        sign = -1.0 if key.startswith("-") else 1.0
        key = key.lstrip("+-")
        if key not in DIRECTIONS:
            raise ValueError(
                f"unknown direction {want!r}: use {', '.join(DIRECTIONS)} (optionally "
                "with a leading '-'), or give accelerations such as {'r_dot': 0.01}"
            )
        row, s = DIRECTIONS[key]
        i = ACCELERATIONS.index(row)
        if not constrained[i]:
            raise ValueError(f"the requested direction's acceleration {row} cannot be free")
        target[i] = sign * s
        return target, constrained, True
    if isinstance(want, Mapping):
        for k, v in want.items():
            if k not in ACCELERATIONS:
                raise ValueError(f"unknown acceleration {k!r} (use {', '.join(ACCELERATIONS)})")
            if k in free:
                raise ValueError(f"{k} is both requested and free")
            target[ACCELERATIONS.index(k)] = float(v)
    else:
        arr = np.asarray(want, dtype=float)
        if arr.shape != (6,):
            raise ValueError(
                f"want must be a direction, a mapping or a 6-vector {ACCELERATIONS}, "
                f"got shape {arr.shape}"
            )
        target = arr.copy()
    if not np.all(np.isfinite(target)):
        raise ValueError("desired accelerations must be finite")
    return target, constrained, False


@dataclass(frozen=True)
class MixDesign:
    """A designed control mix and what it achieves (SI, radians).

    Attributes
    ----------
    vehicle : str
    model : str
        ``"paper"`` (Eqs. 8-9, Table 2) or ``"coupled"``.
    input_names : tuple of str
        Per-rotor inputs, rotor by rotor.
    mix : numpy.ndarray, shape (n, 3)
        Per-rotor deflections [rad] (collective, longitudinal and lateral
        cyclic), including ``base``. For a named direction: per unit of the
        mix, normalised so that the largest deflection is 1 (or ``limit``).
    variables : tuple of str
        Design variables (per-rotor inputs or tied mixings).
    coefficients : numpy.ndarray, shape (k,)
        Value of each design variable [rad].
    target : numpy.ndarray, shape (6,)
        Desired accelerations [m/s^2, rad/s^2]; NaN on free rows. For a
        direction, the target along the achieved magnitude.
    achieved : numpy.ndarray, shape (6,)
        ``B6 mix`` [m/s^2, rad/s^2] (all rows).
    residual : numpy.ndarray, shape (6,)
        ``achieved - target`` on constrained rows; NaN on free rows.
    free : tuple of str
        Rows left unconstrained.
    exact : bool
        The constrained rows are met to rounding (relative 1e-9).
    limited : bool
        Control limits were active (bounded least squares used).
    method : str
        ``"pseudo-inverse"`` or ``"lsq_linear"``.
    length_scale : float
        Weight of the angular rows in the least-squares norm [m].
    limit : float or None
        Bound on each design variable [rad].
    direction : str or None
        The named direction, if one was asked for.
    rotation_point : float or None
        ``-v_dot / r_dot`` ahead of the lateral DC [m] (None without yaw).
    note : str
    """

    vehicle: str
    model: str
    input_names: tuple[str, ...]
    mix: NDArray[np.float64]
    variables: tuple[str, ...]
    coefficients: NDArray[np.float64]
    target: NDArray[np.float64]
    achieved: NDArray[np.float64]
    residual: NDArray[np.float64]
    free: tuple[str, ...]
    exact: bool
    limited: bool
    method: str
    length_scale: float
    limit: float | None
    direction: str | None
    rotation_point: float | None
    note: str = ""
    rotor_names: tuple[str, ...] = field(default=())

    def accelerations(self) -> dict[str, float]:
        """Achieved accelerations by name [m/s^2, rad/s^2]."""
        return {k: float(self.achieved[i]) for i, k in enumerate(ACCELERATIONS)}

    def to_dict(self) -> dict:
        """JSON-ready dictionary (SI, radians; NaN as None)."""

        def vec(a: NDArray) -> dict[str, float | None]:
            return {k: finite_or_none(a[i]) for i, k in enumerate(ACCELERATIONS)}

        return {
            "vehicle": self.vehicle,
            "model": self.model,
            "units": "SI; controls in rad, accelerations in m/s^2 and rad/s^2",
            "direction": self.direction,
            "mix": {
                r: {c: float(self.mix[i, j]) for j, c in enumerate(CONTROLS)}
                for i, r in enumerate(self.rotor_names)
            },
            "variables": dict(zip(self.variables, map(float, self.coefficients), strict=True)),
            "target": vec(self.target),
            "achieved": vec(self.achieved),
            "residual": vec(self.residual),
            "free": list(self.free),
            "exact": self.exact,
            "limited": self.limited,
            "method": self.method,
            "length_scale": self.length_scale,
            "limit": self.limit,
            "rotation_point": finite_or_none(self.rotation_point),
            "note": self.note,
        }


def design_mix(
    analysis: HoverAnalysis,
    want: str | Mapping[str, float] | ArrayLike,
    *,
    free: Sequence[str] = (),
    controls: Sequence[str | ArrayLike] | str | None = None,
    base: str | ArrayLike | None = None,
    limit: float | None = None,
    model: str = "paper",
    length_scale: float | None = None,
    maximize: bool = False,
) -> MixDesign:
    """Per-rotor control mix producing the desired initial accelerations about the DC.

    Solves ``B6 (base + C c) = a*`` on the constrained rows (see the module
    docstring): minimum-norm exact solution by pseudo-inverse where one
    exists within the limits, else bounded least squares
    (:func:`scipy.optimize.lsq_linear`, ``|c_j| <= limit``).

    Parameters
    ----------
    analysis : HoverAnalysis
    want : str, mapping or array_like, shape (6,)
        A direction of :data:`DIRECTIONS` (``"yaw"``: pure yaw, every other
        constrained acceleration zero; a leading ``"-"`` reverses it); or
        desired accelerations ``{"r_dot": 0.001}`` [m/s^2, rad/s^2] with
        unnamed rows zero; or the 6-vector ``[u_dot, v_dot, w_dot, p_dot,
        q_dot, r_dot]``.
    free : sequence of str
        Accelerations left unconstrained (e.g. ``("r_dot",)``).
    controls : sequence of str or array_like, optional
        Design variables; default every per-rotor input. Strings are input
        names (``"tail_lateral_cyclic"``), glob patterns over them
        (``"*_collective"``: each rotor's collective separately) or mixing
        names (one tied variable, e.g. ``"lateral_cyclic"``); arrays (n, 3)
        are tied columns. Tied columns are scaled to a largest weight of 1.
    base : str or array_like, optional
        A fixed part of the mix (a mixing or input name, 1 rad of it, or
        per-rotor deflections [rad]) to which the design adds (e.g. the
        differential cyclic, to which lateral cyclic is added).
    limit : float, optional
        Bound on each design variable [rad] (e.g. ``radians(10)``). With a
        direction the mix is scaled so its largest variable equals the limit.
    model : {"paper", "coupled"}
        Which B: the paper's (Table 2) or the coupled model's.
    length_scale : float, optional
        Weight of the angular rows [m]; default half the hull length (the
        tangential acceleration at the hull's ends), 1 m without a hull.
    maximize : bool
        With a direction and a limit: instead of the scaled minimum-norm mix,
        the largest pure acceleration along the direction within the limits
        (a linear program, :func:`scipy.optimize.linprog`: maximise the
        direction's row subject to the other constrained rows being zero and
        ``|c_j| <= limit``).

    Returns
    -------
    MixDesign

    Raises
    ------
    ValueError
        Unknown names, inconsistent requests, or a direction no variable can
        produce.
    """
    b6 = _b6(analysis, model)
    target, constrained, is_direction = _target(want, tuple(free))
    if is_direction and base is not None:
        raise ValueError("a named direction cannot be combined with a base mix")
    cols, labels = _columns(analysis, controls)
    if limit is not None and not (np.isfinite(limit) and limit > 0.0):
        raise ValueError("limit must be positive and finite")
    if length_scale is None:
        hull_length = float(getattr(analysis.vehicle.hull, "length", 0.0) or 0.0)
        length_scale = 0.5 * hull_length if hull_length > 0.0 else 1.0
    if not (np.isfinite(length_scale) and length_scale > 0.0):
        raise ValueError("length_scale must be positive")
    w = np.where(_ANGULAR, length_scale, 1.0)[constrained]
    base_vec = np.zeros(b6.shape[1])
    if base is not None:
        base_vec = (
            named_control_vector(analysis, base)
            if isinstance(base, str)
            else _as_flat(analysis, base, "base")
        )

    G = (b6 @ cols)[constrained] * w[:, None]  # weighted design matrix (m, k)
    rhs = (target - b6 @ base_vec)[constrained] * w
    c = np.linalg.pinv(G, rcond=1e-12) @ rhs

    def is_exact(coef: NDArray) -> bool:
        size = max(float(np.linalg.norm(rhs)), float(np.linalg.norm(G, 2) * np.linalg.norm(coef)))
        return bool(np.linalg.norm(G @ coef - rhs) <= _EXACT_RTOL * size)

    def is_exact_rows(coef: NDArray, rows: NDArray) -> bool:
        size = float(np.linalg.norm(G, 2) * np.linalg.norm(coef))
        return bool(rows.size == 0 or np.linalg.norm(rows @ coef) <= _EXACT_RTOL * size)

    exact = is_exact(c)
    method, limited, note = "pseudo-inverse", False, ""

    if maximize and not (is_direction and limit is not None):
        raise ValueError("maximize needs a named direction and a limit")
    if maximize:
        from scipy.optimize import linprog  # only here: responses import this module

        i = int(np.flatnonzero(target)[0])
        rows = np.flatnonzero(constrained)
        k = int(np.flatnonzero(rows == i)[0])
        others = np.delete(G, k, axis=0)
        lp = linprog(-np.sign(target[i]) * G[k], A_eq=others if others.size else None,
                     b_eq=np.zeros(others.shape[0]) if others.size else None,
                     bounds=[(-limit, limit)] * G.shape[1], method="highs")  # fmt: skip
        if lp.status != 0 or -lp.fun <= 1e-12 * float(np.linalg.norm(G[k])) * limit:
            raise ValueError(
                f"{analysis.vehicle.name}: the chosen controls produce no pure {want} acceleration"
            )
        c = lp.x
        exact = is_exact_rows(c, others)
        method, limited = "linprog", True
        note = (
            "direction: largest pure acceleration within the limits (linear program; "
            "one optimal vertex, the optimal mix need not be unique)"
        )
    elif is_direction:
        peak = float(np.max(np.abs(c)))
        i = int(np.flatnonzero(target)[0])
        along = float((b6 @ (cols @ c))[i] * target[i])
        if peak == 0.0 or along <= 0.0:
            raise ValueError(
                f"{analysis.vehicle.name}: the chosen controls produce no {want} acceleration"
            )
        c = c * ((limit if limit is not None else 1.0) / peak)
        note = "direction: minimum-norm mix scaled to a largest variable of " + (
            "the limit" if limit is not None else "1 rad (per unit of the mix)"
        )
        if not exact:
            note += "; no exact pure mix: least-squares best (see the residuals)"
    elif limit is not None and (not exact or np.max(np.abs(c)) > limit * (1 + 1e-12)):
        from scipy.optimize import lsq_linear

        res = lsq_linear(G, rhs, bounds=(-limit, limit), method="bvls", tol=1e-14)
        c = res.x
        method, limited = "lsq_linear", True
        exact = is_exact(c)
        note = "bounded least squares: " + (
            "exact within limits" if exact else "best within limits"
        )
    elif not exact:
        note = "no exact mix: least-squares minimum-norm best mix"

    mix = base_vec + cols @ c
    mix = np.where(np.abs(mix) <= 1e-12 * np.max(np.abs(mix)), 0.0, mix)  # rounding noise
    achieved = b6 @ mix
    weighted = np.abs(achieved) * np.where(_ANGULAR, length_scale, 1.0)
    achieved = np.where(weighted <= 1e-12 * np.max(weighted), 0.0, achieved)  # rounding noise
    if is_direction:
        i = int(np.flatnonzero(target)[0])
        target = np.where(constrained, 0.0, np.nan)
        target[i] = achieved[i]
    else:
        target = np.where(constrained, target, np.nan)
    residual = np.where(constrained, achieved - np.nan_to_num(target), np.nan)
    residual = np.where(np.abs(residual) * np.where(_ANGULAR, length_scale, 1.0)
                        <= 1e-12 * np.max(weighted), 0.0, residual)  # fmt: skip
    return MixDesign(
        vehicle=analysis.vehicle.name,
        model=model,
        input_names=tuple(analysis.input_names),
        mix=mix.reshape(analysis.n, 3),
        variables=tuple(labels),
        coefficients=np.asarray(c, dtype=float),
        target=target,
        achieved=achieved,
        residual=residual,
        free=tuple(free),
        exact=exact,
        limited=limited,
        method=method,
        length_scale=float(length_scale),
        limit=limit,
        direction=want if is_direction else None,
        rotation_point=rotation_point(achieved[1], achieved[5]),
        note=note,
        rotor_names=tuple(analysis.vehicle.rotor_names),
    )
