"""Many vehicles as arrays: the interface between a batch of vehicles and the physics.

:class:`VehicleArrays` holds N vehicles (a sweep's variants, or one vehicle as
a batch of one) in SI units with a leading batch dimension: per-vehicle
quantities ``(N,)``, 3-vectors ``(N, 3)``, per-rotor quantities ``(N, n)``
(vehicles with fewer rotors are padded with inactive rotors). Fields may be
broadcast views of one vehicle (stride 0 along the batch). It is built from
vehicle files by :func:`hoverlta.analysis.batch.vehicle_arrays` and from a
sweep's parameters by :func:`hoverlta.sweeps.variants.chunk_arrays`,
and read by :mod:`hoverlta.core.hover` through :class:`VariantBlock` (a block of
variants: per-variant fields ``(B,)``, 3-vectors ``(3, B)``, per-rotor fields
rotor-major ``(n, B)``, fields that do not vary as ``(1,)``, ``(3, 1)``, ``(n, 1)``
without a copy).
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
from numpy.typing import NDArray

__all__ = ["ROTOR_FIELDS", "VariantBlock", "VehicleArrays"]

FloatArray = NDArray[np.float64]
_FLOAT = np.dtype(np.float64)

ROTOR_FIELDS = (
    "x", "y", "z", "spin", "radius", "rotor_speed", "solidity", "lift_slope", "twist",
    "figure_of_merit", "transmission_efficiency", "installed_power",
    "profile_drag_coefficient",
)  # fmt: skip


@dataclass(frozen=True)
class VehicleArrays:
    """N vehicles as arrays (SI units, radians).

    Per-vehicle fields ``(N,)``: ``mass`` (with payload), ``empty_mass`` [kg],
    ``buoyancy`` [N], ``X_B`` (CB aft of the CG) [m], rigid-body inertias about
    the CG ``I_xx``, ``I_yy``, ``I_zz``, ``I_xz`` [kg m^2], air density ``rho``
    [kg/m^3]. 3-vectors ``(N, 3)``: the CB ``r_B`` and the tail's added-mass
    centre ``r_T`` from the CG in body axes [m] (in the plane of symmetry), the
    hull's and the tail's added masses along x, y, z [kg] and added inertias in
    roll, pitch, yaw [kg m^2]. Per-rotor fields ``(N, n)`` (:data:`ROTOR_FIELDS`):
    hub ``x``, ``y``, ``z`` [m], ``spin`` (+1 counter-clockwise from above),
    ``radius`` [m], ``rotor_speed`` [rad/s], ``solidity`` [-], ``lift_slope``
    [1/rad], ``twist`` [rad], ``figure_of_merit``, ``transmission_efficiency``
    [-], ``installed_power`` [W], ``profile_drag_coefficient`` [-]; ``active``
    marks the real rotors (padding is inactive).

    One twist law (``"hyperbolic"``, ``"linear"`` or ``"tabulated"``), rotor
    model (``"annular"``, ``"uniform"``) and DC convention (``"consistent"``,
    ``"paper"``) per batch; a tabulated twist has its stations ``twist_table_x``
    ``(m,)`` [-] shared and the twist ``twist_table`` ``(N, n, m)`` [rad].
    ``g`` is gravity [m/s^2]. ``r_A`` ``(N, 3)`` [m] is the centre of the hull's
    added mass where it is not the CB (a hull that is not fore-aft symmetric:
    its lateral added-mass centre on the hull axis, :mod:`hoverlta.core.hull_panel`);
    ``None`` puts it at ``r_B``. Use :attr:`hull_added_mass_centre`.
    """

    mass: NDArray
    empty_mass: NDArray
    buoyancy: NDArray
    X_B: NDArray
    I_xx: NDArray
    I_yy: NDArray
    I_zz: NDArray
    I_xz: NDArray
    rho: NDArray
    r_B: NDArray
    r_T: NDArray
    hull_added_mass: NDArray
    hull_added_inertia: NDArray
    tail_added_mass: NDArray
    tail_added_inertia: NDArray
    x: NDArray
    y: NDArray
    z: NDArray
    spin: NDArray
    radius: NDArray
    rotor_speed: NDArray
    solidity: NDArray
    lift_slope: NDArray
    twist: NDArray
    figure_of_merit: NDArray
    transmission_efficiency: NDArray
    installed_power: NDArray
    profile_drag_coefficient: NDArray
    active: NDArray
    twist_law: str = "hyperbolic"
    twist_table_x: NDArray | None = None
    twist_table: NDArray | None = None
    rotor_model: str = "annular"
    dc_convention: str = "consistent"
    g: float = 9.80665
    r_A: NDArray | None = None

    @property
    def hull_added_mass_centre(self) -> NDArray:
        """Where the hull's added mass acts, from the CG [m], ``(N, 3)``: ``r_A``, or the CB
        ``r_B`` when it is not given (a fore-aft symmetric hull)."""
        return self.r_B if self.r_A is None else self.r_A

    @property
    def size(self) -> int:
        """Number of vehicles (variants) in the batch [-]."""
        return int(self.mass.shape[0])

    def take(self, index) -> VehicleArrays:
        """A sub-batch (index array or slice along the batch)."""
        out = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, np.ndarray) and f.name != "twist_table_x":
                value = value[index]
            out[f.name] = value
        return replace(self, **out)


# the fields of each kind that VariantBlock reads together (the ones the input checks of
# hoverlta.core.hover.validity look at first, so that they are a slice of the stack)
_PER_VARIANT_FIELDS = ("mass", "empty_mass", "I_xx", "I_yy", "I_zz", "buoyancy", "rho", "I_xz",
                       "X_B")  # fmt: skip
_VECTOR_FIELDS = ("hull_added_mass", "hull_added_inertia", "tail_added_mass",
                  "tail_added_inertia", "r_B", "r_T", "hull_added_mass_centre")  # fmt: skip
_ROTOR_KIND = tuple(k for k in ROTOR_FIELDS if k != "spin") + ("spin",)
_INDEX = {kind: {name: i for i, name in enumerate(names)} for kind, names in
          (("s", _PER_VARIANT_FIELDS), ("v3", _VECTOR_FIELDS), ("r", _ROTOR_KIND))}  # fmt: skip
_KEYS = {kind: tuple((kind, name) for name in names) for kind, names in _INDEX.items()}


class VariantBlock:
    """Block access to a :class:`VehicleArrays`: per-variant ``(B,)``, per-rotor ``(n, B)``.

    A field that does not vary over the batch (a broadcast view) is returned as
    ``(1,)`` or ``(n, 1)`` without a copy, so that constant inputs cost nothing.
    The fields of a kind (per-variant, 3-vector, per-rotor) are read together on the
    first access to one of them: the constant ones into one array (one row per field,
    :meth:`group`), each varying one into its own block copy. One vehicle is all
    constant, so its fields cost a few numpy calls, not a few per field.

    Parameters
    ----------
    a : VehicleArrays
        The N variants (SI units, as in :class:`VehicleArrays`).
    B : slice
        The variants of the block.
    """

    _KINDS = {"s": _PER_VARIANT_FIELDS, "v3": _VECTOR_FIELDS, "r": _ROTOR_KIND}

    def __init__(self, a: VehicleArrays, B: slice):
        self.a, self.B, self.N = a, B, a.size
        self.n = a.active.shape[-1]
        self._cache: dict = {}
        self._groups: dict[str, tuple[dict[str, int], np.ndarray]] = {}

    def _constant(self, v: np.ndarray) -> bool:
        return v.shape[0] == 1 or v.strides[0] == 0

    def _shape(self, kind: str) -> tuple[int, ...]:
        return {"s": (self.N,), "v3": (self.N, 3), "r": (self.N, self.n)}[kind]

    def _block(self, kind: str, v: np.ndarray) -> np.ndarray:
        """The block's rows of a field of ``kind``, batch last (``(B,)``, ``(3, B)``,
        ``(n, B)``; one column if it is constant), a C-contiguous copy."""
        shape = self._shape(kind)
        if v.shape != shape:
            v = np.broadcast_to(v, shape)
        rows = v[:1] if self._constant(v) else v[self.B]
        return rows.copy() if kind == "s" else rows.T.copy()

    def _read_kind(self, kind: str) -> None:
        """Read every float field of ``kind``: the constant ones into one array
        ``(k,) + (1,)`` / ``(k, 3, 1)`` / ``(k, n, 1)``, the others one copy each."""
        shape = self._shape(kind)
        names = self._KINDS[kind]
        values = [getattr(self.a, name) for name in names]
        one = (1,) + shape[1:]
        if all(type(v) is np.ndarray and v.shape == one and v.dtype is _FLOAT for v in values):
            # one vehicle (every field one row): the rows as they are, in one array
            stack = np.concatenate(values).reshape((len(names),) + shape[1:] + (1,))
            stack.flags.writeable = False
            self._groups[kind] = (_INDEX[kind], stack)
            self._cache.update(zip(_KEYS[kind], stack, strict=True))  # the rows, views
            return
        index = {}
        rows = []
        for name, v in zip(names, values, strict=True):
            if not isinstance(v, np.ndarray) or v.shape != shape or v.dtype is not _FLOAT:
                v = np.broadcast_to(np.asarray(v, dtype=float), shape)
            if v.shape[0] == 1 or v.strides[0] == 0:  # constant over the batch
                index[name] = len(rows)
                rows.append(v[0])
            else:
                v = self._block(kind, v)
                v.flags.writeable = False
                self._cache[(kind, name)] = v
        stack = np.array(rows, dtype=float).reshape((len(rows),) + shape[1:] + (1,))
        stack.flags.writeable = False
        self._groups[kind] = (index, stack)
        for name, i in index.items():
            self._cache[(kind, name)] = stack[i]

    def group(self, kind: str, names: tuple[str, ...]) -> list[tuple[tuple[str, ...], np.ndarray]]:
        """The fields ``names`` of ``kind`` (``"s"``, ``"v3"``, ``"r"``) in groups of
        one shape, for checks that treat them alike: the constant ones stacked
        ``(k, 1)`` / ``(k, 3, 1)`` / ``(k, n, 1)``, each varying one ``(1, B)`` /
        ``(1, 3, B)`` / ``(1, n, B)`` (units of the fields; read-only views, except the
        stack of constant fields not adjacent in the block's order, a copy)."""
        if kind not in self._groups:
            self._read_kind(kind)
        index, stack = self._groups[kind]
        if index is _INDEX[kind] and names == self._KINDS[kind][: len(names)]:
            return [(names, stack[: len(names)])]  # every field constant, the first ones: a view
        const = tuple(k for k in names if k in index)
        out = []
        if const:
            rows = [index[k] for k in const]
            if rows == list(range(rows[0], rows[0] + len(rows))):  # adjacent rows: a view
                out.append((const, stack[rows[0] : rows[0] + len(rows)]))
            else:
                out.append((const, stack[rows]))
        return out + [((k,), self._cache[(kind, k)][None]) for k in names if k not in index]

    def _field(self, kind: str, name: str, dtype=float) -> np.ndarray:
        key = (kind, name) if dtype is float else (kind, name, np.dtype(dtype).str)
        v = self._cache.get(key)
        if v is None:
            if dtype is float and name in self._KINDS[kind] and kind not in self._groups:
                self._read_kind(kind)
                return self._cache[key]
            v = self._block(kind, np.asarray(getattr(self.a, name), dtype=dtype))
            v.flags.writeable = False
            self._cache[key] = v
        return v

    def s(self, name: str) -> FloatArray:
        """A per-variant field as ``(B,)`` or ``(1,)`` (units of the field), read-only."""
        return self._field("s", name)

    def v3(self, name: str) -> FloatArray:
        """A 3-vector field as ``(3, B)`` or ``(3, 1)`` (units of the field), read-only."""
        return self._field("v3", name)

    def twist_table(self) -> FloatArray | None:
        """The tabulated twist of the block's rotors, ``(n, B, m)`` [rad] (None: no table)."""
        a = self.a
        if a.twist_table is None:
            return None
        tab = np.broadcast_to(a.twist_table, (self.N, self.n, a.twist_table.shape[-1]))
        return np.swapaxes(tab[self.B], 0, 1)

    def r(self, name: str, dtype=float) -> np.ndarray:
        """A per-rotor field, rotor-major, as ``(n, B)`` or ``(n, 1)`` (units of the field),
        read-only."""
        return self._field("r", name, dtype)
