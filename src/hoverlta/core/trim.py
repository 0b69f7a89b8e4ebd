"""Hover trim of the whole vehicle: rotor thrust distribution and torque trim.

Thrusts ``T_i`` (up, along -z) at hub positions ``(x_i, y_i)`` must carry the
load and leave no moment about the CG:

    sum T_i = M g - F_B,   sum x_i T_i = X_B F_B,   sum y_i T_i = 0

(the buoyancy acts at the CB, ``X_B`` aft of the CG). With more rotors than
independent equations the distribution is redundant; hoverlta then takes the
least-norm solution (minimum ``sum T_i^2``, which for equal rotors is also the
distribution closest to equal induced power). Two or three rotors in a row make
one equation dependent; then the load is still carried if the moment equation
is consistent, else trim is impossible and that is an error.

Unbalanced rotor torque ``sum spin_i Q_i`` (the trirotor's tail rotor) is trimmed
by longitudinal cyclic: in-plane force ``T_i B1_i`` at the hub gives yaw moment
``-y_i T_i B1_i``; hoverlta takes the least-norm cyclics with no net X force and
no pitching moment (for the trirotor: equal and opposite fore-aft cyclic on the
front rotors, as the paper says).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.jit import python_seconds, run_kernel

#: [-] a torque-trim cyclic below this fraction of its scale (the cyclic that would cancel
#: the sum of every rotor's torque magnitude) is rounding, not torque: the torques, the
#: thrust distribution and the least-norm solve each carry ~1e-16 relative error
ROUNDING_RTOL = 1e-12


@dataclass(frozen=True)
class ThrustTrim:
    """Rotor thrust distribution in hover.

    Attributes
    ----------
    thrust : numpy.ndarray, shape (n, ...)
        Rotor thrusts [N] (positive up), rotor-major.
    residual : numpy.ndarray, shape (...)
        Largest violation of the three equations (rows scaled by the rotor span)
        relative to the largest right-hand side [-].
    feasible : numpy.ndarray of bool, shape (...)
        Whether the equations are satisfied (residual below 1e-9).
    """

    thrust: NDArray[np.float64]
    residual: NDArray[np.float64]
    feasible: NDArray[np.bool_]


def thrust_distribution(
    x: ArrayLike,
    y: ArrayLike,
    rotor_load: ArrayLike,
    pitch_moment: ArrayLike = 0.0,
    active: ArrayLike | None = None,
) -> ThrustTrim:
    """Least-norm thrust distribution with zero moment about the CG.

    ``sum T = rotor_load``, ``sum x T = pitch_moment``, ``sum y T = 0`` with the
    least ``sum T^2``: modified Gram-Schmidt (twice, for orthogonality to
    rounding) on the rows ``[1, x / s, y / s]``, ``s`` the largest hub distance
    (so that the rank decision does not depend on units); a row dependent on the
    earlier ones to 1e-10 (rotors in a line) is dropped, which is the
    pseudo-inverse's least-norm solution. The scaled residual decides feasibility.

    Parameters
    ----------
    x, y : array_like, shape (n, ...)
        Hub positions, body axes from the CG [m], rotor-major (the batch after
        the rotor axis); 0 for rotors that do not exist.
    rotor_load : array_like, shape (...)
        Thrust the rotors must carry, ``M g - F_B`` [N].
    pitch_moment : array_like, shape (...)
        Required ``sum x_i T_i`` [N m] (``X_B F_B``; zero when the CB is above
        the CG).
    active : array_like of bool, shape (n, ...), optional
        Rotors that exist; others (padding in batches of mixed rotor counts)
        carry no thrust. Default: all.

    Returns
    -------
    ThrustTrim
        An inconsistent moment equation (e.g. a CB off the CG of a birotor
        abeam the CG) is infeasible.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    load = np.asarray(rotor_load, dtype=float)
    moment = np.asarray(pitch_moment, dtype=float)
    actf = np.ones_like(x) if active is None else np.asarray(active, dtype=float)
    n = x.shape[0]
    layout = _broadcast_shape(x.shape[1:], y.shape[1:], actf.shape[1:])
    batch = _broadcast_shape(layout, load.shape, moment.shape)
    size = math.prod(batch)
    # the layout's rows once when every vehicle has the same layout, else per vehicle
    nl = 1 if math.prod(layout) == 1 else size
    rows = np.empty((3, n, nl))
    for i, v in enumerate((actf, x, y)):
        rows[i] = v.reshape(n, 1) if nl == 1 else np.broadcast_to(v, (n,) + batch).reshape(n, nl)
    nr = 1 if load.size == 1 and moment.size == 1 else size
    rhs = np.empty((2, nr))
    for i, v in enumerate((load, moment)):
        rhs[i] = v.reshape(1) if nr == 1 else np.broadcast_to(v, batch).reshape(nr)
    thrust = np.empty((n,) + batch)
    residual = np.empty(batch)
    run_kernel(_thrust_kernel, size, rows, rhs, thrust.reshape(n, size), residual.reshape(size),
               np.empty((3, n)), np.empty((3, 6)))  # fmt: skip
    if not batch:  # one vehicle without a batch axis: scalars, as numpy's 0-d results
        residual = residual[()]
    return ThrustTrim(thrust=thrust, residual=residual, feasible=residual < 1e-9)


def _broadcast_shape(*shapes: tuple[int, ...]) -> tuple[int, ...]:
    """``numpy.broadcast_shapes``, without its cost when the shapes are equal (one vehicle)."""
    first = shapes[0]
    if all(s == first for s in shapes):
        return first
    return np.broadcast_shapes(*shapes)


def _maximum(a: float, b: float) -> float:
    """``numpy.maximum`` of two floats: NaN if either is NaN."""
    return a if (a >= b or a != a) else b


# measured per vehicle in Python, three rotors: ~9 us when the batch shares one layout,
# 30-40 us when each vehicle has its own (one vehicle alone: ~35 us)
@python_seconds(12e-6)
def _thrust_kernel(rows, rhs, thrust, residual, q, lmat):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`) of :func:`thrust_distribution`.

    Inputs ``rows`` ``(3, n, L)``: active (1.0/0.0), ``x``, ``y`` [m] of ``L`` layouts
    (1: one layout for the whole batch, else one per vehicle); ``rhs`` ``(2, P)``: the
    rotor load [N] and pitch moment [N m] (``P`` 1 or the batch). Writes ``thrust``
    ``(n, B)`` [N] and ``residual`` ``(B,)`` [-]. Scratch: ``q`` ``(3, n)`` (the
    orthonormal rows of the layout), ``lmat`` ``(3, 6)`` (per row: its projections on the
    earlier rows, its norm, whether kept, its solution). A layout is factored once for
    the vehicles that share it (the modified Gram-Schmidt, twice), then each vehicle's
    right-hand side is solved by forward substitution. Sums over the rotors add in rotor
    order to ``0.0`` and maxima propagate NaN, as numpy's whole-array passes did.
    """
    n, nl, nb = rows.shape[1], rows.shape[2], thrust.shape[1]
    inv = 1.0
    factored = -1
    for k in range(nb):
        kl = k if nl > 1 else 0
        if kl != factored:  # the layout's rows [1, x / s, y / s], orthonormalised
            factored = kl
            sx = abs(rows[1, 0, kl]) if n else 0.0
            sy = abs(rows[2, 0, kl]) if n else 0.0
            for i in range(1, n):
                sx = _maximum(sx, abs(rows[1, i, kl]))
                sy = _maximum(sy, abs(rows[2, i, kl]))
            inv = 1.0 / _maximum(_maximum(sx, sy), 1e-12)
            for r in range(3):
                ref = 0.0
                for i in range(n):
                    v = rows[r, i, kl] * inv if r else rows[r, i, kl]
                    q[r, i] = v
                    ref = ref + v * v
                for sweep in range(2):  # Gram-Schmidt, then reorthogonalise
                    for j in range(r):
                        c = 0.0
                        for i in range(n):
                            c = c + q[r, i] * q[j, i]
                        for i in range(n):
                            q[r, i] = q[r, i] - c * q[j, i]
                        lmat[r, j] = c if sweep == 0 else lmat[r, j] + c
                norm = 0.0
                for i in range(n):
                    norm = norm + q[r, i] * q[r, i]
                norm = math.sqrt(norm)
                kept = norm > 1e-10 * _maximum(math.sqrt(ref), 1e-300) if r else norm > 0
                for i in range(n):
                    q[r, i] = q[r, i] / norm if kept else 0.0
                lmat[r, 3] = norm
                lmat[r, 4] = 1.0 if kept else 0.0
        kr = k if rhs.shape[1] > 1 else 0
        b0, b1 = rhs[0, kr], rhs[1, kr] * inv
        for r in range(3):  # forward substitution of L y = rhs (the norms on the diagonal)
            acc = b0 if r == 0 else (b1 if r == 1 else 0.0)
            for j in range(r):
                acc = acc - lmat[r, j] * lmat[j, 5]
            lmat[r, 5] = acc / lmat[r, 3] if lmat[r, 4] != 0.0 else 0.0
        y0, y1, y2 = lmat[0, 5], lmat[1, 5], lmat[2, 5]
        res0 = res1 = res2 = 0.0
        for i in range(n):
            t = y0 * q[0, i] + y1 * q[1, i] + y2 * q[2, i]
            thrust[i, k] = t
            res0 = res0 + rows[0, i, kl] * t
            res1 = res1 + rows[1, i, kl] * inv * t
            res2 = res2 + rows[2, i, kl] * inv * t
        worst = _maximum(_maximum(abs(res0 - b0), abs(res1 - b1)), abs(res2 - 0.0))
        residual[k] = worst / _maximum(_maximum(abs(b0), abs(b1)), 1e-300)


def torque_trim_cyclic(
    x: ArrayLike, y: ArrayLike, z: ArrayLike, thrust: ArrayLike, torque_reaction: ArrayLike
) -> NDArray[np.float64]:
    """Longitudinal cyclic that cancels an unbalanced rotor torque.

    Parameters
    ----------
    x, y, z : array_like, shape (..., n)
        Hub positions [m].
    thrust : array_like, shape (..., n)
        Trim thrusts [N].
    torque_reaction : array_like, shape (..., n)
        Each rotor's torque reaction on the vehicle ``spin_i Q_i`` [N m]; their
        sum is the yaw moment to cancel.

    Returns
    -------
    numpy.ndarray, shape (..., n)
        Longitudinal cyclic ``B1_i`` [rad], least norm, with zero net X force
        and zero pitching moment. Rotors at zero thrust get zero cyclic; if no
        combination can cancel the torque (e.g. all rotors on the centre line),
        the result leaves the residual and the caller reports it. A cyclic that
        is zero to rounding is exactly zero (see :data:`ROUNDING_RTOL`): the
        torques of a symmetric pair cancel, and a rotor on the centre line of a
        trirotor takes none.
    """
    x, y, z, t, q = (np.asarray(v, dtype=float) for v in (x, y, z, thrust, torque_reaction))
    x, y, z, t, q = np.broadcast_arrays(x, y, z, t, q)
    # rows: X force, pitching moment (z F_x), yaw moment (-y F_x) per unit B1
    a = np.stack([t, z * t, -y * t], axis=-2)
    zero = np.zeros(t.shape[:-1])
    b = np.stack([zero, zero, -np.sum(q, axis=-1)], axis=-1)
    # the scale: the cyclic that would cancel every rotor's torque at once
    b_scale = np.stack([zero, zero, np.sum(np.abs(q), axis=-1)], axis=-1)
    pinv = np.linalg.pinv(a, rcond=1e-10)
    b1 = np.einsum("...ij,...j->...i", pinv, b)
    scale = np.max(np.abs(np.einsum("...ij,...j->...i", pinv, b_scale)), axis=-1, keepdims=True)
    return np.where(np.abs(b1) <= ROUNDING_RTOL * scale, 0.0, b1)
