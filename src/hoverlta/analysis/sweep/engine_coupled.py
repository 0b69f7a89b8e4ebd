"""The coupled 8-state hover model of a block of variants, and what coupling changes.

One reason: for sweeps that ask for it (``[sweep] coupled = true``), assemble
the full model about the dynamic centers with the core's batched builders
(:func:`hoverlta.core.mass_properties.mass_properties`,
:func:`hoverlta.core.linear_model.hover_model`: product of inertia, residual
mass coupling and the longitudinal-lateral cross terms that the paper's
Eqs. 8-9 drop) from the engine's own trim and rotor derivatives, and compare
its roots with those of the paper's decoupled models.

The coupled model has no rotor force from ``u_DC`` or ``v_DC`` (no in-plane
terms), so those two columns of ``A`` vanish: two roots are exactly 0 (surge
and sway integrators) and the others are the eigenvalues of the block of
``[w, p, q, r, phi, theta]``. The paper's roots are those of its 3x3 blocks
``[w, q, theta]`` and ``[p, r, phi]``. The coupled pitch (roll) oscillation is
the coupled root with ``Im > 0`` nearest the paper's.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.sweep.columns import Column
from hoverlta.core.hover import HoverBatch
from hoverlta.core.linear_model import RotorTerms, hover_model, rotor_controls, rotor_damping
from hoverlta.core.mass_matrix import mass_matrix
from hoverlta.core.mass_properties import MassProperties, mass_properties
from hoverlta.core.restoring import restoring_stiffness
from hoverlta.core.rotor.state import RotorHoverState
from hoverlta.core.vehicle_arrays import FloatArray, VariantBlock

__all__ = ["COUPLED_COLUMNS", "put_coupled"]

COUPLED_COLUMNS = [
    Column("coupled_pitch_damping_ratio", "-",
           "damping ratio of the pitch oscillation in the coupled 8-state model"),
    Column("coupled_pitch_period", "s", "period of the pitch oscillation, coupled model"),
    Column("coupled_roll_damping_ratio", "-",
           "damping ratio of the roll-sway oscillation in the coupled 8-state model"),
    Column("coupled_roll_period", "s", "period of the roll-sway oscillation, coupled model"),
    Column("coupled_max_real", "1/s", "largest real part of the coupled model's eigenvalues "
           "(surge and sway integrators left out)"),
    Column("coupling_shift", "1/s", "largest distance of a coupled root from the nearest root "
           "of the paper's decoupled models (0: the paper's decoupling is exact)"),
]  # fmt: skip

_REDUCED = [2, 3, 4, 5, 6, 7]  # w, p, q, r, phi, theta (the u, v columns of A are zero)
_LON3 = [2, 4, 7]  # w, q, theta
_LAT3 = [3, 5, 6]  # p, r, phi


def _models(f: VariantBlock, h: RotorHoverState, x, y, spin, idx: NDArray[np.intp]):
    """The coupled and the paper's 8x8 state matrices of the variants ``idx`` of the block."""
    a, nb, n = f.a, f.B.stop - f.B.start, f.n

    def s(name: str) -> FloatArray:
        return np.broadcast_to(f.s(name), (nb,))[idx]

    def v3(name: str) -> FloatArray:
        return np.broadcast_to(f.v3(name).T, (nb, 3))[idx]

    def rotor(v) -> FloatArray:  # rotor-major (n, B) -> batch-major (k, n)
        return np.broadcast_to(v, (n, nb)).T[idx]

    inputs = dict(
        mass=s("mass"), I_xx=s("I_xx"), I_yy=s("I_yy"), I_zz=s("I_zz"), I_xz=s("I_xz"),
        r_B=v3("r_B"), hull_added_mass=v3("hull_added_mass"),
        hull_added_inertia=v3("hull_added_inertia"), r_T=v3("r_T"),
        tail_added_mass=v3("tail_added_mass"), tail_added_inertia=v3("tail_added_inertia"),
    )  # fmt: skip
    props = mass_properties(**inputs, empty_mass=s("empty_mass"), buoyancy=s("buoyancy"),
                            g=a.g, dc_convention=a.dc_convention)  # fmt: skip
    m6 = mass_matrix(**inputs)
    transform = props.dc_transform
    terms = RotorTerms(
        x=rotor(x), y=rotor(y), z=rotor(f.r("z")), spin=rotor(spin), thrust=rotor(h.thrust),
        T_w=rotor(h.T_w), T_theta0=rotor(h.T_theta0), T_Omega=rotor(h.T_Omega), Q_w=rotor(h.Q_w),
        Q_theta0=rotor(h.Q_theta0), Q_Omega=rotor(h.Q_Omega),
    )  # fmt: skip
    k_cg = restoring_stiffness(props.Z_A, props.buoyancy, v3("r_B"))
    d_cg, g_cg = rotor_damping(terms), rotor_controls(terms)
    coupled = hover_model(m6, transform, k_cg, d_cg, g_cg)
    paper = hover_model(m6, transform, k_cg, d_cg, g_cg, paper=True,
                        inertia_dc=_dc_inertia(props))  # fmt: skip
    return coupled.A, paper.A


def _dc_inertia(p: MassProperties) -> FloatArray:
    """The inertia about the DCs as a matrix (roll, pitch, yaw) [kg m^2], shape ``S + (3, 3)``."""
    j = np.zeros(np.shape(p.I_xx_DC) + (3, 3))
    j[..., 0, 0], j[..., 1, 1], j[..., 2, 2] = p.I_xx_DC, p.I_yy_DC, p.I_zz_DC
    j[..., 0, 2] = j[..., 2, 0] = -p.I_xz_DC
    return j


def _solvable_models(f: VariantBlock, h: RotorHoverState, x, y, spin, idx: NDArray[np.intp]):
    """:func:`_models`; variants whose mass matrix cannot be inverted (numbers far out of
    range) get NaN matrices, found by bisection."""
    try:
        return _models(f, h, x, y, spin, idx)
    except np.linalg.LinAlgError:
        if idx.size == 1:
            nan = np.full((1, 8, 8), np.nan)
            return nan, nan.copy()
    half = idx.size // 2
    lo, hi = (_solvable_models(f, h, x, y, spin, part) for part in (idx[:half], idx[half:]))
    return np.concatenate([lo[0], hi[0]]), np.concatenate([lo[1], hi[1]])


def _nearest_oscillation(roots: NDArray, target: NDArray) -> NDArray:
    """Per variant, the root with ``Im > 0`` nearest ``target`` (NaN where none)."""
    upper = np.where(roots.imag > 0, roots, np.nan + 1j * np.nan)
    dist = np.abs(upper - target[:, None])
    dist = np.where(np.isnan(dist), np.inf, dist)
    pick = np.take_along_axis(upper, np.argmin(dist, axis=1)[:, None], axis=1)[:, 0]
    return np.where(np.isfinite(dist.min(axis=1)) & np.isfinite(target), pick, np.nan)


def _oscillation(roots: NDArray) -> NDArray:
    """Per variant, the root with ``Im > 0`` of a 3x3 block (NaN if all are real)."""
    up = np.where(roots.imag > 0, roots, np.nan + 1j * np.nan)
    has = np.any(roots.imag > 0, axis=1)
    first = np.argmax(roots.imag > 0, axis=1)
    return np.where(has, up[np.arange(roots.shape[0]), first], np.nan)


def put_coupled(put, hb: HoverBatch, ok: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """Write the :data:`COUPLED_COLUMNS` of a block (feasible variants only).

    Parameters
    ----------
    put : callable
        Column writer of the block, ``put(column, values, mask)``.
    hb : HoverBatch
        The block's hover analysis.
    ok : numpy.ndarray of bool, shape (B,)
        Feasible variants; the others stay null.

    Returns
    -------
    numpy.ndarray of bool, shape (B,)
        Feasible variants whose model matrices overflow (entries not finite, or
        no eigenvalues): their coupled figures are null, the caller marks them.
    """
    f, h, x, y, spin = hb.block, hb.rotor, hb.x, hb.y, hb.spin
    nb = ok.size
    overflow = np.zeros(nb, dtype=bool)
    idx = np.flatnonzero(ok)
    cols = {c.name: np.full(nb, np.nan) for c in COUPLED_COLUMNS}
    if idx.size:
        with np.errstate(all="ignore"):
            a_c, a_p = _solvable_models(f, h, x, y, spin, idx)
        finite = np.all(np.isfinite(a_c), axis=(1, 2)) & np.all(np.isfinite(a_p), axis=(1, 2))
        roots = _eigvals(a_c[:, _REDUCED][:, :, _REDUCED], finite)
        lon = _eigvals(a_p[:, _LON3][:, :, _LON3], finite)
        lat = _eigvals(a_p[:, _LAT3][:, :, _LAT3], finite)
        overflow[idx[~finite]] = True
        keep = idx[finite]
        roots, lon, lat = roots[finite], lon[finite], lat[finite]
        paper = np.concatenate([lon, lat], axis=1)
        for slot, block in (("pitch", lon), ("roll", lat)):
            lam = _nearest_oscillation(roots, _oscillation(block))
            cols[f"coupled_{slot}_damping_ratio"][keep] = -lam.real / np.abs(lam)
            cols[f"coupled_{slot}_period"][keep] = 2.0 * np.pi / lam.imag
        cols["coupled_max_real"][keep] = roots.real.max(axis=1)
        shift = np.abs(roots[:, :, None] - paper[:, None, :]).min(axis=2).max(axis=1)
        cols["coupling_shift"][keep] = shift
    for name, v in cols.items():
        put(name, v, ok & ~overflow & np.isfinite(v))
    return overflow


def _eigvals(a: NDArray, finite: NDArray[np.bool_]) -> NDArray:
    """Eigenvalues of the stacked matrices ``a``; rows LAPACK cannot solve become not finite.

    ``finite`` (updated in place) marks the rows to solve; rows that fail are
    cleared from it.
    """
    z = np.full(a.shape[:2], np.nan + 0j)
    rows = np.flatnonzero(finite)
    try:
        z[rows] = np.linalg.eigvals(a[rows])
    except np.linalg.LinAlgError:  # one row did not converge: solve them one at a time
        for r in rows:
            try:
                z[r] = np.linalg.eigvals(a[r])
            except np.linalg.LinAlgError:
                finite[r] = False
    finite &= np.all(np.isfinite(z), axis=1)
    return z
