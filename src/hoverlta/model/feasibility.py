"""Can the rotors trim this vehicle? Checked at the boundary, before any analysis.

The rotors must carry ``M g - F_B`` (negative when the vehicle is light) with
zero moment about the CG, each within the thrust its installed power can
produce in hover (momentum theory with figure of merit and transmission
efficiency; :func:`hoverlta.core.rotor.power.max_thrust_from_power`).
"""

from __future__ import annotations

import numpy as np

from hoverlta.core.rotor.power import max_thrust_from_power
from hoverlta.core.trim import thrust_distribution
from hoverlta.model.errors import problem
from hoverlta.model.vehicle import Vehicle


def check_trimmable(vehicle: Vehicle, payload_from_cli: bool = False) -> None:
    """Raise :class:`VehicleError` if the rotors cannot trim ``vehicle`` in hover.

    Parameters
    ----------
    vehicle : Vehicle
    payload_from_cli : bool
        Name ``--payload`` rather than the file's fields in the message.
    """
    rotors = vehicle.rotors
    x = np.array([r.x for r in rotors])
    y = np.array([r.y for r in rotors])
    load = vehicle.mass * vehicle.g - vehicle.buoyancy
    trim = thrust_distribution(x, y, load, vehicle.X_B * vehicle.buoyancy)
    where = "--payload" if payload_from_cli else "buoyancy"
    if not bool(trim.feasible):
        raise problem(
            "buoyancy.X_B" if vehicle.X_B else "rotors",
            "the rotors cannot balance the pitching moment about the CG (no fore-aft rotor "
            "spacing, or the CB is off the CG)",
            vehicle.name,
        )
    t_max = max_thrust_from_power(
        np.array([r.installed_power for r in rotors]),
        rho=vehicle.rho,
        disk_area=np.array([np.pi * r.radius**2 for r in rotors]),
        figure_of_merit=np.array([r.figure_of_merit for r in rotors]),
        transmission_efficiency=np.array([r.transmission_efficiency for r in rotors]),
    )
    over = np.abs(trim.thrust) > t_max
    if np.any(over):
        i = int(np.argmax(np.abs(trim.thrust) / t_max))
        raise problem(
            where,
            f"the buoyant force cannot be trimmed with the rotors: M g - F_B = {load:.6g} N, "
            f"which needs {trim.thrust[i]:.6g} N from rotor {rotors[i].name!r} but its "
            f"installed power gives at most {t_max[i]:.6g} N in hover",
            vehicle.name,
        )
