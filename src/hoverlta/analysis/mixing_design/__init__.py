"""Control mixing design (the paper's conclusion 5): the public names in one place.

``from hoverlta.analysis.mixing_design import X`` for every X of the parts:
:mod:`~hoverlta.analysis.mixing_design.accelerations` (what a control vector
does) and :mod:`~hoverlta.analysis.mixing_design.design` (solving for a mix);
the paper's statements are :mod:`hoverlta.paper.mixing_statements`.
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

__all__ = [
    "ACCELERATIONS",
    "DIRECTIONS",
    "MixDesign",
    "design_mix",
    "mix_accelerations",
    "named_control_vector",
    "rotation_point",
]
