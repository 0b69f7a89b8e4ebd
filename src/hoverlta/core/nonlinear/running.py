"""Running statistics of a batched simulation, one piece of its history at a time.

A Monte Carlo run of many vehicles over a long time is flown in pieces
(:func:`hoverlta.analysis.simulation.fly_plan`); after each piece the peaks of the
outputs (deviations from trim), the largest thrust and power ratios and the samples
at the limits are brought up to date. :func:`piece_statistics` does it in one
compiled pass over the piece (numba, without the GIL, so that it overlaps the
integration of the next piece), with the semantics of the array code it replaces:
the first sample of the largest ``|deviation|`` (``numpy.argmax``), NaN ratios
propagating as ``numpy.maximum`` does, and the heading unwrapped as ``numpy.unwrap``
does across the piece boundary.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from hoverlta.core.nonlinear.kernel import euler

__all__ = ["OUTPUT_STATES", "piece_statistics"]

OUTPUT_STATES = ("x", "y", "z", "u", "v", "w", "p", "q", "r")
"""States taken as they are for the first nine outputs (then roll, pitch, yaw)."""


@njit(cache=True, nogil=True, error_model="numpy")
def _larger(old, new):
    """``numpy.maximum``: NaN if either is."""
    if old != old or new != new:
        return np.nan
    return new if new > old else old


@njit(cache=True, nogil=True, error_model="numpy")
def piece_statistics(state, thrust, power, saturated, count, times, trim, state_index,
                     yaw_prev, has_prev, per_limit, thrust_at, power_at, hit_scale, peak,
                     peak_time, max_thrust, max_power, thrust_hits, power_hits, sat_hits,
                     sat_by_input, outputs):  # fmt: skip
    """Bring the running statistics up to date with the first ``count`` samples of a piece.

    Parameters
    ----------
    state : numpy.ndarray, shape (B, n, n_x)
        The piece's states.
    thrust, power : numpy.ndarray, shape (B, n, n_r)
        [N], [W].
    saturated : numpy.ndarray of bool, shape (B, n, n_u)
    count : int
        Samples counted (the last one may be the next piece's first) [-].
    times : numpy.ndarray, shape (count,)
        Their times [s].
    trim : numpy.ndarray, shape (B, 12)
        Each run's outputs at trim (nine states, roll, pitch, yaw) [SI].
    state_index : numpy.ndarray of int, shape (9,)
        Where :data:`OUTPUT_STATES` are in the state vector.
    yaw_prev : numpy.ndarray, shape (B,)
        The unwrapped yaw of the sample before the piece [rad] (``has_prev``), updated.
    has_prev : bool
    per_limit, thrust_at, power_at : numpy.ndarray, shape (B, n_r)
        Thrust for the thrust ratio (NaN: no ratio), thrust and power at the limits.
    hit_scale : float
        A sample is at a limit at or above ``limit * hit_scale`` [-].
    peak, peak_time : numpy.ndarray, shape (B, 12)
        Largest deviation from trim [SI] and when [s], updated.
    max_thrust, max_power : numpy.ndarray, shape (B, n_r)
        Largest ratios to the limits [-], updated.
    thrust_hits, power_hits, sat_hits : numpy.ndarray of int, shape (B,)
        Samples with a rotor at its thrust or power limit, or an input saturated, updated.
    sat_by_input : numpy.ndarray of int, shape (B, n_u)
        Samples each input saturated, updated.
    outputs : numpy.ndarray, shape (B, count, 12)
        The outputs of the counted samples (yaw unwrapped), written.
    """
    nb = state.shape[0]
    n_r, n_u = thrust.shape[2], saturated.shape[2]
    two_pi = 2.0 * np.pi
    for b in range(nb):
        for k in range(count):
            for o in range(9):
                outputs[b, k, o] = state[b, k, state_index[o]]
            phi, theta, psi = euler(state[b, k, 3], state[b, k, 4], state[b, k, 5],
                                    state[b, k, 6])  # fmt: skip
            outputs[b, k, 9], outputs[b, k, 10], outputs[b, k, 11] = phi, theta, psi
        # the heading continuous across pieces (numpy.unwrap of [yaw_prev, yaw...])
        last = yaw_prev[b] if has_prev else outputs[b, 0, 11]
        correction = 0.0
        for k in range(0 if has_prev else 1, count):
            raw = outputs[b, k, 11]
            dd = raw - last
            ddmod = np.mod(dd + np.pi, two_pi) - np.pi
            if ddmod == -np.pi and dd > 0.0:
                ddmod = np.pi
            if not np.abs(dd) < np.pi:
                correction += ddmod - dd
            outputs[b, k, 11] = raw + correction
            last = raw
        if count > 0:
            yaw_prev[b] = outputs[b, count - 1, 11]
        # peaks: the first sample of the largest |deviation|
        for o in range(12):
            best, at = -1.0, 0
            for k in range(count):
                a = np.abs(outputs[b, k, o] - trim[b, o])
                if a > best or (a != a and best == best):
                    best, at = a, k
            if count > 0:
                val = outputs[b, at, o] - trim[b, o]
                if np.abs(val) > np.abs(peak[b, o]):
                    peak[b, o] = val
                    peak_time[b, o] = times[at]
        # rotor and input limits
        for r in range(n_r):
            mt, mp = np.nan, np.nan
            for k in range(count):
                vt, vp = thrust[b, k, r] / per_limit[b, r], power[b, k, r] / power_at[b, r]
                mt = vt if k == 0 else _larger(mt, vt)
                mp = vp if k == 0 else _larger(mp, vp)
            if count > 0:
                max_thrust[b, r] = _larger(max_thrust[b, r], mt)
                max_power[b, r] = _larger(max_power[b, r], mp)
        for k in range(count):
            at_t = at_p = at_s = False
            for r in range(n_r):
                at_t = at_t or thrust[b, k, r] >= thrust_at[b, r] * hit_scale
                at_p = at_p or power[b, k, r] >= power_at[b, r] * hit_scale
            for m in range(n_u):
                if saturated[b, k, m]:
                    at_s = True
                    sat_by_input[b, m] += 1
            if at_t:
                thrust_hits[b] += 1
            if at_p:
                power_hits[b] += 1
            if at_s:
                sat_hits[b] += 1
