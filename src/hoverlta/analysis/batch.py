"""Vehicles as a batch: :class:`~hoverlta.core.vehicle_arrays.VehicleArrays` from vehicle files.

:func:`vehicle_arrays` stacks vehicles (or batches of variants of one layout)
into the arrays the one hover analysis (:func:`hoverlta.core.hover.evaluate`)
reads: ``hoverlta analyze`` stacks one vehicle, a sweep builds its variants
through :func:`hoverlta.sweeps.variants.chunk_arrays`.
"""

from __future__ import annotations

from operator import attrgetter

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.added_mass import added_masses
from hoverlta.core.vehicle_arrays import ROTOR_FIELDS, VehicleArrays
from hoverlta.model.vehicle import Vehicle

_ROTOR_VALUES = attrgetter(*ROTOR_FIELDS)
_PER_VEHICLE = ("mass", "empty_mass", "buoyancy", "X_B", "I_xx", "I_yy", "I_zz", "I_xz", "rho")


def _fields(v: Vehicle, n: int) -> dict[str, NDArray]:
    """The :class:`VehicleArrays` fields of one vehicle or batch of variants, ``n`` rotors.

    Every field has a leading dimension of 1 (the same for all variants) or the
    batch size; the added masses are computed from each variant's own geometry
    and density (:func:`hoverlta.analysis.added_mass.added_masses`).
    """
    am = added_masses(v)
    out = {k: np.array(getattr(v, k), dtype=float, ndmin=1, copy=None) for k in _PER_VEHICLE}
    r_B = v.r_B
    for key, value in (("r_B", r_B), ("r_A", am.hull_centre(r_B)), ("r_T", v.r_T),
                       ("hull_added_mass", am.hull_translational),
                       ("hull_added_inertia", am.hull_rotational),
                       ("tail_added_mass", am.tail_translational),
                       ("tail_added_inertia", am.tail_rotational)):  # fmt: skip
        out[key] = np.array(value, dtype=float, ndmin=2, copy=None)
    # rotors beyond the vehicle's own pad the batch: copies of its first, inactive
    rotors = [v.rotors[j] if j < len(v.rotors) else v.rotors[0] for j in range(n)]
    values = [_ROTOR_VALUES(r) for r in rotors]  # per rotor: its ROTOR_FIELDS
    columns = dict(zip(ROTOR_FIELDS, zip(*values, strict=True), strict=True))
    if {type(x) for row in values for x in row} <= {float, int}:
        plain = list(ROTOR_FIELDS)  # one vehicle: every field numbers
    else:
        plain = [k for k, xs in columns.items() if all(isinstance(x, (float, int)) for x in xs)]
    # the fields that are numbers as rows of one table, (1, n) each
    table = np.array([columns[k] for k in plain], dtype=float).reshape(len(plain), 1, n)
    out.update(zip(plain, table, strict=True))
    for k in ROTOR_FIELDS:  # fields of variants: arrays over the batch
        if k not in out:
            parts = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in columns[k]))
            out[k] = np.atleast_2d(np.stack(parts, axis=-1))
    out["active"] = (np.arange(n) < len(v.rotors))[None, :]
    if rotors[0].twist_law == "tabulated":
        out["twist_table"] = np.array([[[p[1] for p in r.twist_table] for r in rotors]])
    return out


def vehicle_arrays(vehicles: list[Vehicle], rotor_model: str | None = None) -> VehicleArrays:
    """Stack vehicles into :class:`VehicleArrays` (pads rotors to the largest count).

    A vehicle may be a batch of variants of one layout (numeric fields arrays
    of shape ``(m,)``, :func:`hoverlta.model.parameters.apply_parameters`): it
    gives ``m`` rows, and the fields that do not vary over it stay broadcast
    views (no memory per variant). Everything computed from geometry (the
    added masses) is computed for each row from its own values.

    Parameters
    ----------
    vehicles : list of Vehicle
        All must share one twist law, rotor model and DC convention.
    rotor_model : str, optional
        Override of the vehicles' rotor model.
    """
    if not vehicles:
        raise ValueError("no vehicles to evaluate")
    laws = {r.twist_law for v in vehicles for r in v.rotors}
    if len(laws) != 1:
        raise ValueError(f"one twist law per batch, got {sorted(laws)}")
    law = laws.pop()
    models = {rotor_model or v.rotor_model for v in vehicles}
    conventions = {v.dc_convention for v in vehicles}
    if len(models) != 1 or len(conventions) != 1:
        raise ValueError("one rotor model and one DC convention per batch")
    table_x = None
    if law == "tabulated":
        xs = {tuple(p[0] for p in r.twist_table) for v in vehicles for r in v.rotors}
        if len(xs) != 1:
            raise ValueError("tabulated twist: one table of stations per batch")
        table_x = np.array(xs.pop())
    n = max(len(v.rotors) for v in vehicles)
    parts = []
    for v in vehicles:
        f = _fields(v, n)
        rows = max(x.shape[0] for x in f.values())
        if rows > 1:  # a batch of variants: the fields that do not vary as broadcast views
            f = {k: x if x.shape[0] == rows else np.broadcast_to(x, (rows,) + x.shape[1:])
                 for k, x in f.items()}  # fmt: skip
        parts.append(f)
    data = parts[0] if len(parts) == 1 else {
        k: np.concatenate([p[k] for p in parts]) for k in parts[0]
    }  # fmt: skip
    return VehicleArrays(
        **data,
        twist_law=law,
        twist_table_x=table_x,
        rotor_model=models.pop(),
        dc_convention=conventions.pop(),
        g=vehicles[0].g,
    )
