"""hoverlta.core.rotor: rotor thrust, torque, derivatives, trim and power in hover.

Pure numpy/scipy in SI units and radians; everything broadcasts over a leading
batch. The maths is in ``docs/rotor.md``. Entry point for the rest of hoverlta:
:func:`rotor_hover_state`.
"""

from .annular import annular_hyperbolic_thrust_coefficient, eq11_thrust_coefficient
from .bemt import DEFAULT_NODES, annular_rotor
from .inflow import RotorCoefficients, solve_inflow
from .models import MODELS, rotor_coefficients, trimmed_coefficients
from .paper_method import paper_method_derivatives
from .power import (
    installed_power_required,
    max_thrust_from_power,
    power_coefficient,
    untrimmed_max_thrust,
)
from .state import RotorHoverState, rotor_hover_state
from .trim import TrimError, bracketed_root, collective_for_thrust_coefficient
from .trimmed_thrust import (
    POWER_MODELS,
    TrimmedMaxThrust,
    max_thrust_trimmed,
    max_thrust_trimmed_independent,
    max_thrust_trimmed_shared,
)
from .twist import TWIST_LAWS, TwistLaw, make_twist
from .uniform import (
    eq10_derivatives,
    uniform_induced_inflow,
    uniform_rotor,
    uniform_rotor_trimmed,
)

__all__ = [
    "DEFAULT_NODES",
    "MODELS",
    "POWER_MODELS",
    "TWIST_LAWS",
    "RotorCoefficients",
    "RotorHoverState",
    "TrimError",
    "TrimmedMaxThrust",
    "TwistLaw",
    "annular_hyperbolic_thrust_coefficient",
    "annular_rotor",
    "bracketed_root",
    "collective_for_thrust_coefficient",
    "eq10_derivatives",
    "eq11_thrust_coefficient",
    "installed_power_required",
    "make_twist",
    "max_thrust_from_power",
    "max_thrust_trimmed",
    "max_thrust_trimmed_independent",
    "max_thrust_trimmed_shared",
    "paper_method_derivatives",
    "power_coefficient",
    "rotor_coefficients",
    "rotor_hover_state",
    "solve_inflow",
    "trimmed_coefficients",
    "uniform_induced_inflow",
    "uniform_rotor",
    "uniform_rotor_trimmed",
    "untrimmed_max_thrust",
]
