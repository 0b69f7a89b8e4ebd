"""Many vehicles as arrays: the interface between a batch of vehicles and the physics.

:class:`VehicleArrays` holds N vehicles (a sweep's variants, or one vehicle as
a batch of one) in SI units with a leading batch dimension: per-vehicle
quantities ``(N,)``, 3-vectors ``(N, 3)``, per-rotor quantities ``(N, n)``
(vehicles with fewer rotors are padded with inactive rotors). Fields may be
broadcast views of one vehicle (stride 0 along the batch). It is built from
vehicle files by :func:`hoverlta.analysis.batch.vehicle_arrays` and from a
sweep's parameters by :func:`hoverlta.analysis.sweep.variants.chunk_arrays`,
and read by :mod:`hoverlta.core.hover`.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
from numpy.typing import NDArray

__all__ = ["ROTOR_FIELDS", "VehicleArrays"]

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
    ``g`` is gravity [m/s^2].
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
