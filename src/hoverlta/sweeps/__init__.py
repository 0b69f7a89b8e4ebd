"""Design sweeps: the paper's hover analysis of many vehicle variants at once (docs/sweeps.md).

Above :mod:`hoverlta.analysis` (a sweep's variants are stacked by
:func:`hoverlta.analysis.batch.vehicle_arrays`), below :mod:`hoverlta.plotting`
(which draws its results). The parts of ``hoverlta sweep``:

- the sweep file: :mod:`.schema` (its pydantic shape), :mod:`.values` (one
  ``[[parameters]]`` table validated), :mod:`.parse` (reading a whole file,
  every problem with its field path) and :mod:`.definition` (the validated
  :class:`~hoverlta.sweeps.definition.SweepSpec`); the parameters themselves
  and what they set in a vehicle are the model's
  (:mod:`hoverlta.model.parameters`);
- :mod:`.variants` (parameter values and vehicles of each variant),
  :mod:`.engine` (the one hover analysis, :func:`hoverlta.core.hover.evaluate`,
  over blocks of variants, written to result columns, with the ``engine_*``
  column passes for the maximum thrusts and the coupled model),
  :mod:`.columns` (the result columns and their units);
- :mod:`.estimate`, :mod:`.runner` and :mod:`.store` (the run's cost, chunked
  and resumable runs written to disk);
- for ``hoverlta sweep-plot`` and ``hoverlta check``: :mod:`.results` (reading
  a results file), :mod:`.limits` (``--where``/``--limit`` requirements),
  :mod:`.display_units` and :mod:`.requirements` (one vehicle's sweep figures
  against requirements).
"""
