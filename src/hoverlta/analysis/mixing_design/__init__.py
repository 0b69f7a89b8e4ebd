"""Control mixing design (the paper's conclusion 5).

The parts: :mod:`~hoverlta.analysis.mixing_design.accelerations` (what a control vector
does) and :mod:`~hoverlta.analysis.mixing_design.design` (solving for a mix);
the paper's statements are :mod:`hoverlta.paper.mixing_statements`.
The formulation is in ``docs/mixing-design.md``.
"""
