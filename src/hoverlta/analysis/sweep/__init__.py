"""Design sweeps: the paper's hover analysis of many vehicle variants at once (docs/sweeps.md).

The package holds the parts of ``hoverlta sweep``: :mod:`.variants` (parameter
values and vehicles of each variant), :mod:`.engine` (the one hover analysis,
:func:`hoverlta.core.hover.evaluate`, over blocks of variants, written to result
columns, with the ``engine_*`` column passes for the modes, the maximum thrusts
and the coupled model), :mod:`.columns` (the result columns and their units),
:mod:`.runner` and :mod:`.store` (chunked, resumable runs written to disk), and,
for ``hoverlta sweep-plot``, :mod:`.results` (reading a results file),
:mod:`.limits` (``--where``/``--limit`` requirements) and :mod:`.display_units`.
"""
