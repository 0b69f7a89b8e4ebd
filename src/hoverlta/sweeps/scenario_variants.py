"""Vehicle variants of a sweep file flown in one batch by ``hoverlta simulate --variants``.

A sweep file (:mod:`hoverlta.sweeps.parse`, ``docs/sweeps.md``) gives the parameter
values; its variants are the sweep's own (:func:`hoverlta.sweeps.variants.parameter_values`,
grid, list and random parameters alike) and each is made with the sweep's variant rules,
:func:`hoverlta.model.parameters.apply_parameters`, but on the vehicle being simulated
(at its payload), not on the sweep's base. A variant beyond the vehicle file's bounds
(:func:`hoverlta.model.bounds.vehicle_bounds`) is refused with its values.
"""

from __future__ import annotations

from hoverlta.model.bounds import vehicle_bounds
from hoverlta.model.errors import FieldProblem
from hoverlta.model.parameters import apply_parameters
from hoverlta.model.vehicle import Vehicle
from hoverlta.sweeps.definition import SweepSpec
from hoverlta.sweeps.parse import SweepError
from hoverlta.sweeps.variants import parameter_values

__all__ = ["MAX_SIMULATED_VARIANTS", "scenario_variants"]

MAX_SIMULATED_VARIANTS = 500
"""Most variants of one simulation batch (each is built and trimmed on its own) [-]."""


def scenario_variants(spec: SweepSpec, vehicle: Vehicle,
                      calibration_vehicle: Vehicle | None = None) -> list[tuple]:  # fmt: skip
    """The variants of a sweep applied to a vehicle, with their parameter values.

    Parameters
    ----------
    spec : SweepSpec
        A validated sweep (:func:`hoverlta.sweeps.parse.load_sweep`).
    vehicle : Vehicle
        The vehicle the parameters are set on.
    calibration_vehicle : Vehicle, optional
        The vehicle at the payload of the hull-drag calibration (the file's): each
        variant's calibration vehicle is it with the variant's values but the payload.

    Returns
    -------
    list of (dict, Vehicle, Vehicle)
        Per variant, in the sweep's order: ``{parameter: value [SI]}``, its vehicle and
        its drag-calibration vehicle.

    Raises
    ------
    SweepError
        A sweep over base vehicles, too many variants, or a variant beyond the
        vehicle file's bounds.
    """
    def fail(path: str, reason: str) -> SweepError:
        return SweepError([FieldProblem(path, reason)], spec.source)

    if any(p.name == "vehicle" for p in spec.parameters):
        raise fail("parameters", "a sweep over base vehicles: simulate one vehicle at a time "
                   "(the variants are set on the vehicle being simulated)")  # fmt: skip
    if spec.size > MAX_SIMULATED_VARIANTS:
        raise fail("parameters", f"{spec.size} variants: at most {MAX_SIMULATED_VARIANTS} fly "
                   "in one batch (each is trimmed on its own)")  # fmt: skip
    values = parameter_values(spec, 0, spec.size)
    out = []
    for i in range(spec.size):
        label = {k: float(v[i]) for k, v in values.items()}
        variant = apply_parameters(vehicle, label)
        broken = vehicle_bounds(variant)
        if broken:
            named = ", ".join(f"{k}={x:.6g}" for k, x in label.items())
            raise fail("parameters", f"variant {i} ({named}): {broken[0].text(0)}")
        base = vehicle if calibration_vehicle is None else calibration_vehicle
        cal = apply_parameters(base, {k: x for k, x in label.items() if k != "payload"})
        out.append((label, variant, cal))
    return out
