"""The sweep engine: the hover analysis of many variants, written to result columns.

:func:`evaluate_sweep` takes :class:`hoverlta.core.vehicle_arrays.VehicleArrays`
(N variants; fields may be broadcast views) and runs the one hover analysis,
:func:`hoverlta.core.hover.evaluate` -- the same code ``hoverlta analyze`` runs on
one vehicle -- in blocks of :data:`BLOCK` variants, writing its figures into the
columns of :func:`hoverlta.sweeps.columns.result_columns` with the
status codes of :data:`hoverlta.core.hover.REASONS`, the modes of the paper's
models (:func:`hoverlta.core.paper_modes.paper_modes`) and, on request, the coupled
model's roots (:mod:`.engine_coupled`); then the trimmed maximum thrusts
(:mod:`.engine_thrust`).

Variants that are physically invalid or cannot be trimmed get a reason code
and no figures (nulls); so do variants whose numbers overflow (a figure would
be infinite or NaN: :data:`hoverlta.core.hover.NOT_FINITE`), so that no result
is ever inf or NaN where it is marked valid. ``tests/test_sweep_engine.py``
checks the columns against ``hoverlta analyze`` of each variant's vehicle.
"""

from __future__ import annotations

import math
import sys
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.hover import (
    NOT_FINITE,
    OK,
    OVERLAP,
    REASONS,
    HoverBatch,
    evaluate,
)
from hoverlta.core.jit import python_seconds, run_kernel
from hoverlta.core.linear_model import (
    ACCELERATIONS,
    LATERAL_DERIVATIVES,
    LONGITUDINAL_DERIVATIVES,
)
from hoverlta.core.mixing import MIXINGS, weights_mixing, write_sensitivities
from hoverlta.core.paper_modes import AxisModes, mode_names_of_codes, paper_modes
from hoverlta.core.rotor.coefficients import direct_trim
from hoverlta.core.rotor.hover import prepare_tables
from hoverlta.core.rotor.table import rotor_table
from hoverlta.core.vehicle_arrays import VariantBlock, VehicleArrays
from hoverlta.sweeps.columns import (
    result_columns,
    user_mixing_column,
    user_mixing_columns,
)
from hoverlta.sweeps.engine_coupled import COUPLED_COLUMNS, put_coupled
from hoverlta.sweeps.engine_thrust import put_max_thrust

__all__ = ["BLOCK", "EngineResult", "batch_columns", "evaluate_sweep"]

BLOCK = 8192
"""Variants per inner block [-] (temporaries stay in the L2 cache)."""

MODES_BLOCK = 32768
"""Variants per block of the modes, computed after the other figures [-] (arrays of 3 per
variant: bigger blocks, fewer calls)."""

DERIVATIVES = LONGITUDINAL_DERIVATIVES + LATERAL_DERIVATIVES

MAX_THRUST_COLUMNS = ("max_thrust_trimmed", "max_thrust_trimmed_independent", "thrust_margin")
"""The columns :func:`~hoverlta.sweeps.engine_thrust.put_max_thrust` writes."""

_direct_annular = direct_trim
"""The direct trim the engine uses; looked up here at each call, as is
``rotor_table`` (the table builder), so that tests can replace either on this module."""

Put = Callable[[str, np.ndarray, np.ndarray], None]
"""``put(column, values, mask)``: a block's values of a result column and where they are valid."""


@dataclass(frozen=True)
class EngineResult:
    """Figures of N variants.

    Attributes
    ----------
    columns : dict of str to numpy.ndarray
        Every column of :func:`hoverlta.sweeps.columns.result_columns`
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
        :data:`hoverlta.core.rotor.hover.TABLE_MIN_ROTORS` rotors in ``a`` (None). A sweep
        fixes this per sweep so that results do not depend on the chunking.
    mixings : mapping of str to numpy.ndarray, optional
        Vehicle-file mixings: name -> per-rotor weights ``(n, 3)`` (collective,
        longitudinal cyclic, lateral cyclic) [rad per unit], the same for every
        variant; adds the columns :func:`~hoverlta.sweeps.columns.user_mixing_columns`.
    coupled : bool
        Also the coupled 8-state model's roots against the paper's
        (:data:`~hoverlta.sweeps.engine_coupled.COUPLED_COLUMNS`).

    Returns
    -------
    EngineResult
        Values where ``valid`` is False are undefined (not necessarily 0).
    """
    if a.rotor_model not in ("annular", "uniform"):
        raise ValueError(f"unknown rotor model {a.rotor_model!r}")
    if a.dc_convention not in ("consistent", "paper"):
        raise ValueError(f"unknown DC convention {a.dc_convention!r}")
    N = a.size
    n = a.active.shape[-1]
    mixings = {k: np.asarray(w, dtype=float) for k, w in (mixings or {}).items()}
    for k, w in mixings.items():
        if w.shape != (n, 3):
            raise ValueError(f"mixing {k!r}: weights must have shape ({n}, 3), got {w.shape}")
    t, status, codes = _allocate(N, n, mixings, coupled)
    tables = prepare_tables(
        model=a.rotor_model, solidity=a.solidity, lift_slope=a.lift_slope, twist=a.twist,
        twist_law=a.twist_law, active=np.broadcast_to(a.active, (N, n)),
        rotor_tables=rotor_tables, table_of=rotor_table,
    )  # fmt: skip
    for start in range(0, N, BLOCK):
        B = slice(start, min(start + BLOCK, N))
        with np.errstate(all="ignore"):
            h = evaluate(VariantBlock(a, B), tables, table_of=rotor_table, direct=_direct_annular)
            _write_block(h, t, status, mixings, coupled, codes, block_modes=coupled)
    if not coupled:  # the modes of all variants from their derivative columns, in big blocks
        for start in range(0, N, MODES_BLOCK):
            B = slice(start, min(start + MODES_BLOCK, N))
            derivatives = {k: t.out[k][B] for k in DERIVATIVES}
            put_modes(t.writer(B), paper_modes(derivatives, status[B] == OK),
                      status[B] == OK, codes, B)  # fmt: skip
    return _finish(a, t, status, codes, max_thrust)


def batch_columns(
    h: HoverBatch,
    mixings: Mapping[str, NDArray[np.float64]] | None = None,
    coupled: bool = False,
    *,
    modes: dict[str, AxisModes] | None = None,
    coupled_matrix: NDArray[np.float64] | None = None,
    trimmed: dict[str, NDArray[np.float64]] | None = None,
) -> EngineResult:
    """The result columns of an evaluated batch, as :func:`evaluate_sweep` writes them.

    For a vehicle analysed already (``hoverlta check``, ``report --limit``): its
    figures as a sweep has them, from its :class:`~hoverlta.core.hover.HoverBatch`
    and, if given, the parts it computed (nothing is evaluated twice).

    Parameters
    ----------
    h : HoverBatch
        A batch evaluated from the start of its arrays (:func:`hoverlta.core.hover.evaluate`).
    mixings, coupled
        As :func:`evaluate_sweep`.
    modes : dict of str to AxisModes, optional
        The batch's :func:`hoverlta.core.paper_modes.paper_modes`.
    coupled_matrix : numpy.ndarray, shape (B, 8, 8), optional
        The coupled models' ``A`` (:func:`hoverlta.core.hover.coupled_model`).
    trimmed : dict of str to numpy.ndarray, optional
        The trimmed maximum thrusts of every vehicle
        (:func:`hoverlta.core.max_thrust.trimmed_max_thrusts`).
    """
    a, n = h.block.a, h.block.n
    if h.block.B != slice(0, a.size):
        raise ValueError("batch_columns needs a batch evaluated over all of its arrays")
    mixings = {k: np.asarray(w, dtype=float) for k, w in (mixings or {}).items()}
    t, status, codes = _allocate(a.size, n, mixings, coupled)
    with np.errstate(all="ignore"):
        _write_block(h, t, status, mixings, coupled, codes, modes, coupled_matrix)
    return _finish(a, t, status, codes, True, trimmed)


@dataclass
class _Table:
    """The result columns of N variants as rows of two arrays, written block by block.

    ``values`` ``(F + S, N)`` holds the F float columns (rows in the order of the
    columns) and S scratch rows; ``valid`` ``(F + 2, N)`` their validity, then that of
    ``lon_modes`` and ``lat_modes``. ``out`` and ``ok`` name the rows (views): they
    become :class:`EngineResult`'s ``columns`` and ``valid``. ``bad`` ``(N,)``: where a
    value written so far is marked valid and is not finite (:func:`_overflow`).
    """

    values: NDArray[np.float64]
    valid: NDArray[np.bool_]
    row: dict[str, int]
    out: dict[str, np.ndarray]
    ok: dict[str, np.ndarray]
    floats: int
    table2_rows: NDArray[np.int64]
    user_rows: NDArray[np.int64]
    derivative_rows: NDArray[np.int64] = field(init=False)
    table2_kept: NDArray[np.bool_] = field(init=False)
    table2_stored: list[NDArray[np.int64]] = field(init=False)
    bad: NDArray[np.bool_] = field(init=False)

    def __post_init__(self):
        self.derivative_rows = np.array([self.row[k] for k in DERIVATIVES], dtype=np.int64)
        self.table2_kept = self.table2_rows < self.floats  # a column, not a scratch row
        self.table2_stored = [r[k] for r, k in zip(self.table2_rows, self.table2_kept,
                                                   strict=True)]  # fmt: skip
        self.bad = np.zeros(self.values.shape[1], dtype=bool)

    def writer(self, B: slice) -> _Writer:
        """The column writer of the variants ``B``."""
        return _Writer(self, B)


class _Writer:
    """``put(column, values, mask)``: a block's values of a result column and where they
    are valid (:data:`Put`), into a :class:`_Table`."""

    __slots__ = ("B", "t")

    def __init__(self, t: _Table, B: slice):
        self.t, self.B = t, B

    def __call__(self, name: str, value, mask) -> None:
        t, B = self.t, self.B
        nb = B.stop - B.start
        value, mask = np.asarray(value), np.asarray(mask)
        value = value if value.shape == (nb,) else np.broadcast_to(value, (nb,))
        mask = mask if mask.shape == (nb,) else np.broadcast_to(mask, (nb,))
        run_kernel(_put_kernel, nb, t.values, t.valid, t.row[name], B.start, _arg(value),
                   _arg(mask, np.bool_), t.bad)  # fmt: skip


@python_seconds(0.8e-6)  # measured per value in Python
def _put_kernel(values, valid, row, start, value, mask, bad):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): ``values[row, start + k] =
    value[k]``, ``valid[row, start + k] = mask[k]``, and ``bad[start + k]`` also where the
    value is marked valid and is inf or NaN (one pass: the final check reads nothing
    again)."""
    nb = value.shape[0]
    x = values[row, start : start + nb]
    ok = valid[row, start : start + nb]
    b = bad[start : start + nb]
    for k in range(nb):
        v, m = value[k], mask[k]
        x[k] = v
        ok[k] = m
        b[k] = b[k] | (m & (not math.isfinite(v)))  # no branch: vectorised


def _arg(x: np.ndarray, dtype: type = np.float64) -> np.ndarray:
    """An array as the kernels take it: C-contiguous and writeable (a copy only if not)."""
    if not (x.dtype == dtype and x.flags.c_contiguous and x.flags.writeable):
        x = np.array(x, dtype=dtype, order="C")
    return x


_SPARE: list[np.ndarray] = []
"""The last result table's float array (at most one), for :func:`_table_memory`."""

_SPARE_LOCK = threading.Lock()


def _table_memory(shape: tuple[int, int]) -> NDArray[np.float64]:
    """Uninitialised memory for a result table's floats ``shape``.

    The last table's array if nothing refers to it any more (its result and every column
    of it dropped, as a sweep does chunk after chunk), else a new one. A table of a chunk
    is tens of MB: new memory costs its pages' faults and zeroing by the OS on first
    write (measured 0.13-0.24 s per 1e6 variants), reused memory does not.
    """
    with _SPARE_LOCK:
        # references: the list's and getrefcount's argument: no result holds it
        if _SPARE and _SPARE[0].shape == shape and sys.getrefcount(_SPARE[0]) == 2:
            return _SPARE[0]
        values = np.empty(shape)
        _SPARE[:] = [values]
        return values


def _allocate(N: int, n: int, mixings, coupled: bool):
    cols = [c.name for c in result_columns(n) + user_mixing_columns(list(mixings))]
    cols += [c.name for c in COUPLED_COLUMNS] if coupled else []
    names = [c for c in cols if c not in ("lon_modes", "lat_modes")]
    row = {c: i for i, c in enumerate(names)}
    # each Table 2 mixing's accelerations: their columns, or a scratch row (summed there)
    scratch = {k: len(names) + j for j, k in enumerate(ACCELERATIONS)}
    table2 = np.array([[row.get(f"{m}_{k}", scratch[k]) for k in ACCELERATIONS]
                       for m in MIXINGS], dtype=np.int64)  # fmt: skip
    user = np.array([[row[user_mixing_column(m, k)] for k in ACCELERATIONS] for m in mixings],
                    dtype=np.int64).reshape(-1, 6)  # fmt: skip
    used = int(max(np.max(table2, initial=0), np.max(user, initial=0))) + 1
    values = _table_memory((max(used, len(names)), N))
    valid = np.zeros((len(names) + 2, N), dtype=bool)
    vrow = {**row, "lon_modes": len(names), "lat_modes": len(names) + 1}
    t = _Table(values, valid, row, {c: values[row[c]] for c in names},
               {c: valid[vrow[c]] for c in cols}, len(names), table2, user)  # fmt: skip
    codes = {"lon": np.zeros(N, dtype=np.int64), "lat": np.zeros(N, dtype=np.int64)}
    return t, np.zeros(N, dtype=np.int8), codes


def _finish(a, t: _Table, status, codes, max_thrust: bool, trimmed=None) -> EngineResult:
    out, valid = t.out, t.ok
    for key, axis in (("lon", "longitudinal"), ("lat", "lateral")):
        out[f"{key}_modes"] = mode_names_of_codes(codes[key], axis)
        np.equal(status, OK, out=valid[f"{key}_modes"])
    with np.errstate(all="ignore"):
        put_max_thrust(a, out, valid, status, max_thrust, trimmed)
    _overflow(t, status)
    return EngineResult(columns=out, valid=valid, status=status)


@python_seconds(0.7e-6)  # measured per value in Python
def _not_finite_kernel(values, valid, rows, start, bad):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`): ``bad[k]`` also where a value
    ``values[r, start + k]`` of a row ``r`` of ``rows`` is marked ``valid[r, start + k]``
    and is inf or NaN."""
    for j in range(rows.shape[0]):
        x = values[rows[j], start : start + bad.shape[0]]
        ok = valid[rows[j], start : start + bad.shape[0]]
        for k in range(bad.shape[0]):
            bad[k] = bad[k] | (ok[k] & (not math.isfinite(x[k])))  # no branch: vectorised


def _not_finite(
    t: _Table, rows: NDArray[np.int64], B: slice, bad: NDArray[np.bool_] | None = None
) -> NDArray[np.bool_]:
    """Where a value marked valid in one of the float rows ``rows`` of ``t`` is inf or NaN,
    for the variants ``B`` (or'ed into ``bad`` if given); one pass over each row."""
    start, stop, _ = B.indices(t.values.shape[1])
    bad = np.zeros(stop - start, dtype=bool) if bad is None else bad
    run_kernel(_not_finite_kernel, (stop - start) * rows.size, t.values, t.valid, rows, start,
               bad)  # fmt: skip
    return bad


def _overflow(t: _Table, status: NDArray[np.int8]) -> None:
    """Variants with a valid figure that is not finite: :data:`NOT_FINITE`, no figures.

    The figures written through a :class:`_Writer` and the sensitivities were checked as
    they were written (``t.bad``); the maximum thrusts are checked here.
    """
    rows = np.array([t.row[k] for k in MAX_THRUST_COLUMNS], dtype=np.int64)
    status[_not_finite(t, rows, slice(None), t.bad.copy())] = NOT_FINITE
    gone = status == NOT_FINITE
    if np.any(gone):
        t.valid[:, gone] = False


def _write_block(
    h: HoverBatch,
    t: _Table,
    status: NDArray[np.int8],
    mixings: Mapping[str, NDArray[np.float64]],
    coupled: bool,
    codes: dict[str, NDArray[np.int64]],
    modes: dict[str, AxisModes] | None = None,
    coupled_matrix: NDArray[np.float64] | None = None,
    block_modes: bool = True,
) -> None:
    """The columns of one evaluated block (and, with ``block_modes``, its modes and
    coupled model; else the caller computes the modes of many blocks at once)."""
    B = h.block.B
    put = t.writer(B)

    st = h.status.copy()
    valid_in = (st == OK) | (st > OVERLAP)  # not an invalid input (codes 1 to OVERLAP)
    put_mass_columns(put, h, valid_in)
    put("max_thrust_untrimmed", h.max_thrust_untrimmed, valid_in)
    ok = st == OK
    put_rotor_columns(put, h, ok)
    derivatives = h.model.derivatives()
    for name, value in derivatives.items():
        put(name, value, ok)
    put_control_sensitivities(put, h, ok, mixings)
    # ---- overflow: no modes or coupled model from derivatives that are not finite (the
    # other columns are checked once at the end, :func:`_overflow`)
    st[_not_finite(t, t.derivative_rows, B)] = NOT_FINITE
    ok = st == OK
    if block_modes:
        if modes is None:
            modes = paper_modes(h.model, ok)
        put_modes(put, modes, ok, codes, B)
    if coupled:  # ---- the coupled 8-state model (opt-in)
        st[put_coupled(put, h, modes, st == OK, coupled_matrix)] = NOT_FINITE
    status[B] = st


def put_modes(put: Put, modes: dict[str, AxisModes], ok, codes, B) -> None:
    """Write the mode columns of both axes and keep their name codes."""
    for key, slots, m in (("lon", ("pitch", "heave"), modes["longitudinal"]),
                          ("lat", ("roll", "yaw"), modes["lateral"])):  # fmt: skip
        put_mode_columns(put, key, slots, m, ok)
        codes[key][B] = m.codes


def put_mode_columns(
    put: Put, key: str, slots: tuple[str, str], m: AxisModes, ok: np.ndarray
) -> None:
    """Write the mode-slot columns of one axis of a block (feasible variants ``ok``).

    Columns: ``<osc>_natural_frequency`` [rad/s], ``<osc>_damping_ratio`` [-] (a
    quadratic factor with a positive product of roots), ``<osc>_eigenvalue_real``,
    ``<osc>_eigenvalue_imag`` [1/s], ``<osc>_period`` [s] (a conjugate pair),
    ``<real>_eigenvalue`` [1/s], ``<real>_time_constant`` [s] (away from the
    origin), ``<key>_max_real`` [1/s].
    """
    osc, real = slots
    has_w, osc_ok = ok & m.has_frequency, ok & m.oscillatory
    put(f"{osc}_natural_frequency", m.natural_frequency, has_w)
    put(f"{osc}_damping_ratio", m.damping_ratio, has_w)
    put(f"{osc}_eigenvalue_real", m.eigenvalue_real, osc_ok)
    put(f"{osc}_eigenvalue_imag", m.eigenvalue_imag, osc_ok)
    put(f"{osc}_period", m.period, osc_ok)
    put(f"{real}_eigenvalue", m.real_eigenvalue, ok)
    put(f"{real}_time_constant", m.real_time_constant, ok & m.has_time_constant)
    put(f"{key}_max_real", m.max_real, ok)


def put_mass_columns(put: Put, h: HoverBatch, valid_in: np.ndarray) -> None:
    """Write the mass and dynamic-center columns of a block.

    Columns: ``mass`` [kg], ``rotor_load`` [N], ``beta`` [-], ``X_DC``, ``Z_DC``,
    ``X_DC_lateral``, ``Z_DC_lateral`` [m], ``omega_theta``, ``omega_phi`` [rad/s]
    (where the pendulum is stable), ``Z_IC``, ``Z_IC_lateral`` [m]; where
    ``valid_in`` (the variants with valid inputs).
    """
    d = h.props
    Z_A = d.Z_A
    put("mass", d.mass, valid_in)
    put("rotor_load", -Z_A, valid_in)
    put("beta", d.beta, valid_in)
    put("X_DC", d.X_DC, valid_in)
    put("Z_DC", d.Z_DC, valid_in)
    put("X_DC_lateral", d.X_DC_lateral, valid_in)
    put("Z_DC_lateral", d.Z_DC_lateral, valid_in)
    w2t, w2p = d.pitch_stiffness / d.I_yy_DC, d.roll_stiffness / d.I_xx_DC
    put("omega_theta", np.sqrt(w2t), valid_in & (w2t >= 0))
    put("omega_phi", np.sqrt(w2p), valid_in & (w2p >= 0))
    wt, wp = np.sqrt(w2t), np.sqrt(w2p)
    put("Z_IC", -Z_A / (d.M_x * wt * wt), valid_in & (w2t > 0))
    put("Z_IC_lateral", -Z_A / (d.M_y * wp * wp), valid_in & (w2p > 0))


def put_rotor_columns(put: Put, h: HoverBatch, ok: np.ndarray) -> None:
    """Write the per-rotor and total rotor columns of a block (feasible variants ``ok``).

    Columns: ``rotor<i>_thrust`` [N], ``rotor<i>_collective`` [rad],
    ``rotor<i>_C_T`` [-], ``rotor<i>_shaft_power`` [W], ``shaft_power`` [W],
    ``yaw_torque`` [N m].
    """
    r = h.rotor
    okr = ok & h.active
    for i in range(r.thrust.shape[0]):
        m_i = okr[i]
        put(f"rotor{i + 1}_thrust", r.thrust[i], m_i)
        put(f"rotor{i + 1}_collective", r.theta0[i], m_i)
        put(f"rotor{i + 1}_C_T", r.C_T[i], m_i)
        put(f"rotor{i + 1}_shaft_power", r.shaft_power[i], m_i)
    put("shaft_power", r.shaft_power.sum(axis=0), ok)
    put("yaw_torque", (h.spin * r.torque).sum(axis=0), ok)


def put_control_sensitivities(
    put: _Writer, h: HoverBatch, ok: np.ndarray, mixings: Mapping[str, NDArray[np.float64]]
) -> None:
    """Write the Table 2 and the vehicle file's mixings' accelerations of a block, straight
    into their columns (:func:`hoverlta.core.mixing.write_sensitivities`).

    Columns: ``<mixing>_<response>`` of
    :data:`~hoverlta.sweeps.columns.SENSITIVITY_RESPONSES` (where the
    layout can form the mixing) and
    :func:`~hoverlta.sweeps.columns.user_mixing_column` [m/s^2 or rad/s^2 per unit].
    Their overflow check (:func:`_overflow`) is the kernel's NaN flags: after the
    rounding clean an acceleration is not finite only where one of its mixing's is NaN.
    """
    t, B = put.t, put.B
    c = h.model.controls
    start, stop, _ = B.indices(t.values.shape[1])
    bad = t.bad[B]
    # where a mixing's accelerations have a NaN: the only way a cleaned one is not finite
    nan = np.empty((len(MIXINGS), stop - start), dtype=bool)
    produced = write_sensitivities(c, [h.mixings[m] for m in MIXINGS], t.values, t.table2_rows,
                                   start, nan=nan)  # fmt: skip
    exact = not np.any(produced & ~t.table2_kept)  # every produced acceleration is a column
    for m, name in enumerate(MIXINGS):
        mask = ok & h.mixings[name].available
        t.valid[t.table2_stored[m], B] = mask
        if exact:
            bad |= nan[m] & mask
    if not exact:  # the NaN flags count a scratch row too: read the columns instead
        _not_finite(t, np.concatenate(t.table2_stored), B, bad)
    if mixings:
        user = [weights_mixing(w) for w in mixings.values()]
        nan = np.empty((len(user), stop - start), dtype=bool)
        write_sensitivities(c, user, t.values, t.user_rows, start, nan=nan)
        t.valid[t.user_rows.ravel(), B] = ok
        bad |= np.logical_or.reduce(nan, axis=0) & ok
