"""Pictures of design-sweep results: modes, control power and the feasible region.

:func:`~hoverlta.plotting.sweep.figure.sweep_plot` reads a results file (Parquet or CSV written by
``hoverlta sweep``) and draws one of

``modes``
    damping ratio and period of the oscillatory modes (pitch, roll) against
    one parameter (curves; scatter and median where other parameters or random
    draws vary too) or two (maps);
``control``
    the control power of the Table 2 mixings (initial accelerations per degree
    of control) and the heave thrust margin against a parameter;
``feasible``
    the variants meeting user limits such as ``pitch_damping_ratio>=0.05``:
    over two parameters a map of which limit fails first, over one the
    fraction of variants meeting them all;
a column name
    that column against one or two parameters.

Every axis, colour bar and legend carries its unit, in the display units of
the sweep's base vehicle (``Vehicle.display_units``; ``units="si"`` or
``"us"`` overrides): angles in degrees, control power per degree of control
(as the ``hoverlta analyze`` tables), payloads and empty masses as weights in
US units (lbf) and masses in SI (kg). The kind of quantity of each column
comes from the results file (Parquet field metadata; for CSV the sidecar
``<file>.units.json``), or, for older files, from the column's name; a column
whose unit is not known is labelled ``[SI]``. Every figure has a title and a
legend or colour bar, and files are written atomically.

The parts: :mod:`~hoverlta.plotting.sweep.figure` (choosing and writing the
picture), :mod:`~hoverlta.plotting.sweep.modes`,
:mod:`~hoverlta.plotting.sweep.control`, :mod:`~hoverlta.plotting.sweep.feasible`
and :mod:`~hoverlta.plotting.sweep.column` (one picture each),
:mod:`~hoverlta.plotting.sweep.curves` and :mod:`~hoverlta.plotting.sweep.maps`
(values against one or two parameters), :mod:`~hoverlta.plotting.sweep.layout`
(figure, ticks, notes, titles); reading the results, their units and the
``--where``/``--limit`` requirements are in the sweeps layer
(:mod:`hoverlta.sweeps.results`, :mod:`hoverlta.sweeps.limits`,
:mod:`hoverlta.sweeps.display_units`). Import each name from its module.
"""
