"""The nonlinear model's constants for a batch of vehicles, and its state layout.

:class:`NonlinearVehicle` holds everything the state derivative needs as arrays with
a leading batch dimension ``B`` (computed once: mass matrices and their inverse,
rotor constants, drag strips), so that a step costs no Python work per vehicle.
:func:`nonlinear_vehicles` builds it from the hover analysis of a batch
(:class:`hoverlta.core.hover.HoverBatch`): the mass matrix is
:func:`hoverlta.core.mass_matrix.mass_matrix`, the rotors those of the linear model.

State vector (``docs/nonlinear.md`` section 1), in this order:

- :data:`STATE_NAMES`: earth position ``x, y, z`` (north, east, down) [m] of the
  body origin, the attitude quaternion ``q0..q3`` [-], body velocity ``u, v, w``
  [m/s] and rates ``p, q, r`` [rad/s];
- with inflow dynamics, per rotor the lagged ``C_T`` and ``C_Q`` [-];
- with actuator dynamics, per rotor the applied collective, longitudinal and
  lateral cyclic [rad];
- with a slung load, its earth position and velocity [m, m/s].

Inputs are per rotor, rotor-major: collective, longitudinal cyclic, lateral cyclic
[rad] (:data:`hoverlta.core.linear_model.CONTROLS`), the order of the linear model's
``B`` columns.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.linear_model import CONTROLS
from hoverlta.core.mass_matrix import added_mass_at, mass_matrix, rigid_body_matrix
from hoverlta.core.nonlinear.hull_drag import HullDrag
from hoverlta.core.nonlinear.kernel import INFLOW_MARGIN
from hoverlta.core.nonlinear.rotor_forces import CYCLIC_FORCES, Rotors
from hoverlta.core.nonlinear.rotor_table import rotor_table
from hoverlta.core.nonlinear.slung_load import SlungLoad
from hoverlta.core.rotor.coefficients import COLLECTIVE_LIMITS
from hoverlta.core.trim import torque_trim_cyclic

__all__ = [
    "BODY_STATES",
    "SLUNG_LOAD_KEYS",
    "CYCLIC_LIMIT",
    "PITT_PETERS_MASS",
    "STATE_NAMES",
    "NonlinearVehicle",
    "nonlinear_vehicles",
]

STATE_NAMES = ("x", "y", "z", "q0", "q1", "q2", "q3", "u", "v", "w", "p", "q", "r")
"""The rigid-body states, always first [m, -, m/s, rad/s]."""
BODY_STATES = len(STATE_NAMES)

CYCLIC_LIMIT = np.radians(20.0)
"""Default cyclic position limit, +- [rad]."""

PITT_PETERS_MASS = 8.0 / (3.0 * np.pi)
"""Apparent-mass coefficient of uniform dynamic inflow (Pitt-Peters), 0.849 [-]."""

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class NonlinearVehicle:
    """Constants of the nonlinear model of B vehicles (SI, radians), leading dimension B.

    Attributes
    ----------
    g : float
        Gravity [m/s^2].
    rho : numpy.ndarray, shape (B,)
        Air density [kg/m^3].
    rigid_mass, added_mass : numpy.ndarray, shape (B, 6, 6)
        ``M_RB`` (with the payload where it is) and ``M_A`` about the body origin.
    mass_matrix, mass_inverse : numpy.ndarray, shape (B, 6, 6)
        ``M = M_RB + M_A`` and its inverse.
    mass : numpy.ndarray, shape (B,)
        Mass of the vehicle (without a slung load) [kg].
    cg : numpy.ndarray, shape (B, 3)
        Its CG from the body origin [m].
    buoyancy : numpy.ndarray, shape (B,)
        ``F_B`` [N].
    cb : numpy.ndarray, shape (B, 3)
        The CB from the body origin [m].
    rotors : Rotors
    drag : HullDrag or None
    slung : SlungLoad or None
    input_lower, input_upper : numpy.ndarray, shape (B, 3 n)
        Position limits of the inputs [rad].
    actuator_time_constant, actuator_rate_limit : numpy.ndarray or None, shape (B, 3 n)
        First-order actuators [s] with rate limits [rad/s] (None: inputs act at once).
    inflow_time_constant : numpy.ndarray or None, shape (B, n)
        First-order lag of the rotor loads [s] (None: quasi-steady).
    thrust_limits : bool
        Whether the rotors' thrust limits apply.
    rotor_names : tuple of str
    """

    g: float
    rho: FloatArray
    rigid_mass: FloatArray
    added_mass: FloatArray
    mass_matrix: FloatArray
    mass_inverse: FloatArray
    mass: FloatArray
    cg: FloatArray
    buoyancy: FloatArray
    cb: FloatArray
    rotors: Rotors
    drag: HullDrag | None
    slung: SlungLoad | None
    input_lower: FloatArray
    input_upper: FloatArray
    actuator_time_constant: FloatArray | None
    actuator_rate_limit: FloatArray | None
    inflow_time_constant: FloatArray | None
    thrust_limits: bool
    rotor_names: tuple[str, ...]

    @property
    def size(self) -> int:
        """Vehicles in the batch B [-]."""
        return int(self.rho.shape[0])

    @property
    def n_rotors(self) -> int:
        """Rotors per vehicle n [-]."""
        return self.rotors.count

    @property
    def n_inputs(self) -> int:
        """Inputs ``3 n`` [-]."""
        return 3 * self.rotors.count

    @property
    def inflow_slice(self) -> slice:
        """Inflow-lag states, ``(C_T, C_Q)`` per rotor (empty without inflow dynamics)."""
        k = 2 * self.n_rotors if self.inflow_time_constant is not None else 0
        return slice(BODY_STATES, BODY_STATES + k)

    @property
    def actuator_slice(self) -> slice:
        """Actuator states, the applied inputs (empty without actuator dynamics)."""
        start = self.inflow_slice.stop
        k = self.n_inputs if self.actuator_time_constant is not None else 0
        return slice(start, start + k)

    @property
    def load_slice(self) -> slice:
        """Slung-load states, earth position and velocity (empty without a load)."""
        start = self.actuator_slice.stop
        return slice(start, start + (6 if self.slung is not None else 0))

    @property
    def n_states(self) -> int:
        """Length of the state vector [-]."""
        return self.load_slice.stop

    @property
    def input_names(self) -> tuple[str, ...]:
        """``"<rotor>_<control>"``, rotor-major (as ``hoverlta analyze``)."""
        return tuple(f"{r}_{c}" for r in self.rotor_names for c in CONTROLS)

    @property
    def state_names(self) -> tuple[str, ...]:
        """Names of the whole state vector (:data:`STATE_NAMES` first)."""
        names = list(STATE_NAMES)
        if self.inflow_time_constant is not None:
            names += [f"{r}_{c}" for r in self.rotor_names for c in ("C_T", "C_Q")]
        if self.actuator_time_constant is not None:
            names += [f"{n}_applied" for n in self.input_names]
        if self.slung is not None:
            names += ["load_x", "load_y", "load_z", "load_vx", "load_vy", "load_vz"]
        return tuple(names)

    @cached_property
    def packed(self):
        """The constants packed for the compiled kernel
        (:class:`hoverlta.core.nonlinear.kernel.Packed`), computed once."""
        from hoverlta.core.nonlinear.kernel import pack

        return pack(self)

    def take(self, index: ArrayLike) -> NonlinearVehicle:
        """The vehicles ``index`` of the batch (e.g. ``np.zeros(N, int)``: N copies of the
        first, for N turbulence seeds); no constant is recomputed."""
        idx = np.asarray(index, dtype=np.intp).reshape(-1)
        nb, n = self.size, self.n_rotors

        def part(obj):
            if obj is None:
                return None
            out = {}
            for f in fields(obj):
                v = getattr(obj, f.name)
                if f.name == "table" and v is not None:
                    blade = v.blade.reshape(nb, n)[idx].reshape(-1)
                    out[f.name] = replace(v, blade=blade)
                elif isinstance(v, np.ndarray) and f.name != "twist_table_x" and v.ndim:
                    out[f.name] = v[idx]
            return replace(obj, **out)

        out = part(replace(self, rotors=None, drag=None, slung=None))
        return replace(out, rotors=part(self.rotors), drag=part(self.drag), slung=part(self.slung))

    def with_options(self, **changes) -> NonlinearVehicle:
        """The same vehicles with fields replaced (e.g. ``drag=None``, ``thrust_limits=False``)."""
        if "cyclic_force" in changes:
            form = changes.pop("cyclic_force")
            if form not in CYCLIC_FORCES:
                raise ValueError(f"cyclic_force must be one of {CYCLIC_FORCES}, got {form!r}")
            changes["rotors"] = replace(changes.get("rotors", self.rotors), cyclic_force=form)
        return replace(self, **changes)


SLUNG_LOAD_KEYS = ("length", "mass", "hook", "stretch", "damping_ratio", "drag_area")
"""The fields of the ``slung_load`` option of :func:`nonlinear_vehicles`."""


def _check_options(cyclic_force, payload_offset, slung_load, collective_limits, cyclic_limit,
                   rotor_nodes, drag_strips) -> None:  # fmt: skip
    """Refuse options that are not physical, naming the option (ValueError)."""

    def finite(name, v, positive=False, non_negative=False):
        a = np.asarray(v, dtype=float)
        bad = (
            ~np.isfinite(a)
            | ((a <= 0.0) if positive else False)
            | ((a < 0.0) if non_negative else False)
        )
        if np.any(bad):
            what = "positive" if positive else "non-negative" if non_negative else "finite"
            raise ValueError(f"{name}: must be {what}, got {v!r}")

    if cyclic_force not in CYCLIC_FORCES:
        raise ValueError(f"cyclic_force: must be one of {CYCLIC_FORCES}, got {cyclic_force!r}")
    off = np.asarray(payload_offset, dtype=float)
    if off.shape[-1:] != (3,):
        raise ValueError(f"payload_offset: must be three coordinates, got {payload_offset!r}")
    finite("payload_offset", payload_offset)
    lo, hi = collective_limits
    if not (lo < hi) or np.isnan(lo) or np.isnan(hi):
        raise ValueError(f"collective_limits: need lower < upper, got {collective_limits!r}")
    if not cyclic_limit > 0.0:
        raise ValueError(f"cyclic_limit: must be positive, got {cyclic_limit!r}")
    if int(rotor_nodes) < 2 or int(drag_strips) < 1:
        raise ValueError("rotor_nodes must be at least 2 and drag_strips at least 1")
    if slung_load is None:
        return
    unknown = sorted(set(slung_load) - set(SLUNG_LOAD_KEYS))
    if unknown:
        raise ValueError(f"slung_load.{unknown[0]}: unknown field (known: "
                         f"{', '.join(SLUNG_LOAD_KEYS)})")  # fmt: skip
    if "length" not in slung_load:
        raise ValueError("slung_load.length: required")
    finite("slung_load.length", slung_load["length"], positive=True)
    if "stretch" in slung_load:
        finite("slung_load.stretch", slung_load["stretch"], positive=True)
    for key in ("damping_ratio", "drag_area"):
        if key in slung_load:
            finite(f"slung_load.{key}", slung_load[key], non_negative=True)
    if "hook" in slung_load:
        finite("slung_load.hook", slung_load["hook"])
    if "mass" in slung_load:
        finite("slung_load.mass", slung_load["mass"], positive=True)


def _per_vehicle(v: ArrayLike, nb: int) -> FloatArray:
    return np.broadcast_to(np.asarray(v, dtype=float), (nb,)).copy()


def _vectors(v: ArrayLike, nb: int) -> FloatArray:
    return np.broadcast_to(np.asarray(v, dtype=float), (nb, 3)).copy()


def nonlinear_vehicles(
    batch,
    *,
    rotor_names: tuple[str, ...] | None = None,
    hull_length: ArrayLike | None = None,
    cross_flow_drag_area: ArrayLike = 0.0,
    axial_drag_area: ArrayLike = 0.0,
    drag_strips: int = 8,
    payload_mass: ArrayLike = 0.0,
    payload_offset: ArrayLike = (0.0, 0.0, 0.0),
    slung_load: dict | None = None,
    inflow_dynamics: bool = False,
    actuator_time_constant: ArrayLike | None = None,
    actuator_rate_limit: ArrayLike = np.inf,
    collective_limits: tuple[float, float] = COLLECTIVE_LIMITS,
    cyclic_limit: float = CYCLIC_LIMIT,
    thrust_limits: bool = True,
    cyclic_force: str = "tilt",
    rotor_nodes: int = 32,
    tabulate_rotors: bool = True,
    table_nodes: tuple[int, int] = (241, 41),
    flapping: bool = False,
) -> tuple[NonlinearVehicle, FloatArray]:
    """The nonlinear model of the vehicles of a hover analysis, and their linear trim inputs.

    Parameters
    ----------
    batch : hoverlta.core.hover.HoverBatch
        The hover analysis of B vehicles (one layout, every vehicle trimmed).
    rotor_names : tuple of str, optional
        For the state and input names (default ``rotor0``, ``rotor1``, ...).
    hull_length : array_like, shape (B,), optional
        Hull ``L`` [m]; needed for drag.
    cross_flow_drag_area, axial_drag_area : array_like
        ``C_D S`` on the planform and ``C_Dx A`` [m^2]; both 0: no hull drag.
    drag_strips : int
        Strips of the cross-flow drag [-].
    payload_mass : array_like
        The payload included in the vehicle's mass [kg] (moved by ``payload_offset``,
        or hung on the cable when ``slung_load`` takes it).
    payload_offset : array_like, shape (3,) or (B, 3)
        Payload position from its nominal place (the body origin), body axes [m].
    slung_load : dict, optional
        ``length`` [m] and optionally ``mass`` [kg] (default: the payload, taken
        off the vehicle), ``hook`` (3,) [m] (default: the body origin),
        ``stretch`` (static stretch, default 1 % of the length) [m],
        ``damping_ratio`` of the bounce mode [-] (default 0.05), ``drag_area`` [m^2].
    inflow_dynamics : bool
        Lag the rotor loads with the Pitt-Peters time constant of each rotor's trim.
    actuator_time_constant : array_like, optional
        First-order actuator time constant [s] (scalar or per input ``(3 n,)``).
    actuator_rate_limit : array_like
        Actuator rate limit [rad/s].
    collective_limits : tuple of float
        Collective position limits [rad].
    cyclic_limit : float
        Cyclic position limit +- [rad].
    thrust_limits : bool
        Limit each rotor's thrust to what its installed power gives in hover.
    cyclic_force : {"tilt", "trim_thrust"}
        :mod:`.rotor_forces`.
    rotor_nodes : int
        Quadrature nodes per piece of the annular rotor model [-].
    tabulate_rotors : bool
        Evaluate the rotor model through a table over the collective limits and the
        inflow range (:mod:`.rotor_table`: one per distinct blade, built once) instead
        of directly at every step; only with finite collective limits.
    table_nodes : tuple of int
        Table nodes in collective and inflow [-].
    flapping : bool
        The rotors' in-plane forces: the thrust tilts back from the hub's in-plane
        velocity by the hover flapping (speed stability and dihedral; the coupled
        model's ``in_plane`` terms; the paper neglects them).

    Returns
    -------
    vehicle : NonlinearVehicle
    inputs : numpy.ndarray, shape (B, 3 n)
        The linear model's trim inputs: each rotor's collective at its trim thrust and
        the torque-trim longitudinal cyclic [rad] (the start of the nonlinear trim).
    """
    _check_options(cyclic_force, payload_offset, slung_load, collective_limits, cyclic_limit,
                   rotor_nodes, drag_strips)  # fmt: skip
    f, h = batch.block, batch
    nb, n = h.size, f.n
    a = f.a

    def s(name):
        return np.broadcast_to(f.s(name), (nb,)).astype(float)

    def v3(name):
        return np.broadcast_to(f.v3(name).T, (nb, 3)).astype(float)

    def rot(v, dtype=float):  # (n, B) -> (B, n)
        return np.ascontiguousarray(np.broadcast_to(v, (n, nb)).T.astype(dtype))

    args = dict(I_xx=s("I_xx"), I_yy=s("I_yy"), I_zz=s("I_zz"), I_xz=s("I_xz"))
    m_file = s("mass")
    total = mass_matrix(
        mass=m_file, r_A=v3("hull_added_mass_centre"), hull_added_mass=v3("hull_added_mass"),
        hull_added_inertia=v3("hull_added_inertia"), r_T=v3("r_T"),
        tail_added_mass=v3("tail_added_mass"), tail_added_inertia=v3("tail_added_inertia"),
        **args,
    )  # fmt: skip
    rigid_file = rigid_body_matrix(m_file, **args)
    added = total - rigid_file
    payload = _per_vehicle(payload_mass, nb)
    offset = _vectors(payload_offset, nb)
    zeros3 = np.zeros((nb, 3))
    at_origin = added_mass_at(zeros3, payload[:, None] * np.ones(3), zeros3)
    rigid = rigid_file + added_mass_at(offset, payload[:, None] * np.ones(3), zeros3) - at_origin
    mass = m_file.copy()
    cg = payload[:, None] * offset / mass[:, None]
    slung = None
    if slung_load is not None:
        sl = dict(slung_load)
        m_load = _per_vehicle(sl.get("mass", payload), nb)
        if not np.all((m_load > 0.0) & (m_load < mass)):
            raise ValueError(
                "slung_load.mass: must be positive and below the vehicle's mass (by default "
                "the payload hangs on the cable: a vehicle without payload needs a mass)"
            )
        length = _per_vehicle(sl["length"], nb)
        hook = _vectors(sl.get("hook", (0.0, 0.0, 0.0)), nb)
        stretch = _per_vehicle(sl.get("stretch", 0.01 * length), nb)
        k = m_load * a.g / stretch
        zeta = _per_vehicle(sl.get("damping_ratio", 0.05), nb)
        slung = SlungLoad(
            mass=m_load, hook=hook, length=length, stiffness=k,
            damping=2.0 * zeta * np.sqrt(k * m_load),
            drag_area=_per_vehicle(sl.get("drag_area", 0.0), nb),
        )  # fmt: skip
        # the load leaves the vehicle from where the payload is
        rigid = rigid - added_mass_at(offset, m_load[:, None] * np.ones(3), zeros3)
        cg = (mass[:, None] * cg - m_load[:, None] * offset) / (mass - m_load)[:, None]
        mass = mass - m_load
    full = rigid + added
    r = h.rotor
    position = np.stack([rot(h.x), rot(h.y), rot(h.z)], axis=-1)
    radius = rot(f.r("radius"))
    active = rot(h.active, bool)
    table = f.twist_table()
    rotors = Rotors(
        position=position, spin=rot(h.spin), radius=radius, area=np.pi * radius * radius,
        rotor_speed=rot(f.r("rotor_speed")), solidity=rot(f.r("solidity")),
        lift_slope=rot(f.r("lift_slope")), twist=rot(f.r("twist")),
        profile_drag_coefficient=rot(f.r("profile_drag_coefficient")),
        transmission_efficiency=rot(f.r("transmission_efficiency")),
        thrust_limit=np.where(active, rot(h.thrust_limit), np.inf) if thrust_limits
        else np.full((nb, n), np.inf),
        trim_thrust=rot(r.thrust), active=active, model=a.rotor_model, twist_law=a.twist_law,
        twist_table_x=a.twist_table_x,
        twist_table=None if table is None
        else np.ascontiguousarray(np.broadcast_to(np.moveaxis(table, 0, 1), (nb, n,
                                                  table.shape[-1]))),
        nodes=int(rotor_nodes), cyclic_force=cyclic_force, flapping=bool(flapping),
    )  # fmt: skip
    if tabulate_rotors and np.all(np.isfinite(collective_limits)):
        blades = dict(
            solidity=rotors.solidity.ravel(), lift_slope=rotors.lift_slope.ravel(),
            twist=rotors.twist.ravel(),
            profile_drag_coefficient=rotors.profile_drag_coefficient.ravel(),
            twist_table=None if rotors.twist_table is None
            else rotors.twist_table.reshape(nb * n, -1),
        )  # fmt: skip
        table = rotor_table(
            blades, model=rotors.model, twist_law=rotors.twist_law,
            twist_table_x=rotors.twist_table_x, theta_range=tuple(collective_limits),
            s_limit=INFLOW_MARGIN, theta_nodes=table_nodes[0], s_nodes=table_nodes[1],
            nodes=rotors.nodes,
        )  # fmt: skip
        rotors = replace(rotors, table=table)
    drag = None
    cross, axial = _per_vehicle(cross_flow_drag_area, nb), _per_vehicle(axial_drag_area, nb)
    if np.any(cross > 0.0) or np.any(axial > 0.0):
        if hull_length is None:
            raise ValueError("hull drag needs hull_length")
        drag = HullDrag.spheroid(
            length=_per_vehicle(hull_length, nb), centre=v3("r_B"), cross_flow_drag_area=cross,
            axial_drag_area=axial, strips=drag_strips,
        )  # fmt: skip
    m = 3 * n
    lower = np.tile(np.array([collective_limits[0], -cyclic_limit, -cyclic_limit]), n)
    upper = np.tile(np.array([collective_limits[1], cyclic_limit, cyclic_limit]), n)
    tau_a = rate = None
    if actuator_time_constant is not None:
        tau_a = np.broadcast_to(np.asarray(actuator_time_constant, float), (nb, m)).copy()
        rate = np.broadcast_to(np.asarray(actuator_rate_limit, float), (nb, m)).copy()
        if not np.all(tau_a > 0.0) or not np.all(rate > 0.0):
            raise ValueError(
                "actuator_time_constant, actuator_rate_limit: must be positive, got "
                f"{actuator_time_constant!r}, {actuator_rate_limit!r}"
            )
    tau_i = None
    if inflow_dynamics:
        lam0 = np.sqrt(0.5 * np.abs(rot(r.C_T)))
        k_blade = rotors.solidity * rotors.lift_slope / 4.0
        tau_i = PITT_PETERS_MASS / (rotors.rotor_speed * (k_blade + 4.0 * lam0))
    vehicle = NonlinearVehicle(
        g=float(a.g), rho=s("rho"), rigid_mass=rigid, added_mass=added, mass_matrix=full,
        mass_inverse=np.linalg.inv(full), mass=mass, cg=cg, buoyancy=s("buoyancy"),
        cb=v3("r_B"), rotors=rotors, drag=drag, slung=slung,
        input_lower=np.broadcast_to(lower, (nb, m)).copy(),
        input_upper=np.broadcast_to(upper, (nb, m)).copy(),
        actuator_time_constant=tau_a, actuator_rate_limit=rate, inflow_time_constant=tau_i,
        thrust_limits=bool(thrust_limits),
        rotor_names=tuple(rotor_names) if rotor_names is not None
        else tuple(f"rotor{i}" for i in range(n)),
    )  # fmt: skip
    b1 = torque_trim_cyclic(
        rotors.position[..., 0],
        rotors.position[..., 1],
        rotors.position[..., 2],
        rot(r.thrust),
        rotors.spin * rot(r.torque),
    )
    inputs = np.zeros((nb, n, 3))
    inputs[..., 0] = np.where(active, rot(r.theta0), 0.0)
    inputs[..., 1] = np.where(active, b1, 0.0)
    return vehicle, inputs.reshape(nb, m)
