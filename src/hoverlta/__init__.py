"""hoverlta: stability and control of buoyant VTOL airships in hovering flight.

Layers (imports point one way, enforced by import-linter):

``hoverlta.core``
    Pure numerics in SI units and radians on floats and numpy arrays with a
    leading batch dimension: atmosphere, hull and tail added mass, mass
    matrix and dynamic center, rotor aerodynamics, trim, linear model,
    modes, controls, responses.
``hoverlta.model``
    Vehicle files (TOML with units, parsed with pint), validation, the
    bundled example vehicles.
``hoverlta.analysis``
    Result objects built from a vehicle by calling the core.
``hoverlta.plotting``, ``hoverlta.report``, ``hoverlta.cli``
    Figures (the only matplotlib importer), the HTML report, the command line.
"""

__version__ = "0.1.0"
