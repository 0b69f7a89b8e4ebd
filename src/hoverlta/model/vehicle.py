"""The vehicle: a complete, validated description in SI units and radians.

A :class:`Vehicle` is what a vehicle file becomes after the boundary: plain
floats in SI units, body-axis positions from the CG (x forward, y right, z
down; see docs/conventions.md). The paper's magnitudes ``Z_B`` (CB above CG) and
``X_B`` (CB aft of CG) are kept as given, with the body-axis position of the CB
available as :attr:`Vehicle.r_B`.

The same classes describe a batch of variants of one layout (a sweep chunk,
:func:`hoverlta.model.parameters.apply_parameters` with arrays): there, any
numeric field may be a numpy array of shape ``(n,)`` over the variants, the
others are floats shared by all (the derived quantities broadcast:
:attr:`Vehicle.mass`, :attr:`Vehicle.r_B` of shape ``(n, 3)``, ...). Names,
counts, laws, shapes and mixings are the layout's and never vary in a batch.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

ROTOR_MODELS = ("annular", "uniform")


def _vector(x, y, z) -> np.ndarray:
    """A 3-vector ``(3,)`` of floats, or ``(n, 3)`` when a component is an array over a batch.

    The components (numbers or arrays) are broadcast against each other; each is
    written into its column of the result.
    """
    shape = np.shape(x)
    if not shape == np.shape(y) == np.shape(z):
        shape = np.broadcast_shapes(shape, np.shape(y), np.shape(z))
    out = np.empty(shape + (3,))
    out[..., 0], out[..., 1], out[..., 2] = x, y, z
    return out


TWIST_LAWS = ("hyperbolic", "linear", "tabulated")


@dataclass(frozen=True)
class Hull:
    """Hull envelope.

    Attributes
    ----------
    length : float
        Hull length ``L`` [m].
    max_diameter : float
        Maximum diameter ``D_m`` [m].
    volume : float
        Hull volume ``V`` [m^3] (displaced air ``rho V`` sets the added mass).
    shape : str
        ``"spheroid"`` (added mass from Lamb's coefficients) or ``"custom"``
        (added masses from the ``profile`` by the panel method,
        :mod:`hoverlta.core.hull_panel`; without a profile they must be given).
    profile : tuple of (float, float) or None
        Custom hull outline, ``(x / L from the nose, r / (D_m / 2))`` pairs
        [-], piecewise linear, its volume centroid at the CB: the hull's added
        masses, their lateral centre, the fins' root radius and the drawings.
        ``None``: a spheroid of ``L`` and ``D_m``.
    """

    length: float
    max_diameter: float
    volume: float
    shape: str = "spheroid"
    profile: tuple[tuple[float, float], ...] | None = None

    @property
    def fineness_ratio(self) -> float:
        """``L / D_m`` [-]."""
        return self.length / self.max_diameter


@dataclass(frozen=True)
class Fins:
    """Tail-fin geometry for the strip-theory estimate.

    Attributes
    ----------
    root_chord, tip_chord, span : float
        Trapezoidal fin planform: chords at the hull and tip, exposed span [m].
    vertical, horizontal : int
        Number of vertical fins (added mass in y) and horizontal fins (in z).
    factor_3d : float
        Empirical three-dimensional factor [-] (paper: 0.8).
    """

    root_chord: float
    tip_chord: float
    span: float
    vertical: int = 2
    horizontal: int = 2
    factor_3d: float = 0.8


@dataclass(frozen=True)
class Tail:
    """Tail surfaces: added mass in y and z at ``arm`` aft of the CB.

    Attributes
    ----------
    arm : float
        ``l_T``: distance of the tail's added-mass centre aft of the CB, at
        hull-axis height [m].
    added_mass : float or None
        ``M_AT`` in y and z [kg]; ``None`` to estimate it from ``fins``.
    added_inertia : tuple of float or None
        Added inertia of the tail about its centre in roll, pitch, yaw
        [kg m^2]; ``None`` (whole or per axis) to estimate from ``fins`` (roll)
        or take zero.
    fins : Fins or None
        Geometry for the estimate.
    """

    arm: float
    added_mass: float | None = None
    added_inertia: tuple[float | None, float | None, float | None] | None = None
    fins: Fins | None = None


@dataclass(frozen=True)
class AddedMassOverrides:
    """Given values that replace computed added masses [kg] and inertia [kg m^2].

    ``None`` means: compute it.
    """

    M_Ax: float | None = None
    M_Ay: float | None = None
    M_Az: float | None = None
    I_A: float | None = None


@dataclass(frozen=True)
class Rotor:
    """One lifting rotor.

    Attributes
    ----------
    name : str
        Label used in tables and mixings.
    x, y, z : float
        Hub position in body axes from the CG [m] (z > 0 below the CG).
    spin : int
        +1 counter-clockwise seen from above, -1 clockwise.
    diameter : float
        Rotor diameter [m].
    blades : int
        Number of blades [-].
    solidity : float
        Blade area over disk area ``sigma`` [-].
    lift_slope : float
        Blade section lift-curve slope ``a`` [1/rad].
    rotor_speed : float
        ``Omega`` [rad/s].
    twist_law : str
        ``"hyperbolic"`` (theta = theta0 + twist / x), ``"linear"``
        (theta = theta0 + twist * x) or ``"tabulated"``.
    twist : float
        Twist value [rad] (hyperbolic: wash-out is positive).
    twist_table : tuple of (float, float) or None
        ``(x, delta_theta [rad])`` pairs for ``"tabulated"``.
    figure_of_merit : float
        Hover figure of merit ``FM`` [-].
    transmission_efficiency : float
        ``eta`` [-].
    installed_power : float
        Installed power for this rotor [W].
    profile_drag_coefficient : float
        Mean blade profile drag coefficient ``Cd0`` [-] (torque derivatives).
    """

    name: str
    x: float
    y: float
    z: float
    spin: int
    diameter: float
    blades: int
    solidity: float
    lift_slope: float
    rotor_speed: float
    twist_law: str
    twist: float
    figure_of_merit: float
    transmission_efficiency: float
    installed_power: float
    profile_drag_coefficient: float = 0.01
    twist_table: tuple[tuple[float, float], ...] | None = None

    @property
    def radius(self) -> float:
        """``R`` [m]."""
        return self.diameter / 2.0

    @property
    def position(self) -> np.ndarray:
        """Hub position ``(x, y, z)`` [m]."""
        return np.array([self.x, self.y, self.z])


@dataclass(frozen=True)
class Mixing:
    """A user-defined control mixing: per-rotor control weights [rad per unit].

    Attributes
    ----------
    name : str
        Mixing name.
    description : str
        What it is for.
    collective, longitudinal_cyclic, lateral_cyclic : dict of str to float
        Rotor name -> control deflection per unit of the mixing [rad].
    """

    name: str
    description: str = ""
    # dicts are compared but not hashed, so a Vehicle with mixings stays hashable
    # (equal mixings still hash equal: the hash uses the name and description)
    collective: dict[str, float] = field(default_factory=dict, hash=False)
    longitudinal_cyclic: dict[str, float] = field(default_factory=dict, hash=False)
    lateral_cyclic: dict[str, float] = field(default_factory=dict, hash=False)


@dataclass(frozen=True)
class Vehicle:
    """A buoyant VTOL vehicle in SI units (see the module docstring).

    Attributes
    ----------
    name, description : str
        Identification.
    hull : Hull
    empty_mass : float
        Mass without payload [kg].
    payload_mass : float
        Payload at the CG of the unloaded vehicle [kg].
    buoyancy : float
        Buoyant force ``F_B`` [N].
    Z_B, X_B : float
        CB above the CG and aft of the CG [m].
    I_xx, I_yy, I_zz, I_xz : float
        Rigid-body inertias about the CG [kg m^2].
    rho : float
        Air density [kg/m^3].
    tail : Tail
    added_mass : AddedMassOverrides
    rotors : tuple of Rotor
    mixings : tuple of Mixing
    rotor_model : str
        ``"annular"`` (default, valid at every thrust) or ``"uniform"`` (Eq. 10).
    dc_convention : str
        ``"consistent"`` or ``"paper"`` (see :mod:`hoverlta.core.mass_properties`).
    display_units : str
        ``"si"`` or ``"us"``: the units tables use by default.
    notes : tuple of str
        The file's notes on its own data (e.g. inferred values), shown on
        drawings and reports.
    g : float
        Gravity [m/s^2].
    """

    name: str
    hull: Hull
    empty_mass: float
    payload_mass: float
    buoyancy: float
    Z_B: float
    X_B: float
    I_xx: float
    I_yy: float
    I_zz: float
    I_xz: float
    rho: float
    tail: Tail
    rotors: tuple[Rotor, ...]
    added_mass: AddedMassOverrides = AddedMassOverrides()
    mixings: tuple[Mixing, ...] = ()
    rotor_model: str = "annular"
    dc_convention: str = "consistent"
    display_units: str = "si"
    description: str = ""
    notes: tuple[str, ...] = ()
    g: float = 9.80665

    @property
    def mass(self) -> float:
        """Total mass ``M`` with payload [kg]."""
        return self.empty_mass + self.payload_mass

    @property
    def r_B(self) -> np.ndarray:
        """Centre of buoyancy in body axes from the CG [m], ``(3,)`` (a batch: ``(n, 3)``)."""
        return _vector(-np.asarray(self.X_B, dtype=float), 0.0, -np.asarray(self.Z_B, dtype=float))

    @property
    def r_T(self) -> np.ndarray:
        """Centre of the tail's added mass in body axes from the CG [m], ``(3,)`` (a batch:
        ``(n, 3)``)."""
        x = -np.asarray(self.X_B, dtype=float) - self.tail.arm
        return _vector(x, 0.0, -np.asarray(self.Z_B, dtype=float))

    @property
    def rotor_names(self) -> tuple[str, ...]:
        """Names of the rotors, in file order."""
        return tuple(r.name for r in self.rotors)

    def mixing_weights(self) -> dict[str, np.ndarray]:
        """The file's mixings as per-rotor weights ``(n, 3)`` [rad per unit].

        Columns in the order collective, longitudinal cyclic, lateral cyclic
        (:data:`hoverlta.core.linear_model.CONTROLS`); rows in rotor order.
        """
        names = self.rotor_names
        out = {}
        for m in self.mixings:
            w = np.zeros((len(names), 3))
            for c, control in enumerate(("collective", "longitudinal_cyclic", "lateral_cyclic")):
                for rotor, value in getattr(m, control).items():
                    w[names.index(rotor), c] = value
            out[m.name] = w
        return out

    def with_payload(self, payload_mass: float) -> Vehicle:
        """A copy with another payload [kg]."""
        return replace(self, payload_mass=float(payload_mass))

    def with_options(self, **changes) -> Vehicle:
        """A copy with some fields replaced (e.g. ``rotor_model="uniform"``)."""
        return replace(self, **changes)
