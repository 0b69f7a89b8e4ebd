"""The sweep engine: the paper's hover analysis of many variants in array passes.

:func:`evaluate_sweep` takes :class:`hoverlta.core.vehicle_arrays.VehicleArrays`
(N variants; fields may be broadcast views) and computes, without a Python loop
per variant, what ``hoverlta analyze`` reports for the paper's decoupled models:
mass properties and dynamic centers (Eqs. 3-6), the least-norm thrust trim, the
rotor hover state and its derivatives, the stability derivatives of Eqs. 8-9,
the eigenvalues and named modes of the 4-state longitudinal and lateral models,
the Table 2 control sensitivities and the maximum thrusts of Table 1.

It is the same physics as :func:`hoverlta.analysis.batch.evaluate`, written out
for the structure of the paper's model instead of through 6x6 and 8x8 matrices.
This module is the orchestrator: it runs the steps, in blocks of :data:`BLOCK`
variants, and collects their columns and status codes. One module per step:

* :mod:`.engine_status` -- status codes (:data:`REASONS`) and the input checks;
* :mod:`.engine_fields` -- block access to the variants' fields;
* :mod:`.engine_mass` -- mass properties and dynamic centers (diagonal
  translational mass, four DC-transform entries, scalar DC inertias);
* :func:`hoverlta.core.trim.thrust_distribution` -- the least-norm thrust trim;
* :mod:`hoverlta.core.rotor.hover` -- the rotors' collective and hover coefficients
  (annular rotor through a per-blade table of :mod:`hoverlta.core.rotor.table`,
  uniform in closed form), :mod:`hoverlta.core.rotor.state` -- the dimensional
  rotor hover state, :mod:`hoverlta.core.rotor.power` -- the power check;
* :mod:`.engine_models` -- the paper's 4-state models about the DCs (stability
  derivatives, control columns; control power in :mod:`.control_power`);
* :mod:`.engine_modes` -- eigenvalues (:func:`hoverlta.core.eig4.eigvals3` on the
  3x3 blocks) and named modes from participations, without eigenvectors;
* :mod:`.engine_thrust` -- trimmed maximum thrusts per distinct layout.

Variants that are physically invalid or cannot be trimmed get a reason code
and no figures (nulls); so do variants whose numbers overflow (a figure would
be infinite or NaN: :data:`.engine_status.NOT_FINITE`), so that no result is
ever inf or NaN where it is marked valid. The agreement with ``hoverlta analyze`` is a test
(``tests/test_sweep_engine.py``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.sweep.columns import result_columns, user_mixing_columns
from hoverlta.analysis.sweep.engine_coupled import COUPLED_COLUMNS, put_coupled
from hoverlta.analysis.sweep.engine_fields import FloatArray, Put, VariantBlock
from hoverlta.analysis.sweep.engine_mass import dynamic_centers, put_mass_columns
from hoverlta.analysis.sweep.engine_models import (
    put_control_sensitivities,
    put_stability_derivatives,
)
from hoverlta.analysis.sweep.engine_modes import put_modes
from hoverlta.analysis.sweep.engine_status import (
    COLLECTIVE,
    NO_TRIM,
    NOT_FINITE,
    OK,
    POWER,
    REASONS,
    validity,
)
from hoverlta.analysis.sweep.engine_thrust import put_max_thrust
from hoverlta.core.rotor.coefficients import direct_trim
from hoverlta.core.rotor.hover import hover_coefficients, prepare_tables
from hoverlta.core.rotor.power import hover_thrust_limit
from hoverlta.core.rotor.state import RotorHoverState, hover_state, rotor_disks
from hoverlta.core.rotor.table import BladeKey, rotor_table
from hoverlta.core.trim import thrust_distribution
from hoverlta.core.vehicle_arrays import VehicleArrays

__all__ = ["BLOCK", "REASONS", "EngineResult", "evaluate_sweep"]

BLOCK = 8192
"""Variants per inner block [-] (temporaries stay in the L2 cache)."""

_direct_annular = direct_trim
"""The direct trim the engine uses; looked up here at each call, as is
``rotor_table`` (the table builder), so that tests can replace either on this module."""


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
        """Where a variant is feasible (status 0), bool array of shape (N,)."""
        return self.status == OK

    @property
    def reason(self) -> np.ndarray:
        """Reason strings (``None`` where feasible), object array."""
        text = np.array([None, *REASONS[1:]], dtype=object)
        return text[self.status]


def evaluate_sweep(
    a: VehicleArrays,
    max_thrust: bool = True,
    rotor_tables: bool | None = None,
    mixings: Mapping[str, NDArray[np.float64]] | None = None,
    coupled: bool = False,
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
        :data:`.engine_rotors.TABLE_MIN_ROTORS` rotors in ``a`` (None). A sweep
        fixes this per sweep so that results do not depend on the chunking.
    mixings : mapping of str to numpy.ndarray, optional
        Vehicle-file mixings: name -> per-rotor weights ``(n, 3)`` (collective,
        longitudinal cyclic, lateral cyclic) [rad per unit], the same for every
        variant; adds the columns :func:`~hoverlta.analysis.sweep.columns.user_mixing_columns`.
    coupled : bool
        Also the coupled 8-state model's roots against the paper's
        (:data:`~hoverlta.analysis.sweep.engine_coupled.COUPLED_COLUMNS`).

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
    cols += [c.name for c in COUPLED_COLUMNS] if coupled else []
    out = {c: np.empty(N) for c in cols if c not in ("lon_modes", "lat_modes")}
    valid = {c: np.zeros(N, dtype=bool) for c in cols}
    status = np.zeros(N, dtype=np.int8)
    tables = prepare_tables(
        model=a.rotor_model, solidity=a.solidity, lift_slope=a.lift_slope, twist=a.twist,
        twist_law=a.twist_law, active=np.broadcast_to(a.active, (N, n)),
        rotor_tables=rotor_tables, table_of=rotor_table,
    )  # fmt: skip
    for start in range(0, N, BLOCK):
        B = slice(start, min(start + BLOCK, N))
        with np.errstate(all="ignore"):
            _block(VariantBlock(a, B), out, valid, status, tables, mixings, coupled)
    put_modes(out, valid, status)
    with np.errstate(all="ignore"):
        put_max_thrust(a, out, valid, status, max_thrust)
    _overflow(out, valid, status)
    return EngineResult(columns=out, valid=valid, status=status)


def _not_finite(out, valid, names, rows=slice(None)) -> NDArray[np.bool_]:
    """Where a value marked valid in one of the columns ``names`` is inf or NaN."""
    bad = None
    for name in names:
        v = out[name][rows]
        if v.dtype != object:
            b = valid[name][rows] & ~np.isfinite(v)
            bad = b if bad is None else bad | b
    return bad


def _overflow(out, valid, status: NDArray[np.int8]) -> None:
    """Variants with a valid figure that is not finite: :data:`NOT_FINITE`, no figures."""
    bad = _not_finite(out, valid, out)
    if bad is not None:
        status[bad] = NOT_FINITE
    gone = status == NOT_FINITE
    if np.any(gone):
        for name in valid:
            valid[name][gone] = False


def _block(
    f: VariantBlock,
    out: dict[str, np.ndarray],
    valid: dict[str, np.ndarray],
    status: NDArray[np.int8],
    tables: set[BladeKey] | None,
    mixings: Mapping[str, NDArray[np.float64]],
    coupled: bool = False,
) -> None:
    """Every per-block step: checks, mass and DCs, trim, rotors, the paper's models."""
    B, n, a = f.B, f.n, f.a
    act = f.r("active", dtype=bool)
    actf = act.astype(float)
    st = validity(f, np.broadcast_to(act, (n, B.stop - B.start)))
    nb = st.size

    written: list[str] = []

    def put(name, value, mask):
        out[name][B] = value
        valid[name][B] = mask
        written.append(name)

    valid_in = st == OK
    # ---- mass properties and dynamic centers (Eqs. 3-6)
    dc = dynamic_centers(f)
    put_mass_columns(put, dc, valid_in)
    # ---- thrust trim (rotor-major arrays (n, B))
    x = np.where(act, f.r("x"), 0.0)
    y = np.where(act, f.r("y"), 0.0)
    load = np.broadcast_to(-dc.Z_A, (nb,))
    trim = thrust_distribution(x, y, load, f.s("X_B") * dc.buoyancy, active=actf)
    T, trim_ok = trim.thrust, trim.feasible
    T = T * actf
    st[(st == OK) & ~trim_ok] = NO_TRIM
    # ---- power available (as the boundary check)
    disks = rotor_disks(f.s("rho"), f.r("radius"), f.r("rotor_speed"))
    fm, eta = f.r("figure_of_merit"), f.r("transmission_efficiency")
    installed = np.where(act, f.r("installed_power"), 0.0)
    t_max = np.where(act, hover_thrust_limit(installed, disks.rho, disks.area, fm, eta), 0.0)
    put("max_thrust_untrimmed", t_max.sum(axis=0), valid_in)
    st[(st == OK) & np.any(act & (np.abs(T) > t_max), axis=0)] = POWER
    # ---- rotor hover state (the table builder and direct trim looked up here)
    sel = act & (st == OK)
    C_T = T / np.where(sel, disks.force, 1.0)
    coef, in_range = hover_coefficients(
        C_T, sel, model=a.rotor_model, solidity=f.r("solidity"), lift_slope=f.r("lift_slope"),
        twist_law=a.twist_law, twist=f.r("twist"), twist_table_x=a.twist_table_x,
        twist_table=f.twist_table(), tables=tables, table_of=rotor_table, direct=_direct_annular,
    )  # fmt: skip
    st[(st == OK) & np.any(sel & ~in_range, axis=0)] = COLLECTIVE
    ok = st == OK
    hover = hover_state(
        disks, T, C_T, coef, solidity=f.r("solidity"),
        profile_drag_coefficient=f.r("profile_drag_coefficient"), figure_of_merit=fm,
        transmission_efficiency=eta, active=actf,
    )  # fmt: skip
    spin = f.r("spin")
    put_rotor_columns(put, hover, spin, ok, act)
    # ---- the paper's models (Eqs. 8-9) about the DCs, and the control sensitivities
    xi = x + dc.X_DC
    put_stability_derivatives(put, dc, hover, xi, y, spin, ok)
    put_control_sensitivities(put, dc, hover, x, xi, y, f.r("z"), spin, act, ok, mixings)
    # ---- overflow: no mode, maximum thrust or coupled model from numbers that are not finite
    bad = _not_finite(out, valid, written, B)
    if bad is not None:
        st[bad] = NOT_FINITE
    if coupled:  # ---- the coupled 8-state model (opt-in)
        st[put_coupled(put, f, hover, x, y, spin, st == OK)] = NOT_FINITE
    status[B] = st


def put_rotor_columns(
    put: Put, h: RotorHoverState, spin: FloatArray, ok: np.ndarray, act: np.ndarray
) -> None:
    """Write the per-rotor and total rotor columns of a block.

    Parameters
    ----------
    put : Put
        Column writer of the block.
    h : RotorHoverState
        The rotors' hover state, rotor-major ``(n, B)``.
    spin : numpy.ndarray, shape (n, B) or (n, 1)
        Spin directions (+1 or -1) [-].
    ok : numpy.ndarray of bool, shape (B,)
        Feasible variants.
    act : numpy.ndarray of bool, shape (n, B) or (n, 1)
        Which rotors are active.

    Notes
    -----
    Columns: ``rotor<i>_thrust`` [N], ``rotor<i>_collective`` [rad],
    ``rotor<i>_C_T`` [-], ``rotor<i>_shaft_power`` [W], ``shaft_power`` [W],
    ``yaw_torque`` [N m].
    """
    okr = ok & act
    for i in range(h.thrust.shape[0]):
        m_i = okr[i]
        put(f"rotor{i + 1}_thrust", h.thrust[i], m_i)
        put(f"rotor{i + 1}_collective", h.theta0[i], m_i)
        put(f"rotor{i + 1}_C_T", h.C_T[i], m_i)
        put(f"rotor{i + 1}_shaft_power", h.shaft_power[i], m_i)
    put("shaft_power", h.shaft_power.sum(axis=0), ok)
    put("yaw_torque", (spin * h.torque).sum(axis=0), ok)
