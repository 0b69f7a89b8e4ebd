"""Added masses of a vehicle: computed from geometry, given in the file, used.

The hull's added masses come from Lamb's coefficients of the spheroid with the
displaced air's mass (:mod:`hoverlta.core.hull`); the tail's from strip theory
of its fins (:mod:`hoverlta.core.tail`) when their geometry is given. A value
given in the vehicle file overrides the computed one; both are reported.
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
        """Hull added masses along body x, y, z, ``[M_Ax, M_Ay, M_Az]``, at the CB ``r_B`` [kg]
        (a batch: ``(n, 3)``)."""
        return _vector(self.M_Ax.used, self.M_Ay.used, self.M_Az.used)

    @property
    def hull_rotational(self) -> np.ndarray:
        """Hull added inertias about its centre in roll, pitch, yaw, ``[0, I_A, I_A]`` [kg m^2]."""
        return _vector(0.0, self.I_A.used, self.I_A.used)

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
        m_at = self.M_AT.used
        return m_at * self.tail_arm / (self.M_Ay.used + m_at)

    tail_arm: float | np.ndarray = 0.0


def _vector(*parts) -> np.ndarray:
    """A 3-vector ``(3,)``, or ``(n, 3)`` when a part is an array over a batch."""
    return np.stack(np.broadcast_arrays(*(np.asarray(p, dtype=float) for p in parts)), axis=-1)


def _plain(x):
    """A float for one value, the array itself over a batch."""
    return float(x) if np.ndim(x) == 0 else x


def _fins(vehicle: Vehicle) -> tuple[float | None, tuple[float | None, ...]]:
    fins = vehicle.tail.fins
    if fins is None:
        return None, (None, None, None)
    hull = vehicle.hull
    a, b = hull.length / 2, hull.max_diameter / 2
    # the fins sit on the hull at the tail station: the spheroid's radius there
    s = np.minimum(np.abs(vehicle.tail.arm) / a, 1.0)
    root_radius = b * np.sqrt(1.0 - s**2)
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
    if hull.shape == "spheroid":
        h = spheroid_added_mass(hull.length, hull.max_diameter, hull.volume, vehicle.rho)
        comp = {"M_Ax": _plain(h.M_Ax), "M_Ay": _plain(h.M_Ay), "M_Az": _plain(h.M_Az),
                "I_A": _plain(h.I_A)}  # fmt: skip
        c = h.coefficients
        k1, k2, kp = _plain(c.k1), _plain(c.k2), _plain(c.k_prime)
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
    )
