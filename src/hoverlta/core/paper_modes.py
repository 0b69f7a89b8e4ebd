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
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.eig4 import eigenvalue_order, eigvals3
from hoverlta.core.jit import python_seconds, run_kernel
from hoverlta.core.linear_model import LATERAL, LONGITUDINAL, PaperModel
from hoverlta.core.modes import (
    Mode,
    classify_modes,
    eigen_decomposition,
    first_max,
    modal_properties,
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
    "root_participation",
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
    spec = AXES[axis]
    shape = np.broadcast_shapes(*(np.shape(derivatives[k]) for k in spec["entries"]))
    if ok is not None:
        shape = np.broadcast_shapes(shape, ok.shape)
    m = np.zeros(shape + (3, 3))
    masked = ok is not None and not ok.all()  # all ok: the values as they are
    for name, (i, j) in spec["entries"].items():
        v = derivatives[name]
        m[..., i, j] = np.where(ok, v, 0.0) if masked else v
    i, j = spec["kinematic"]
    m[..., i, j] = 1.0
    return m


def root_participation(m: FloatArray, roots: NDArray, lateral: bool) -> FloatArray:
    """Participation of the three states in each root of the 3x3 blocks, ``(B, 3, 3)``.

    ``[k, root, state] = |det(l I - A_ii)| / sum_j |det(l I - A_jj)|`` [-] (0 where
    every numerator vanishes: a root of higher multiplicity), with ``det(l I - A_ii) =
    l^2 + p_i l + q_i`` (``A_ii``: the block without state ``i``; as :func:`_axis_kernel`).
    """
    a00, a01, a10, a11 = m[:, 0, 0], m[:, 0, 1], m[:, 1, 0], m[:, 1, 1]
    p = np.stack([-a11, -a00, -(a00 + a11)], axis=-1)[:, None, :]  # (B, 1, state)
    q = np.zeros((m.shape[0], 1, 3))
    q[:, 0, 1 if lateral else 0] = -m[:, 0, 2] if lateral else -m[:, 1, 2]
    q[:, 0, 2] = a00 * a11 - a01 * a10
    z = roots[:, :, None]
    mags = np.abs((z + p) * z + q)
    tot = mags.sum(axis=-1, keepdims=True)
    return np.divide(mags, tot, out=np.zeros_like(mags), where=tot > 0)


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


def mode_names_of_codes(codes: NDArray[np.int64], axis: str) -> np.ndarray:
    """Mode names of mode codes, ``"pitch oscillation, heave, surge"`` (object array of str)."""
    names = AXES[axis]["names"]
    codes = np.asarray(codes, dtype=np.int64)
    lut = np.empty(8**4, dtype=object)  # every code is four octal digits
    for c in np.flatnonzero(np.bincount(codes.ravel(), minlength=lut.size)):
        lut[c] = ", ".join(names[d] for d in mode_digits(c) if d != 7)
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
    blocks = [block_matrix(derivatives, axis, ok) for axis in AXES]
    nb = blocks[0].shape[0]
    if nb <= 64:  # few vehicles: one kernel call for both axes (the same roots either way)
        z = eigvals3(np.concatenate(blocks))
        roots = [z[:nb], z[nb:]]
    else:
        roots = [eigvals3(m) for m in blocks]
    with np.errstate(invalid="ignore", divide="ignore"):  # no frequency: NaN, masked
        return {
            axis: _axis_modes(axis, m, z, ok, derivatives)
            for axis, m, z in zip(AXES, blocks, roots, strict=True)
        }


@python_seconds(4e-6)  # measured per vehicle in Python (two axes: twice)
def _axis_kernel(m, z, lateral, group, codes, undefined, osc, w_n, zeta, has_frequency,
                 pair_real, pair_imag, period, real_root, max_real):  # fmt: skip
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): mode slots and codes of one axis.

    Per vehicle ``k`` of the blocks ``m`` ``(B, 3, 3)`` [SI] and their sorted roots
    ``z`` ``(B, 3)`` [1/s]: the residues ``det(l I - A_ii) = l^2 + p_i l + q_i`` of
    the three states at the real root ``z[k, 1]`` and at the pair's root ``z[k, 0]``,
    the digit-0 group's share of each (state ``group``), the mode digits (0/1
    aperiodic of the digit-0/other group, +2 oscillatory, 4 integrator, 7 none) in
    mode order; for three real roots the real-root slot (the most participation of
    the group, the first at a tie) and the other two as the oscillation slot's
    factor. Writes the outputs (arrays ``(B,)``): ``codes``, ``undefined`` (residues
    not defined: a second root at the origin or a repeated root), ``osc`` (a pair),
    ``w_n`` [rad/s], ``zeta`` [-], ``has_frequency``, ``pair_real``, ``pair_imag``
    [1/s], ``period`` [s], ``real_root`` [1/s], ``max_real`` [1/s]. A division by
    zero gives the IEEE result without dividing (inf with the quotient's sign, NaN
    for 0/0); a negative product of roots gives ``w_n`` NaN.
    """
    hi = 0.5 + _HALF_TIE  # lateral: a share above it is yaw (a tie is roll)
    lo = 0.5 - _HALF_TIE  # longitudinal: a share at or above it is heave (a tie too)
    two_pi = 2.0 * math.pi
    for k in range(m.shape[0]):
        a00, a01, a02 = m[k, 0, 0], m[k, 0, 1], m[k, 0, 2]
        a10, a11, a12 = m[k, 1, 0], m[k, 1, 1], m[k, 1, 2]
        # det(l I - A_ii) = l^2 + p_i l + q_i without state i ([w, q, theta] or [p, r, phi])
        p0, p1, p2 = -a11, -a00, -(a00 + a11)
        q2 = a00 * a11 - a01 * a10
        if lateral:
            q0, q1 = 0.0, -a02
        else:
            q0, q1 = -a12, 0.0
        x0, y0, x1 = z[k, 0].real, z[k, 0].imag, z[k, 1].real
        o = y0 > ORIGIN_TOL
        # the real root z[k, 1]: residue magnitudes, the group's share
        g0 = abs((x1 + p0) * x1 + q0)
        g1 = abs((x1 + p1) * x1 + q1)
        g2 = abs((x1 + p2) * x1 + q2)
        t1 = g0 + g1 + g2
        share = ((g0 if group == 0 else g1) / t1) if t1 > 0 else 0.0
        c_real1 = 0 if ((share > hi) if lateral else (share >= lo)) else 1
        # the pair's root x0 + i y0: complex residue magnitudes
        y2 = y0 * y0
        re_ = x0 * x0 - y2 + p0 * x0 + q0
        im_ = y0 * (2.0 * x0 + p0)
        c0 = math.sqrt(re_ * re_ + im_ * im_)
        re_ = x0 * x0 - y2 + p1 * x0 + q1
        im_ = y0 * (2.0 * x0 + p1)
        c1 = math.sqrt(re_ * re_ + im_ * im_)
        re_ = x0 * x0 - y2 + p2 * x0 + q2
        im_ = y0 * (2.0 * x0 + p2)
        c2 = math.sqrt(re_ * re_ + im_ * im_)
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
            r0, r1, r2 = x0, x1, z[k, 2].real
            g0 = abs((r0 + p0) * r0 + q0)
            g1 = abs((r0 + p1) * r0 + q1)
            g2 = abs((r0 + p2) * r0 + q2)
            t0 = g0 + g1 + g2
            s0 = ((g0 if group == 0 else g1) / t0) if t0 > 0 else 0.0
            g0 = abs((r1 + p0) * r1 + q0)
            g1 = abs((r1 + p1) * r1 + q1)
            g2 = abs((r1 + p2) * r1 + q2)
            s1 = ((g0 if group == 0 else g1) / t1) if t1 > 0 else 0.0
            g0 = abs((r2 + p0) * r2 + q0)
            g1 = abs((r2 + p1) * r2 + q1)
            g2 = abs((r2 + p2) * r2 + q2)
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
        codes[k] = code
        undefined[k] = und
        osc[k] = o
        w_n[k] = w
        zeta[k] = zt
        has_frequency[k] = prod > 0
        pair_real[k] = x0
        pair_imag[k] = y0
        period[k] = two_pi / y0 if y0 != 0 else math.copysign(math.inf, y0)
        real_root[k] = lam
        max_real[k] = top


def _axis_modes(
    axis: str, m: FloatArray, z: NDArray, ok: NDArray[np.bool_], derivatives
) -> AxisModes:
    """Mode slots, properties and names of one axis from the sorted 3x3 eigenvalues.

    The roots are in the order of :func:`hoverlta.core.eig4.sort_eigenvalues`: a
    conjugate pair gives ``[l+, real, l-]`` (the usual case: the real root is then
    the heave or yaw mode), three real roots ``[r0 <= r1 <= r2]`` (the real-root
    slot is then the one with the most heave or yaw participation); per vehicle by
    the loop kernel :func:`_axis_kernel`, and where the residues are not defined by
    the general method.
    """
    spec = AXES[axis]
    nb = m.shape[0]
    z = np.ascontiguousarray(z, dtype=np.complex128)
    codes = np.empty(nb, dtype=np.int64)
    undefined, osc, has_w = (np.empty(nb, dtype=bool) for _ in range(3))
    w_n, zeta, x0, y0, period, lam, top = (np.empty(nb) for _ in range(7))
    run_kernel(_axis_kernel, nb, m, z, spec["lateral"], spec["group"], codes, undefined, osc,
               w_n, zeta, has_w, x0, y0, period, lam, top)  # fmt: skip
    # the general method where the residues are not defined, as axis_mode_list names them
    general = undefined & ok
    rows = np.flatnonzero(general)
    if rows.size:
        a4 = axis_matrix(derivatives, axis, m, rows)
        finite = np.all(np.isfinite(a4), axis=(1, 2))
        rows, a4 = rows[finite], a4[finite]
        general[:] = False
        general[rows] = True
        codes[rows] = _general_codes(axis, a4)
    return AxisModes(
        axis=axis, matrix=m, roots=z, codes=codes, general=general, oscillatory=osc,
        natural_frequency=w_n, damping_ratio=zeta, has_frequency=has_w,
        eigenvalue_real=x0, eigenvalue_imag=y0, period=period, real_eigenvalue=lam,
        max_real=top,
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


def _null_vectors(a: FloatArray, lam: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Unit vectors spanning the null space of ``A - lambda I`` (columns), one per eigenvalue,
    phase as :func:`hoverlta.core.modes.eigen_decomposition`."""
    n = a.shape[-1]
    shifted = a[None, :, :] - lam[:, None, None] * np.eye(n)
    _, _, vh = np.linalg.svd(shifted)
    vec = np.conj(vh[:, -1, :]).T  # (n, k): the right singular vector of the least value
    big = np.argmax(np.abs(vec), axis=0)
    phase = vec[big, np.arange(vec.shape[1])]
    return vec * (np.abs(phase) / phase) / np.linalg.norm(vec, axis=0)


def axis_mode_list(am: AxisModes, a4: FloatArray, index: int = 0) -> list[Mode]:
    """The named modes of one vehicle's axis, as :func:`hoverlta.core.modes.classify_modes`.

    The eigenvalues are the integrator's 0 and the roots of :class:`AxisModes`, named
    by its mode codes (the names a sweep gives) and ranked by their residue
    participation; the eigenvectors are the null vectors of ``A - lambda I``. Where
    the residues are not defined (:attr:`AxisModes.general`: an eigenvalue at the
    origin besides the integrator, or a repeated root -- the CB at the CG: no attitude
    spring) the axis is classified by the general method from LAPACK eigenvectors
    and the origin cluster's invariant subspace
    (:func:`~hoverlta.core.modes.classify_modes`, whose names the codes hold there).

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
    """
    states = LONGITUDINAL if am.axis == "longitudinal" else LATERAL
    if am.general[index]:
        lam_g, vec = eigen_decomposition(a4)
        return classify_modes(lam_g, vec, state_names=states, axis=am.axis, A=a4)
    roots = am.roots[index]
    share = root_participation(am.matrix[index][None], roots[None], AXES[am.axis]["lateral"])
    lam = np.concatenate([[0.0 + 0.0j], roots])
    part = np.zeros((4, 4))  # [eigenvalue, state]
    part[0, 0] = 1.0  # the integrator: the DC velocity alone
    part[1:, 1:] = share[0]
    order = eigenvalue_order(lam)
    lam, part = lam[order], part[order]
    pr = modal_properties(lam, ORIGIN_TOL)
    keep = np.flatnonzero(mode_mask(lam, ORIGIN_TOL))
    vec = _null_vectors(a4, lam[keep])
    state = first_max(part.T)
    names = AXES[am.axis]["names"]
    labels = [names[d] for d in mode_digits(am.codes[index]) if d != 7]
    modes = []
    for col, k in enumerate(keep):
        participation = {st: float(part[k, i]) for i, st in enumerate(states)}
        modes.append(Mode.of_root(pr, k, labels[col], states[state[k]], participation, vec[:, col]))
    return modes
