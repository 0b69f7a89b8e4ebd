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

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.jit import python_seconds, run_kernel
from hoverlta.core.linear_model import ACCELERATIONS, ControlColumns

__all__ = [
    "CENTRE_TOL",
    "MIXINGS",
    "Mixing",
    "accelerations",
    "clean_accelerations",
    "sensitivities",
    "standard_mixings",
    "sensitivity_table",
    "weights_mixing",
    "write_sensitivities",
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
    planes : numpy.ndarray, shape (K, n, B), optional
        The array whose planes the array weights are (:func:`standard_mixings` makes
        all its mixings' weights in one), so that the kernels take it without a copy;
        ``plane`` is the index of each weight in it (-1: not an array weight).
    """

    collective: Weight
    longitudinal_cyclic: Weight
    lateral_cyclic: Weight
    available: NDArray[np.bool_]
    planes: FloatArray | None = field(default=None, repr=False, compare=False)
    plane: tuple[int, int, int] = field(default=(-1, -1, -1), repr=False, compare=False)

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


@python_seconds(20e-6)  # measured per vehicle in Python, four rotors
def _table2_kernel(q_col, w_col, y, xi, active, centre_tol, weights, available, sums):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): the geared Table 2 mixings.

    Inputs rotor-major ``(n, B)``: ``q_col``, ``w_col`` the q_dot and w_dot per unit
    collective of each rotor [1/s^2/rad, m/s^2/rad]; ``y``, ``xi`` the hub positions
    [m]; ``active`` the real rotors; ``centre_tol`` [m]. Writes ``weights``
    ``(5, n, B)`` [rad per unit]: the collective of ``geared_collective``,
    ``differential_longitudinal_collective`` and ``differential_lateral_collective``,
    and the longitudinal and lateral cyclic of ``differential_cyclic``; and
    ``available`` ``(4, B)``: where the first three and ``differential_cyclic`` can be
    formed. ``sums`` ``(2, B)`` is scratch.

    Two groups of rotors geared so that their total effects balance (the q_dot or
    w_dot of a unit collective): the group with the larger total is scaled down by
    the ratio of the two, so that no weight exceeds 1; a differential mixing has the
    second group's collective opposite. Not formable unless both groups act. The
    sums run over the rotors in order (as ``numpy.sum`` over the rotor axis); the
    loops over the batch are innermost, so that they vectorise.
    """
    n, nb = q_col.shape
    for g in range(3):  # geared, differential longitudinal, differential lateral
        effect = q_col if g == 0 else w_col
        for i in range(n):
            for k in range(nb):
                e = effect[i, k]
                if g == 0:
                    pos, neg = e > 0, e < 0
                elif g == 1:
                    pos, neg = xi[i, k] > 0, xi[i, k] < 0
                else:  # lateral group +1: left (y < 0)
                    pos, neg = y[i, k] < -centre_tol, y[i, k] > centre_tol
                tp = e * (1.0 if pos else 0.0)  # numpy: the effect times the group's 1.0/0.0
                tn = e * (1.0 if neg else 0.0)
                sums[0, k] = tp if i == 0 else sums[0, k] + tp
                sums[1, k] = tn if i == 0 else sums[1, k] + tn
        for k in range(nb):
            sum_p, sum_n = sums[0, k], sums[1, k]
            avail = abs(sum_p) > 0 and abs(sum_n) > 0
            sp = sum_p if avail else 1.0
            sn = sum_n if avail else 1.0
            big = abs(sum_p) >= abs(sum_n)
            scale_p = abs(sn / sp) if big else 1.0
            scale_n = 1.0 if big else abs(sp / sn)
            sums[0, k] = scale_p
            sums[1, k] = -scale_n if g > 0 else scale_n
            available[g, k] = avail
        for i in range(n):
            for k in range(nb):
                if g == 0:
                    pos, neg = q_col[i, k] > 0, q_col[i, k] < 0
                elif g == 1:
                    pos, neg = xi[i, k] > 0, xi[i, k] < 0
                else:
                    pos, neg = y[i, k] < -centre_tol, y[i, k] > centre_tol
                act = 1.0 if active[i, k] else 0.0
                weights[g, i, k] = ((sums[0, k] if pos else 0.0)
                                    + (sums[1, k] if neg else 0.0)) * act  # fmt: skip
    # differential cyclic: B1 forward on the left, aft on the right; A1 on the centre line
    for k in range(nb):
        available[3, k] = False
    for i in range(n):
        for k in range(nb):
            act = 1.0 if active[i, k] else 0.0
            yi, xii = y[i, k], xi[i, k]
            left, right = yi < -centre_tol, yi > centre_tol
            centre = not (left or right)
            weights[3, i, k] = ((1.0 if left else 0.0) - (1.0 if right else 0.0)) * act
            weights[4, i, k] = ((1.0 if (centre and xii > 0) else 0.0)
                                - (1.0 if (centre and xii < 0) else 0.0)) * act  # fmt: skip
            yaw = active[i, k] and (abs(yi) > centre_tol or abs(xii) > centre_tol)
            available[3, k] = available[3, k] or yaw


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
    per_rotor = [c.collective[2], c.collective[0], y, xi, active]
    n = per_rotor[0].shape[0]
    width = (n,) + np.broadcast_shapes(nb, *(np.shape(x)[1:] for x in per_rotor))
    args = [_full(x, width) for x in per_rotor[:4]] + [_full(active, width, np.bool_)]
    weights = np.empty((5,) + width)
    available = np.empty((4,) + width[1:], dtype=bool)
    run_kernel(_table2_kernel, width[1], *args, float(centre_tol), weights, available,
               np.empty((2,) + width[1:]))  # fmt: skip
    always = np.ones(nb, dtype=bool)
    w = weights
    return {
        "longitudinal_cyclic": Mixing(None, 1.0, None, always),
        "collective": Mixing(1.0, None, None, always),
        "geared_collective": Mixing(w[0], None, None, available[0], w, (0, -1, -1)),
        "differential_longitudinal_collective": Mixing(w[1], None, None, available[1], w,
                                                       (1, -1, -1)),  # fmt: skip
        "lateral_cyclic": Mixing(None, None, 1.0, always),
        "differential_lateral_collective": Mixing(w[2], None, None, available[2], w,
                                                  (2, -1, -1)),  # fmt: skip
        "differential_cyclic": Mixing(None, w[3], w[4], available[3], w, (-1, 3, 4)),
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


def _weight_kind(w: Weight) -> int:
    """0: no such control; 1: the unit control on every rotor (``1.0``); 2: weights."""
    if w is None:
        return 0
    return 1 if isinstance(w, float) and w == 1.0 else 2


def _rotor_sum(x, w, kind, out, row):
    """Scalar helper of the kernels: ``out[row] = sum_i x[i] w[i]`` over the rotors in
    order (``x``, ``w`` ``(n, B)``; ``kind`` 1: ``sum_i x[i]``, 2: weighted)."""
    for i in range(x.shape[0]):
        for k in range(x.shape[1]):
            t = x[i, k] * w[i, k] if kind == 2 else x[i, k]
            out[row, k] = t if i == 0 else out[row, k] + t


def _noise_to_zero(u, v, w, p, q, r, rtol, nan):
    """Scalar helper of the kernels: rounding noise of one mixing's six accelerations
    ``(B,)`` to 0, per vehicle ``k``: an entry with ``|a| <= rtol max |a|`` is 0 (a NaN
    among the six keeps all six, as ``numpy.max`` propagates it; an infinite one makes
    all six 0). ``nan[k]``: whether one of the six is NaN (then, and only then, one is
    not finite afterwards)."""
    for k in range(u.shape[0]):
        a0, a1, a2, a3, a4, a5 = abs(u[k]), abs(v[k]), abs(w[k]), abs(p[k]), abs(q[k]), abs(r[k])
        t = a0
        t = t if t != t else (a1 if (a1 > t or a1 != a1) else t)
        t = t if t != t else (a2 if (a2 > t or a2 != a2) else t)
        t = t if t != t else (a3 if (a3 > t or a3 != a3) else t)
        t = t if t != t else (a4 if (a4 > t or a4 != a4) else t)
        t = t if t != t else (a5 if (a5 > t or a5 != a5) else t)
        limit = rtol * t
        nan[k] = t != t
        u[k] = 0.0 if a0 <= limit else u[k]
        v[k] = 0.0 if a1 <= limit else v[k]
        w[k] = 0.0 if a2 <= limit else w[k]
        p[k] = 0.0 if a3 <= limit else p[k]
        q[k] = 0.0 if a4 <= limit else q[k]
        r[k] = 0.0 if a5 <= limit else r[k]


def _fill_zero(x):
    """Scalar helper of the kernels: ``x[k] = 0``."""
    for k in range(x.shape[0]):
        x[k] = 0.0


@python_seconds(6e-6)  # measured per vehicle and mixing in Python, four rotors
def _sensitivity_kernel(col, thrust, lon_q, lon_r, lat_p, lat_r, inv_mx, inv_my, weights,
                        slots, kinds, fused, produced, clean, dest, dest_rows, start,
                        nan, tmp):  # fmt: skip
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): accelerations per unit of
    several mixings, written where the caller keeps them.

    The sums over the rotors (in order, as ``numpy.sum`` over the rotor axis) of the
    per-rotor columns ``col`` ``(4, n, B)``, ``thrust``, ``lon_q``, ``lon_r``,
    ``lat_p``, ``lat_r`` ``(n, B)``
    (:class:`~hoverlta.core.linear_model.ControlColumns`) times each mixing's weights
    [rad per unit]; ``inv_mx``, ``inv_my`` ``(B,)`` [1/kg]. Mixing ``m`` has the weight
    kinds ``kinds[m]`` ``(3,)`` of its collective, longitudinal and lateral cyclic
    (:func:`_weight_kind`: 0 none, 1 the unit control, summed without weights, 2 the
    weights ``weights[slots[m, c]]`` ``(n, B)`` of ``weights`` ``(K, n, B)``). With
    ``fused[m]`` the yaw terms of both cyclics are added per rotor before the sum. The
    accelerations of :data:`~hoverlta.core.linear_model.ACCELERATIONS` the mixing
    produces (``produced[m]`` ``(6,)``) [m/s^2, rad/s^2 per unit], with ``clean`` their
    rounding noise set to 0 (:func:`clean_accelerations`), are summed in place in
    ``dest[dest_rows[m, j], start + k]`` (six distinct rows); the others are set to 0.
    With ``clean``, ``nan[m, k]`` ``(M, B)`` is whether one of them is NaN (the only way
    one is not finite after the clean); ``tmp`` ``(6, B)`` is scratch.
    """
    n, nb = thrust.shape
    for m in range(kinds.shape[0]):
        kc, kb, ka = kinds[m, 0], kinds[m, 1], kinds[m, 2]
        wc, wb, wa = weights[slots[m, 0]], weights[slots[m, 1]], weights[slots[m, 2]]
        fused_r = fused[m]
        du = dest[dest_rows[m, 0], start : start + nb]
        dv = dest[dest_rows[m, 1], start : start + nb]
        dw = dest[dest_rows[m, 2], start : start + nb]
        dp = dest[dest_rows[m, 3], start : start + nb]
        dq = dest[dest_rows[m, 4], start : start + nb]
        dr = dest[dest_rows[m, 5], start : start + nb]
        for j, x in ((0, du), (1, dv), (2, dw), (3, dp), (4, dq), (5, dr)):
            if not produced[m, j]:  # exactly 0 in the paper's model
                _fill_zero(x)
        if kc > 0:  # collective: w_dot, p_dot, q_dot, r_dot
            for i in range(n):
                for k in range(nb):
                    if kc == 2:
                        w = wc[i, k]
                        t0, t1 = col[0, i, k] * w, col[1, i, k] * w
                        t2, t3 = col[2, i, k] * w, col[3, i, k] * w
                    else:
                        t0, t1, t2, t3 = col[0, i, k], col[1, i, k], col[2, i, k], col[3, i, k]
                    if i == 0:
                        dw[k], dp[k], dq[k], dr[k] = t0, t1, t2, t3
                    else:
                        dw[k], dp[k], dq[k], dr[k] = dw[k] + t0, dp[k] + t1, dq[k] + t2, dr[k] + t3
        if kb > 0:  # longitudinal cyclic: thrust, q_dot, r_dot
            _rotor_sum(thrust, wb, kb, tmp, 0)
            _rotor_sum(lon_q, wb, kb, tmp, 1)
            if fused_r:  # both cyclics' yaw terms per rotor, then the sum
                for i in range(n):
                    for k in range(nb):
                        t = lon_r[i, k] * wb[i, k] + (lat_r[i, k] * wa[i, k] if ka == 2
                                                      else lat_r[i, k])  # fmt: skip
                        tmp[2, k] = t if i == 0 else tmp[2, k] + t
            else:
                _rotor_sum(lon_r, wb, kb, tmp, 2)
            for k in range(nb):
                du[k] = tmp[0, k] * inv_mx[k]
                dq[k] = dq[k] + tmp[1, k] if kc > 0 else tmp[1, k]
                if fused_r or ka == 0:  # else r_dot below: col + (lon + lat)
                    dr[k] = dr[k] + tmp[2, k] if kc > 0 else tmp[2, k]
        if ka > 0:  # lateral cyclic: thrust, p_dot, r_dot
            _rotor_sum(thrust, wa, ka, tmp, 3)
            _rotor_sum(lat_p, wa, ka, tmp, 4)
            if not fused_r:
                _rotor_sum(lat_r, wa, ka, tmp, 0)
            for k in range(nb):
                dv[k] = tmp[3, k] * inv_my[k]
                dp[k] = dp[k] + tmp[4, k] if kc > 0 else tmp[4, k]
                if not fused_r:  # r_dot = col + (lon + lat): the cyclics' sum first
                    r_cyc = tmp[2, k] + tmp[0, k] if kb > 0 else tmp[0, k]
                    dr[k] = dr[k] + r_cyc if kc > 0 else r_cyc
        if clean:  # rounding noise to 0 (clean_accelerations; the others are 0)
            _noise_to_zero(du, dv, dw, dp, dq, dr, ROUNDING_RTOL, nan[m])


@python_seconds(1e-6)  # measured per vehicle in Python
def _clean_kernel(values, rtol, top):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): rounding noise of the rows of
    ``values`` ``(m, B)`` to 0 (:func:`clean_accelerations`): an entry with ``|a| <= rtol
    max |a|`` over its column is 0 (a NaN in the column keeps it, as ``numpy.max``
    propagates it). ``top`` ``(B,)`` is scratch."""
    for j in range(values.shape[0]):
        for k in range(values.shape[1]):
            v = abs(values[j, k])
            t = top[k]
            top[k] = v if j == 0 else (t if t != t else (v if (v > t or v != v) else t))
    for j in range(values.shape[0]):
        for k in range(values.shape[1]):
            if abs(values[j, k]) <= rtol * top[k]:
                values[j, k] = 0.0


def _arg(x, dtype: type = np.float64) -> NDArray:
    """An array argument of a kernel: C-contiguous, writeable, of ``dtype`` -- a copy only
    if it is not (a broadcast view, another type), so that each kernel is compiled once."""
    if not (isinstance(x, np.ndarray) and x.dtype == dtype and x.flags.c_contiguous
            and x.flags.writeable):  # fmt: skip
        x = np.array(x, dtype=dtype, order="C")
    return x


def _full(x, shape: tuple[int, ...], dtype: type = np.float64) -> NDArray:
    """``x`` broadcast to ``shape`` as a kernel argument (:func:`_arg`; a copy only if needed)."""
    x = np.asarray(x)
    return _arg(x if x.shape == shape else np.broadcast_to(x, shape), dtype)


_PRODUCED = {
    (kc, kb, ka): [kb > 0, ka > 0, kc > 0, kc > 0 or ka > 0, kc > 0 or kb > 0,
                   kc > 0 or kb > 0 or ka > 0]
    for kc in range(3) for kb in range(3) for ka in range(3)
}  # fmt: skip
"""Which of :data:`~hoverlta.core.linear_model.ACCELERATIONS` a mixing of weight kinds
``(kc, kb, ka)`` (:func:`_weight_kind`) produces."""

_PLANS: dict[tuple, tuple[NDArray, ...]] = {}
"""The small arguments of :func:`_sensitivity_kernel` by the mixings' kinds, weight
slots and fused flags (built once, reused: they are read only)."""



def _prepared(c: ControlColumns) -> tuple[tuple[int, ...], list[NDArray]]:
    """The batch shape of the control columns and the columns as the kernel takes them."""
    per_vehicle = (c.inv_mx, c.inv_my)
    nb = c.thrust.shape[1:]
    shapes = (c.collective.shape[2:], *(np.shape(x) for x in per_vehicle))
    if any(sh != nb for sh in shapes):
        nb = np.broadcast_shapes(nb, *shapes)
    full = (c.thrust.shape[0],) + nb
    cols = [_full(c.collective, (4,) + full)]
    cols += [_full(x, full) for x in (c.thrust, c.lon_q, c.lon_r, c.lat_p, c.lat_r)]
    cols += [_full(x, nb) for x in per_vehicle]
    return nb, cols


def _plan(mixings: Sequence[Mixing]) -> tuple[list, list, list, list, FloatArray | None]:
    """Per mixing its weight kinds (:func:`_weight_kind`) ``[kc, kb, ka]``, the index of
    each array weight in the list of them (0 if none), whether its cyclics' yaw terms
    are fused; the array weights in order; and the array whose planes they all are
    (:attr:`Mixing.planes`), or None."""
    kinds, slots, fused, weighted = [], [], [], []
    planes, shared = None, True
    for m in mixings:
        ks, ss = [], []
        for w, p in zip((m.collective, m.longitudinal_cyclic, m.lateral_cyclic), m.plane,
                        strict=True):  # fmt: skip
            kind = _weight_kind(w)
            ks.append(kind)
            ss.append(len(weighted) if kind == 2 else 0)
            if kind == 2:
                weighted.append(w)
                planes = m.planes if planes is None else planes
                shared = shared and p >= 0 and m.planes is planes
        kinds.append(ks)
        slots.append(ss)
        # the yaw terms of both cyclics added per rotor before the sum (per-rotor weights)
        wb = m.longitudinal_cyclic
        fused.append(wb is not None and m.lateral_cyclic is not None and not isinstance(wb, float))
    return kinds, slots, fused, weighted, planes if shared else None


def _run(
    prepared: tuple[tuple[int, ...], list[NDArray]],
    mixings: Sequence[Mixing],
    clean: bool,
    dest: NDArray | None = None,
    dest_rows: NDArray[np.int64] | None = None,
    start: int = 0,
    nan: NDArray[np.bool_] | None = None,
) -> tuple[NDArray, NDArray[np.bool_]]:
    """Run :func:`_sensitivity_kernel` for ``mixings`` on the :func:`_prepared` columns.

    Writes to ``dest[dest_rows[m, j], start + k]`` (default: a new ``(6 M, B)`` array,
    mixing ``m``'s rows ``6 m`` to ``6 m + 5``) and, with ``clean``, to ``nan`` ``(M,
    B)`` if given; returns ``dest`` and which accelerations each mixing produces,
    ``(M, 6)``.
    """
    if not mixings:
        return np.zeros((0, prepared[0][0])), np.zeros((0, 6), dtype=bool)
    nb, cols = prepared
    n = cols[1].shape[0]
    count = len(mixings)
    kinds, slots, fused, weighted, planes = _plan(mixings)
    shapes = {np.shape(w)[1:] for w in weighted}
    if shapes - {(1,), ()} and np.broadcast_shapes(nb, *shapes) != nb:
        # weights per vehicle, controls the same for all: broadcast those
        nb = np.broadcast_shapes(nb, *shapes)
        full = (n,) + nb
        cols = ([_full(cols[0], (4,) + full)] + [_full(x, full) for x in cols[1:6]]
                + [_full(x, nb) for x in cols[6:]])  # fmt: skip
    width = nb[0]
    if (planes is not None and planes.shape[1:] == (n, width) and planes.dtype == np.float64
            and planes.flags.c_contiguous):  # fmt: skip
        # the weights are planes of one array (standard_mixings'): pass it, no copy
        weights = planes
        index = [p for m, ks in zip(mixings, kinds, strict=True)
                 for p, k in zip(m.plane, ks, strict=True) if k == 2]  # fmt: skip
        slots = [[index[s] if k == 2 else 0 for s, k in zip(ss, ks, strict=True)]
                 for ss, ks in zip(slots, kinds, strict=True)]  # fmt: skip
    else:
        weights = np.empty((max(len(weighted), 1), n, width))
        for s, w in enumerate(weighted):
            weights[s] = w
    key = (tuple(map(tuple, kinds)), tuple(map(tuple, slots)), tuple(fused))
    plan = _PLANS.get(key)
    if plan is None:  # the kernel's small arguments, the same for every batch of a sweep
        if len(_PLANS) > 256:
            _PLANS.clear()
        plan = _PLANS[key] = (
            np.array(slots, dtype=np.int64), np.array(kinds, dtype=np.int64),
            np.array(fused, dtype=bool), np.array([_PRODUCED[k] for k in key[0]]),
            np.arange(6 * count, dtype=np.int64).reshape(count, 6),
        )  # fmt: skip
    slots_a, kinds_a, fused_a, produced, rows = plan
    if dest is None:
        dest, dest_rows, start = np.empty((6 * count, width)), rows, 0
    run_kernel(_sensitivity_kernel, width * count, *cols, weights, slots_a, kinds_a, fused_a,
               produced, bool(clean), dest, dest_rows, int(start),
               np.empty((count, width), dtype=bool) if nan is None else nan,
               np.empty((6, width)))  # fmt: skip
    return dest, produced.copy()


def _as_dicts(
    names: Sequence[str], dest: NDArray, produced: NDArray[np.bool_]
) -> dict[str, dict[str, FloatArray]]:
    return {
        name: {k: dest[6 * i + j] for j, k in enumerate(ACCELERATIONS) if produced[i, j]}
        for i, name in enumerate(names)
    }


def accelerations(c: ControlColumns, m: Mixing, clean: bool = False) -> dict[str, FloatArray]:
    """Initial accelerations about the DCs per unit of a mixing (a row of Table 2).

    Parameters
    ----------
    c : ControlColumns
        Per-rotor columns ``(n, B)`` (``collective`` ``(4, n, B)``; a batch dimension
        of 1 is the same for every vehicle).
    m : Mixing
    clean : bool
        Set rounding noise to 0 in the same pass, as :func:`clean_accelerations` does.

    Returns
    -------
    dict of str to numpy.ndarray, shape (B,)
        Those of :data:`hoverlta.core.linear_model.ACCELERATIONS` the mixing can
        produce in the paper's model (the others are exactly zero and absent)
        [m/s^2, rad/s^2 per unit]; rows of one ``(6, B)`` array.
    """
    return _as_dicts(["m"], *_run(_prepared(c), [m], clean))["m"]


def sensitivities(
    c: ControlColumns, mixings: Mapping[str, Mixing], clean: bool = True
) -> dict[str, dict[str, FloatArray]]:
    """:func:`accelerations` of several mixings of a batch (in one pass over the batch).

    Parameters
    ----------
    c : ControlColumns
    mixings : mapping of str to Mixing
    clean : bool
        Rounding noise to 0 (:func:`clean_accelerations`), by default.

    Returns
    -------
    dict of str to dict of str to numpy.ndarray, shape (B,)
        Per mixing, as :func:`accelerations` [m/s^2, rad/s^2 per unit].
    """
    return _as_dicts(list(mixings), *_run(_prepared(c), list(mixings.values()), clean))


def sensitivity_table(
    c: ControlColumns, mixings: Sequence[Mixing], clean: bool = True
) -> FloatArray:
    """:func:`accelerations` of several mixings of a batch as one array.

    Parameters
    ----------
    c : ControlColumns
        Per-rotor columns of B vehicles.
    mixings : sequence of Mixing
        M mixings.
    clean : bool
        Rounding noise to 0 (:func:`clean_accelerations`), by default.

    Returns
    -------
    numpy.ndarray, shape (M, 6, B)
        Per mixing, every one of :data:`~hoverlta.core.linear_model.ACCELERATIONS`
        [m/s^2, rad/s^2 per unit]: 0.0 where the mixing cannot produce it (exactly
        zero in the paper's model).
    """
    dest, _ = _run(_prepared(c), list(mixings), clean) if mixings else (None, None)
    if dest is None:
        return np.zeros((0, 6, c.thrust.shape[1]))
    return dest.reshape(len(mixings), 6, dest.shape[1])


def write_sensitivities(
    c: ControlColumns,
    mixings: Sequence[Mixing],
    dest: FloatArray,
    dest_rows: NDArray[np.int64],
    start: int = 0,
    clean: bool = True,
    nan: NDArray[np.bool_] | None = None,
) -> NDArray[np.bool_]:
    """:func:`sensitivities` written straight into the caller's columns (a sweep's).

    Parameters
    ----------
    c : ControlColumns
        Per-rotor columns of B vehicles.
    mixings : sequence of Mixing
        M mixings.
    dest : numpy.ndarray, shape (R, N), C-contiguous
        The caller's columns (rows).
    dest_rows : numpy.ndarray of int64, shape (M, 6)
        The row of ``dest`` of each mixing's accelerations (order of
        :data:`~hoverlta.core.linear_model.ACCELERATIONS`), six distinct rows per
        mixing: an acceleration the mixing produces (:func:`accelerations`) is summed
        in its row, the others are set to 0 (scratch rows if the caller does not keep
        them).
    start : int
        Vehicle ``k`` goes to ``dest[:, start + k]`` [-].
    clean : bool
        Rounding noise to 0 (:func:`clean_accelerations`), by default.
    nan : numpy.ndarray of bool, shape (M, B), C-contiguous, optional
        With ``clean``, set to whether one of mixing ``m``'s six accelerations of vehicle
        ``k`` is NaN: the only way one of them is not finite after the clean (an
        infinite one makes all six 0), so a caller need not read them again to check.

    Returns
    -------
    numpy.ndarray of bool, shape (M, 6)
        Which accelerations each mixing produces (the others' rows are 0).
    """
    if dest.dtype != np.float64 or not dest.flags.c_contiguous or dest.ndim != 2:
        raise ValueError("dest must be a C-contiguous float64 array (R, N)")
    rows = np.ascontiguousarray(dest_rows, dtype=np.int64)
    if (rows.shape != (len(mixings), 6) or np.any(rows < 0) or np.any(rows >= dest.shape[0])
            or any(len(set(r)) < 6 for r in rows.tolist())):  # fmt: skip
        raise ValueError(f"dest_rows must be ({len(mixings)}, 6) distinct rows of dest per mixing")
    prepared = _prepared(c)
    if start < 0 or start + prepared[0][0] > dest.shape[1]:
        raise ValueError("the vehicles do not fit in dest from start")
    if nan is not None and (nan.dtype != np.bool_ or not nan.flags.c_contiguous
                            or nan.shape != (len(mixings), prepared[0][0])):  # fmt: skip
        raise ValueError(f"nan must be a C-contiguous bool array ({len(mixings)}, B)")
    return _run(prepared, list(mixings), clean, dest, rows, start, nan)[1]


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
    values = [np.asarray(acc[k], dtype=float) for k in keys]
    if len({v.shape for v in values}) > 1:
        values = np.broadcast_arrays(*values)
    stacked = np.stack(values)  # a copy: the input stays as it is
    flat = stacked.reshape(len(keys), -1)
    run_kernel(_clean_kernel, flat.shape[1], flat, ROUNDING_RTOL, np.empty(flat.shape[1]))
    return dict(zip(keys, stacked, strict=True))
