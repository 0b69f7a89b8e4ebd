"""Control mixing design (the paper's conclusion 5): the public names in one place.

``from hoverlta.analysis.mixing_design import X`` for every X of the parts:
:mod:`~hoverlta.analysis.mixing_design.accelerations` (what a control vector
does), :mod:`~hoverlta.analysis.mixing_design.design` (solving for a mix) and
:mod:`~hoverlta.analysis.mixing_design.statements` (the paper's statements).
The formulation is in ``docs/mixing-design.md``.
"""

from hoverlta.analysis.mixing_design.accelerations import (
    ACCELERATIONS,
    DIRECTIONS,
    mix_accelerations,
    named_control_vector,
    rotation_point,
)
from hoverlta.analysis.mixing_design.design import MixDesign, design_mix
from hoverlta.analysis.mixing_design.statements import MixingStatement, paper_mixing_statements

__all__ = [
    "ACCELERATIONS",
    "DIRECTIONS",
    "MixDesign",
    "MixingStatement",
    "design_mix",
    "mix_accelerations",
    "named_control_vector",
    "paper_mixing_statements",
    "rotation_point",
]
