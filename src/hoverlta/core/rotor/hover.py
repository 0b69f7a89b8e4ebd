"""The hover coefficients of many rotors at once: closed form, table or direct.

One entry, :func:`hover_coefficients`: the :data:`.coefficients.QUANTITIES`
of every selected rotor from its thrust coefficient, grouped by blade. The
uniform-inflow rotor is solved in closed form
(:func:`.coefficients.uniform_hover_coefficients`); the annular rotor through a
per-blade table of the hover state versus ``C_T`` (:mod:`.table`, built once
per process) for the blades a caller prepared a table for
(:func:`prepare_tables`: sweeps, with many rotors per blade), else directly
(Newton per rotor on the quadrature model, :func:`.coefficients.direct_trim`), as
for one vehicle or a blade parameter drawn per variant: all those rotors in one
call, each with its own blade. Both are loop kernels (:mod:`hoverlta.core.jit`).
A tabulated twist is trimmed directly with either model.

Arrays have any shape ``S`` (a sweep passes rotor-major ``(n, B)``); blade
parameters broadcast to ``S`` (a tabulated twist's table to ``S + (m,)``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from .coefficients import (
    COLLECTIVE_LIMITS,
    QUANTITIES,
    direct_trim,
    uniform_hover_coefficients,
)
from .table import BladeKey, RotorTable, rotor_table

__all__ = [
    "TABLE_MIN_ROTORS",
    "DirectTrim",
    "TableBuilder",
    "blade_groups",
    "hover_coefficients",
    "prepare_tables",
]

TABLE_MIN_ROTORS = 4096
"""With ``rotor_tables=None``: build a rotor table for a blade with at least this many
rotors in the batch [-] (fewer are trimmed directly; a table takes about 0.3 s)."""

FloatArray = NDArray[np.float64]
Coefficients = dict[str, FloatArray]
TableBuilder = Callable[[BladeKey], RotorTable]
"""``rotor_table(key)``: the (cached) table of one blade."""
DirectTrim = Callable[..., tuple[Coefficients, NDArray[np.bool_]]]
"""``direct(C_T, model=..., **blade)``: the direct trim, as :func:`.coefficients.direct_trim`."""


def blade_groups(
    solidity: FloatArray, lift_slope: FloatArray, twist: FloatArray, twist_law: str, sel: NDArray
) -> list[tuple[BladeKey, NDArray[np.intp]]]:
    """Blade groups of the selected rotors: (BladeKey, flat indices into ``sel``) per blade.

    Parameters
    ----------
    solidity, lift_slope, twist : numpy.ndarray
        Blade parameters [-], [1/rad], [rad], broadcastable to ``sel.shape``.
    twist_law : {"hyperbolic", "linear"}
    sel : numpy.ndarray of bool
        The rotors to group.
    """
    flat = np.flatnonzero(sel.ravel())
    if flat.size == 0:
        return []
    raw = [np.asarray(f, dtype=float) for f in (solidity, lift_slope, twist)]
    if all(np.all(f == f.flat[0]) for f in raw):
        first = [float(f.flat[0]) for f in raw]
        return [(BladeKey(first[0], first[1], twist_law, first[2]), flat)]
    rows = np.stack([np.broadcast_to(f, sel.shape).reshape(-1)[flat] for f in raw], axis=-1)
    uniq, inverse = np.unique(rows, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    order = np.argsort(inverse, kind="stable")
    bounds = np.searchsorted(inverse[order], np.arange(uniq.shape[0] + 1))
    return [
        (
            BladeKey(float(uniq[g, 0]), float(uniq[g, 1]), twist_law, float(uniq[g, 2])),
            flat[order[bounds[g] : bounds[g + 1]]],
        )
        for g in range(uniq.shape[0])
    ]


def hover_coefficients(
    C_T: FloatArray,
    sel: NDArray[np.bool_],
    *,
    model: str,
    solidity: FloatArray,
    lift_slope: FloatArray,
    twist_law: str,
    twist: FloatArray | None,
    twist_table_x: FloatArray | None = None,
    twist_table: FloatArray | None = None,
    tables: set[BladeKey] | None = frozenset(),
    table_of: TableBuilder = rotor_table,
    direct: DirectTrim = direct_trim,
) -> tuple[Coefficients, NDArray[np.bool_]]:
    """Hover coefficients of the selected rotors.

    Parameters
    ----------
    C_T : numpy.ndarray, shape S
        Thrust coefficients ``T / (rho A (Omega R)^2)`` [-].
    sel : numpy.ndarray of bool, shape S
        The rotors to trim (the others get 0).
    model : {"annular", "uniform"}
    solidity, lift_slope : numpy.ndarray
        ``sigma`` [-], ``a`` [1/rad], broadcastable to S.
    twist_law : {"hyperbolic", "linear", "tabulated"}
    twist : numpy.ndarray or None
        ``theta_h`` or ``theta_tw`` [rad], broadcastable to S (None: tabulated).
    twist_table_x, twist_table : numpy.ndarray, optional
        Tabulated twist: stations ``(m,)`` [-], twist broadcastable to ``S + (m,)`` [rad].
    tables : set of BladeKey or None
        Annular blades trimmed through a table (from :func:`prepare_tables`);
        None: all of them; empty (default): none.
    table_of : TableBuilder
        The table builder (:func:`.table.rotor_table`).
    direct : DirectTrim
        The direct trim (:func:`.coefficients.direct_trim`).

    Returns
    -------
    coefficients : dict of str to numpy.ndarray, shape S
        :data:`.coefficients.QUANTITIES`: ``theta0`` [rad], ``C_T_theta0``,
        ``C_Q_theta0`` [1/rad], ``C_T_wbar``, ``C_Qi``, ``C_Q_wbar`` [-]; 0 where
        not selected and where not reachable (``ok`` False), through a table or not.
    ok : numpy.ndarray of bool, shape S
        False where no collective within the limits gives ``C_T``.
    """
    shape = sel.shape
    flat_c = C_T.reshape(-1)

    def zeros() -> tuple[Coefficients, NDArray[np.bool_]]:
        return {q: np.zeros(shape) for q in QUANTITIES}, np.ones(shape, dtype=bool)

    def pick(v):
        return (v if np.shape(v) == shape else np.broadcast_to(v, shape)).reshape(-1)[idx]

    if twist_law == "tabulated":
        out, ok = zeros()
        idx = np.flatnonzero(sel.ravel())
        if idx.size == 0:
            return out, ok
        m = np.shape(twist_table)[-1]
        table = np.broadcast_to(twist_table, shape + (m,)).reshape(-1, m)[idx]
        blade = dict(solidity=pick(solidity), lift_slope=pick(lift_slope), twist_law=twist_law,
                     twist=None, twist_table_x=twist_table_x, twist_table=table)  # fmt: skip
        vals, inside = direct(flat_c[idx], model=model, **blade)
        ok.reshape(-1)[idx] = inside
        for q in QUANTITIES:
            out[q].reshape(-1)[idx] = vals[q]
        return out, ok
    if model == "uniform":
        out, ok = zeros()
        idx = np.flatnonzero(sel.ravel())
        vals = uniform_hover_coefficients(
            flat_c[idx], pick(solidity), pick(lift_slope), twist_law, pick(twist)
        )
        lo, hi = COLLECTIVE_LIMITS
        inside = (vals["theta0"] >= lo) & (vals["theta0"] <= hi)
        ok.reshape(-1)[idx] = inside
        for q in QUANTITIES:
            out[q].reshape(-1)[idx] = np.where(inside, vals[q], 0.0)
        return out, ok
    if model != "annular":
        raise ValueError(f"unknown rotor model {model!r}")
    by_table = [] if tables is not None and not tables else [
        (key, idx)
        for key, idx in blade_groups(solidity, lift_slope, twist, twist_law, sel)
        if tables is None or key in tables
    ]  # fmt: skip
    groups = [(table_of(key).lookup, idx) for key, idx in by_table]
    n_sel = np.count_nonzero(sel)
    if not by_table and n_sel == sel.size:  # every rotor directly: one trim, no index
        idx = slice(None)
        vals, inside = direct(
            flat_c, model="annular", solidity=pick(solidity), lift_slope=pick(lift_slope),
            twist_law=twist_law, twist=pick(twist),
        )  # fmt: skip
        return {q: vals[q].reshape(shape) for q in QUANTITIES}, inside.reshape(shape)
    if sum(idx.size for _, idx in by_table) < n_sel:
        rest = sel.reshape(-1).copy()  # the others directly, each rotor with its own blade
        for _, idx in by_table:
            rest[idx] = False
        idx = np.flatnonzero(rest)
        blade = dict(solidity=pick(solidity), lift_slope=pick(lift_slope), twist_law=twist_law,
                     twist=pick(twist))  # fmt: skip
        groups.append((lambda c, blade=blade: direct(c, model="annular", **blade), idx))
    if len(groups) == 1 and groups[0][1].size == sel.size:  # one table for the whole batch
        vals, inside = groups[0][0](flat_c)
        return {q: vals[q].reshape(shape) for q in QUANTITIES}, inside.reshape(shape)
    out, ok = zeros()
    for trim, idx in groups:
        vals, inside = trim(flat_c[idx])
        ok.reshape(-1)[idx] = inside
        for q in QUANTITIES:
            out[q].reshape(-1)[idx] = vals[q]
    return out, ok


def prepare_tables(
    *,
    model: str,
    solidity: FloatArray,
    lift_slope: FloatArray,
    twist: FloatArray,
    twist_law: str,
    active: NDArray[np.bool_],
    rotor_tables: bool | None,
    table_of: TableBuilder = rotor_table,
) -> set[BladeKey] | None:
    """The annular blades to trim through a table, their tables built (once per process).

    Parameters
    ----------
    model : {"annular", "uniform"}
    solidity, lift_slope, twist : numpy.ndarray
        Blade parameters of a batch [-], [1/rad], [rad], broadcastable to ``active``.
    twist_law : str
    active : numpy.ndarray of bool
        The batch's real rotors.
    rotor_tables : bool, optional
        True: every blade through a table; False: none; None: the blades with
        at least :data:`TABLE_MIN_ROTORS` active rotors.
    table_of : TableBuilder
        The table builder (:func:`.table.rotor_table`).

    Returns
    -------
    set of BladeKey or None
        The blades with a table; None: all of them.
    """
    if model != "annular" or twist_law == "tabulated" or rotor_tables is False:
        return set()
    groups = blade_groups(solidity, lift_slope, twist, twist_law, active)
    if rotor_tables is True:
        keys = {key for key, _ in groups}
        built = {key for key in keys if _built(key, table_of)}
        return None if built == keys else built
    return {key for key, idx in groups if idx.size >= TABLE_MIN_ROTORS and _built(key, table_of)}


_NO_TABLE: set[BladeKey] = set()
"""Blades whose table cannot be built (``C_T`` not increasing with the collective over
the limits: blade numbers far outside any rotor); their rotors are trimmed directly,
which finds no collective for them. A property of the blade, so the same in every chunk."""


def _built(key: BladeKey, table_of: TableBuilder) -> bool:
    """Build the table of a blade; False if the blade has none (:data:`_NO_TABLE`)."""
    if key in _NO_TABLE:
        return False
    try:
        with np.errstate(all="ignore"):
            table_of(key)
    except ValueError:
        if len(_NO_TABLE) >= 1024:
            _NO_TABLE.clear()
        _NO_TABLE.add(key)
        return False
    return True
