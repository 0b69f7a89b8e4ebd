"""Eigenvalues and named modes of the paper's 4-state models for all variants of a sweep.

One reason: the modes of the longitudinal and lateral models from their
stability derivatives. Each 4-state model has a zero first column (the DC
velocity is a pure integrator), so its eigenvalues are 0 and those of the 3x3
block of the other states, ``[w, q, theta]`` and ``[p, r, phi]``, computed by
the closed-form kernel :func:`hoverlta.core.eig4.eigvals3`. The participation
of state ``i`` in the mode of a simple eigenvalue ``l`` of a 3x3 block ``A`` is
``det(l I - A_ii) / p'(l)`` (``A_ii``: ``A`` without row and column ``i``),
which fills the mode slots (oscillation, real root, maximum real part) and
names the modes as ``hoverlta analyze`` does, without eigenvectors.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.eig4 import eigvals3
from hoverlta.core.hover import OK
from hoverlta.core.vehicle_arrays import FloatArray

__all__ = ["LAT_NAMES", "LON_NAMES", "MODES_BLOCK", "ORIGIN_TOL", "put_modes"]

MODES_BLOCK = 32768
"""Variants per block of the mode post-processing (arrays of 3 per variant) [-]."""

ORIGIN_TOL = 1e-9
"""As :func:`hoverlta.core.modes.modal_properties`: ``|lambda|`` at or below is the origin [1/s]."""

LON_NAMES = ("heave", "pitch", "heave oscillation", "pitch oscillation", "surge")
"""Longitudinal mode names by digit of the mode code."""
LAT_NAMES = ("yaw", "roll", "yaw oscillation", "roll-sway oscillation", "sway")
"""Lateral mode names by digit of the mode code."""


def put_modes(out: dict[str, np.ndarray], valid: dict[str, np.ndarray], status: np.ndarray) -> None:
    """Write the mode columns of all variants from their stability derivative columns.

    Parameters
    ----------
    out, valid : dict of str to numpy.ndarray, shape (N,)
        The result columns and their validity; reads ``Z_w`` .. ``N_phi``
        [1/s, 1/s^2, ...], writes the mode slots (``pitch_*``, ``heave_*``,
        ``roll_*``, ``yaw_*``: eigenvalues [1/s], natural frequencies [rad/s],
        damping ratios [-], periods and time constants [s]), ``lon_max_real``,
        ``lat_max_real`` [1/s] and the mode names ``lon_modes``, ``lat_modes``
        (object arrays of str).
    status : numpy.ndarray of int8, shape (N,)
        Status codes; modes only where 0 (:data:`hoverlta.core.hover.OK`).
    """
    N = status.size
    codes = {"lon": np.zeros(N, dtype=np.int64), "lat": np.zeros(N, dtype=np.int64)}
    with np.errstate(all="ignore"):
        _modes(out, valid, status, codes)
    out["lon_modes"] = _decode(codes["lon"], LON_NAMES)
    out["lat_modes"] = _decode(codes["lat"], LAT_NAMES)
    ok = status == OK
    valid["lon_modes"] = ok.copy()
    valid["lat_modes"] = ok.copy()


def _decode(codes: NDArray[np.int64], names: tuple[str, ...]) -> np.ndarray:
    """Mode names (object array of str) of mode codes: four octal digits, 7 for none."""
    uniq, inv = np.unique(codes, return_inverse=True)
    text = []
    for c in uniq:
        parts = [(int(c) >> (3 * (3 - i))) & 7 for i in range(4)]
        text.append(", ".join(names[p] for p in parts if p != 7))
    return np.array(text, dtype=object)[inv.ravel()]


def _modes(out, valid, status, codes) -> None:
    """Eigenvalues of the 3x3 blocks [w, q, theta] and [p, r, phi] of all variants, and modes.

    One :func:`hoverlta.core.eig4.eigvals3` call per axis over the whole batch
    (the kernel blocks internally), then the mode slots and names in blocks.
    """
    N = status.size
    ok = status == OK
    okf = ok.astype(float)
    lon = np.zeros((N, 3, 3))
    lat = np.zeros((N, 3, 3))
    for (i, j), name in (
        ((0, 0), "Z_w"),
        ((0, 1), "Z_q"),
        ((1, 0), "M_w"),
        ((1, 1), "M_q"),
        ((1, 2), "M_theta"),
    ):
        np.multiply(np.where(ok, out[name], 0.0), okf, out=lon[:, i, j])
    for (i, j), name in (
        ((0, 0), "L_p"),
        ((0, 1), "L_r"),
        ((0, 2), "L_phi"),
        ((1, 0), "N_p"),
        ((1, 1), "N_r"),
        ((1, 2), "N_phi"),
    ):
        np.multiply(np.where(ok, out[name], 0.0), okf, out=lat[:, i, j])
    lon[:, 2, 1] = 1.0
    lat[:, 2, 0] = 1.0
    z_lon = eigvals3(lon)
    z_lat = eigvals3(lat)
    for start in range(0, N, MODES_BLOCK):
        B = slice(start, min(start + MODES_BLOCK, N))
        _block_modes(lon[B], lat[B], z_lon[B], z_lat[B], ok[B], B, out, valid, codes)


def _quads(m: FloatArray, lateral: bool, zero: FloatArray):
    """``(p_i, q_i)`` with ``det(l I - A_ii) = l^2 + p_i l + q_i`` for the three states."""
    a00, a01, a10, a11 = m[:, 0, 0], m[:, 0, 1], m[:, 1, 0], m[:, 1, 1]
    last = (-(a00 + a11), a00 * a11 - a01 * a10)
    if lateral:  # [p, r, phi]: without p, without r, without phi
        return [(-a11, zero), (-a00, -m[:, 0, 2]), last]
    return [(-a11, -m[:, 1, 2]), (-a00, zero), last]  # [w, q, theta]


def _aperiodic_share(quads, group: int, x: FloatArray) -> FloatArray:
    """Participation of state ``group`` in the real eigenvalue ``x`` (residue rule)."""
    mags = [np.abs((x + p) * x + q) for p, q in quads]
    tot = mags[0] + mags[1] + mags[2]
    return np.divide(mags[group], tot, out=np.zeros_like(tot), where=tot > 0)


def _block_modes(lon, lat, zl, zt, ok, B, out, valid, codes) -> None:
    """Mode slots, properties and names of one block from sorted 3x3 eigenvalues.

    ``zl``, ``zt`` are in the order of :func:`hoverlta.core.eig4.sort_eigenvalues`:
    a conjugate pair gives ``[l+, real, l-]`` (the usual case: the real root is
    then the heave or yaw mode), three real roots ``[r0 <= r1 <= r2]`` (the
    real-root slot is then the one with the most heave or yaw participation).
    """
    nb = ok.size
    zero = np.zeros(nb)
    for A, z, osc_slot, real_slot, key, group, lateral in (
        (lon, zl, "pitch", "heave", "lon", 0, False),
        (lat, zt, "roll", "yaw", "lat", 1, True),
    ):
        quads = _quads(A, lateral, zero)
        re, im = z.real, z.imag
        x0, y0, x1 = re[:, 0], im[:, 0], re[:, 1]
        osc = y0 > ORIGIN_TOL
        lam = x1.copy()
        ssum = 2.0 * x0
        prod = x0 * x0 + y0 * y0
        c_real1 = np.where(_aperiodic_share(quads, group, x1) >= 0.5, 0, 1)
        # the pair's group from the complex residues at x0 + i y0
        y2 = y0 * y0
        cm = []
        for p, q in quads:
            real = x0 * x0 - y2 + p * x0 + q
            imag = y0 * (2.0 * x0 + p)
            cm.append(np.sqrt(real * real + imag * imag))
        c_pair = np.where(cm[group] >= (cm[0] + cm[1] + cm[2]) - cm[group], 2, 3)
        neg1 = x1 < 0  # digits: 0/1 aperiodic/other group, +2 oscillatory, 4 integrator, 7 none
        d = [c_pair, np.where(neg1, c_real1, 4), np.where(neg1, 4, c_real1), np.full(nb, 7)]
        top = np.maximum(x0, x1)
        real_rows = np.flatnonzero(~osc)
        if real_rows.size:  # three real roots (overdamped): pick the real-root slot
            r = re[real_rows]
            qs = [(p[real_rows], q[real_rows]) for p, q in quads]
            part = np.stack([_aperiodic_share(qs, group, r[:, j]) for j in range(3)], axis=1)
            k = np.argmax(part, axis=1)
            ar = np.arange(real_rows.size)
            lam[real_rows] = r[ar, k]
            r1, r2 = r[ar, np.where(k == 0, 1, 0)], r[ar, np.where(k == 2, 1, 2)]
            ssum[real_rows] = r1 + r2
            prod[real_rows] = r1 * r2
            top[real_rows] = r[:, 2]
            cr = np.where(part >= 0.5, 0, 1)
            m = (r < 0).sum(axis=1)  # where the integrator's 0 goes among the roots
            for j in range(4):
                d[j][real_rows] = np.where(
                    j < m, cr[:, min(j, 2)], np.where(j == m, 4, cr[:, max(j - 1, 0)])
                )
        w_n = np.sqrt(prod)
        has_w = ok & (prod > 0)
        osc_ok = ok & osc
        for name, value, mask in (
            ("natural_frequency", w_n, has_w),
            ("damping_ratio", -ssum / (2.0 * w_n), has_w),
            ("eigenvalue_real", x0, osc_ok),
            ("eigenvalue_imag", y0, osc_ok),
            ("period", 2.0 * np.pi / y0, osc_ok),
        ):
            out[f"{osc_slot}_{name}"][B] = value
            valid[f"{osc_slot}_{name}"][B] = mask
        out[f"{real_slot}_eigenvalue"][B] = lam
        valid[f"{real_slot}_eigenvalue"][B] = ok
        out[f"{real_slot}_time_constant"][B] = -1.0 / lam
        valid[f"{real_slot}_time_constant"][B] = ok & (np.abs(lam) > ORIGIN_TOL)
        out[f"{key}_max_real"][B] = top
        valid[f"{key}_max_real"][B] = ok
        codes[key][B] = ((d[0] * 8 + d[1]) * 8 + d[2]) * 8 + d[3]
