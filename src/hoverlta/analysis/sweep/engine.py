"""The sweep engine: the paper's hover analysis of many variants in array passes.

:func:`evaluate_sweep` takes :class:`hoverlta.analysis.batch.VehicleArrays`
(N variants; fields may be broadcast views) and computes, without a Python loop
per variant, what ``hoverlta analyze`` reports for the paper's decoupled models:
mass properties and dynamic centers (Eqs. 3-6), the least-norm thrust trim, the
rotor hover state and its derivatives, the stability derivatives of Eqs. 8-9,
the eigenvalues and named modes of the 4-state longitudinal and lateral models,
the Table 2 control sensitivities and the maximum thrusts of Table 1.

It is the same physics as :func:`hoverlta.analysis.batch.evaluate`, written out
for the structure of the paper's model instead of through 6x6 and 8x8 matrices:

* the mass matrix of rigid body plus hull and tail added masses at points in the
  plane of symmetry has a diagonal translational block and four coupling
  entries, so the DC transform ``T`` has four entries and the DC-frame inertias
  are scalars (the paper's model keeps only the diagonal of ``M_DC``);
* the rotor damping and control matrices about the DC follow from per-rotor
  sums with the hub positions measured from the longitudinal DC,
  ``xi = x + X_DC``;
* each 4-state model has a zero first column (the DC velocity is a pure
  integrator), so its eigenvalues are 0 and those of the 3x3 block of the other
  states, computed by the closed-form kernel :func:`hoverlta.core.eig4.eigvals3`;
* the participation of state ``i`` in the mode of a simple eigenvalue ``l`` of a
  3x3 block ``A`` is ``det(l I - A_ii) / p'(l)`` (``A_ii``: ``A`` without row and
  column ``i``), which names the modes as ``hoverlta analyze`` does without
  eigenvectors;
* the annular rotor is trimmed through a per-blade table of the hover state
  versus ``C_T`` (:mod:`.rotor_table`), the uniform rotor in closed form.

Variants that are physically invalid or cannot be trimmed get a reason code
and no figures (nulls). The agreement with ``hoverlta analyze`` is a test
(``tests/test_sweep_engine.py``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.batch import VehicleArrays
from hoverlta.analysis.sweep.columns import (
    SENSITIVITY_RESPONSES,
    result_columns,
    user_mixing_column,
    user_mixing_columns,
)
from hoverlta.analysis.sweep.control_power import (
    ACCELERATIONS,
    ControlColumns,
    clean_rows,
    table2_rows,
    user_mixing_rows,
)
from hoverlta.analysis.sweep.rotor_table import (
    COLLECTIVE_LIMITS,
    QUANTITIES,
    BladeKey,
    rotor_table,
    uniform_coefficients,
)
from hoverlta.core.eig4 import eigvals3
from hoverlta.core.rotor.models import rotor_coefficients
from hoverlta.core.rotor.state import rotor_hover_state
from hoverlta.core.rotor.trimmed_thrust import max_thrust_trimmed

__all__ = ["BLOCK", "REASONS", "EngineResult", "evaluate_sweep"]

BLOCK = 8192
"""Variants per inner block [-] (temporaries stay in the L2 cache)."""

MODES_BLOCK = 32768
"""Variants per block of the mode post-processing (arrays of 3 per variant) [-]."""

ORIGIN_TOL = 1e-9
"""As :func:`hoverlta.core.modes.modal_properties`: ``|lambda|`` at or below is the origin [1/s]."""

CENTRE_TOL = 1e-6
"""As :func:`hoverlta.core.mixing.standard_mixings`: rotors with ``|y|`` below are central [m]."""

TABLE_MIN_ROTORS = 4096
"""With ``rotor_tables=None``: build a rotor table for a blade with at least this many
rotors in the batch [-] (fewer are trimmed directly; a table takes about 0.3 s)."""

REASONS = (
    "",
    "invalid mass or inertia (must be positive)",
    "invalid buoyancy, density or added mass (must not be negative; density positive)",
    "invalid rotor (radius, speed, lift slope positive; solidity, figure of merit and "
    "transmission efficiency in (0, 1]; drag and power not negative)",
    "rotors overlap",
    "the rotors cannot balance the pitching moment about the CG",
    "a rotor needs more thrust than its installed power gives in hover",
    "no collective within the limits gives a rotor's thrust",
)
"""Reason of each status code (0: feasible)."""

(OK, BAD_MASS, BAD_AIR, BAD_ROTOR, OVERLAP, NO_TRIM, POWER, COLLECTIVE) = range(len(REASONS))

_LON_NAMES = ("heave", "pitch", "heave oscillation", "pitch oscillation", "surge")
_LAT_NAMES = ("yaw", "roll", "yaw oscillation", "roll-sway oscillation", "sway")

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class EngineResult:
    """Figures of N variants.

    Attributes
    ----------
    columns : dict of str to numpy.ndarray
        Every column of :func:`hoverlta.analysis.sweep.columns.result_columns`
        (float64; ``lon_modes``/``lat_modes`` as object arrays of str).
    valid : dict of str to numpy.ndarray of bool
        Where each column holds a value (elsewhere it is null).
    status : numpy.ndarray of int8
        0 if feasible, else the index into :data:`REASONS`.
    """

    columns: dict[str, np.ndarray]
    valid: dict[str, np.ndarray]
    status: NDArray[np.int8]

    @property
    def feasible(self) -> NDArray[np.bool_]:
        return self.status == OK

    @property
    def reason(self) -> np.ndarray:
        """Reason strings (``None`` where feasible), object array."""
        text = np.array([None, *REASONS[1:]], dtype=object)
        return text[self.status]


def _is_constant(a: np.ndarray) -> bool:
    """Whether every row of ``a`` (leading axis) equals the first."""
    if a.shape[0] <= 1 or all(s == 0 for s in a.strides[:1]):
        return True
    return bool(np.all(a == a[:1]))


# --------------------------------------------------------------------------- rotors


def _rotor_groups(a, sel: NDArray[np.bool_]):
    """Blade groups of the selected rotors: list of (BladeKey, flat indices into ``sel``)."""
    flat = np.flatnonzero(sel.ravel())
    if flat.size == 0:
        return []
    raw = [np.asarray(getattr(a, f), dtype=float) for f in ("solidity", "lift_slope", "twist")]
    if all(np.all(f == f.flat[0]) for f in raw):
        return [
            (
                BladeKey(
                    float(raw[0].flat[0]), float(raw[1].flat[0]), a.twist_law, float(raw[2].flat[0])
                ),
                flat,
            )
        ]
    rows = np.stack([np.broadcast_to(f, sel.shape).reshape(-1)[flat] for f in raw], axis=-1)
    uniq, inverse = np.unique(rows, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    order = np.argsort(inverse, kind="stable")
    bounds = np.searchsorted(inverse[order], np.arange(uniq.shape[0] + 1))
    out = []
    for g in range(uniq.shape[0]):
        idx = flat[order[bounds[g] : bounds[g + 1]]]
        out.append(
            (BladeKey(float(uniq[g, 0]), float(uniq[g, 1]), a.twist_law, float(uniq[g, 2])), idx)
        )
    return out


def _rotor_coefficients(
    a: VehicleArrays, C_T: FloatArray, sel: NDArray[np.bool_], tables: set[BladeKey] | None
):
    """Hover-state coefficients of the selected rotors; returns (dict of (N, n), ok (N, n)).

    ``ok`` is False where no collective within the limits gives ``C_T``.
    """
    shape = sel.shape
    out = {q: np.zeros(shape) for q in QUANTITIES}
    ok = np.ones(shape, dtype=bool)
    flat_c = C_T.reshape(-1)
    if a.twist_law == "tabulated":
        _direct_rotors(a, C_T, sel, out, ok)
        return out, ok
    if a.rotor_model == "uniform":
        idx = np.flatnonzero(sel.ravel())
        c = flat_c[idx]
        sig = np.broadcast_to(a.solidity, shape).reshape(-1)[idx]
        lift = np.broadcast_to(a.lift_slope, shape).reshape(-1)[idx]
        tw = np.broadcast_to(a.twist, shape).reshape(-1)[idx]
        vals = uniform_coefficients(c, sig, lift, a.twist_law, tw)
        lo, hi = COLLECTIVE_LIMITS
        inside = (vals["theta0"] >= lo) & (vals["theta0"] <= hi)
        ok.reshape(-1)[idx] = inside
        for q in QUANTITIES:
            out[q].reshape(-1)[idx] = np.where(inside, vals[q], 0.0)
        return out, ok
    for key, idx in _rotor_groups(a, sel):
        every = idx.size == sel.size
        c = flat_c if every else flat_c[idx]
        if tables is None or key in tables:
            table = rotor_table(key)
            inside = table.in_range(c)
            vals = table.coefficients(np.where(inside, c, 0.5 * (table.c_min + table.c_max)))
        else:
            vals, inside = _direct_annular(key, c)
        if every:  # one blade for the whole block: no scatter
            return {q: vals[q].reshape(shape) for q in QUANTITIES}, inside.reshape(shape)
        ok.reshape(-1)[idx] = inside
        for q in QUANTITIES:
            out[q].reshape(-1)[idx] = vals[q]
    return out, ok


def _prepare_tables(a: VehicleArrays, rotor_tables: bool | None) -> set[BladeKey] | None:
    """The blades trimmed through a table (built once per process); None: all of them."""
    if a.rotor_model != "annular" or a.twist_law == "tabulated" or rotor_tables is False:
        return set()
    n = a.active.shape[-1]
    groups = _rotor_groups(a, np.broadcast_to(a.active, (a.size, n)))
    if rotor_tables is True:
        for key, _ in groups:
            rotor_table(key)
        return None
    keys = {key for key, idx in groups if idx.size >= TABLE_MIN_ROTORS}
    for key in keys:
        rotor_table(key)
    return keys


def _direct_annular(key: BladeKey, c: FloatArray):
    """Direct trim (root finder + quadrature) of rotors of one blade; (dict, inside)."""
    from hoverlta.analysis.sweep.rotor_table import direct_coefficients

    lo, hi = COLLECTIVE_LIMITS
    ends = rotor_coefficients(np.array([lo, hi]), model="annular", **key.blade()).C_T
    inside = (c >= ends[0]) & (c <= ends[1])
    vals = {q: np.zeros(c.shape) for q in QUANTITIES}
    if np.any(inside):
        d = direct_coefficients(c[inside], key)
        for q in QUANTITIES:
            vals[q][inside] = d[q]
    return vals, inside


def _direct_rotors(a: VehicleArrays, C_T, sel, out, ok) -> None:
    """Tabulated twist: trim every selected rotor directly with ``rotor_hover_state``."""
    shape = sel.shape
    idx = np.flatnonzero(sel.ravel())
    if idx.size == 0:
        return
    m = a.twist_table.shape[-1]
    table = np.broadcast_to(a.twist_table, shape + (m,)).reshape(-1, m)[idx]
    blade = dict(
        solidity=np.broadcast_to(a.solidity, shape).reshape(-1)[idx],
        lift_slope=np.broadcast_to(a.lift_slope, shape).reshape(-1)[idx],
        twist_law="tabulated",
        twist=None,
        twist_table_x=a.twist_table_x,
        twist_table=table,
    )
    lo, hi = COLLECTIVE_LIMITS
    c = C_T.reshape(-1)[idx]
    c_lo = rotor_coefficients(np.full(idx.size, lo), model=a.rotor_model, **blade).C_T
    c_hi = rotor_coefficients(np.full(idx.size, hi), model=a.rotor_model, **blade).C_T
    inside = (c >= c_lo) & (c <= c_hi)
    ok.reshape(-1)[idx] = inside
    good = idx[inside]
    if good.size == 0:
        return
    sub = {
        k: (v[inside] if isinstance(v, np.ndarray) and k != "twist_table_x" else v)
        for k, v in blade.items()
    }
    # unit rotor (rho = R = Omega = 1): the state's dimensional fields are the coefficients
    s = rotor_hover_state(
        c[inside],
        model=a.rotor_model,
        rho=1.0,
        radius=1.0,
        rotor_speed=1.0,
        profile_drag_coefficient=0.0,
        **sub,
    )
    area = np.pi
    vals = {
        "theta0": s.theta0,
        "C_T_theta0": s.T_theta0 / area,
        "C_T_wbar": s.T_w / area,
        "C_Qi": s.torque / area,
        "C_Q_theta0": s.Q_theta0 / area,
        "C_Q_wbar": s.Q_w / area,
    }
    for q in QUANTITIES:
        out[q].reshape(-1)[good] = vals[q]


# --------------------------------------------------------------------------- trim


def _thrust_trim(x, y, actf, load, moment):
    """Least-norm thrusts with sum T = load, sum x T = moment, sum y T = 0.

    Rotor-major arrays ``(n, B)``. Modified Gram-Schmidt (twice) on the rows
    ``[1, x, y]`` scaled as :func:`hoverlta.core.trim.thrust_distribution`
    scales them; dependent rows (collinear rotors) are dropped. Returns
    ``(thrust (n, B), feasible (B,))``.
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


# --------------------------------------------------------------------------- modes


def _decode(codes: NDArray[np.int64], names: tuple[str, ...]) -> np.ndarray:
    uniq, inv = np.unique(codes, return_inverse=True)
    text = []
    for c in uniq:
        parts = [(int(c) >> (3 * (3 - i))) & 7 for i in range(4)]
        text.append(", ".join(names[p] for p in parts if p != 7))
    return np.array(text, dtype=object)[inv.ravel()]


# --------------------------------------------------------------------------- main


class _Fields:
    """Block access to a :class:`VehicleArrays`: per-variant ``(B,)``, per-rotor ``(n, B)``.

    A field that does not vary over the batch (a broadcast view) is returned as
    ``(1,)`` or ``(n, 1)`` without a copy, so that constant inputs cost nothing.
    """

    def __init__(self, a: VehicleArrays, B: slice):
        self.a, self.B, self.N = a, B, a.size
        self.n = a.active.shape[-1]

    def _constant(self, v: np.ndarray) -> bool:
        return v.shape[0] == 1 or v.strides[0] == 0

    def s(self, name: str) -> FloatArray:
        v = np.broadcast_to(np.asarray(getattr(self.a, name), dtype=float), (self.N,))
        return v[:1].copy() if self._constant(v) else v[self.B].copy()

    def v3(self, name: str) -> FloatArray:
        """A 3-vector field as (3, B) or (3, 1)."""
        v = np.broadcast_to(np.asarray(getattr(self.a, name), dtype=float), (self.N, 3))
        return v[:1].T.copy() if self._constant(v) else v[self.B].T.copy()

    def r(self, name: str, dtype=float) -> np.ndarray:
        v = np.broadcast_to(np.asarray(getattr(self.a, name), dtype=dtype), (self.N, self.n))
        return v[:1].T.copy() if self._constant(v) else v[self.B].T.copy()


def _validity(f: _Fields, act: NDArray[np.bool_]) -> NDArray[np.int8]:
    """Status codes for physically invalid inputs (0 where valid); ``act`` is (n, B)."""
    nb = act.shape[1]
    status = np.zeros(nb, dtype=np.int8)

    def flag(bad, code):
        bad = np.broadcast_to(bad, (nb,))
        status[(status == 0) & bad] = code

    mass_bad = ~(f.s("mass") > 0) | ~(f.s("empty_mass") > 0)
    for name in ("I_xx", "I_yy", "I_zz"):
        mass_bad = mass_bad | ~(f.s(name) > 0)
    flag(mass_bad, BAD_MASS)
    air_bad = ~(f.s("buoyancy") >= 0) | ~(f.s("rho") > 0)
    for name in ("hull_added_mass", "hull_added_inertia", "tail_added_mass", "tail_added_inertia"):
        air_bad = air_bad | ~np.all(f.v3(name) >= 0, axis=0)
    flag(air_bad, BAD_AIR)

    def frac(v):
        return (v > 0) & (v <= 1)

    good = (f.r("radius") > 0) & (f.r("rotor_speed") > 0) & (f.r("lift_slope") > 0)
    good = good & frac(f.r("solidity")) & frac(f.r("figure_of_merit"))
    good = good & frac(f.r("transmission_efficiency")) & np.isfinite(f.r("twist"))
    good = good & (f.r("profile_drag_coefficient") >= 0) & (f.r("installed_power") >= 0)
    x, y, z, rad = f.r("x"), f.r("y"), f.r("z"), f.r("radius")
    good = good & np.isfinite(x) & np.isfinite(y) & np.isfinite(z)
    flag(np.any(act & ~good, axis=0), BAD_ROTOR)
    over = np.zeros(1, dtype=bool)
    for i in range(f.n):  # overlapping disks, as the vehicle-file check
        for j in range(i + 1, f.n):
            gap = np.hypot(x[i] - x[j], y[i] - y[j])
            need = rad[i] + rad[j]
            close = act[i] & act[j] & (gap < need)
            if np.any(close):  # only then the heights matter
                over = over | (close & (np.abs(z[i] - z[j]) < need))
    flag(over, OVERLAP)
    return status


def evaluate_sweep(
    a: VehicleArrays,
    max_thrust: bool = True,
    rotor_tables: bool | None = None,
    mixings: Mapping[str, NDArray[np.float64]] | None = None,
) -> EngineResult:
    """Hover analysis (paper's decoupled models) of every variant in ``a``.

    Parameters
    ----------
    a : VehicleArrays
        N variants (SI). Array fields may be broadcast views of one vehicle.
    max_thrust : bool
        Compute the trimmed maximum thrusts (an optimisation per distinct rotor
        layout and power; cheap when the layout does not vary).
    rotor_tables : bool, optional
        Trim annular rotors through per-blade tables (True), directly (False),
        or through a table only for blades with at least
        :data:`TABLE_MIN_ROTORS` rotors in ``a`` (None). A sweep fixes this per
        sweep so that results do not depend on the chunking.
    mixings : mapping of str to numpy.ndarray, optional
        Vehicle-file mixings: name -> per-rotor weights ``(n, 3)`` (collective,
        longitudinal cyclic, lateral cyclic) [rad per unit], the same for every
        variant; adds the columns :func:`~hoverlta.analysis.sweep.columns.user_mixing_columns`.

    Returns
    -------
    EngineResult
        Values where ``valid`` is False are undefined (not necessarily 0).
    """
    if a.rotor_model not in ("annular", "uniform"):
        raise ValueError(f"unknown rotor model {a.rotor_model!r}")
    if a.dc_convention not in ("consistent", "paper"):
        raise ValueError(f"unknown DC convention {a.dc_convention!r}")
    for name in ("r_B", "r_T"):
        v = np.asarray(getattr(a, name))
        if np.any(v[..., 1] != 0.0):
            raise ValueError(f"{name} must lie in the plane of symmetry (y = 0)")
    N = a.size
    n = a.active.shape[-1]
    mixings = {k: np.asarray(w, dtype=float) for k, w in (mixings or {}).items()}
    for k, w in mixings.items():
        if w.shape != (n, 3):
            raise ValueError(f"mixing {k!r}: weights must have shape ({n}, 3), got {w.shape}")
    cols = [c.name for c in result_columns(n) + user_mixing_columns(list(mixings))]
    out = {c: np.empty(N) for c in cols if c not in ("lon_modes", "lat_modes")}
    valid = {c: np.zeros(N, dtype=bool) for c in cols}
    codes = {"lon": np.zeros(N, dtype=np.int64), "lat": np.zeros(N, dtype=np.int64)}
    status = np.zeros(N, dtype=np.int8)
    tables = _prepare_tables(a, rotor_tables)
    for start in range(0, N, BLOCK):
        B = slice(start, min(start + BLOCK, N))
        with np.errstate(all="ignore"):
            _block(_Fields(a, B), out, valid, status, codes, tables, mixings)
    with np.errstate(all="ignore"):
        _modes(out, valid, status, codes)
    out["lon_modes"] = _decode(codes["lon"], _LON_NAMES)
    out["lat_modes"] = _decode(codes["lat"], _LAT_NAMES)
    ok = status == OK
    valid["lon_modes"] = ok.copy()
    valid["lat_modes"] = ok.copy()
    with np.errstate(all="ignore"):
        _max_thrust(a, out, valid, status, max_thrust)
    return EngineResult(columns=out, valid=valid, status=status)


def _block(f: _Fields, out, valid, status, codes, tables, mixings) -> None:  # noqa: C901
    B, n, a = f.B, f.n, f.a
    act = f.r("active", dtype=bool)
    actf = act.astype(float)
    st = _validity(f, np.broadcast_to(act, (n, B.stop - B.start)))
    nb = st.size

    def put(name, value, mask):
        out[name][B] = value
        valid[name][B] = mask

    valid_in = st == OK
    g = a.g
    # ---- mass properties and dynamic centers (Eqs. 3-6)
    M, Me, FB = f.s("mass"), f.s("empty_mass"), f.s("buoyancy")
    rB, rT = f.v3("r_B"), f.v3("r_T")
    hm, hj = f.v3("hull_added_mass"), f.v3("hull_added_inertia")
    tm, tj = f.v3("tail_added_mass"), f.v3("tail_added_inertia")
    xb, zb, xt, zt = rB[0], rB[2], rT[0], rT[2]
    add = hm + tm
    Mx, My, Mz = M + add[0], M + add[1], M + add[2]
    C_uq = hm[0] * zb + tm[0] * zt
    C_vp = -(hm[1] * zb + tm[1] * zt)
    C_vr = hm[1] * xb + tm[1] * xt
    C_wq = -(hm[2] * xb + tm[2] * xt)
    Jp = f.s("I_xx") + hj[0] + hm[1] * zb * zb + tj[0] + tm[1] * zt * zt
    Jq = (
        f.s("I_yy")
        + hj[1]
        + hm[0] * zb * zb
        + hm[2] * xb * xb
        + tj[1]
        + tm[0] * zt * zt
        + tm[2] * xt * xt
    )
    Jr = f.s("I_zz") + hj[2] + hm[1] * xb * xb + tj[2] + tm[1] * xt * xt
    if a.dc_convention == "paper":
        Px, Py, Pz = Me + add[0], Me + add[1], Me + add[2]
    else:
        Px, Py, Pz = Mx, My, Mz
    T_uq, T_vp, T_vr, T_wq = C_uq / Px, C_vp / Py, C_vr / Py, C_wq / Pz
    Jdp = Jp - 2.0 * T_vp * C_vp + T_vp * T_vp * My
    Jdq = Jq - 2.0 * (T_uq * C_uq + T_wq * C_wq) + T_uq * T_uq * Mx + T_wq * T_wq * Mz
    Jdr = Jr - 2.0 * T_vr * C_vr + T_vr * T_vr * My
    Z_A = FB - M * g
    k_theta = FB * zb - Z_A * T_uq  # dM/dtheta about the DC
    k_phi = FB * zb + Z_A * T_vp  # dL/dphi
    k_phi_n = -FB * xb + Z_A * T_vr  # dN/dphi
    put("mass", M, valid_in)
    put("rotor_load", -Z_A, valid_in)
    put("beta", FB / (M * g), valid_in)
    put("X_DC", T_wq, valid_in)
    put("Z_DC", -T_uq, valid_in)
    put("X_DC_lateral", -T_vr, valid_in)
    put("Z_DC_lateral", T_vp, valid_in)
    w2t, w2p = -k_theta / Jdq, -k_phi / Jdp
    put("omega_theta", np.sqrt(w2t), valid_in & (w2t >= 0))
    put("omega_phi", np.sqrt(w2p), valid_in & (w2p >= 0))
    wt, wp = np.sqrt(w2t), np.sqrt(w2p)
    put("Z_IC", -Z_A / (Mx * wt * wt), valid_in & (w2t > 0))
    put("Z_IC_lateral", -Z_A / (My * wp * wp), valid_in & (w2p > 0))
    # ---- thrust trim (rotor-major arrays (n, B))
    x = np.where(act, f.r("x"), 0.0)
    y = np.where(act, f.r("y"), 0.0)
    z = f.r("z")
    spin = f.r("spin")
    load = np.broadcast_to(-Z_A, (nb,))
    T, trim_ok = _thrust_trim(x, y, actf, load, f.s("X_B") * FB)
    T = T * actf
    st[(st == OK) & ~trim_ok] = NO_TRIM
    # ---- power available (as the boundary check)
    rho = f.s("rho")
    R = f.r("radius")
    area = np.pi * R * R
    fm, eta = f.r("figure_of_merit"), f.r("transmission_efficiency")
    installed = np.where(act, f.r("installed_power"), 0.0)
    t_max = np.where(act, (installed * np.sqrt(2.0 * rho * area) * fm * eta) ** (2.0 / 3.0), 0.0)
    put("max_thrust_untrimmed", t_max.sum(axis=0), valid_in)
    st[(st == OK) & np.any(act & (np.abs(T) > t_max), axis=0)] = POWER
    # ---- rotor hover state
    omega = f.r("rotor_speed")
    tip = omega * R
    force = rho * area * tip * tip
    sel = act & (st == OK)
    C_T = T / np.where(sel, force, 1.0)
    coef, in_range = _rotor_coefficients(_BlockView(f), C_T, sel, tables)
    st[(st == OK) & np.any(sel & ~in_range, axis=0)] = COLLECTIVE
    ok = st == OK
    okr = ok & act
    C_Q = coef["C_Qi"] + f.r("solidity") * f.r("profile_drag_coefficient") / 8.0
    # the coefficients are 0 for rotors not trimmed here (inactive or failed earlier)
    torque = force * R * C_Q * actf
    rat = rho * area * tip
    T_w = rat * coef["C_T_wbar"]
    Q_w = rat * R * coef["C_Q_wbar"]
    T_th = force * coef["C_T_theta0"]
    Q_th = force * R * coef["C_Q_theta0"]
    Q_Om = 2.0 * torque / omega
    T_Om = 2.0 * T / omega
    p_shaft = T * np.sign(T) * np.sqrt(np.abs(T) / (2.0 * rho * area)) / (fm * eta)
    for i in range(n):
        m_i = okr[i]
        put(f"rotor{i + 1}_thrust", T[i], m_i)
        put(f"rotor{i + 1}_collective", coef["theta0"][i], m_i)
        put(f"rotor{i + 1}_C_T", C_T[i], m_i)
        put(f"rotor{i + 1}_shaft_power", p_shaft[i], m_i)
    put("shaft_power", p_shaft.sum(axis=0), ok)
    put("yaw_torque", (spin * torque).sum(axis=0), ok)
    # ---- the paper's models (Eqs. 8-9) about the DCs
    xi = x + T_wq
    Twx = T_w * xi
    a_ww = -T_w.sum(axis=0) / Mz
    a_wq = Twx.sum(axis=0) / Mz
    a_qw = Twx.sum(axis=0) / Jdq
    a_qq = -(Twx * xi).sum(axis=0) / Jdq
    a_qt = np.broadcast_to(k_theta / Jdq, (nb,))
    a_pp = -(T_w * y * y).sum(axis=0) / Jdp
    a_pr = (T_Om * spin * y).sum(axis=0) / Jdp
    a_pf = np.broadcast_to(k_phi / Jdp, (nb,))
    a_rp = (spin * Q_w * y).sum(axis=0) / Jdr
    a_rr = -(spin * spin * Q_Om).sum(axis=0) / Jdr
    a_rf = k_phi_n / Jdr
    for name, val in (
        ("X_theta", Z_A / Mx),
        ("Z_w", a_ww),
        ("Z_q", a_wq),
        ("M_w", a_qw),
        ("M_q", a_qq),
        ("M_theta", a_qt),
        ("Y_phi", -Z_A / My),
        ("L_p", a_pp),
        ("L_r", a_pr),
        ("L_phi", a_pf),
        ("N_p", a_rp),
        ("N_r", a_rr),
        ("N_phi", a_rf),
    ):
        put(name, val, ok)
    # ---- Table 2 and vehicle-file mixings: control sensitivities (B = M_diag^-1 G_DC)
    inv_p, inv_q, inv_r = 1.0 / Jdp, 1.0 / Jdq, 1.0 / Jdr
    cc = ControlColumns(
        collective=np.stack(np.broadcast_arrays(
            -T_th / Mz, -T_th * y * inv_p, T_th * xi * inv_q, spin * Q_th * inv_r)),
        thrust=T,
        lon_q=T * (z - T_uq) * inv_q,
        lon_r=-T * y * inv_r,
        lat_p=-T * (z + T_vp) * inv_p,
        lat_r=T * (x - T_vr) * inv_r,
        inv_mx=1.0 / Mx,
        inv_my=1.0 / My,
    )  # fmt: skip
    rows = table2_rows(cc, y, xi, act, CENTRE_TOL)
    for mixing, responses in SENSITIVITY_RESPONSES.items():
        vals, avail = rows[mixing]
        stacked = clean_rows(np.stack([np.broadcast_to(vals[k], (nb,)) for k in responses]))
        mask = ok & avail
        for k, v in zip(responses, stacked, strict=True):
            put(f"{mixing}_{k}", v, mask)
    for name, vals in user_mixing_rows(cc, mixings).items():
        stacked = clean_rows(np.stack([np.broadcast_to(vals[k], (nb,)) for k in ACCELERATIONS]))
        for k, v in zip(ACCELERATIONS, stacked, strict=True):
            put(user_mixing_column(name, k), v, ok)
    status[B] = st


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


class _BlockView:
    """The blade fields of one block, rotor-major ``(n, B)`` (for the rotor trim)."""

    def __init__(self, f: _Fields):
        a = f.a
        self.twist_law, self.rotor_model = a.twist_law, a.rotor_model
        self.twist_table_x = a.twist_table_x
        self.twist_table = None
        if a.twist_table is not None:
            tab = np.broadcast_to(a.twist_table, (f.N, f.n, a.twist_table.shape[-1]))
            self.twist_table = np.swapaxes(tab[f.B], 0, 1)
        for name in ("solidity", "lift_slope", "twist"):
            setattr(self, name, f.r(name))


def _max_thrust(a: VehicleArrays, out, valid, status, enabled: bool) -> None:
    """Trimmed maximum thrusts (Table 1) per distinct layout; and the thrust margin."""
    N = a.size
    n = a.active.shape[-1]
    for name in ("max_thrust_trimmed", "max_thrust_trimmed_independent", "thrust_margin"):
        valid[name][:] = False
    usable = np.isin(status, (OK, POWER, COLLECTIVE))
    if not enabled or not np.any(usable):
        return
    raw = {
        "x": (a.x, (N, n)),
        "y": (a.y, (N, n)),
        "installed": (a.installed_power, (N, n)),
        "radius": (a.radius, (N, n)),
        "fm": (a.figure_of_merit, (N, n)),
        "eta": (a.transmission_efficiency, (N, n)),
        "active": (a.active, (N, n)),
        "rho": (a.rho, (N,)),
        "X_B": (a.X_B, (N,)),
        "buoyancy": (a.buoyancy, (N,)),
    }
    views = {k: np.broadcast_to(np.asarray(v), shape) for k, (v, shape) in raw.items()}
    idx = np.flatnonzero(usable)
    if all(v.strides[0] == 0 or _is_constant(v[idx]) for v in views.values()):
        rows = {k: v[idx[:1]] for k, v in views.items()}
        inverse = np.zeros(idx.size, dtype=np.intp)
    else:
        flat = [
            np.ascontiguousarray(v[idx].reshape(idx.size, -1), dtype=float) for v in views.values()
        ]
        stacked = np.ascontiguousarray(np.concatenate(flat, axis=1))
        keys = stacked.view(np.dtype((np.void, stacked.dtype.itemsize * stacked.shape[1])))
        _, first, inverse = np.unique(keys.ravel(), return_index=True, return_inverse=True)
        inverse = inverse.ravel()
        rows = {k: v[idx[first]] for k, v in views.items()}
    act = rows["active"].astype(bool)
    p = {
        "x": np.where(act, rows["x"], 0.0),
        "y": np.where(act, rows["y"], 0.0),
        "installed": np.where(act, rows["installed"], 0.0),
        "area": np.pi * rows["radius"] ** 2,
        "fm": np.where(act, rows["fm"], 1e-12),
        "eta": rows["eta"],
        "rho": rows["rho"][:, None],
        "moment": rows["X_B"] * rows["buoyancy"],
    }
    for name, model in (
        ("max_thrust_trimmed", "shared"),
        ("max_thrust_trimmed_independent", "independent"),
    ):
        v = _robust_max_thrust(p, model)[inverse]
        good = np.isfinite(v)
        out[name][idx] = v
        valid[name][idx] = good
    ok = status == OK
    margin_ok = ok & valid["max_thrust_trimmed"]
    out["thrust_margin"] = out["max_thrust_trimmed"] - out["rotor_load"]
    valid["thrust_margin"] = margin_ok


def _robust_max_thrust(p: dict, model: str) -> FloatArray:
    """``max_thrust_trimmed`` on rows; rows that fail (no trim) give NaN, found by bisection."""
    m = p["x"].shape[0]
    try:
        return max_thrust_trimmed(
            p["x"],
            p["y"],
            power_model=model,
            installed_power=p["installed"],
            rho=p["rho"],
            disk_area=p["area"],
            figure_of_merit=p["fm"],
            transmission_efficiency=p["eta"],
            pitching_moment=p["moment"],
        ).total
    except ValueError:
        if m == 1:
            return np.full(1, np.nan)
    h = m // 2
    lo = {k: v[:h] for k, v in p.items()}
    hi = {k: v[h:] for k, v in p.items()}
    return np.concatenate([_robust_max_thrust(lo, model), _robust_max_thrust(hi, model)])
