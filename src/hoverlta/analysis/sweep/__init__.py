"""Design sweeps: the paper's hover analysis of many vehicle variants at once (docs/sweeps.md).

The package holds the parts of ``hoverlta sweep``: :mod:`.variants` (parameter
values and vehicles of each variant), the array engine :mod:`.engine` with its
passes in the ``engine_*`` modules (mass properties and dynamic centers, trim,
rotors, models, modes, maximum thrusts, the coupled model, status codes),
:mod:`.rotor_table` (precomputed rotor hover tables), :mod:`.control_power`
(mixing accelerations), :mod:`.columns` (the result columns and their units),
:mod:`.runner` and :mod:`.store` (chunked, resumable runs written to disk), and,
for ``hoverlta sweep-plot``, :mod:`.results` (reading a results file),
:mod:`.limits` (``--where``/``--limit`` requirements) and :mod:`.display_units`.
"""
