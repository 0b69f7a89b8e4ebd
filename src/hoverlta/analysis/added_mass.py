"""Added masses of a vehicle: computed from geometry, given in the file, used.

The hull's added masses come from Lamb's coefficients of the spheroid with the
displaced air's mass (:mod:`hoverlta.core.hull`), or, for a custom hull with a
profile, from the panel method on the profile (:mod:`hoverlta.core.hull_panel`),
scaled to the file's volume; the tail's from strip theory of its fins
(:mod:`hoverlta.core.tail`) when their geometry is given, with the fins' root
radius the hull's radius at the tail station. A value given in the vehicle file
overrides the computed one; both are reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hoverlta.core.hull import spheroid_added_mass
from hoverlta.core.tail import fin_added_mass
from hoverlta.model.vehicle import Vehicle


@dataclass(frozen=True)
class AddedMassValue:
    """One added-mass quantity: computed, given, and the value used (SI).

    Attributes
    ----------
    computed : float or None
        From geometry [kg or kg m^2]; ``None`` if no method applies.
    given : float or None
        From the vehicle file.
    default : float or None
        Used when neither exists (a tail inertia axis with no data: zero).
    """

    computed: float | np.ndarray | None
    given: float | np.ndarray | None
    default: float | None = None

    @property
    def used(self) -> float | np.ndarray:
        """The given value where there is one, else the computed one, else the default."""
        value = self.given if self.given is not None else self.computed
        if value is None:
            value = self.default
        if value is None:
            raise ValueError("no added-mass value available")
        return value


HULL_METHODS = {
    "spheroid": "Lamb's spheroid coefficients",
    "panel": "potential-flow panel method on the profile",
    "file": "the file's values (custom hull without profile)",
}
"""What each hull added-mass method is, for titles (:attr:`AddedMasses.method`)."""


@dataclass(frozen=True)
class AddedMasses:
    """All added masses of a vehicle [kg] and inertias [kg m^2]."""

    M_Ax: AddedMassValue
    M_Ay: AddedMassValue
    M_Az: AddedMassValue
    I_A: AddedMassValue
    M_AT: AddedMassValue
    I_T: tuple[AddedMassValue, AddedMassValue, AddedMassValue]
    k1: float | np.ndarray | None
    k2: float | np.ndarray | None
    k_prime: float | np.ndarray | None

    @property
    def hull_translational(self) -> np.ndarray:
        """Hull added masses along body x, y, z, ``[M_Ax, M_Ay, M_Az]``, at the hull's
        added-mass centre (:meth:`hull_centre`) [kg] (a batch: ``(n, 3)``)."""
        return _vector(self.M_Ax.used, self.M_Ay.used, self.M_Az.used)

    @property
    def hull_rotational(self) -> np.ndarray:
        """Hull added inertias about its added-mass centre in roll, pitch, yaw, ``[0, I_A, I_A]``
        [kg m^2]."""
        return _vector(0.0, self.I_A.used, self.I_A.used)

    def hull_centre(self, r_B: np.ndarray) -> np.ndarray:
        """Where the hull's added mass acts, from the CG [m]: ``X_A`` aft of the CB ``r_B``
        on the hull axis (``r_B`` itself for a fore-aft symmetric hull)."""
        if not np.any(self.X_A):  # 0 (NaN is not: it is used, as any value)
            return r_B
        return r_B - _vector(self.X_A, 0.0, 0.0)

    @property
    def tail_translational(self) -> np.ndarray:
        """Tail added masses along body x, y, z, ``[0, M_AT, M_AT]``, at ``r_T`` [kg]."""
        return _vector(0.0, self.M_AT.used, self.M_AT.used)

    @property
    def tail_rotational(self) -> np.ndarray:
        """Tail added inertias about its centre in roll, pitch, yaw [kg m^2]."""
        return _vector(*(v.used for v in self.I_T))

    @property
    def X_B_star(self) -> float | np.ndarray:
        """Centre of the hull+tail lateral added mass aft of the CB [m]."""
        m_at, m_ay = self.M_AT.used, self.M_Ay.used
        return (m_at * self.tail_arm + m_ay * self.X_A) / (m_ay + m_at)

    tail_arm: float | np.ndarray = 0.0
    X_A: float | np.ndarray = 0.0
    """The hull's lateral added-mass centre aft of the CB [m] (0: fore-aft symmetric)."""
    method: str = "spheroid"
    """How the hull's added masses are computed: ``"spheroid"`` (Lamb's coefficients),
    ``"panel"`` (the panel method on the profile), or ``"file"`` (not computed: a custom hull
    without a profile, all four given). Given values override the computed ones."""
    profile_volume: float | np.ndarray | None = None
    """Volume of the profile's body of revolution [m^3] (``"panel"`` only)."""


def _vector(*parts) -> np.ndarray:
    """A 3-vector ``(3,)``, or ``(n, 3)`` when a part is an array over a batch."""
    if all(isinstance(p, (float, int)) for p in parts):  # one vehicle: no arrays to broadcast
        return np.array(parts, dtype=float)
    return np.stack(np.broadcast_arrays(*(np.asarray(p, dtype=float) for p in parts)), axis=-1)


def _plain(x):
    """A float for one value, the array itself over a batch."""
    if type(x) is float:
        return x
    nd = x.ndim if isinstance(x, (np.ndarray, np.generic)) else np.ndim(x)
    return float(x) if nd == 0 else x


def fin_root_radius(vehicle: Vehicle) -> float | np.ndarray:
    """The hull's radius at the tail station, ``l_T`` aft of the CB, where the fins sit [m].

    The spheroid's radius there, or, for a custom hull with a profile, the
    profile's (its volume centroid at the CB); zero beyond the hull's ends.
    """
    hull, arm = vehicle.hull, vehicle.tail.arm
    b = hull.max_diameter / 2
    if hull.profile is not None:
        from hoverlta.core.hull_panel import profile_radius_at, profile_volume_centroid

        centroid = profile_volume_centroid(hull.profile)[1]
        return b * profile_radius_at(hull.profile, centroid + arm / hull.length)
    s = np.minimum(np.abs(arm) / (hull.length / 2), 1.0)
    return b * np.sqrt(1.0 - s**2)


def _fins(vehicle: Vehicle) -> tuple[float | None, tuple[float | None, ...]]:
    fins = vehicle.tail.fins
    if fins is None:
        return None, (None, None, None)
    # the fins sit on the hull at the tail station
    root_radius = fin_root_radius(vehicle)
    one = fin_added_mass(
        fins.root_chord, fins.tip_chord, fins.span, root_radius, vehicle.rho, fins.factor_3d
    )
    # vertical fins move normal to themselves in y, horizontal fins in z; the paper
    # uses one M_AT for both directions: the mean of the two sets.
    m_y = fins.vertical * one.added_mass
    m_z = fins.horizontal * one.added_mass
    roll = (fins.vertical + fins.horizontal) * one.roll_inertia
    return _plain(0.5 * (m_y + m_z)), (_plain(roll), 0.0, 0.0)


def added_masses(vehicle: Vehicle) -> AddedMasses:
    """Computed, given and used added masses of ``vehicle``.

    Parameters
    ----------
    vehicle : Vehicle
        One vehicle, or a batch of variants (numeric fields floats or arrays ``(n,)``).

    Returns
    -------
    AddedMasses
        Floats for one vehicle; over a batch, arrays where the inputs vary.
    """
    hull = vehicle.hull
    over = vehicle.added_mass
    k1 = k2 = kp = None
    comp: dict[str, float | None] = dict.fromkeys(("M_Ax", "M_Ay", "M_Az", "I_A"))
    x_a, method, profile_volume = 0.0, "file", None
    if hull.shape == "spheroid":
        h = spheroid_added_mass(hull.length, hull.max_diameter, hull.volume, vehicle.rho)
        comp = {"M_Ax": _plain(h.M_Ax), "M_Ay": _plain(h.M_Ay), "M_Az": _plain(h.M_Az),
                "I_A": _plain(h.I_A)}  # fmt: skip
        c = h.coefficients
        k1, k2, kp = _plain(c.k1), _plain(c.k2), _plain(c.k_prime)
        method = "spheroid"
    elif hull.profile is not None:
        # the panel method only for a custom hull (its quadrature rules cost ~9 ms to import)
        from hoverlta.core.hull_panel import profile_added_mass

        p = profile_added_mass(hull.profile, hull.length, hull.max_diameter)
        # the shape from the profile, the displaced air from the file's volume (as the
        # spheroid's): each per-density value times rho V / V_profile
        scale = np.asarray(vehicle.rho, dtype=float) * hull.volume / p.volume
        comp = {"M_Ax": _plain(scale * p.axial), "M_Ay": _plain(scale * p.lateral),
                "M_Az": _plain(scale * p.lateral), "I_A": _plain(scale * p.rotation)}  # fmt: skip
        k1, k2, kp = _plain(p.k1), _plain(p.k2), _plain(p.k_prime)
        x_a, method, profile_volume = _plain(p.centre_aft), "panel", _plain(p.volume)
    m_at_comp, i_t_comp = _fins(vehicle)
    tail = vehicle.tail
    i_t_given = tail.added_inertia if tail.added_inertia is not None else (None, None, None)
    i_t = tuple(AddedMassValue(c, g, default=0.0) for c, g in zip(i_t_comp, i_t_given, strict=True))
    return AddedMasses(
        M_Ax=AddedMassValue(comp["M_Ax"], over.M_Ax),
        M_Ay=AddedMassValue(comp["M_Ay"], over.M_Ay),
        M_Az=AddedMassValue(comp["M_Az"], over.M_Az),
        I_A=AddedMassValue(comp["I_A"], over.I_A),
        M_AT=AddedMassValue(m_at_comp, tail.added_mass),
        I_T=i_t,
        k1=k1,
        k2=k2,
        k_prime=kp,
        tail_arm=tail.arm,
        X_A=x_a,
        method=method,
        profile_volume=profile_volume,
    )
