"""Thrust trim of a block of variants: the least-norm rotor thrusts.

One reason: the rotor thrusts that hold the vehicle in hover -- total thrust
equal to the rotor load, pitching moment about the CG balanced, no rolling
moment -- with the least sum of squares, as
:func:`hoverlta.core.trim.thrust_distribution` gives them, for many variants
at once (rotor-major arrays, no Python loop per variant).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.sweep.engine_fields import FloatArray

__all__ = ["thrust_trim"]


def thrust_trim(
    x: FloatArray, y: FloatArray, actf: FloatArray, load: FloatArray, moment: FloatArray
) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Least-norm thrusts with ``sum T = load``, ``sum x T = moment``, ``sum y T = 0``.

    Modified Gram-Schmidt (twice) on the rows ``[1, x, y]`` scaled as
    :func:`hoverlta.core.trim.thrust_distribution` scales them; dependent rows
    (collinear rotors) are dropped.

    Parameters
    ----------
    x, y : numpy.ndarray, shape (n, B) or (n, 1)
        Hub positions from the CG [m], 0 for inactive rotors.
    actf : numpy.ndarray, shape (n, B) or (n, 1)
        1.0 for active rotors, else 0.0.
    load : numpy.ndarray, shape (B,)
        Total rotor thrust [N].
    moment : numpy.ndarray, shape (B,) or (1,)
        Pitching moment the thrusts must balance, ``sum x T`` [N m].

    Returns
    -------
    thrust : numpy.ndarray, shape (n, B)
        Rotor thrusts [N].
    feasible : numpy.ndarray of bool, shape (B,)
        Where the three conditions hold (to 1e-9 relative).
    """
    nb = load.shape[0]
    span = np.maximum(np.maximum(np.abs(x).max(axis=0), np.abs(y).max(axis=0)), 1e-12)
    inv = 1.0 / span
    rows = [actf, x * inv, y * inv]
    rhs = [load, np.broadcast_to(moment * inv, (nb,)), np.zeros(nb)]
    q, lmat, keep = [], [], []
    for i, r in enumerate(rows):
        v = np.array(r)
        coef = []
        for qj in q:
            c = (v * qj).sum(axis=0)
            v -= c * qj
            coef.append(c)
        for j, qj in enumerate(q):  # reorthogonalise
            c = (v * qj).sum(axis=0)
            v -= c * qj
            coef[j] = coef[j] + c
        norm = np.sqrt((v * v).sum(axis=0))
        ref = np.sqrt((r * r).sum(axis=0))
        kept = norm > 1e-10 * np.maximum(ref, 1e-300) if i else norm > 0
        q.append(np.where(kept, v / np.where(kept, norm, 1.0), 0.0))
        lmat.append((coef, norm))
        keep.append(kept)
    ysol = []
    for i in range(3):
        coef, diag = lmat[i]
        acc = np.array(np.broadcast_to(rhs[i], (nb,)), dtype=float)
        for j, c in enumerate(coef):
            acc -= c * ysol[j]
        ysol.append(np.where(keep[i], acc / np.where(keep[i], diag, 1.0), 0.0))
    t = ysol[0] * q[0] + ysol[1] * q[1] + ysol[2] * q[2]  # (n, B) even for a fixed layout
    res = [np.abs((r * t).sum(axis=0) - b) for r, b in zip(rows, rhs, strict=True)]
    ref = np.maximum(np.maximum(np.abs(rhs[0]), np.abs(rhs[1])), 1e-300)
    feasible = np.maximum(np.maximum(res[0], res[1]), res[2]) / ref < 1e-9
    return t, feasible
