"""hoverlta: stability and control of buoyant VTOL airships in hovering flight.

The public face, in the style of python-control::

    import hoverlta as hl

    v = hl.load_vehicle("trirotor", payload="10000 lbf")   # bundled name or a TOML path
    a = hl.analyze(v)                                      # trim, derivatives, modes, ...
    sys = a.to_control("longitudinal")                     # python-control StateSpace
    m = hl.analyze_mass(v)                                 # added masses, dynamic centers

Every name below is importable as ``hoverlta.<name>``; each is loaded on first use
(:pep:`562`), so that ``import hoverlta`` and the command line start at once and only
what a program uses is imported. Everything is SI with angles in radians.

Layers (imports point one way, enforced by import-linter):

``hoverlta.core``
    Pure numerics in SI units and radians on floats and numpy arrays with a
    leading batch dimension: atmosphere, hull and tail added mass, mass
    matrix and dynamic center, rotor aerodynamics, trim, linear model,
    modes, controls, responses.
``hoverlta.model``
    Vehicle files (TOML with units), validation, the bundled example vehicles.
``hoverlta.analysis``
    Result objects built from a vehicle by calling the core.
``hoverlta.sweeps``, ``hoverlta.paper``, ``hoverlta.drawing``
    Side by side: design sweeps (sweep files, variants, runs, results), the
    paper's reproduction and the numeric geometry of the drawings (outline,
    layout, mode shapes).
``hoverlta.plotting``, ``hoverlta.report``, ``hoverlta.cli``
    Figures (the only matplotlib importer), the HTML report, the command line.
"""

from __future__ import annotations

# No imports at run time: the entry point (hoverlta.cli.main) imports this package before it
# can catch Ctrl-C, so this module must not open a window for it. Type checkers treat a name
# TYPE_CHECKING as true (mypy, pyright) and see the real objects below.
TYPE_CHECKING = False

__version__ = "0.1.0"

#: public name -> module that defines it (the one place that maps the public face)
_PUBLIC: dict[str, str] = {
    # vehicles
    "Vehicle": "hoverlta.model.vehicle",
    "load_vehicle": "hoverlta.model.loader",
    "read_vehicle_text": "hoverlta.model.loader",
    "bundled_names": "hoverlta.model.catalogue",
    "vehicle_to_toml": "hoverlta.model.writer",
    "InputError": "hoverlta.model.errors",
    # analyses of one vehicle
    "analyze": "hoverlta.analysis.hover",
    "HoverAnalysis": "hoverlta.analysis.hover",
    "analyze_mass": "hoverlta.analysis.mass",
    "MassResult": "hoverlta.analysis.mass",
    "step_responses": "hoverlta.analysis.responses",
    "forced_responses": "hoverlta.analysis.responses",
    "figure4_steady_states": "hoverlta.analysis.steady_states",
    "design_mix": "hoverlta.analysis.mixing_design.design",
    "MixDesign": "hoverlta.analysis.mixing_design.design",
    # the paper
    "compare_with_paper": "hoverlta.paper.reproduction",
    # design sweeps
    "run_sweep": "hoverlta.sweeps.runner",
}

__all__ = [
    "HoverAnalysis",
    "InputError",
    "MassResult",
    "MixDesign",
    "Vehicle",
    "analyze",
    "analyze_mass",
    "bundled_names",
    "compare_with_paper",
    "design_mix",
    "figure4_steady_states",
    "forced_responses",
    "load_vehicle",
    "read_vehicle_text",
    "run_sweep",
    "step_responses",
    "vehicle_to_toml",
    "__version__",
]

if TYPE_CHECKING:  # static type checkers and IDEs see the real objects
    from hoverlta.analysis.hover import HoverAnalysis, analyze
    from hoverlta.analysis.mass import MassResult, analyze_mass
    from hoverlta.analysis.mixing_design.design import MixDesign, design_mix
    from hoverlta.analysis.responses import forced_responses, step_responses
    from hoverlta.analysis.steady_states import figure4_steady_states
    from hoverlta.model.catalogue import bundled_names
    from hoverlta.model.errors import InputError
    from hoverlta.model.loader import load_vehicle, read_vehicle_text
    from hoverlta.model.vehicle import Vehicle
    from hoverlta.model.writer import vehicle_to_toml
    from hoverlta.paper.reproduction import compare_with_paper
    from hoverlta.sweeps.runner import run_sweep


def __getattr__(name: str) -> object:
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'hoverlta' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_PUBLIC))
