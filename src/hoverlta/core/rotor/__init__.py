"""hoverlta.core.rotor: rotor thrust, torque, derivatives, trim and power in hover.

Pure numpy/scipy in SI units and radians; everything broadcasts over a leading
batch. The maths is in ``docs/rotor.md``. Entry point for the rest of hoverlta:
:func:`hoverlta.core.rotor.state.rotor_hover_state`; import each name from its module.
"""
