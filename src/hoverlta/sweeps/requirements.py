"""Design requirements on one vehicle: ``COLUMN OP VALUE`` checked, pass or fail.

One reason: test a vehicle against the requirements a design review sets
(``"pitch_damping_ratio>=0.05"``, ``"thrust_margin>=2000 lbf"``,
``"mixing.yaw.r_dot>=0.02 deg/s^2/deg"``) in the same language and on the same
figures as a sweep's ``--limit`` (docs/sweeps.md section 4): the sweep's columns
of the vehicle (with its own mixings and the coupled model) written from the one
hover analysis -- an analysis already made (``report``) is not evaluated again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hoverlta.analysis.batch import vehicle_arrays
from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.core.hover import evaluate
from hoverlta.core.vehicle_arrays import VariantBlock
from hoverlta.model.vehicle import Vehicle
from hoverlta.sweeps.columns import Column, result_columns, user_mixing_columns
from hoverlta.sweeps.display_units import display_unit_of, format_value
from hoverlta.sweeps.engine import batch_columns
from hoverlta.sweeps.engine_coupled import COUPLED_COLUMNS
from hoverlta.sweeps.limits import Limit, parse_limit

__all__ = ["RequirementCheck", "Requirements", "check_requirements", "vehicle_figures"]


@dataclass(frozen=True)
class RequirementCheck:
    """One requirement and the vehicle's value.

    Attributes
    ----------
    limit : Limit
        The requirement (its value in the column's SI unit).
    value : float or None
        The vehicle's value [SI unit of the column]; None where it is not
        defined (e.g. no oscillation, a mixing the layout cannot form).
    passed : bool
        A missing value never passes.
    """

    limit: Limit
    value: float | None
    passed: bool

    def shown_value(self, system: str) -> str:
        """The vehicle's value in display units (``"-"`` when missing)."""
        if self.value is None:
            return "-"
        f, unit = display_unit_of(self.limit.kind, system)
        return format_value(self.value * f, unit)


@dataclass(frozen=True)
class Requirements:
    """A vehicle checked against its requirements.

    Attributes
    ----------
    vehicle : str
    checks : tuple of RequirementCheck
    reason : str or None
        Why the vehicle cannot be trimmed (then its dynamic figures are missing).
    """

    vehicle: str
    checks: tuple[RequirementCheck, ...]
    reason: str | None = None

    @property
    def passed(self) -> bool:
        """Every requirement met."""
        return all(c.passed for c in self.checks)

    def to_dict(self, system: str = "si") -> dict:
        """JSON-ready (values SI; ``shown`` in ``system``)."""
        return {
            "vehicle": self.vehicle,
            "passed": self.passed,
            "reason": self.reason,
            "checks": [
                {"requirement": c.limit.text, "column": c.limit.column, "op": c.limit.op,
                 "required": c.limit.value, "value": c.value, "passed": c.passed,
                 "shown": {"requirement": c.limit.shown(system),
                           "value": c.shown_value(system)}}
                for c in self.checks
            ],
        }  # fmt: skip


def _columns(v: Vehicle) -> list[Column]:
    return (result_columns(len(v.rotors)) + user_mixing_columns([m.name for m in v.mixings])
            + COUPLED_COLUMNS)  # fmt: skip


def vehicle_figures(v: Vehicle | HoverAnalysis) -> tuple[dict[str, float | None], str | None]:
    """Every sweep figure of one vehicle (SI) and the reason it is infeasible, if it is.

    Parameters
    ----------
    v : Vehicle or HoverAnalysis
        A vehicle (evaluated here once) or its analysis (its batch, modes, coupled
        model and maximum thrusts are used as they are).

    Returns
    -------
    tuple of (dict of str to float or None, str or None)
        Column -> value (None where undefined); the infeasibility reason or None.
    """
    if isinstance(v, HoverAnalysis):
        a, vehicle = v, v.vehicle
        res = batch_columns(
            a.batch, vehicle.mixing_weights(), coupled=True, modes=a.paper_modes,
            coupled_matrix=None if a.in_plane else a.coupled_model.A,
            trimmed=a.trimmed_max_thrusts,
        )  # fmt: skip
    else:
        vehicle = v
        with np.errstate(all="ignore"):
            h = evaluate(VariantBlock(vehicle_arrays([v]), slice(0, 1)))
        res = batch_columns(h, v.mixing_weights(), coupled=True)
    out: dict[str, float | None] = {}
    for c in _columns(vehicle):
        if c.dtype != "float64":
            continue
        x = float(res.columns[c.name][0])
        out[c.name] = x if bool(res.valid[c.name][0]) and math.isfinite(x) else None
    return out, None if res.feasible[0] else str(res.reason[0])


def check_requirements(
    v: Vehicle | HoverAnalysis, texts: list[str], where: str = "--limit"
) -> Requirements:
    """Check ``v`` against requirements ``COLUMN OP VALUE``.

    Parameters
    ----------
    v : Vehicle or HoverAnalysis
        The vehicle, or its analysis (not evaluated again).
    texts : list of str
        Requirements as written (a unit may follow the value; a bare number is SI).
    where : str, optional
        The option they came from, for messages.

    Returns
    -------
    Requirements

    Raises
    ------
    InputError
        Bad syntax, an unknown column (with close names), a value in the wrong unit.
    """
    vehicle = v.vehicle if isinstance(v, HoverAnalysis) else v
    cols = [c for c in _columns(vehicle) if c.dtype == "float64"]
    units = {c.name: c.unit for c in cols}
    kinds = {c.name: c.kind for c in cols}
    limits = [parse_limit(t, units, where=where, kinds=kinds) for t in texts]
    values, reason = vehicle_figures(v)
    checks = []
    for lim in limits:
        x = values.get(lim.column)
        ok = x is not None and bool(lim.holds(np.array([x]))[0])
        checks.append(RequirementCheck(lim, x, ok))
    return Requirements(vehicle.name, tuple(checks), reason)
