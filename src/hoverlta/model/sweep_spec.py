"""The sweep definition file (TOML): a base vehicle and the parameters to vary.

A sweep file names a base vehicle (bundled or a path, relative to the sweep
file) and the parameters to vary, each as a grid, a list or a random
distribution (uncertainty studies, reproducible with a seed)::

    [sweep]
    name = "payload-and-rotor-height"
    base = "quadrotor"
    seed = 1
    samples = 100            # random draws per grid point (random parameters only)

    [[parameters]]
    name = "payload"
    start = "0 lbf"
    stop = "20000 lbf"
    num = 101

    [[parameters]]
    name = "rotor.z"         # every rotor's hub height below the CG
    values = ["6 ft", "8.5 ft", "11 ft"]

    [[parameters]]
    name = "rotor.twist"
    distribution = "normal"
    mean = "6.5 deg"
    std = "0.5 deg"

Grid and list parameters combine as a full factorial (the first one varies
slowest); every grid point is repeated ``samples`` times with independent
random draws. Invalid files are refused like vehicle files: every problem with
its field path (``parameters[1].stop``), exit code 2. The format is documented
in ``docs/sweeps.md``; :data:`PARAMETERS` lists the parameters.

One reason: the public face of sweep definitions — every name is defined in
a module of its own reason and re-exported here:

- :mod:`hoverlta.model.sweep_parameters`: the parameter registry
  (:data:`PARAMETERS`, :data:`ROTOR_FIELDS`, :class:`ParameterInfo`);
- :mod:`hoverlta.model.sweep_schema`: the pydantic schema of the file;
- :mod:`hoverlta.model.sweep_values`: one ``[[parameters]]`` table validated
  (grids, lists, distributions in SI units);
- :mod:`hoverlta.model.sweep_definition`: :class:`Parameter` and
  :class:`SweepSpec` (sizes, chunks);
- :mod:`hoverlta.model.sweep_parse`: reading and validating a file with
  field-path errors (:func:`load_sweep`, :func:`read_sweep_text`,
  :func:`parse_sweep`, :class:`SweepError`);
- :mod:`hoverlta.model.sweep_apply`: :func:`apply_parameters`, one variant's vehicle.
"""

from hoverlta.model.sweep_apply import apply_parameters
from hoverlta.model.sweep_definition import Parameter, SweepSpec
from hoverlta.model.sweep_parameters import PARAMETERS, ROTOR_FIELDS, ParameterInfo, parameter_info
from hoverlta.model.sweep_parse import SweepError, load_sweep, parse_sweep, read_sweep_text
from hoverlta.model.sweep_schema import (
    DEFAULT_CHUNK,
    MAX_CHUNK,
    MAX_VARIANTS,
    ParameterSection,
    SweepFile,
    SweepSection,
    check_chunk_size,
)

__all__ = [
    "DEFAULT_CHUNK",
    "MAX_CHUNK",
    "MAX_VARIANTS",
    "PARAMETERS",
    "ROTOR_FIELDS",
    "Parameter",
    "ParameterInfo",
    "ParameterSection",
    "SweepError",
    "SweepFile",
    "SweepSection",
    "SweepSpec",
    "apply_parameters",
    "check_chunk_size",
    "load_sweep",
    "parameter_info",
    "parse_sweep",
    "read_sweep_text",
]
