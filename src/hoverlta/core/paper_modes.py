"""Modes of the paper's 4-state models (Eqs. 8-9): eigenvalues, names and mode slots.

One implementation for a batch of any size (``hoverlta analyze`` one vehicle,
a sweep its variants). Each 4-state model has a zero first column (the DC
velocity is a pure integrator), so its eigenvalues are 0 and those of the 3x3
block of the other states, ``[w, q, theta]`` and ``[p, r, phi]``, computed by
the closed-form kernel :func:`hoverlta.core.eig4.eigvals3`. The participation
of state ``i`` in the mode of a simple eigenvalue ``l`` of a 3x3 block ``A`` is
the residue ``det(l I - A_ii) / p'(l)`` (``A_ii``: ``A`` without row and column
``i``); normalised, it equals the ``|V W|`` participation of
:func:`hoverlta.core.modes.participation_factors` without
eigenvectors (tested). A mode is named after the motion group with the larger
participation (a tie within :data:`hoverlta.core.modes.TIE_TOL`: the first
in :data:`hoverlta.core.modes.GROUPS`), the integrator is surge (sway). Where the
residues are not defined (a second root at the origin or a repeated root: the CB
at the CG), the vehicle's axis is named by the general method of
:func:`hoverlta.core.modes.mode_names` instead, for a sweep as for ``analyze``.

Per axis, :class:`AxisModes` has the roots, the names (a code of four octal
digits per vehicle, in the mode order of :func:`hoverlta.core.eig4.sort_eigenvalues`)
and the two mode slots: the oscillation (``pitch``, ``roll``) as the quadratic
factor ``s^2 + 2 zeta omega s + omega^2`` of the conjugate pair -- or, without
one, of the two real roots other than the one with the most heave (yaw)
participation -- and the real root with the most heave (yaw) participation.
For one vehicle, :func:`axis_mode_list` gives the axis' :class:`~hoverlta.core.modes.Mode`
list (what ``analyze`` reports), with eigenvectors from the block's structure (the
kinematic row: ``q = lambda theta``, ``p = lambda phi``), no SVD.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.eig4 import _cdiv, eigvals3
from hoverlta.core.jit import batch_empty, python_seconds, run_kernel
from hoverlta.core.linear_model import LATERAL, LONGITUDINAL, PaperModel
from hoverlta.core.modes import (
    TIE_TOL,
    Mode,
    classify_modes,
    eigen_decomposition,
    modal_scalars,
    mode_mask,
    mode_names,
)

__all__ = [
    "AXES",
    "LAT_NAMES",
    "LON_NAMES",
    "ORIGIN_TOL",
    "AxisModes",
    "axis_mode_list",
    "block_matrix",
    "mode_digits",
    "mode_names_of_codes",
    "paper_modes",
]

ORIGIN_TOL = 1e-9
"""As :func:`hoverlta.core.modes.modal_properties`: ``|lambda|`` at or below is the origin [1/s]."""

LON_NAMES = ("heave", "pitch", "heave oscillation", "pitch oscillation", "surge",
             "surge oscillation")  # fmt: skip
"""Longitudinal mode names by digit of the mode code (every name
:func:`hoverlta.core.modes.mode_names` can give the states ``u_DC, w_DC, q, theta``)."""
LAT_NAMES = ("yaw", "roll", "yaw oscillation", "roll-sway oscillation", "sway",
             "sway oscillation")  # fmt: skip
"""Lateral mode names by digit of the mode code (states ``v_DC, p, r, phi``)."""

AXES = {
    "longitudinal": dict(states=("w_DC", "q", "theta"), group=0, names=LON_NAMES, lateral=False,
                         entries={"Z_w": (0, 0), "Z_q": (0, 1), "M_w": (1, 0), "M_q": (1, 1),
                                  "M_theta": (1, 2)}, kinematic=(2, 1), integrator="X_theta",
                         model_states=LONGITUDINAL),
    "lateral": dict(states=("p", "r", "phi"), group=1, names=LAT_NAMES, lateral=True,
                    entries={"L_p": (0, 0), "L_r": (0, 1), "L_phi": (0, 2), "N_p": (1, 0),
                             "N_r": (1, 1), "N_phi": (1, 2)}, kinematic=(2, 0),
                    integrator="Y_phi", model_states=LATERAL),
}  # fmt: skip
"""Per axis: the 3x3 block's states, the state of the digit-0 group (heave: ``w``;
yaw: ``r``), the names, the derivatives' places in the block, the derivative in the
DC velocity's row (place (0, 3) of the 4-state matrix) and the 4-state model's states."""

_HALF_TIE = 0.5e-12  # a group share within this of 1/2 is a tie (participations 1e-12 apart)
FloatArray = NDArray[np.float64]


def block_matrix(
    derivatives: Mapping[str, FloatArray], axis: str, ok: NDArray[np.bool_] | None = None
) -> FloatArray:
    """The 3x3 block ``[w, q, theta]`` or ``[p, r, phi]`` of an axis, ``(B, 3, 3)`` [SI].

    ``derivatives`` maps the derivative names (``Z_w`` .. ``N_phi``) to arrays of the
    batch (:meth:`hoverlta.core.linear_model.PaperModel.derivatives`, or a sweep's
    columns). Rows not ``ok`` are zero (their inputs may be anything).
    """
    names = AXES[axis]["entries"]
    values = [derivatives[k] for k in names] + ([] if ok is None else [ok])
    m = np.zeros(np.broadcast(*values).shape + (3, 3))
    _fill_block(m, derivatives, axis, None if ok is None or ok.all() else ok)
    return m


def _fill_block(
    m: FloatArray, derivatives: Mapping[str, FloatArray], axis: str, ok: NDArray[np.bool_] | None
) -> None:
    """Write the derivatives and the kinematic 1 of an axis into the zero blocks ``m``
    ``(..., 3, 3)``; with ``ok``, zero in the rows not ``ok``."""
    spec = AXES[axis]
    for name, (i, j) in spec["entries"].items():
        v = derivatives[name]
        m[..., i, j] = v if ok is None else np.where(ok, v, 0.0)
    i, j = spec["kinematic"]
    m[..., i, j] = 1.0


def _minor_polynomials(a00: float, a01: float, a02: float, a10: float, a11: float, a12: float,
                       lateral: bool) -> tuple[float, ...]:  # fmt: skip
    """``(p_0, p_1, p_2, q_0, q_1, q_2)`` of ``det(l I - A_ii) = l^2 + p_i l + q_i`` of a
    block with the first two rows ``a00 .. a12`` without state ``i`` (``[w, q, theta]`` or
    ``[p, r, phi]``; a loop-kernel helper, :mod:`hoverlta.core.jit`: scalars only, as a
    call with an array costs more than the sums)."""
    if lateral:
        q0, q1 = 0.0, -a02
    else:
        q0, q1 = -a12, 0.0
    return -a11, -a00, -(a00 + a11), q0, q1, a00 * a11 - a01 * a10


def _residues(x: float, y: float, p0: float, p1: float, p2: float, q0: float, q1: float,
              q2: float) -> tuple[float, float, float]:  # fmt: skip
    """``|det(l I - A_ii)|`` of the three states at the root ``l = x + i y`` (a loop-kernel
    helper): ``|(x + p_i) x + q_i|`` for a real root (``y == 0``), else the modulus of
    ``x^2 - y^2 + p_i x + q_i + i y (2 x + p_i)``."""
    if y == 0.0:
        return abs((x + p0) * x + q0), abs((x + p1) * x + q1), abs((x + p2) * x + q2)
    y2 = y * y
    re_ = x * x - y2 + p0 * x + q0
    im_ = y * (2.0 * x + p0)
    c0 = math.sqrt(re_ * re_ + im_ * im_)
    re_ = x * x - y2 + p1 * x + q1
    im_ = y * (2.0 * x + p1)
    c1 = math.sqrt(re_ * re_ + im_ * im_)
    re_ = x * x - y2 + p2 * x + q2
    im_ = y * (2.0 * x + p2)
    c2 = math.sqrt(re_ * re_ + im_ * im_)
    return c0, c1, c2


@dataclass(frozen=True)
class AxisModes:
    """The modes of one axis of the paper's model for a batch; arrays ``(B,)``.

    Attributes
    ----------
    axis : str
        ``"longitudinal"`` or ``"lateral"``.
    matrix : numpy.ndarray, shape (B, 3, 3)
        The 3x3 block (rows not computed are zero).
    roots : numpy.ndarray of complex, shape (B, 3)
        Its eigenvalues in the order of :func:`hoverlta.core.eig4.sort_eigenvalues`
        (a pair ``[l+, real, l-]`` or three real ``r0 <= r1 <= r2``) [1/s].
    codes : numpy.ndarray of int64
        Mode names: four octal digits in mode order (index into :data:`LON_NAMES`
        or :data:`LAT_NAMES`; 7: none).
    general : numpy.ndarray of bool
        Vehicles whose residues are not defined (a root at the origin besides the
        integrator's, or a repeated root: the CB at the CG), named by the general
        method (:func:`hoverlta.core.modes.mode_names` from LAPACK eigenvectors and
        the origin cluster's invariant subspace) -- as :func:`axis_mode_list` names them.
    oscillatory : numpy.ndarray of bool
        A conjugate pair (``Im > ORIGIN_TOL``).
    natural_frequency, damping_ratio : numpy.ndarray
        Of the oscillation slot's quadratic factor [rad/s], [-]; defined where
        ``has_frequency`` (a product of the two roots > 0).
    has_frequency : numpy.ndarray of bool
    eigenvalue_real, eigenvalue_imag, period : numpy.ndarray
        Of the pair [1/s], [1/s], [s]; defined where ``oscillatory``.
    real_eigenvalue : numpy.ndarray
        The real slot's root [1/s].
    max_real : numpy.ndarray
        The largest real part of the axis' eigenvalues (the integrator's 0 included) [1/s].
    """

    axis: str
    matrix: FloatArray
    roots: NDArray[np.complex128]
    codes: NDArray[np.int64]
    general: NDArray[np.bool_]
    oscillatory: NDArray[np.bool_]
    natural_frequency: FloatArray
    damping_ratio: FloatArray
    has_frequency: NDArray[np.bool_]
    eigenvalue_real: FloatArray
    eigenvalue_imag: FloatArray
    period: FloatArray
    real_eigenvalue: FloatArray
    max_real: FloatArray

    @property
    def real_time_constant(self) -> FloatArray:
        """``-1 / lambda`` of the real slot [s]; defined where :attr:`has_time_constant`."""
        with np.errstate(divide="ignore"):
            return -1.0 / self.real_eigenvalue

    @property
    def has_time_constant(self) -> NDArray[np.bool_]:
        """Where the real slot is away from the origin."""
        return np.abs(self.real_eigenvalue) > ORIGIN_TOL

    def names(self) -> np.ndarray:
        """The mode names of each vehicle, ``"pitch oscillation, heave, surge"`` (object array)."""
        return mode_names_of_codes(self.codes, self.axis)


def mode_digits(code: int) -> list[int]:
    """The four digits of a mode code, in mode order (7: none)."""
    return [(int(code) >> (3 * (3 - i))) & 7 for i in range(4)]


@functools.lru_cache(maxsize=1024)
def _code_labels(axis: str, code: int) -> tuple[str, ...]:
    """The mode names of one mode code, in mode order (a code has 8**4 values)."""
    names = AXES[axis]["names"]
    return tuple(names[d] for d in mode_digits(code) if d != 7)


def mode_names_of_codes(codes: NDArray[np.int64], axis: str) -> np.ndarray:
    """Mode names of mode codes, ``"pitch oscillation, heave, surge"`` (object array of str)."""
    codes = np.asarray(codes, dtype=np.int64)
    lut = np.empty(8**4, dtype=object)  # every code is four octal digits
    for c in np.flatnonzero(np.bincount(codes.ravel(), minlength=lut.size)):
        lut[c] = ", ".join(_code_labels(axis, int(c)))
    return lut[codes]


def paper_modes(
    model: PaperModel | Mapping[str, FloatArray], ok: NDArray[np.bool_]
) -> dict[str, AxisModes]:
    """The modes of the paper's longitudinal and lateral models of a batch.

    Parameters
    ----------
    model : PaperModel or mapping of str to numpy.ndarray
        The models, or their derivatives by name (``X_theta`` .. ``N_phi`` of
        :meth:`hoverlta.core.linear_model.PaperModel.derivatives`, arrays ``(B,)``).
    ok : numpy.ndarray of bool, shape (B,)
        The vehicles to compute (the others get zero matrices, no meaning).

    Returns
    -------
    dict of str to AxisModes
        ``"longitudinal"`` and ``"lateral"``.
    """
    derivatives = model.derivatives() if isinstance(model, PaperModel) else model
    nb = ok.shape[0]
    masked = not ok.all()  # all ok: the values as they are
    m = np.zeros((2 * nb, 3, 3))  # the longitudinal blocks, then the lateral ones
    lon, lat = m[:nb], m[nb:]
    for axis, block in zip(AXES, (lon, lat), strict=True):
        _fill_block(block, derivatives, axis, ok if masked else None)
    codes = np.empty(2 * nb, dtype=np.int64)
    flags = np.empty((3, 2 * nb), dtype=bool)
    out = batch_empty((7,), 2 * nb)
    groups = AXES["longitudinal"]["group"], AXES["lateral"]["group"]
    if nb <= 64:  # few vehicles: one call of each kernel for both axes
        z = eigvals3(m)
        general = run_kernel(_axis_kernel, 2 * nb, m, z, ok, nb, *groups, codes, flags, out)
        roots = z[:nb], z[nb:]
    else:  # the axes apart (the same numbers)
        roots = eigvals3(lon), eigvals3(lat)
        general = 0
        for i, z in enumerate(roots):
            rows = slice(i * nb, (i + 1) * nb)
            general += run_kernel(_axis_kernel, nb, m[rows], z, ok, nb * (1 - i), *groups,
                                  codes[rows], flags[:, rows], out[:, rows])  # fmt: skip
    return {
        axis: _axis_modes(axis, block, z, derivatives, codes[rows], flags[:, rows],
                          out[:, rows], general > 0)  # fmt: skip
        for axis, block, z, rows in zip(AXES, (lon, lat), roots,
                                        (slice(0, nb), slice(nb, 2 * nb)), strict=True)
    }


@python_seconds(4e-6)  # measured per vehicle and axis in Python
def _axis_kernel(m, z, ok, lateral_from, group_lon, group_lat, codes, flags, out):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): mode slots and codes of the axes.

    Per row ``k`` of the blocks ``m`` ``(R, 3, 3)`` [SI] (rows from ``lateral_from`` on
    lateral, the others longitudinal) and their sorted roots ``z`` ``(R, 3)`` [1/s]: the
    residues ``det(l I - A_ii) = l^2 + p_i l + q_i`` (:func:`_residues`) of the three
    states at the real root ``z[k, 1]`` and at the pair's root ``z[k, 0]``, the digit-0
    group's share of each (state ``group_lon`` or ``group_lat``), the mode digits (0/1
    aperiodic of the digit-0/other group, +2 oscillatory, 4 integrator, 7 none) in mode
    order; for three real roots the real-root slot (the most participation of the
    group, the first at a tie) and the other two as the oscillation slot's factor.
    Writes ``codes[k]``, ``flags[:, k]``: residues not defined (a second root at the
    origin or a repeated root) in a vehicle to compute (``ok`` ``(B,)``, of each axis'
    rows), a pair, has a frequency; ``out[:, k]``: ``w_n`` [rad/s], ``zeta`` [-], the
    pair's real and imaginary part [1/s], period [s], the real slot's root [1/s], the
    largest real part [1/s]. Returns the number of rows with the first flag. A division
    by zero gives the IEEE result without dividing (inf with the quotient's sign, NaN
    for 0/0); a negative product of roots gives ``w_n`` NaN.
    """
    hi = 0.5 + _HALF_TIE  # lateral: a share above it is yaw (a tie is roll)
    lo = 0.5 - _HALF_TIE  # longitudinal: a share at or above it is heave (a tie too)
    two_pi = 2.0 * math.pi
    general = 0
    for k in range(m.shape[0]):
        lateral = k >= lateral_from
        group = group_lat if lateral else group_lon
        p0, p1, p2, q0, q1, q2 = _minor_polynomials(
            float(m[k, 0, 0]), float(m[k, 0, 1]), float(m[k, 0, 2]), float(m[k, 1, 0]),
            float(m[k, 1, 1]), float(m[k, 1, 2]), lateral)  # fmt: skip
        x0, y0, x1 = float(z[k, 0].real), float(z[k, 0].imag), float(z[k, 1].real)
        o = y0 > ORIGIN_TOL
        # the real root z[k, 1]: residue magnitudes, the group's share
        g0, g1, g2 = _residues(x1, 0.0, p0, p1, p2, q0, q1, q2)
        t1 = g0 + g1 + g2
        s1 = ((g0 if group == 0 else g1) / t1) if t1 > 0 else 0.0
        c_real1 = 0 if ((s1 > hi) if lateral else (s1 >= lo)) else 1
        # the pair's root x0 + i y0 (used where it is one: o)
        c0, c1, c2 = _residues(x0, y0, p0, p1, p2, q0, q1, q2)
        tot = c0 + c1 + c2
        share = ((c0 if group == 0 else c1) / tot) if tot > 0 else 0.0
        c_pair = 2 if ((share > hi) if lateral else (share >= lo)) else 3
        und = t1 == 0 or abs(x1) <= ORIGIN_TOL or (o and tot == 0)
        lam = x1
        ssum = 2.0 * x0
        prod = x0 * x0 + y0 * y0
        top = x0 if (x0 > x1 or x0 != x0) else x1  # numpy.maximum (NaN first)
        if o:
            d1, d2 = (c_real1, 4) if x1 < 0 else (4, c_real1)
            code = ((c_pair * 8 + d1) * 8 + d2) * 8 + 7
        else:  # three real roots r0 <= r1 <= r2 (overdamped): pick the real-root slot
            r0, r1, r2 = x0, x1, float(z[k, 2].real)
            g0, g1, g2 = _residues(r0, 0.0, p0, p1, p2, q0, q1, q2)
            t0 = g0 + g1 + g2
            s0 = ((g0 if group == 0 else g1) / t0) if t0 > 0 else 0.0
            g0, g1, g2 = _residues(r2, 0.0, p0, p1, p2, q0, q1, q2)
            t2 = g0 + g1 + g2
            s2 = ((g0 if group == 0 else g1) / t2) if t2 > 0 else 0.0
            und = (und or t0 == 0 or t2 == 0 or r0 == r1 or r1 == r2 or abs(r0) <= ORIGIN_TOL
                   or abs(r1) <= ORIGIN_TOL or abs(r2) <= ORIGIN_TOL)  # fmt: skip
            best = 0  # numpy.argmax: the first largest share, a NaN first
            if s0 == s0:
                if s1 != s1:
                    best = 1
                else:
                    if s1 > s0:
                        best = 1
                    if s2 != s2 or s2 > (s1 if best == 1 else s0):
                        best = 2
            if best == 0:
                lam, f1, f2 = r0, r1, r2
            elif best == 1:
                lam, f1, f2 = r1, r0, r2
            else:
                lam, f1, f2 = r2, r0, r1
            ssum = f1 + f2
            prod = f1 * f2
            top = r2
            e0 = 0 if ((s0 > hi) if lateral else (s0 >= lo)) else 1
            e1 = 0 if ((s1 > hi) if lateral else (s1 >= lo)) else 1
            e2 = 0 if ((s2 > hi) if lateral else (s2 >= lo)) else 1
            n_neg = (1 if r0 < 0 else 0) + (1 if r1 < 0 else 0) + (1 if r2 < 0 else 0)
            code = 0
            for j in range(4):  # the integrator's 0 among the roots in ascending order
                if j == n_neg:
                    d = 4
                else:
                    i = j if j < n_neg else j - 1
                    d = e0 if i == 0 else (e1 if i == 1 else e2)
                code = code * 8 + d
        w = math.sqrt(prod) if prod >= 0 else math.nan
        den = 2.0 * w
        if den != 0:
            zt = -ssum / den
        elif ssum == 0 or ssum != ssum:
            zt = math.nan
        else:
            zt = math.copysign(math.inf, -ssum) * math.copysign(1.0, den)
        und = und and ok[k - lateral_from if lateral else k]
        general += 1 if und else 0
        codes[k] = code
        flags[0, k] = und
        flags[1, k] = o
        flags[2, k] = prod > 0
        out[0, k] = w
        out[1, k] = zt
        out[2, k] = x0
        out[3, k] = y0
        out[4, k] = two_pi / y0 if y0 != 0 else math.copysign(math.inf, y0)
        out[5, k] = lam
        out[6, k] = top
    return general


def _axis_modes(
    axis: str, m: FloatArray, z: NDArray, derivatives, codes, flags, out, any_general: bool
) -> AxisModes:
    """The :class:`AxisModes` of one axis from the outputs of :func:`_axis_kernel` (its rows
    of them), with the general method where the residues are not defined (if
    ``any_general``: in a vehicle of either axis)."""
    general = flags[0]
    if any_general and general.any():
        rows = np.flatnonzero(general)
        a4 = axis_matrix(derivatives, axis, m, rows)
        finite = np.all(np.isfinite(a4), axis=(1, 2))
        rows, a4 = rows[finite], a4[finite]
        general[:] = False
        general[rows] = True
        with np.errstate(invalid="ignore", divide="ignore"):
            codes[rows] = _general_codes(axis, a4)
    return AxisModes(
        axis=axis, matrix=m, roots=z, codes=codes, general=general, oscillatory=flags[1],
        natural_frequency=out[0], damping_ratio=out[1], has_frequency=flags[2],
        eigenvalue_real=out[2], eigenvalue_imag=out[3], period=out[4], real_eigenvalue=out[5],
        max_real=out[6],
    )  # fmt: skip


def axis_matrix(
    derivatives: Mapping[str, FloatArray], axis: str, block: FloatArray, rows: NDArray[np.intp]
) -> FloatArray:
    """The 4-state matrices of an axis (states :data:`LONGITUDINAL` or :data:`LATERAL`) of
    the vehicles ``rows``, ``(k, 4, 4)`` [SI]: the 3x3 ``block`` (:func:`block_matrix`) with
    the DC velocity's row and zero column (as
    :attr:`hoverlta.core.linear_model.PaperModel.longitudinal`)."""
    a4 = np.zeros((rows.size, 4, 4))
    a4[:, 1:, 1:] = block[rows]
    first = np.asarray(derivatives[AXES[axis]["integrator"]], dtype=float)
    a4[:, 0, 3] = np.broadcast_to(first, (block.shape[0],))[rows]
    return a4


def _general_codes(axis: str, a4: FloatArray) -> NDArray[np.int64]:
    """Mode codes of 4-state matrices ``(k, 4, 4)`` named by the general method
    (:func:`hoverlta.core.modes.mode_names`, the names of
    :func:`hoverlta.core.modes.classify_modes`), in mode order."""
    spec = AXES[axis]
    lam, vec = eigen_decomposition(a4)
    names = mode_names(lam, vec, state_names=spec["model_states"], axis=axis, A=a4)
    digits = np.full(names.shape, 7, dtype=np.int64)
    for i, name in enumerate(spec["names"]):
        digits[names == name] = i
    keep = mode_mask(lam, ORIGIN_TOL)
    # the modes first, in eigenvalue order (a conjugate pair once), then 7 (none)
    order = np.argsort(~keep, axis=1, kind="stable")
    d = np.where(np.take_along_axis(keep, order, axis=1),
                 np.take_along_axis(digits, order, axis=1), 7)  # fmt: skip
    return ((d[:, 0] * 8 + d[:, 1]) * 8 + d[:, 2]) * 8 + d[:, 3]


def _precedes(xi: float, yi: float, xj: float, yj: float) -> bool:
    """Whether ``xi + i yi`` comes strictly before ``xj + i yj`` in the order of
    :func:`hoverlta.core.eig4.sort_eigenvalues` (key ``(-Im, Re)``; a loop-kernel helper)."""
    return -yi < -yj or (-yi == -yj and xi < xj)


def _block_null_vector(a00: float, a01: float, a02: float, a10: float, a11: float, a12: float,
                       lateral: bool, x: float, y: float) -> tuple[float, ...]:  # fmt: skip
    """A null vector ``(w_0, w_1, w_2)`` of ``M - lambda I`` (``M``: the block with the first
    two rows ``a00 .. a12``), ``lambda = x + i y``, as six floats (re, im of each; a
    loop-kernel helper), not normalised.

    The block's last row is kinematic (``theta' = q``, ``phi' = p``: state ``k = 1`` or
    ``0``), so ``w_k = lambda w_2``, and each of the two other rows ``i`` reads
    ``alpha_i w_o + beta_i w_2 = 0`` (``o``: the remaining state, ``w`` or ``r``) with
    ``alpha_i = M_io - lambda [i = o]``, ``beta_i = (M_ik - lambda [i = k]) lambda + M_i2``.
    The row with the largest coefficient (``|re| + |im|``, the first of equals) gives
    ``(w_o, w_2) = (-beta_i, alpha_i)`` (no division; both rows zero -- a repeated
    root -- give ``w_o = 1, w_2 = 0``).
    """
    # the rows' entries of the states o and k (lateral: k = p, o = r; else k = q, o = w)
    o0, k0, o1, k1 = (a01, a00, a11, a10) if lateral else (a00, a01, a10, a11)
    best, br, bi, cr, ci = -1.0, 1.0, 0.0, 0.0, 0.0  # alpha (br, bi), beta (cr, ci)
    for i in range(2):
        mo, mk, ml = (o0, k0, a02) if i == 0 else (o1, k1, a12)
        own = (i == 1) if lateral else (i == 0)  # row i is state o's (else k's)
        ar, ai = mo - (x if own else 0.0), -y if own else 0.0
        kr, ki = mk - (0.0 if own else x), 0.0 if own else -y
        er = kr * x - ki * y + ml
        ei = kr * y + ki * x
        size = max(abs(ar) + abs(ai), abs(er) + abs(ei))
        if size > best:
            best, br, bi, cr, ci = size, ar, ai, er, ei
    if not best > 0.0:
        br, bi, cr, ci = 0.0, 0.0, -1.0, 0.0
    # w_o = -beta, w_2 = alpha, w_k = lambda alpha
    wor, woi, w2r, w2i = -cr, -ci, br, bi
    wkr, wki = x * br - y * bi, x * bi + y * br
    if lateral:  # states p (k), r (o), phi
        return wkr, wki, wor, woi, w2r, w2i
    return wor, woi, wkr, wki, w2r, w2i  # w (o), q (k), theta


def _normalised(ar: float, ai: float, br: float, bi: float, cr: float, ci: float, dr: float,
                di: float) -> tuple[float, ...]:  # fmt: skip
    """The vector ``(a, b, c, d)`` (re, im of each) scaled to unit 2-norm with its largest
    component (squared modulus, the first of equals) real and positive, the phase of
    :func:`hoverlta.core.modes.eigen_decomposition`; no negative zeros (a loop-kernel
    helper). A zero, infinite or NaN vector gives NaN."""
    # scaled by a power of two first (exact): no underflow or overflow of the squares
    top = max(abs(ar), abs(ai), abs(br), abs(bi), abs(cr), abs(ci), abs(dr), abs(di))
    if not 0.0 < top < math.inf:  # zero, infinite or NaN
        return math.nan, math.nan, math.nan, math.nan, math.nan, math.nan, math.nan, math.nan
    f = math.ldexp(1.0, -math.frexp(top)[1])
    ar, ai, br, bi, cr, ci = ar * f, ai * f, br * f, bi * f, cr * f, ci * f
    dr, di = dr * f, di * f
    ma, mb, mc, md = ar * ar + ai * ai, br * br + bi * bi, cr * cr + ci * ci, dr * dr + di * di
    big, pr, pi, m2 = 0, ar, ai, ma  # m2 >= 1/4 below
    if mb > m2:
        big, pr, pi, m2 = 1, br, bi, mb
    if mc > m2:
        big, pr, pi, m2 = 2, cr, ci, mc
    if md > m2:
        big, pr, pi, m2 = 3, dr, di, md
    # v conj(v_big) / |v_big|^2 (v_big becomes 1), then over the norm (>= 1)
    ar, ai = (ar * pr + ai * pi) / m2, (ai * pr - ar * pi) / m2
    br, bi = (br * pr + bi * pi) / m2, (bi * pr - br * pi) / m2
    cr, ci = (cr * pr + ci * pi) / m2, (ci * pr - cr * pi) / m2
    dr, di = (dr * pr + di * pi) / m2, (di * pr - dr * pi) / m2
    norm = math.sqrt((ar * ar + ai * ai) + (br * br + bi * bi) + (cr * cr + ci * ci)
                     + (dr * dr + di * di))  # fmt: skip
    ar, ai = (1.0 / norm, 0.0) if big == 0 else (ar / norm + 0.0, ai / norm + 0.0)
    br, bi = (1.0 / norm, 0.0) if big == 1 else (br / norm + 0.0, bi / norm + 0.0)
    cr, ci = (1.0 / norm, 0.0) if big == 2 else (cr / norm + 0.0, ci / norm + 0.0)
    dr, di = (1.0 / norm, 0.0) if big == 3 else (dr / norm + 0.0, di / norm + 0.0)
    return ar, ai, br, bi, cr, ci, dr, di


@python_seconds(50e-6)  # measured per vehicle in Python (48-49 us)
def _mode_list_kernel(a4, m, z, wn, lateral, out, vec):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): the modes of one axis per vehicle.

    Per vehicle ``b`` of the 4-state models ``a4[b] = [[0, row], [0, m[b]]]`` (``a4`` ``(B, 4,
    4)``, ``row``: the DC velocity's row without its zero; ``m`` ``(B, 3, 3)``: the block [SI]):
    the eigenvalues, the integrator's 0 and the roots ``z[b]`` (``(B, 6)``: re, im)
    [1/s] of the block (moduli ``wn[b]`` [rad/s]), in the order of
    :func:`hoverlta.core.eig4.eigenvalue_order` (stable, by ``(-Im, Re)``); the modes
    among them (a conjugate pair once, ``Im > 0``) into the slots ``s = 0, 1, ...`` of
    ``out[b, s]`` ``(B, 4, 13)``:

    - 0, 1: the eigenvalue's re, im [1/s]; 2-5: modulus [rad/s], damping ratio [-],
      period [s], time constant [s] (:func:`hoverlta.core.modes.modal_scalars`);
    - 6-9: participation of the four states [-] (the integrator: the DC velocity
      alone; a root: its residues (:func:`_residues`) normalised, a root counted
      real, ``|Im| <= ORIGIN_TOL``, at its real part as in :func:`_axis_kernel`);
    - 10: the dominant state (the first within :data:`hoverlta.core.modes.TIE_TOL` of
      the largest participation, as :func:`hoverlta.core.modes.first_max`), -1 in a
      slot without a mode; 11, 12: oscillatory, at the origin (1.0 or 0.0);

    and the eigenvector ``vec[b, s]`` (4 complex as 8 floats, :func:`_normalised`):
    ``e_0`` for the integrator (and a root at 0), else ``[row . w / lambda, w]`` with
    the block's null vector ``w`` (:func:`_block_null_vector`). The roots are taken
    finite. Returns the number of vehicles whose ``a4`` is not of that form (a nonzero
    first column or another block; NaN where ``m`` has NaN counts as equal).
    """
    other = 0
    for b in range(m.shape[0]):
        same = a4[b, 0, 0] == 0.0
        for i in range(3):
            same = same and a4[b, i + 1, 0] == 0.0
            for j in range(3):
                x, y = a4[b, i + 1, j + 1], m[b, i, j]
                same = same and (x == y or (x != x and y != y))
        other += 0 if same else 1
        a00, a01, a02 = float(m[b, 0, 0]), float(m[b, 0, 1]), float(m[b, 0, 2])
        a10, a11, a12 = float(m[b, 1, 0]), float(m[b, 1, 1]), float(m[b, 1, 2])
        p0, p1, p2, q0, q1, q2 = _minor_polynomials(a00, a01, a02, a10, a11, a12, lateral)
        x1, y1, x2, y2 = float(z[b, 0]), float(z[b, 1]), float(z[b, 2]), float(z[b, 3])
        x3, y3 = float(z[b, 4]), float(z[b, 5])
        d0, d1, d2 = float(a4[b, 0, 1]), float(a4[b, 0, 2]), float(a4[b, 0, 3])
        # places of [0, z0, z1, z2] in the stable order by (-Im, Re)
        r0, r1, r2, r3 = 0, 0, 0, 0
        if _precedes(x1, y1, 0.0, 0.0):
            r0 += 1
        else:
            r1 += 1
        if _precedes(x2, y2, 0.0, 0.0):
            r0 += 1
        else:
            r2 += 1
        if _precedes(x3, y3, 0.0, 0.0):
            r0 += 1
        else:
            r3 += 1
        if _precedes(x2, y2, x1, y1):
            r1 += 1
        else:
            r2 += 1
        if _precedes(x3, y3, x1, y1):
            r1 += 1
        else:
            r3 += 1
        if _precedes(x3, y3, x2, y2):
            r2 += 1
        else:
            r3 += 1
        s = 0
        for place in range(4):
            e = 0 if r0 == place else (1 if r1 == place else (2 if r2 == place else 3))
            x = 0.0 if e == 0 else (x1 if e == 1 else (x2 if e == 2 else x3))
            y = 0.0 if e == 0 else (y1 if e == 1 else (y2 if e == 2 else y3))
            w = 0.0 if e == 0 else float(wn[b, e - 1])
            zeta, period, tau, osc, origin = modal_scalars(x, y, w, ORIGIN_TOL)
            if osc and y < 0.0:
                continue  # the conjugate of a pair's mode
            out[b, s, 0], out[b, s, 1], out[b, s, 2] = x, y, w
            out[b, s, 3], out[b, s, 4], out[b, s, 5] = zeta, period, tau
            if e == 0:
                g0, g1, g2, tot = 0.0, 0.0, 0.0, 0.0
            else:
                g0, g1, g2 = _residues(x, y if abs(y) > ORIGIN_TOL else 0.0,
                                       p0, p1, p2, q0, q1, q2)  # fmt: skip
                tot = g0 + g1 + g2
            u0 = 1.0 if e == 0 else 0.0
            u1 = g0 / tot if tot > 0 else 0.0
            u2 = g1 / tot if tot > 0 else 0.0
            u3 = g2 / tot if tot > 0 else 0.0
            out[b, s, 6], out[b, s, 7], out[b, s, 8], out[b, s, 9] = u0, u1, u2, u3
            top = u0  # numpy.max: NaN propagates
            if u1 > top or u1 != u1:
                top = u1
            if u2 > top or u2 != u2:
                top = u2
            if u3 > top or u3 != u3:
                top = u3
            top = top - TIE_TOL
            state = 0 if u0 >= top else (1 if u1 >= top else (2 if u2 >= top else (
                3 if u3 >= top else 0)))  # fmt: skip
            out[b, s, 10] = state
            out[b, s, 11] = 1.0 if osc else 0.0
            out[b, s, 12] = 1.0 if origin else 0.0
            if e == 0 or (x == 0.0 and y == 0.0):  # the DC velocity alone (exact)
                v = (1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
            else:
                ar, ai, br, bi, cr, ci = _block_null_vector(a00, a01, a02, a10, a11, a12,
                                                            lateral, x, y)  # fmt: skip
                sr = d0 * ar + d1 * br + d2 * cr
                si = d0 * ai + d1 * bi + d2 * ci
                v0r, v0i = _cdiv(sr, si, x, y)
                v = _normalised(v0r, v0i, ar, ai, br, bi, cr, ci)
            for i in range(8):
                vec[b, s, i] = v[i]
            s += 1
        for place in range(s, 4):
            out[b, place, 10] = -1.0
    return other


def axis_mode_list(am: AxisModes, a4: FloatArray, index: int = 0) -> list[Mode]:
    """The named modes of one vehicle's axis, as :func:`hoverlta.core.modes.classify_modes`.

    The eigenvalues are the integrator's 0 and the roots of :class:`AxisModes`, named
    by its mode codes (the names a sweep gives) and ranked by their residue
    participation; the eigenvectors are the null vectors of ``A - lambda I`` from the
    model's structure (:func:`_block_null_vector`; ``e_0`` for the integrator), all by
    the loop kernel :func:`_mode_list_kernel`. Where the residues are not defined
    (:attr:`AxisModes.general`: an eigenvalue at the origin besides the integrator, or
    a repeated root -- the CB at the CG: no attitude spring) the axis is classified by
    the general method from LAPACK eigenvectors and the origin cluster's invariant
    subspace (:func:`~hoverlta.core.modes.classify_modes`, whose names the codes hold
    there).

    Parameters
    ----------
    am : AxisModes
    a4 : numpy.ndarray, shape (4, 4)
        The vehicle's 4-state matrix of the axis (states :data:`LONGITUDINAL` or
        :data:`LATERAL`) [SI].
    index : int
        The vehicle in the batch.

    Returns
    -------
    list of Mode
        In eigenvalue order (a conjugate pair once, ``Im > 0``).

    Raises
    ------
    ValueError
        If ``a4`` is not ``[[0, row], [0, block]]`` with the block of ``am`` (another
        model's matrix).
    """
    spec = AXES[am.axis]
    states = spec["model_states"]
    if am.general[index]:
        lam_g, vec_g = eigen_decomposition(a4)
        return classify_modes(lam_g, vec_g, state_names=states, axis=am.axis, A=a4)
    roots = am.roots[index : index + 1]
    out = np.empty((1, 4, 13))
    vec = np.empty((1, 4, 4), dtype=np.complex128)
    a4 = np.asarray(a4, dtype=float)
    if a4.shape != (4, 4) or run_kernel(
        _mode_list_kernel, 1, a4[None], am.matrix[index : index + 1], roots.view(np.float64),
        np.abs(roots), spec["lateral"], out, vec.view(np.float64),
    ):  # fmt: skip
        raise ValueError("a4 must be the 4-state matrix of the axis: a zero first column and "
                         "the 3x3 block of the AxisModes")  # fmt: skip
    labels = _code_labels(am.axis, int(am.codes[index]))
    modes = []
    for s, (re, im, wn, zeta, period, tau, *part, state, osc, origin) in enumerate(
        out[0].tolist()
    ):
        if state < 0:
            break
        modes.append(Mode(
            name=labels[s], eigenvalue=complex(re, im), natural_frequency=wn,
            damping_ratio=zeta, period=period, time_constant=tau, is_oscillatory=osc > 0,
            at_origin=origin > 0, dominant_state=states[int(state)],
            participation=dict(zip(states, part, strict=True)), eigenvector=vec[0, s],
        ))  # fmt: skip
    return modes
