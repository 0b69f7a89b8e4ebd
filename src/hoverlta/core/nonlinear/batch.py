"""Several nonlinear vehicles as one batch: the batches of :class:`NonlinearVehicle` joined.

Vehicles built and trimmed one at a time (each its own hover analysis, drag and trim,
:func:`hoverlta.analysis.nonlinear.build_nonlinear`) fly together once joined along
the batch: every per-vehicle array is concatenated, the rotor tables' blades are
renumbered into one table. The vehicles must share the layout (rotor count and names)
and the model options (which components exist, the table's grid, the rotor model).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import fields, replace

import numpy as np

from hoverlta.core.nonlinear.rotor_table import RotorTable
from hoverlta.core.nonlinear.vehicle import NonlinearVehicle

__all__ = ["concatenate_vehicles"]


def _same(name: str, values: list) -> object:
    first = values[0]
    for v in values[1:]:
        same = (np.array_equal(first, v) if isinstance(first, np.ndarray)
                or isinstance(v, np.ndarray) else v == first)  # fmt: skip
        if not same:
            raise ValueError(f"the vehicles differ in {name} ({first!r} and {v!r}): only "
                             "vehicles of one layout and model options join")  # fmt: skip
    return first


def _tables(tables: list[RotorTable], sizes: list[int]) -> RotorTable:
    """One table of the blades of all, each vehicle's blade numbers offset."""
    for key in ("theta_start", "theta_step", "s_start", "s_step"):
        _same(f"the rotor table's {key}", [getattr(t, key) for t in tables])
    _same("the rotor table's grid", [t.shape[1:] for t in tables])
    offset, blades, cells = 0, [], []
    for t in tables:
        blades.append(np.asarray(t.blade) + offset)
        cells.append(t.cells)
        offset += t.shape[0]
    _, nt, ns = tables[0].shape
    return replace(tables[0], cells=np.concatenate(cells, axis=2), shape=(offset, nt, ns),
                   blade=np.concatenate(blades).astype(np.intp))  # fmt: skip


def _join(objs: list, where: str, sizes: list[int]):
    """One dataclass of the per-vehicle parts: arrays concatenated, the rest equal."""
    if all(o is None for o in objs):
        return None
    if any(o is None for o in objs):
        raise ValueError(f"some vehicles have {where} and some do not")
    out = {}
    for f in fields(objs[0]):
        values = [getattr(o, f.name) for o in objs]
        if f.name in ("rotors", "drag", "slung"):
            continue
        if f.name == "table":
            out[f.name] = None if values[0] is None else _tables(values, sizes)
        elif f.name == "twist_table_x" or not isinstance(values[0], np.ndarray):
            if any(v is None for v in values) and not all(v is None for v in values):
                raise ValueError(f"some vehicles have {where}.{f.name} and some do not")
            _same(f"{where}.{f.name}", values)
        elif values[0].ndim == 0:
            _same(f"{where}.{f.name}", values)
        else:
            out[f.name] = np.concatenate(values, axis=0)
    return replace(objs[0], **out)


def concatenate_vehicles(vehicles: Sequence[NonlinearVehicle]) -> NonlinearVehicle:
    """The vehicles of several batches as one batch, in order.

    Parameters
    ----------
    vehicles : sequence of NonlinearVehicle
        Batches of ``B_1, B_2, ...`` vehicles of one rotor layout and model options.

    Returns
    -------
    NonlinearVehicle
        ``B_1 + B_2 + ...`` vehicles: vehicle ``B_1 + j`` is vehicle ``j`` of the second.

    Raises
    ------
    ValueError
        Vehicles of different layouts or options (the field that differs named).
    """
    vs = list(vehicles)
    if not vs:
        raise ValueError("no vehicles to join")
    if len(vs) == 1:
        return vs[0]
    sizes = [v.size for v in vs]
    _same("rotor_names", [v.rotor_names for v in vs])
    body = _join(vs, "the vehicle", sizes)
    return replace(body, rotors=_join([v.rotors for v in vs], "rotors", sizes),
                   drag=_join([v.drag for v in vs], "drag", sizes),
                   slung=_join([v.slung for v in vs], "slung", sizes))  # fmt: skip
