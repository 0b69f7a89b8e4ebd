"""Rotor hover coefficients of a block of variants: each rotor's collective for its ``C_T``.

One reason: the non-dimensional hover state of every trimmed rotor --
``theta0`` and the coefficient derivatives of :data:`.rotor_table.QUANTITIES`
-- from its thrust coefficient, grouped by blade. The uniform-inflow rotor is
solved in closed form; the annular rotor through a per-blade table of the hover
state versus ``C_T`` (:mod:`.rotor_table`, built once per process) or, for
blades with few rotors, directly (root finder and quadrature); a tabulated
twist directly with :func:`hoverlta.core.rotor.state.rotor_hover_state`.

The table builder and the direct annular trim are passed in by the caller
(the engine passes its own ``rotor_table`` and ``_direct_annular``, so that
tests can replace them there).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.sweep.engine_fields import FloatArray, VariantBlock
from hoverlta.analysis.sweep.rotor_table import (
    COLLECTIVE_LIMITS,
    QUANTITIES,
    BladeKey,
    RotorTable,
    direct_coefficients,
    uniform_coefficients,
)
from hoverlta.core.rotor.models import rotor_coefficients
from hoverlta.core.rotor.state import rotor_hover_state
from hoverlta.core.vehicle_arrays import VehicleArrays

__all__ = [
    "TABLE_MIN_ROTORS",
    "BladeView",
    "DirectTrim",
    "TableBuilder",
    "blade_coefficients",
    "direct_annular",
    "prepare_tables",
]

TABLE_MIN_ROTORS = 4096
"""With ``rotor_tables=None``: build a rotor table for a blade with at least this many
rotors in the batch [-] (fewer are trimmed directly; a table takes about 0.3 s)."""

Coefficients = dict[str, FloatArray]
TableBuilder = Callable[[BladeKey], RotorTable]
"""``rotor_table(key)``: the (cached) table of one blade."""
DirectTrim = Callable[[BladeKey, FloatArray], tuple[Coefficients, NDArray[np.bool_]]]
"""``direct(key, C_T)``: the direct annular trim, as :func:`direct_annular`."""


class BladeView:
    """The blade fields of one block, rotor-major ``(n, B)`` (for the rotor trim).

    Parameters
    ----------
    f : VariantBlock
        The block; ``solidity`` [-], ``lift_slope`` [1/rad], ``twist`` [rad] and
        the tabulated twist (``twist_table`` [rad] at ``twist_table_x`` [-]).
    """

    def __init__(self, f: VariantBlock):
        a = f.a
        self.twist_law, self.rotor_model = a.twist_law, a.rotor_model
        self.twist_table_x = a.twist_table_x
        self.twist_table = None
        if a.twist_table is not None:
            tab = np.broadcast_to(a.twist_table, (f.N, f.n, a.twist_table.shape[-1]))
            self.twist_table = np.swapaxes(tab[f.B], 0, 1)
        for name in ("solidity", "lift_slope", "twist"):
            setattr(self, name, f.r(name))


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


def blade_coefficients(
    a: BladeView,
    C_T: FloatArray,
    sel: NDArray[np.bool_],
    tables: set[BladeKey] | None,
    *,
    table_of: TableBuilder,
    direct: DirectTrim,
) -> tuple[Coefficients, NDArray[np.bool_]]:
    """Hover-state coefficients of the selected rotors of a block.

    Parameters
    ----------
    a : BladeView
        The block's blades.
    C_T : numpy.ndarray, shape (n, B)
        Thrust coefficients ``T / (rho A (Omega R)^2)`` [-].
    sel : numpy.ndarray of bool, shape (n, B)
        The rotors to trim.
    tables : set of BladeKey, optional
        Annular blades trimmed through a table (None: all), from :func:`prepare_tables`.
    table_of : TableBuilder
        The table builder, :func:`hoverlta.analysis.sweep.rotor_table.rotor_table`.
    direct : DirectTrim
        The direct annular trim, :func:`direct_annular`.

    Returns
    -------
    coefficients : dict of str to numpy.ndarray, shape (n, B)
        :data:`~hoverlta.analysis.sweep.rotor_table.QUANTITIES`: ``theta0`` [rad],
        ``C_T_theta0``, ``C_Q_theta0`` [1/rad], ``C_T_wbar``, ``C_Qi``,
        ``C_Q_wbar`` [-]; 0 where not trimmed.
    ok : numpy.ndarray of bool, shape (n, B)
        False where no collective within the limits gives ``C_T``.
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
            table = table_of(key)
            inside = table.in_range(c)
            vals = table.coefficients(np.where(inside, c, 0.5 * (table.c_min + table.c_max)))
        else:
            vals, inside = direct(key, c)
        if every:  # one blade for the whole block: no scatter
            return {q: vals[q].reshape(shape) for q in QUANTITIES}, inside.reshape(shape)
        ok.reshape(-1)[idx] = inside
        for q in QUANTITIES:
            out[q].reshape(-1)[idx] = vals[q]
    return out, ok


def prepare_tables(
    a: VehicleArrays, rotor_tables: bool | None, *, table_of: TableBuilder
) -> set[BladeKey] | None:
    """The annular blades trimmed through a table, their tables built (once per process).

    Parameters
    ----------
    a : VehicleArrays
        The N variants.
    rotor_tables : bool, optional
        True: every blade through a table; False: none; None: the blades with
        at least :data:`TABLE_MIN_ROTORS` active rotors in ``a``.
    table_of : TableBuilder
        The table builder, :func:`hoverlta.analysis.sweep.rotor_table.rotor_table`.

    Returns
    -------
    set of BladeKey or None
        The blades with a table; None: all of them.
    """
    if a.rotor_model != "annular" or a.twist_law == "tabulated" or rotor_tables is False:
        return set()
    n = a.active.shape[-1]
    groups = _rotor_groups(a, np.broadcast_to(a.active, (a.size, n)))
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


def direct_annular(key: BladeKey, c: FloatArray) -> tuple[Coefficients, NDArray[np.bool_]]:
    """Direct trim (root finder + quadrature) of annular rotors of one blade.

    Parameters
    ----------
    key : BladeKey
        The blade.
    c : numpy.ndarray
        Thrust coefficients [-].

    Returns
    -------
    coefficients : dict of str to numpy.ndarray
        As :func:`blade_coefficients` (0 outside the collective limits).
    inside : numpy.ndarray of bool
        Where a collective within the limits gives ``c``.
    """
    lo, hi = COLLECTIVE_LIMITS
    ends = rotor_coefficients(np.array([lo, hi]), model="annular", **key.blade()).C_T
    inside = (c >= ends[0]) & (c <= ends[1])
    vals = {q: np.zeros(c.shape) for q in QUANTITIES}
    if np.any(inside):
        d = direct_coefficients(c[inside], key)
        for q in QUANTITIES:
            vals[q][inside] = d[q]
    return vals, inside


def _direct_rotors(a: BladeView, C_T, sel, out, ok) -> None:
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
    # unit rotor (rho = R = Omega = 1, disk area pi): thrust = pi C_T, and the state's
    # dimensional derivatives divided by the area are the coefficients
    area = np.pi
    s = rotor_hover_state(
        area * c[inside],
        model=a.rotor_model,
        rho=1.0,
        radius=1.0,
        rotor_speed=1.0,
        profile_drag_coefficient=0.0,
        **sub,
    )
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
