"""Variants of a sweep: parameter values by index, their vehicles, and chunk evaluation.

Variant ``i`` of a sweep with grid sizes ``n_1 .. n_k`` (grid and list
parameters in file order, the first varying slowest) and ``S`` samples per
grid point has grid index ``g = i // S`` and multi-index ``unravel(g, (n_1 ..
n_k))``. A random parameter's draw for variant ``i`` is the ``i % 65536``-th
uniform number of block ``i // 65536`` of its own stream (seeded by the sweep
seed, the parameter name and the block), pushed through the inverse CDF, so
the values do not depend on the chunking or the scheduler.

One set of variant rules, :func:`hoverlta.model.parameters.apply_parameters`:
:func:`variant_vehicle` applies it to one variant (the vehicle ``hoverlta
analyze`` is given, and ``--vehicle-file`` writes), :func:`chunk_arrays` /
:func:`variant_batch` to a range of variants at once (the values as arrays, no
Python loop per variant) and builds their
:class:`hoverlta.core.vehicle_arrays.VehicleArrays` with the code that builds
them for a vehicle read from its file (:func:`hoverlta.analysis.batch.vehicle_arrays`):
the added masses of every variant are computed from its own geometry and
density, fields no parameter touches stay broadcast views of the base. A
variant beyond the vehicle file's bounds (:mod:`hoverlta.model.bounds`) is an
invalid variant whose reason is the bound (:func:`bound_reasons`).
"""

from __future__ import annotations

import zlib
from dataclasses import fields, replace

import numpy as np
import pyarrow as pa
from scipy.special import log_ndtr, ndtri, ndtri_exp

from hoverlta.analysis.batch import vehicle_arrays
from hoverlta.core.hover import REASONS, TRIM_FAILURES
from hoverlta.core.vehicle_arrays import VehicleArrays
from hoverlta.model.bounds import vehicle_bounds
from hoverlta.model.parameters import apply_parameters
from hoverlta.model.vehicle import Vehicle
from hoverlta.sweeps.columns import (
    IDENTITY,
    STATUS,
    Column,
    parameter_kind,
    result_columns,
    user_mixing_columns,
)
from hoverlta.sweeps.definition import Parameter, SweepSpec
from hoverlta.sweeps.engine import evaluate_sweep
from hoverlta.sweeps.engine_coupled import COUPLED_COLUMNS

__all__ = [
    "RANDOM_BLOCK",
    "chunk_arrays",
    "chunk_table",
    "parameter_values",
    "range_table",
    "schema",
    "variant_values",
    "variant_vehicle",
]

RANDOM_BLOCK = 65536
"""Uniform draws per block of a random parameter's stream [-]."""

_RANGE_TEXT = {"positive": "> 0", "nonnegative": ">= 0", "fraction": "in (0, 1]"}


# --------------------------------------------------------------------------- values


def _uniforms(seed: int, name: str, start: int, stop: int) -> np.ndarray:
    """Uniform numbers in (0, 1) for variants [start, stop) of a parameter's stream."""
    key = zlib.crc32(name.encode())
    out = []
    for b in range(start // RANDOM_BLOCK, (stop - 1) // RANDOM_BLOCK + 1):
        rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([seed, key, b])))
        u = rng.random(RANDOM_BLOCK) + 2.0**-54  # never exactly 0
        lo = max(start - b * RANDOM_BLOCK, 0)
        hi = min(stop - b * RANDOM_BLOCK, RANDOM_BLOCK)
        out.append(u[lo:hi])
    return np.concatenate(out)


def _truncated_normal(a: float, b: float, u: np.ndarray) -> np.ndarray:
    """Standard normal draws truncated to ``[a, b]`` (``a < b``, either infinite).

    The inverse CDF in logarithms (:func:`scipy.special.log_ndtr`,
    :func:`scipy.special.ndtri_exp`), on the lower tail (an interval above the
    mean is mirrored), so that a truncation far out in a tail (``low`` 40
    standard deviations above the mean) still gives its draws instead of
    ``ndtr`` rounding to 1.
    """
    if a > 0:  # mirror: the interval in the lower tail, where log_ndtr keeps its precision
        return -_truncated_normal(-b, -a, 1.0 - u)
    log_a, log_b = log_ndtr(a), log_ndtr(b)
    # log(Phi(a) + u (Phi(b) - Phi(a))) = log((1 - u) Phi(a) + u Phi(b))
    log_p = np.logaddexp(np.log1p(-u) + log_a, np.log(u) + log_b)
    return ndtri_exp(np.minimum(log_p, 0.0))


def _draw(p: Parameter, u: np.ndarray) -> np.ndarray:
    a = p.args
    if p.distribution == "uniform":
        return a["low"] + (a["high"] - a["low"]) * u
    if p.distribution == "normal":
        if "low" in a or "high" in a:
            lo = (a["low"] - a["mean"]) / a["std"] if "low" in a else -np.inf
            hi = (a["high"] - a["mean"]) / a["std"] if "high" in a else np.inf
            return a["mean"] + a["std"] * _truncated_normal(lo, hi, u)
        return a["mean"] + a["std"] * ndtri(u)
    if p.distribution == "lognormal":
        return a["median"] * np.exp(a["sigma"] * ndtri(u))
    raise ValueError(f"unknown distribution {p.distribution!r}")


def parameter_values(spec: SweepSpec, start: int, stop: int) -> dict[str, np.ndarray]:
    """Parameter values of variants ``[start, stop)``.

    Returns
    -------
    dict of str to numpy.ndarray
        Values in SI units; for ``vehicle`` the index into ``spec.bases``.
    """
    v = np.arange(start, stop, dtype=np.int64)
    g = v // spec.samples
    out: dict[str, np.ndarray] = {}
    shape = spec.grid_shape
    strides = [int(np.prod(shape[i + 1 :], dtype=np.int64)) for i in range(len(shape))]
    for p, n, st in zip(spec.grid_parameters, shape, strides, strict=True):
        idx = (g // st) % n
        out[p.name] = idx if p.name == "vehicle" else p.take(idx)
    for p in spec.random_parameters:
        with np.errstate(all="ignore"):  # a draw that overflows makes an invalid variant
            out[p.name] = _draw(p, _uniforms(spec.seed, p.name, start, stop))
    return out


def variant_values(spec: SweepSpec, index: int) -> dict[str, float | str]:
    """Parameter values of one variant (SI; ``vehicle`` as its name in the file)."""
    if not 0 <= index < spec.size:
        raise ValueError(f"variant {index} is not in the sweep (0 to {spec.size - 1})")
    vals = parameter_values(spec, index, index + 1)
    out: dict[str, float | str] = {}
    for k, v in vals.items():
        out[k] = spec.base_names[int(v[0])] if k == "vehicle" else float(v[0])
    return out


def variant_vehicle(spec: SweepSpec, index: int) -> Vehicle:
    """The vehicle of variant ``index`` (what ``hoverlta analyze`` would be given).

    The same rules as the sweep's chunks (:func:`chunk_arrays`): the parameter
    values of the variant set on its base by
    :func:`hoverlta.model.parameters.apply_parameters`. Whether it is within
    the vehicle file's bounds: :func:`hoverlta.model.bounds.vehicle_bounds`.
    """
    vals = parameter_values(spec, index, index + 1)
    base = spec.bases[int(vals.pop("vehicle", np.zeros(1, dtype=int))[0])]
    return apply_parameters(base, {k: float(v[0]) for k, v in vals.items()})


# --------------------------------------------------------------------------- arrays


def _broadcast(a: VehicleArrays, n: int) -> VehicleArrays:
    """A batch of one as ``n`` equal variants (broadcast views, no memory per variant)."""
    out = {}
    for f in fields(a):
        value = getattr(a, f.name)
        if isinstance(value, np.ndarray) and f.name != "twist_table_x":
            value = np.broadcast_to(value[0], (n,) + value.shape[1:])
        out[f.name] = value
    return replace(a, **out)


def variant_batch(
    base: Vehicle, values: dict[str, np.ndarray], n: int
) -> tuple[Vehicle, VehicleArrays]:
    """``n`` variants of one base vehicle: the batch vehicle and its :class:`VehicleArrays`.

    Parameters
    ----------
    base : Vehicle
    values : dict of str to numpy.ndarray
        Parameter name -> (n,) values in SI units (no ``vehicle``).
    n : int
        Number of variants.

    Returns
    -------
    vehicle : Vehicle
        The batch (:func:`hoverlta.model.parameters.apply_parameters` with
        arrays): what the bounds are checked on.
    arrays : VehicleArrays
        Built by :func:`hoverlta.analysis.batch.vehicle_arrays`, as for a vehicle
        read from its file: the added masses of every variant from its own
        geometry and density. Fields no parameter touches stay broadcast views.
    """
    vehicle = apply_parameters(base, values)
    arrays = vehicle_arrays([vehicle])
    return vehicle, arrays if arrays.size == n else _broadcast(arrays, n)


def chunk_arrays(base: Vehicle, values: dict[str, np.ndarray], n: int) -> VehicleArrays:
    """VehicleArrays of ``n`` variants of one base vehicle with the given parameter values.

    The arrays of :func:`variant_batch`: the variants are built by the rules and
    the code that build one vehicle (:func:`variant_vehicle`), with arrays.
    """
    return variant_batch(base, values, n)[1]


def bound_reasons(vehicle: Vehicle, n: int) -> list[tuple[str, np.ndarray]]:
    """The first vehicle-file bound each variant of a batch breaks, as its reason.

    Parameters
    ----------
    vehicle : Vehicle
        A batch of ``n`` variants (:func:`variant_batch`).
    n : int

    Returns
    -------
    list of (str, numpy.ndarray of bool)
        ``("<field path>: <bound>", where)`` per bound broken, ``where`` (n,)
        the variants whose first broken bound it is; the text is the message
        reading the variant's vehicle file gives, without its numbers. Empty
        when every variant is within the bounds (the usual case: no work per
        variant).
    """
    out, seen = [], np.zeros(n, dtype=bool)
    for check in vehicle_bounds(vehicle):
        bad = np.broadcast_to(check.failed, (n,)) & ~seen
        if np.any(bad):
            out.append((f"{check.path}: {check.rule}", bad))
            seen |= bad
    return out


# --------------------------------------------------------------------------- chunk


def _parameter_columns(spec: SweepSpec) -> list[Column]:
    cols = []
    for p in spec.parameters:
        if p.name == "vehicle":
            cols.append(Column("vehicle", "", "base vehicle", "string"))
        else:
            cols.append(
                Column(
                    p.name,
                    p.info.unit,
                    f"parameter: {p.info.description}",
                    kind=parameter_kind(p.info),
                )
            )
    return cols


def n_rotors(spec: SweepSpec) -> int:
    """Largest rotor count of the sweep's base vehicles."""
    return max(len(b.rotors) for b in spec.bases)


def mixing_names(spec: SweepSpec) -> list[str]:
    """The base vehicles' own mixing names, in first-seen order."""
    return list(dict.fromkeys(m.name for b in spec.bases for m in b.mixings))


def columns(spec: SweepSpec) -> list[Column]:
    """All columns of the sweep's results, in order."""
    return (IDENTITY + _parameter_columns(spec) + STATUS + result_columns(n_rotors(spec))
            + user_mixing_columns(mixing_names(spec))
            + (COUPLED_COLUMNS if spec.coupled else []))  # fmt: skip


_ARROW = {"float64": pa.float64(), "bool": pa.bool_(), "int64": pa.int64(), "string": pa.string()}


def display_units(spec: SweepSpec) -> str:
    """The display units of the sweep's pictures: the (first) base vehicle's, ``"si"`` or
    ``"us"``."""
    return spec.bases[0].display_units


def schema(spec: SweepSpec) -> pa.Schema:
    """Arrow schema of the results, with the SI unit, kind of quantity
    (:mod:`.columns`) and description of every column as field metadata, the
    sweep definition (``hoverlta.sweep``, JSON), its digest (``hoverlta.digest``, as the
    parts' manifest) and the base vehicle's display units (``hoverlta.display_units``)
    as schema metadata."""
    import json

    out = []
    for c in columns(spec):
        meta = {"unit": c.unit, "kind": c.kind, "description": c.description}
        out.append(pa.field(c.name, _ARROW[c.dtype], nullable=c.name != "variant", metadata=meta))
    meta = {
        "hoverlta.sweep": json.dumps(spec.describe()),
        "hoverlta.digest": spec.digest,
        "hoverlta.display_units": display_units(spec),
    }
    return pa.schema(out, metadata=meta)


def rotor_tables(spec: SweepSpec) -> bool:
    """Whether a sweep trims its annular rotors through blade tables.

    Yes unless a blade parameter (solidity, lift slope, twist) is random: then
    every rotor has its own blade and is trimmed directly. Decided per sweep,
    not per chunk, so the results do not depend on the chunking.
    """
    blade = ("solidity", "lift_slope", "twist")
    return not any(p.mode == "random" and p.name.split(".")[-1] in blade for p in spec.parameters)


def _range_bad(p: Parameter, x: np.ndarray) -> np.ndarray:
    """Draws outside the parameter's range, or not finite (overflowed)."""
    sign = p.info.sign
    bad = ~np.isfinite(x)
    if sign == "positive":
        return bad | ~(x > 0)
    if sign == "nonnegative":
        return bad | ~(x >= 0)
    if sign == "fraction":
        return bad | ~((x > 0) & (x <= 1))
    return bad


def chunk_table(spec: SweepSpec, index: int) -> pa.Table:
    """Evaluate chunk ``index`` of a sweep; the result as an Arrow table (see :func:`schema`)."""
    return range_table(spec, *spec.chunk(index))


def range_table(spec: SweepSpec, start: int, stop: int) -> pa.Table:
    """Evaluate the variants ``[start, stop)`` of a sweep; an Arrow table (:func:`schema`)."""
    n = stop - start
    vals = parameter_values(spec, start, stop)
    base_idx = vals.pop("vehicle", np.zeros(n, dtype=np.int64))
    nr = n_rotors(spec)
    res_cols = result_columns(nr) + user_mixing_columns(mixing_names(spec))
    res_cols += COUPLED_COLUMNS if spec.coupled else []
    data = {c.name: np.zeros(n) for c in res_cols if c.dtype == "float64"}
    data["lon_modes"] = np.empty(n, dtype=object)
    data["lat_modes"] = np.empty(n, dtype=object)
    valid = {c.name: np.zeros(n, dtype=bool) for c in res_cols}
    reason = np.empty(n, dtype=object)
    bounds: list[tuple[str, np.ndarray]] = []  # (reason, rows) of variants beyond the bounds
    status = np.zeros(n, dtype=np.int8)
    for b, base in enumerate(spec.bases):
        rows = np.flatnonzero(base_idx == b)
        if rows.size == 0:
            continue
        sub = {k: v[rows] for k, v in vals.items()} if rows.size != n else vals
        with np.errstate(all="ignore"):  # overflow is a reason code, not a warning
            vehicle, arrays = variant_batch(base, sub, rows.size)
            bounds += [(text, rows[where]) for text, where in bound_reasons(vehicle, rows.size)]
            res = evaluate_sweep(arrays, max_thrust=spec.max_thrust,
                                 rotor_tables=rotor_tables(spec), mixings=base.mixing_weights(),
                                 coupled=spec.coupled)  # fmt: skip
        for name, v in res.columns.items():
            data[name][rows] = v
            valid[name][rows] = res.valid[name]
        status[rows] = res.status
    reason[:] = np.array([None, *REASONS[1:]], dtype=object)[status]
    # parameter values outside their allowed range (random draws) make invalid variants
    param_bad = np.zeros(n, dtype=bool)
    for p in spec.random_parameters:
        bad = _range_bad(p, vals[p.name]) & ~param_bad
        if np.any(bad):
            rule = _RANGE_TEXT.get(p.info.sign, "finite")
            reason[bad] = f"parameter {p.name} outside its range ({rule})"
            reason[bad & ~np.isfinite(vals[p.name])] = f"parameter {p.name} overflows (not finite)"
            param_bad |= bad
    # then the vehicle file's bounds: the variant's file would be refused
    invalid = param_bad.copy()  # no figures at all
    for text, where in bounds:
        where = where[~param_bad[where]]
        reason[where] = text
        invalid[where] = True
    feasible = (status == 0) & ~invalid
    for name in valid:
        valid[name] &= feasible | (_keeps_value(name, status) & ~invalid)
    arrays_out = {"variant": pa.array(np.arange(start, stop, dtype=np.int64))}
    for p in spec.parameters:
        if p.name == "vehicle":
            arrays_out["vehicle"] = pa.array(
                np.array(spec.base_names, dtype=object)[base_idx], type=pa.string()
            )
        else:  # a draw that overflowed is null (its reason says so), never inf or NaN
            x = vals[p.name]
            arrays_out[p.name] = pa.array(x, mask=~np.isfinite(x), type=pa.float64())
    arrays_out["feasible"] = pa.array(feasible)
    arrays_out["reason"] = pa.array(np.where(feasible, None, reason), type=pa.string())
    for c in res_cols:
        mask = ~valid[c.name]
        if c.dtype == "string":
            arrays_out[c.name] = pa.array(np.where(mask, None, data[c.name]), type=pa.string())
        else:
            arrays_out[c.name] = pa.array(data[c.name], mask=mask, type=pa.float64())
    return pa.Table.from_arrays(list(arrays_out.values()), schema=schema(spec))


_KEEP_WHEN_INFEASIBLE = {
    "mass",
    "rotor_load",
    "beta",
    "X_DC",
    "Z_DC",
    "X_DC_lateral",
    "Z_DC_lateral",
    "omega_theta",
    "omega_phi",
    "Z_IC",
    "Z_IC_lateral",
    "max_thrust_untrimmed",
    "max_thrust_trimmed",
    "max_thrust_trimmed_independent",
}


def _keeps_value(name: str, status: np.ndarray) -> np.ndarray:
    """Vehicle figures that stay defined when only the trim fails (valid inputs)."""
    if name in _KEEP_WHEN_INFEASIBLE:
        return np.isin(status, TRIM_FAILURES)  # the inputs are valid
    return np.zeros(status.shape, dtype=bool)
