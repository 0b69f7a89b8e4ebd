"""The coupled 8-state hover model of a block of variants, and what coupling changes.

One reason: for sweeps that ask for it (``[sweep] coupled = true``), the coupled
model of each variant (:func:`hoverlta.core.hover.coupled_model`, as ``hoverlta
analyze`` builds it: product of inertia, residual mass coupling and the
longitudinal-lateral cross terms that the paper's Eqs. 8-9 drop) and its roots
against those of the paper's decoupled models (:mod:`hoverlta.core.paper_modes`).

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

from hoverlta.core.hover import HoverBatch, coupled_model
from hoverlta.core.paper_modes import AxisModes
from hoverlta.sweeps.columns import Column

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


def _solvable_models(hb: HoverBatch, idx: NDArray[np.intp]) -> NDArray:
    """The coupled 8x8 state matrices of the variants ``idx`` of the block
    (:func:`hoverlta.core.hover.coupled_model`); variants whose mass matrix cannot be
    inverted (numbers far out of range) get NaN matrices, found by bisection."""
    try:
        return coupled_model(hb, idx).A
    except np.linalg.LinAlgError:
        if idx.size == 1:
            return np.full((1, 8, 8), np.nan)
    half = idx.size // 2
    return np.concatenate([_solvable_models(hb, part) for part in (idx[:half], idx[half:])])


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


def put_coupled(
    put,
    hb: HoverBatch,
    modes: dict[str, AxisModes],
    ok: NDArray[np.bool_],
    coupled_matrix: NDArray[np.float64] | None = None,
) -> NDArray[np.bool_]:
    """Write the :data:`COUPLED_COLUMNS` of a block (feasible variants only).

    Parameters
    ----------
    put : callable
        Column writer of the block, ``put(column, values, mask)``.
    hb : HoverBatch
        The block's hover analysis.
    modes : dict of str to AxisModes
        The paper's models' modes of the block (:func:`hoverlta.core.paper_modes.paper_modes`):
        their roots are the decoupled roots the coupled ones are compared with.
    ok : numpy.ndarray of bool, shape (B,)
        Feasible variants; the others stay null.
    coupled_matrix : numpy.ndarray, shape (B, 8, 8), optional
        The block's coupled ``A`` if computed already (else built here).

    Returns
    -------
    numpy.ndarray of bool, shape (B,)
        Feasible variants whose model matrices overflow (entries not finite, or
        no eigenvalues): their coupled figures are null, the caller marks them.
    """
    nb = ok.size
    overflow = np.zeros(nb, dtype=bool)
    idx = np.flatnonzero(ok)
    cols = {c.name: np.full(nb, np.nan) for c in COUPLED_COLUMNS}
    if idx.size:
        with np.errstate(all="ignore"):
            a_c = _solvable_models(hb, idx) if coupled_matrix is None else coupled_matrix[idx]
        finite = np.all(np.isfinite(a_c), axis=(1, 2))
        roots = _eigvals(a_c[:, _REDUCED][:, :, _REDUCED], finite)
        lon, lat = modes["longitudinal"].roots[idx], modes["lateral"].roots[idx]
        finite &= np.all(np.isfinite(lon), axis=1) & np.all(np.isfinite(lat), axis=1)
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
