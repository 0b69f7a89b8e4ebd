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

from collections.abc import Mapping
from dataclasses import dataclass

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
    return {
        "longitudinal_cyclic": Mixing(None, 1.0, None, always),
        "collective": Mixing(1.0, None, None, always),
        "geared_collective": Mixing(weights[0], None, None, available[0]),
        "differential_longitudinal_collective": Mixing(weights[1], None, None, available[1]),
        "lateral_cyclic": Mixing(None, None, 1.0, always),
        "differential_lateral_collective": Mixing(weights[2], None, None, available[2]),
        "differential_cyclic": Mixing(None, weights[3], weights[4], available[3]),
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


def _clean_rows(values, rows, rtol, top):
    """Scalar helper of the kernels: rounding noise to 0, in place, per vehicle ``k``.

    Among the rows of ``values`` ``(m, B)`` marked in ``rows`` ``(m,)``, an entry of
    column ``k`` with ``|a| <= rtol max |a|`` is set to 0 (a NaN in the column keeps
    every entry, as ``numpy.max`` propagates it). ``top`` ``(B,)`` is scratch.
    """
    first = True
    for j in range(values.shape[0]):
        if rows[j]:
            for k in range(values.shape[1]):
                v = abs(values[j, k])
                m = top[k]
                top[k] = v if first else (m if m != m else (v if (v > m or v != v) else m))
            first = False
    for j in range(values.shape[0]):
        if rows[j]:
            for k in range(values.shape[1]):
                if abs(values[j, k]) <= rtol * top[k]:
                    values[j, k] = 0.0


@python_seconds(8e-6)  # measured per vehicle and mixing in Python, four rotors
def _acceleration_kernel(col, thrust, lon_q, lon_r, lat_p, lat_r, inv_mx, inv_my, wc, wb, wa,
                         kc, kb, ka, fused_r, rows, clean, out, tmp):  # fmt: skip
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): accelerations per unit mixing.

    The sums over the rotors (in order, as ``numpy.sum`` over the rotor axis) of the
    per-rotor columns ``col`` ``(4, n, B)``, ``thrust``, ``lon_q``, ``lon_r``,
    ``lat_p``, ``lat_r`` ``(n, B)``
    (:class:`~hoverlta.core.linear_model.ControlColumns`) times the weights ``wc``,
    ``wb``, ``wa`` ``(n, B)`` [rad per unit] of the collective, longitudinal and
    lateral cyclic, of the kinds ``kc``, ``kb``, ``ka`` (:func:`_weight_kind`: 0 none,
    1 the unit control, summed without weights, 2 weights); ``inv_mx``, ``inv_my``
    ``(B,)`` [1/kg]. With ``fused_r`` the yaw terms of both cyclics are added per
    rotor before the sum. Writes the rows of ``out`` ``(6, B)``
    (:data:`~hoverlta.core.linear_model.ACCELERATIONS`) that the mixing produces
    (``rows`` ``(6,)``) [m/s^2, rad/s^2 per unit], with ``clean`` their rounding
    noise set to 0 (:func:`_clean_rows`); the others are left as they are. ``tmp``
    ``(5, B)`` is scratch.
    """
    n, nb = thrust.shape
    if kc > 0:  # collective: w_dot, p_dot, q_dot, r_dot (rows 2 to 5)
        for i in range(n):
            for k in range(nb):
                w = wc[i, k] if kc == 2 else 1.0
                for j in range(4):
                    t = col[j, i, k] * w if kc == 2 else col[j, i, k]
                    out[2 + j, k] = t if i == 0 else out[2 + j, k] + t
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
            out[0, k] = tmp[0, k] * inv_mx[k]
            out[4, k] = out[4, k] + tmp[1, k] if kc > 0 else tmp[1, k]
            if fused_r or ka == 0:  # else r_dot below: col + (lon + lat)
                out[5, k] = out[5, k] + tmp[2, k] if kc > 0 else tmp[2, k]
    if ka > 0:  # lateral cyclic: thrust, p_dot, r_dot
        _rotor_sum(thrust, wa, ka, tmp, 3)
        _rotor_sum(lat_p, wa, ka, tmp, 4)
        if not fused_r:
            _rotor_sum(lat_r, wa, ka, tmp, 0)
        for k in range(nb):
            out[1, k] = tmp[3, k] * inv_my[k]
            out[3, k] = out[3, k] + tmp[4, k] if kc > 0 else tmp[4, k]
            if not fused_r:  # r_dot = col + (lon + lat): the cyclics' sum first
                r_cyc = tmp[2, k] + tmp[0, k] if kb > 0 else tmp[0, k]
                out[5, k] = out[5, k] + r_cyc if kc > 0 else r_cyc
    if clean:
        _clean_rows(out, rows, ROUNDING_RTOL, tmp[4])


@python_seconds(1e-6)  # measured per vehicle in Python
def _clean_kernel(values, rows, rtol, top):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): :func:`_clean_rows`."""
    _clean_rows(values, rows, rtol, top)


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
    (kc, kb, ka): np.array([kb > 0, ka > 0, kc > 0, kc > 0 or ka > 0, kc > 0 or kb > 0,
                            kc > 0 or kb > 0 or ka > 0])
    for kc in range(3) for kb in range(3) for ka in range(3)
}  # fmt: skip
"""Which of :data:`~hoverlta.core.linear_model.ACCELERATIONS` a mixing of weight kinds
``(kc, kb, ka)`` (:func:`_weight_kind`) produces."""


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


def _mixing_accelerations(
    prepared: tuple[tuple[int, ...], list[NDArray]], m: Mixing, clean: bool
) -> dict[str, FloatArray]:
    """:func:`accelerations` of a mixing from the :func:`_prepared` control columns."""
    nb, cols = prepared
    wc, wb, wa = m.collective, m.longitudinal_cyclic, m.lateral_cyclic
    kinds = (_weight_kind(wc), _weight_kind(wb), _weight_kind(wa))
    # the yaw terms of both cyclics added per rotor before the sum (per-rotor weights)
    fused_r = wb is not None and wa is not None and not isinstance(wb, float)
    used = [np.shape(w)[1:] for w, kind in zip((wc, wb, wa), kinds, strict=True) if kind == 2]
    if any(sh != nb for sh in used):
        nb2 = np.broadcast_shapes(nb, *used)
        if nb2 != nb:  # weights per vehicle, controls the same for all: broadcast those
            full = (cols[1].shape[0],) + nb2
            cols = ([_full(cols[0], (4,) + full)] + [_full(x, full) for x in cols[1:6]]
                    + [_full(x, nb2) for x in cols[6:]])  # fmt: skip
            nb = nb2
    full = (cols[1].shape[0],) + nb
    weights = [_full(w, full) if kind == 2 else _UNUSED
               for w, kind in zip((wc, wb, wa), kinds, strict=True)]  # fmt: skip
    out = np.empty((6,) + nb)
    rows = _PRODUCED[kinds]
    run_kernel(_acceleration_kernel, nb[0], *cols, *weights, *kinds, fused_r, rows, bool(clean),
               out, np.empty((5,) + nb))  # fmt: skip
    return {k: out[i] for i, k in enumerate(ACCELERATIONS) if rows[i]}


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
    return _mixing_accelerations(_prepared(c), m, clean)


def sensitivities(
    c: ControlColumns, mixings: Mapping[str, Mixing], clean: bool = True
) -> dict[str, dict[str, FloatArray]]:
    """:func:`accelerations` of several mixings of a batch (the columns prepared once).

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
    prepared = _prepared(c)
    return {name: _mixing_accelerations(prepared, m, clean) for name, m in mixings.items()}


_UNUSED = np.zeros((1, 1))
"""The weight argument of a control the mixing does not weight (kind 0 or 1: not read)."""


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
    run_kernel(_clean_kernel, flat.shape[1], flat, np.ones(len(keys), dtype=bool),
               ROUNDING_RTOL, np.empty(flat.shape[1]))  # fmt: skip
    return dict(zip(keys, stacked, strict=True))
