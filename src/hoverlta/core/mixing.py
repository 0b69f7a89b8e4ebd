"""Control mixings: the paper's Table 2 rows for any rotor layout, and their accelerations.

A mixing is a per-rotor control deflection per unit of the mixing (collective
``theta0``, longitudinal cyclic ``B1``, lateral cyclic ``A1`` [rad per unit]).
Its control sensitivity -- the initial accelerations ``u_dot .. r_dot`` about
the DCs per unit mixing, a row of Table 2 -- is ``B w`` with the paper's input
matrix, computed here from its per-rotor columns
(:class:`hoverlta.core.linear_model.ControlColumns`) for many vehicles at once
(per-rotor arrays rotor-major ``(n, B)``). The paper defines its rows per
configuration; hoverlta states the rule behind each so that it applies to any
vehicle, and computes gearings from the model itself:

``longitudinal_cyclic``, ``collective``, ``lateral_cyclic``
    The same unit control on every rotor.
``geared_collective``
    Collective on all rotors, geared for zero pitch acceleration: the rotors
    whose collective pitches the nose up and those that pitch it down form two
    groups; the group with the larger pitch authority is scaled down by the
    ratio of the two (trirotor: tail rotor 0.79; quadrotor: front pair 0.5).
    Not formable when all rotors pitch the same way (birotor).
``differential_longitudinal_collective``
    Collective up on the rotors ahead of the DC, down on those behind, scaled
    so that the net heave acceleration is zero ("no net thrust"); the larger
    group is scaled down (trirotor: 0.46, 0.46, -1).
``differential_lateral_collective``
    Collective up on the left rotors (y < 0) and down on the right rotors,
    scaled for zero net heave; centre-line rotors take none.
``differential_cyclic``
    Yaw control: longitudinal cyclic forward on the left rotors and aft on the
    right rotors; centre-line rotors take lateral cyclic toward a nose-right
    moment (the trirotor's tail rotor).

A vehicle file's own mixings are per-rotor weights ``(n, 3)`` applied the same
way (:func:`accelerations`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.linear_model import ControlColumns

__all__ = [
    "CENTRE_TOL",
    "MIXINGS",
    "Mixing",
    "accelerations",
    "clean_accelerations",
    "standard_mixings",
    "weights_mixing",
]

MIXINGS = (
    "longitudinal_cyclic",
    "collective",
    "geared_collective",
    "differential_longitudinal_collective",
    "lateral_cyclic",
    "differential_lateral_collective",
    "differential_cyclic",
)

CENTRE_TOL = 1e-6
"""Rotors with ``|y|`` at or below this are on the centre line [m]."""

ROUNDING_RTOL = 1e-12
"""An acceleration at or below this fraction of its row's largest is rounding: 0 [-]."""

FloatArray = NDArray[np.float64]
Weight = FloatArray | float | None
"""A per-rotor weight: an array broadcastable to ``(n, B)``, ``1.0`` on every rotor, or
None (no such control)."""


@dataclass(frozen=True)
class Mixing:
    """Per-rotor weights of one mixing for a batch [rad per unit].

    Attributes
    ----------
    collective, longitudinal_cyclic, lateral_cyclic : numpy.ndarray or float or None
        Weight per rotor, broadcastable to ``(n, B)``; ``1.0``: the unit control on
        every (active) rotor; None: not used.
    available : numpy.ndarray of bool, shape (B,) or ()
        Where the layout can form the mixing.
    """

    collective: Weight
    longitudinal_cyclic: Weight
    lateral_cyclic: Weight
    available: NDArray[np.bool_]

    def per_rotor(self, active: NDArray[np.bool_]) -> FloatArray:
        """The weights as ``(n, 3, ...)`` (collective, B1, A1 per rotor) [rad per unit].

        Parameters
        ----------
        active : numpy.ndarray of bool, shape (n, ...)
            The real rotors (a weight ``1.0`` is 1 on them, 0 elsewhere).
        """
        act = np.asarray(active, dtype=float)
        cols = []
        for w in (self.collective, self.longitudinal_cyclic, self.lateral_cyclic):
            cols.append(np.zeros_like(act) if w is None else np.broadcast_to(w * act, act.shape))
        return np.stack(cols, axis=1)


def _two_group(
    effect: FloatArray, pos: NDArray, neg: NDArray, signed: bool, actf: FloatArray
) -> Mixing:
    """Collective on two rotor groups, geared so that their total effects balance.

    The group with the larger total ``effect`` (the q_dot or w_dot each rotor's
    unit collective gives) is scaled down by the ratio of the two totals, so
    that no weight exceeds 1; ``signed``: the second group's collective is
    opposite (a differential mixing). Not formable unless both groups act.
    """
    p_ = (effect * pos).sum(axis=0)
    n_ = (effect * neg).sum(axis=0)
    avail = (np.abs(p_) > 0) & (np.abs(n_) > 0)
    big = np.abs(p_) >= np.abs(n_)
    sp, sn = np.where(avail, p_, 1.0), np.where(avail, n_, 1.0)
    scale_p = np.where(big, np.abs(sn / sp), 1.0)
    scale_n = np.where(big, 1.0, np.abs(sp / sn))
    w = (np.where(pos, scale_p, 0.0) + np.where(neg, -scale_n if signed else scale_n, 0.0)) * actf
    return Mixing(w, None, None, avail)


def standard_mixings(
    c: ControlColumns,
    y: FloatArray,
    xi: FloatArray,
    active: NDArray[np.bool_],
    centre_tol: float = CENTRE_TOL,
) -> dict[str, Mixing]:
    """The Table 2 mixings of a batch, by the rules of this module.

    Parameters
    ----------
    c : ControlColumns
        Per-rotor columns of the paper's input matrix, ``(n, B)``.
    y : numpy.ndarray, shape (n, B) or (n, 1)
        Lateral hub positions from the CG [m] (0 for inactive rotors).
    xi : numpy.ndarray, shape (n, B)
        Hub positions ahead of the longitudinal DC, ``x + X_DC`` [m].
    active : numpy.ndarray of bool, shape (n, B) or (n, 1)
        The real rotors.
    centre_tol : float
        Rotors with ``|y|`` at or below this are on the centre line [m].

    Returns
    -------
    dict of str to Mixing
        In the order of :data:`MIXINGS`.
    """
    nb = np.broadcast_shapes(c.thrust.shape[1:], np.shape(xi)[1:])
    actf = np.asarray(active, dtype=float)
    always = np.ones(nb, dtype=bool)
    right, left = y > centre_tol, y < -centre_tol  # lateral group +1: left (y < 0)
    fwd, aft = xi > 0, xi < 0
    q_col, w_col = c.collective[2], c.collective[0]
    centre = ~(left | right)
    yaw_ok = np.any(active & ((np.abs(y) > centre_tol) | (np.abs(xi) > centre_tol)), axis=0)
    return {
        "longitudinal_cyclic": Mixing(None, 1.0, None, always),
        "collective": Mixing(1.0, None, None, always),
        "geared_collective": _two_group(q_col, q_col > 0, q_col < 0, False, actf),
        "differential_longitudinal_collective": _two_group(w_col, fwd, aft, True, actf),
        "lateral_cyclic": Mixing(None, None, 1.0, always),
        "differential_lateral_collective": _two_group(w_col, left, right, True, actf),
        "differential_cyclic": Mixing(
            None,
            (left.astype(float) - right) * actf,
            (np.where(centre & fwd, 1.0, 0.0) - (centre & aft)) * actf,
            yaw_ok,
        ),
    }


def weights_mixing(weights: FloatArray) -> Mixing:
    """A mixing of per-rotor weights ``(n, 3)`` (a vehicle file's), the same for a batch.

    Parameters
    ----------
    weights : numpy.ndarray, shape (n, 3)
        Collective, longitudinal cyclic, lateral cyclic per rotor [rad per unit].
    """
    w = np.asarray(weights, dtype=float)
    return Mixing(w[:, 0, None], w[:, 1, None], w[:, 2, None], np.ones((), dtype=bool))


def _sum(w: Weight, x: FloatArray, axis: int = 0) -> FloatArray | None:
    if w is None:
        return None
    if isinstance(w, float) and w == 1.0:
        return x.sum(axis=axis)
    return (x * w).sum(axis=axis)


def _add(a, b):
    return b if a is None else a if b is None else a + b


def accelerations(c: ControlColumns, m: Mixing) -> dict[str, FloatArray]:
    """Initial accelerations about the DCs per unit of a mixing (a row of Table 2).

    Parameters
    ----------
    c : ControlColumns
    m : Mixing

    Returns
    -------
    dict of str to numpy.ndarray, shape (B,)
        Those of :data:`hoverlta.core.linear_model.ACCELERATIONS` the mixing can
        produce in the paper's model (the others are exactly zero and absent)
        [m/s^2, rad/s^2 per unit].
    """
    wc, wb, wa = m.collective, m.longitudinal_cyclic, m.lateral_cyclic
    col = _sum(wc, c.collective, axis=1)  # (4, B)
    if col is None:
        col = (None, None, None, None)
    u = _sum(wb, c.thrust)
    v = _sum(wa, c.thrust)
    out = {
        "u_dot": None if u is None else u * c.inv_mx,
        "v_dot": None if v is None else v * c.inv_my,
        "w_dot": col[0],
        "p_dot": _add(col[1], _sum(wa, c.lat_p)),
        "q_dot": _add(col[2], _sum(wb, c.lon_q)),
    }
    if wb is not None and wa is not None and not isinstance(wb, float):
        r_cyc = (wb * c.lon_r + wa * c.lat_r).sum(axis=0)
    else:
        r_cyc = _add(_sum(wb, c.lon_r), _sum(wa, c.lat_r))
    out["r_dot"] = _add(col[3], r_cyc)
    return {k: v for k, v in out.items() if v is not None}


def clean_accelerations(acc: dict[str, FloatArray]) -> dict[str, FloatArray]:
    """Accelerations with rounding noise set to 0.

    Parameters
    ----------
    acc : dict of str to numpy.ndarray, shape (B,)
        As :func:`accelerations`.

    Returns
    -------
    dict of str to numpy.ndarray, shape (B,)
        The same keys; an entry at or below :data:`ROUNDING_RTOL` of the largest of
        its row (the six accelerations of one vehicle) is 0: a mixing's cancelling
        contributions leave ~1e-17, not a control power.
    """
    keys = list(acc)
    values = [acc[k] for k in keys]
    if len({np.shape(v) for v in values}) > 1:
        values = np.broadcast_arrays(*values)
    stacked = np.stack(values)
    mag = np.abs(stacked)
    stacked[mag <= ROUNDING_RTOL * mag.max(axis=0)] = 0.0
    return dict(zip(keys, stacked, strict=True))
