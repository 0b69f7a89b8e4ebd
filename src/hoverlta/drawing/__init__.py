"""hoverlta.drawing: the numeric geometry of the drawings (no matplotlib).

The vehicle's outline, fins, rotor disks and centers in body axes
(:mod:`~hoverlta.drawing.layout`, :mod:`~hoverlta.drawing.hull_outline`), the
mode shapes as motions (:mod:`~hoverlta.drawing.mode_shapes`) and the points of
a mode-shape panel per view (:mod:`~hoverlta.drawing.mode_shape_geometry`).
Above :mod:`hoverlta.analysis`, below :mod:`hoverlta.plotting`, which draws them.
"""
