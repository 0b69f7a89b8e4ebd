"""Named control mixings of the paper's Table 2, defined for any rotor layout.

A mixing is a vector of per-rotor control deflections per unit of the mixing
(inputs ordered rotor by rotor: collective, longitudinal cyclic, lateral
cyclic; see :func:`hoverlta.core.linear_model.rotor_controls`). The paper
defines its rows per configuration; hoverlta states the rule behind each so
that it applies to any vehicle, and computes gearings from the model itself:

``longitudinal_cyclic``, ``collective``, ``lateral_cyclic``
    The same unit control on every rotor.
``geared_collective``
    Collective on all rotors, geared for zero pitch acceleration: the rotors
    whose collective pitches the nose up and those that pitch it down form two
    groups; the group with the larger pitch authority is scaled down by the
    ratio of the two (trirotor: tail rotor 0.73; quadrotor: front pair 0.5).
    Not formable when all rotors pitch the same way (birotor).
``differential_longitudinal_collective``
    Collective up on the nose-up group, down on the nose-down group, scaled so
    that the net heave acceleration is zero ("no net thrust"); the larger group
    is scaled down (trirotor: 0.5, 0.5, -1).
``differential_lateral_collective``
    Collective up on the left rotors (y < 0) and down on the right rotors,
    scaled for zero net heave; centre-line rotors take none.
``differential_cyclic``
    Yaw control: longitudinal cyclic forward on the left rotors and aft on the
    right rotors; centre-line rotors take lateral cyclic toward a nose-right
    moment (the trirotor's tail rotor).

All functions work on a leading batch dimension.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

MIXINGS = (
    "longitudinal_cyclic",
    "collective",
    "geared_collective",
    "differential_longitudinal_collective",
    "lateral_cyclic",
    "differential_lateral_collective",
    "differential_cyclic",
)

_COL, _LON, _LAT = 0, 1, 2
_W_DOT, _Q_DOT = 2, 4  # rows of the 8-state B


def _two_group(effect: NDArray, signs: NDArray, active: NDArray) -> tuple[NDArray, NDArray]:
    """Gearing of two rotor groups whose total effects balance.

    Parameters
    ----------
    effect : numpy.ndarray, shape (..., n)
        What each rotor's unit control produces (e.g. its q_dot) [SI per rad].
    signs : numpy.ndarray, shape (..., n)
        Group of each rotor: +1, -1, or 0 (in neither group).
    active : numpy.ndarray of bool, shape (..., n)
        Real rotors.

    Returns
    -------
    weights : numpy.ndarray, shape (..., n)
        Non-negative gearing per rotor: 1 in the group with the smaller total
        effect, the ratio of the two totals in the other, so that the groups'
        total effects are equal in magnitude and no weight exceeds 1.
    ok : numpy.ndarray of bool, shape (...)
        Whether both groups exist (else the mixing cannot be formed).
    """
    pos = np.where((signs > 0) & active, effect, 0.0).sum(axis=-1)
    neg = np.where((signs < 0) & active, effect, 0.0).sum(axis=-1)
    ok = (np.abs(pos) > 0) & (np.abs(neg) > 0)
    big_pos = np.abs(pos) >= np.abs(neg)
    safe_pos = np.where(ok, pos, 1.0)
    safe_neg = np.where(ok, neg, 1.0)
    scale_pos = np.where(big_pos, np.abs(safe_neg / safe_pos), 1.0)
    scale_neg = np.where(big_pos, 1.0, np.abs(safe_pos / safe_neg))
    w = np.where(signs > 0, scale_pos[..., None], np.where(signs < 0, scale_neg[..., None], 0.0))
    return np.where(active, w, 0.0), ok


def standard_mixings(
    B: NDArray, y: NDArray, x_rel_dc: NDArray, active: NDArray, centre_tol: float = 1e-6
) -> tuple[NDArray, NDArray]:
    """Per-rotor weights of the Table 2 mixings and whether each can be formed.

    Parameters
    ----------
    B : numpy.ndarray, shape (..., 8, 3 n)
        Control matrix of the 8-state hover model.
    y : numpy.ndarray, shape (..., n)
        Lateral hub positions [m].
    x_rel_dc : numpy.ndarray, shape (..., n)
        Hub positions ahead of the longitudinal DC [m].
    active : numpy.ndarray of bool, shape (..., n)
        Real rotors (``False`` for padding in batches of mixed rotor counts).
    centre_tol : float
        Rotors with ``|y|`` below this are on the centre line [m].

    Returns
    -------
    weights : numpy.ndarray, shape (..., 7, n, 3)
        Control deflection per unit mixing, ``[collective, B1, A1]`` per rotor
        [rad/rad], mixings in the order of :data:`MIXINGS`.
    available : numpy.ndarray of bool, shape (..., 7)
    """
    n = y.shape[-1]
    batch = np.broadcast_shapes(B.shape[:-2], y.shape[:-1])
    b = np.broadcast_to(B, batch + B.shape[-2:]).reshape(batch + (8, n, 3))
    y = np.broadcast_to(y, batch + (n,))
    xi = np.broadcast_to(x_rel_dc, batch + (n,))
    act = np.broadcast_to(active, batch + (n,))
    one = act.astype(float)
    w = np.zeros(batch + (len(MIXINGS), n, 3))
    ok = np.ones(batch + (len(MIXINGS),), dtype=bool)

    w[..., 0, :, _LON] = one
    w[..., 1, :, _COL] = one
    q_col = b[..., _Q_DOT, :, _COL]
    w_col = b[..., _W_DOT, :, _COL]
    # geared collective: equal and opposite pitch from the two groups
    g, ok[..., 2] = _two_group(q_col, np.sign(q_col), act)
    w[..., 2, :, _COL] = g
    # differential longitudinal collective: groups by side of the DC, zero heave
    side = np.sign(xi)
    d, ok[..., 3] = _two_group(w_col, side, act)
    w[..., 3, :, _COL] = d * side
    w[..., 4, :, _LAT] = one
    lateral = -np.sign(np.where(np.abs(y) > centre_tol, y, 0.0))  # +1 left, -1 right
    dl, ok[..., 5] = _two_group(w_col, lateral, act)
    w[..., 5, :, _COL] = dl * lateral
    w[..., 6, :, _LON] = lateral * one
    w[..., 6, :, _LAT] = np.where(np.abs(y) <= centre_tol, np.sign(xi), 0.0) * one
    ok[..., 6] = np.any(act & ((np.abs(y) > centre_tol) | (np.abs(xi) > centre_tol)), axis=-1)
    return w, ok


def mixing_sensitivity(B: NDArray, weights: NDArray) -> NDArray[np.float64]:
    """Initial accelerations per unit mixing: ``B @ w``.

    Parameters
    ----------
    B : numpy.ndarray, shape (..., 8, 3 n)
    weights : numpy.ndarray, shape (..., k, n, 3)

    Returns
    -------
    numpy.ndarray, shape (..., k, 8)
        State derivatives per unit mixing (the first six are the accelerations
        ``u_dot_DC, v_dot_DC, w_dot_DC, p_dot, q_dot, r_dot``).
    """
    flat = weights.reshape(weights.shape[:-2] + (-1,))
    return np.einsum("...ij,...kj->...ki", B, flat)
