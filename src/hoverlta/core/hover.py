"""The hover analysis of many vehicles at once: the one path of every figure.

:func:`evaluate` runs the paper's chain on a block of a
:class:`~hoverlta.core.vehicle_arrays.VehicleArrays` (``hoverlta analyze`` a
block of one vehicle, a sweep blocks of its variants), without a Python loop
per vehicle:

1. the input checks (:func:`validity`: why a variant gets no figures,
   :data:`REASONS`);
2. mass properties and dynamic centers
   (:func:`hoverlta.core.mass_properties.mass_properties`);
3. the least-norm thrust trim (:func:`hoverlta.core.trim.thrust_distribution`) and
   the thrust each rotor's installed power gives
   (:func:`hoverlta.core.rotor.power.hover_thrust_limit`);
4. the rotors' hover coefficients and state
   (:func:`hoverlta.core.rotor.hover.hover_coefficients`,
   :func:`hoverlta.core.rotor.state.hover_state`);
5. the paper's models, Eqs. 8-9 (:func:`hoverlta.core.linear_model.paper_model`),
   and the Table 2 mixings (:func:`hoverlta.core.mixing.standard_mixings`).

Per-vehicle results have shape ``(B,)`` (or ``(1,)`` where nothing varies over
the block), per-rotor results rotor-major ``(n, B)``. What only some callers
need is computed from a :class:`HoverBatch` on request: the modes
(:mod:`hoverlta.core.modes`), the maximum thrusts (:mod:`hoverlta.core.max_thrust`),
the coupled model (:func:`hoverlta.core.linear_model.hover_model`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.jit import python_seconds, run_kernel
from hoverlta.core.linear_model import (
    HoverModel,
    PaperModel,
    RotorTerms,
    hover_model,
    paper_model,
    rotor_controls,
    rotor_damping,
)
from hoverlta.core.mass_matrix import mass_matrix
from hoverlta.core.mass_properties import MassProperties, mass_properties
from hoverlta.core.mixing import Mixing, standard_mixings
from hoverlta.core.restoring import restoring_stiffness
from hoverlta.core.rotor.coefficients import direct_trim
from hoverlta.core.rotor.hover import DirectTrim, TableBuilder, hover_coefficients
from hoverlta.core.rotor.power import hover_thrust_limit
from hoverlta.core.rotor.state import (
    RotorHoverState,
    flapping_per_advance_ratio,
    hover_state,
    rotor_disks,
)
from hoverlta.core.rotor.table import BladeKey, rotor_table
from hoverlta.core.trim import thrust_distribution
from hoverlta.core.vehicle_arrays import VariantBlock

__all__ = [
    "BAD_AIR",
    "BAD_MASS",
    "BAD_ROTOR",
    "COLLECTIVE",
    "NOT_FINITE",
    "NO_TRIM",
    "OK",
    "OVERLAP",
    "POWER",
    "REASONS",
    "TRIM_FAILURES",
    "HoverBatch",
    "coupled_model",
    "evaluate",
    "validity",
]

REASONS = (
    "",
    "invalid mass or inertia (must be positive)",
    "invalid buoyancy, density or added mass (must not be negative; density positive)",
    "invalid rotor (radius, speed, lift slope positive; solidity, figure of merit and "
    "transmission efficiency in (0, 1]; drag and power not negative)",
    "rotors overlap",
    "the rotors cannot balance the pitching moment about the CG",
    "a rotor needs more thrust than its installed power gives in hover",
    "no collective within the limits gives a rotor's thrust",
    "the numbers overflow: a figure is not finite for these inputs",
)
"""Reason of each status code (0: feasible)."""

(OK, BAD_MASS, BAD_AIR, BAD_ROTOR, OVERLAP, NO_TRIM, POWER, COLLECTIVE, NOT_FINITE) = range(
    len(REASONS)
)
TRIM_FAILURES = (NO_TRIM, POWER, COLLECTIVE)
"""Codes of variants whose inputs are valid but which cannot be trimmed (their mass
properties, dynamic centers and untrimmed maximum thrust are kept)."""


_LARGEST = float(np.finfo(float).max)
# the input checks: field -> (code, above, at_least, at_most): valid where above < v,
# at_least <= v and v <= at_most (NaN never is; "finite": above -inf, at most the largest
# float). Per kind in the order of VariantBlock's fields, the checked ones first.
_CHECKS = {
    "s": {
        "mass": (BAD_MASS, 0.0, -np.inf, np.inf),
        "empty_mass": (BAD_MASS, 0.0, -np.inf, np.inf),
        "I_xx": (BAD_MASS, 0.0, -np.inf, np.inf),
        "I_yy": (BAD_MASS, 0.0, -np.inf, np.inf),
        "I_zz": (BAD_MASS, 0.0, -np.inf, np.inf),
        "buoyancy": (BAD_AIR, -np.inf, 0.0, np.inf),
        "rho": (BAD_AIR, 0.0, -np.inf, np.inf),
    },
    "v3": {  # every component not negative
        k: (BAD_AIR, -np.inf, 0.0, np.inf)
        for k in ("hull_added_mass", "hull_added_inertia", "tail_added_mass", "tail_added_inertia")
    },
    "r": {  # the active rotors' fields
        "x": (BAD_ROTOR, -np.inf, -np.inf, _LARGEST),
        "y": (BAD_ROTOR, -np.inf, -np.inf, _LARGEST),
        "z": (BAD_ROTOR, -np.inf, -np.inf, _LARGEST),
        "radius": (BAD_ROTOR, 0.0, -np.inf, np.inf),
        "rotor_speed": (BAD_ROTOR, 0.0, -np.inf, np.inf),
        "solidity": (BAD_ROTOR, 0.0, -np.inf, 1.0),
        "lift_slope": (BAD_ROTOR, 0.0, -np.inf, np.inf),
        "twist": (BAD_ROTOR, -np.inf, -np.inf, _LARGEST),
        "figure_of_merit": (BAD_ROTOR, 0.0, -np.inf, 1.0),
        "transmission_efficiency": (BAD_ROTOR, 0.0, -np.inf, 1.0),
        "installed_power": (BAD_ROTOR, -np.inf, 0.0, np.inf),
        "profile_drag_coefficient": (BAD_ROTOR, -np.inf, 0.0, np.inf),
    },
}
_GOOD = np.int8(127)  # no failing field (above every code)


@lru_cache(maxsize=64)
def _bounds(kind: str, names: tuple[str, ...]) -> tuple[NDArray, NDArray]:
    """The codes ``(k,)`` (int8) and bounds ``(3, k)`` (above, at least, at most) of the
    fields ``names`` of ``kind`` (read-only)."""
    rows = np.array([_CHECKS[kind][k] for k in names], dtype=float).reshape(len(names), 4)
    code, bounds = rows[:, 0].astype(np.int8), rows[:, 1:].T.copy()
    code.flags.writeable = bounds.flags.writeable = False
    return code, bounds


_ALL_ACTIVE = np.ones((1, 1), dtype=bool)


def _first_failure(f: VariantBlock, kind: str, worst: NDArray[np.int8], act=_ALL_ACTIVE) -> None:
    """Lower ``worst`` ``(B,)`` to the code of each variant's failing fields of ``kind``
    (rotor fields only where ``act``, ``(n, B)`` or ``(n, 1)``)."""
    for names, v in f.group(kind, tuple(_CHECKS[kind])):
        code, bounds = _bounds(kind, names)
        v3 = v.reshape(v.shape[0], -1, v.shape[-1])  # (k, components or rotors, 1 or B)
        run_kernel(_check_kernel, v3.size, v3, code, bounds, act, worst)


@python_seconds(0.3e-6)  # measured per field value in Python (one vehicle: ~55 values)
def _check_kernel(v, code, bounds, act, worst):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`) of the input checks of a group.

    ``v`` ``(k, m, P)``: ``k`` fields, ``m`` components or rotors, ``P`` 1 (the same for
    every variant) or the block's variants; ``code`` ``(k,)`` and ``bounds`` ``(3, k)``
    (valid where above < v, at least <= v, v <= at most; NaN is never valid); ``act``
    ``(m or 1, B or 1)``: where a component counts. Lowers ``worst[b]`` to the code of
    every failing value that counts for variant ``b``.
    """
    k, m, p = v.shape
    nb = worst.shape[0]
    for f in range(k):
        above, at_least, at_most, c = bounds[0, f], bounds[1, f], bounds[2, f], code[f]
        for i in range(m):
            ai = i if act.shape[0] > 1 else 0
            for j in range(p):
                x = v[f, i, j]
                if x > above and x >= at_least and x <= at_most:
                    continue
                lo, hi = (0, nb) if p == 1 else (j, j + 1)  # a constant field: every variant
                for b in range(lo, hi):
                    if act[ai, b if act.shape[1] > 1 else 0] and c < worst[b]:
                        worst[b] = c


@python_seconds(0.4e-6)  # measured per rotor pair and variant in Python (one vehicle: 3 pairs)
def _overlap_kernel(x, y, z, radius, act, worst, overlap):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`) of the disk-overlap check.

    ``x``, ``y``, ``z``, ``radius`` ``(n, B or 1)`` [m], ``act`` ``(n, B or 1)``: two
    active rotors overlap where their hubs are closer in the plane than the sum of
    their radii and their heights differ by less than it (as the vehicle-file check).
    Lowers ``worst[b]`` to ``overlap`` where variant ``b`` has such a pair. Inputs of
    one column (the same for every variant) are tested once: the in-plane test of a
    pair when ``x``, ``y``, ``radius``, ``act`` are, the whole test when ``z`` is too.
    """
    n, nb = x.shape[0], worst.shape[0]
    plane = max(x.shape[1], y.shape[1], radius.shape[1], act.shape[1]) == 1
    one = plane and z.shape[1] == 1  # one layout: checked once for every variant
    for i in range(n):
        for j in range(i + 1, n):
            if plane:  # the in-plane test once: the heights matter only where it fails
                if not (act[i, 0] and act[j, 0]):
                    continue
                if not (math.hypot(x[i, 0] - x[j, 0], y[i, 0] - y[j, 0])
                        < radius[i, 0] + radius[j, 0]):  # fmt: skip
                    continue
            for b in range(1 if one else nb):
                if worst[b] <= overlap and not one:
                    continue
                bx, by, bz = (b if x.shape[1] > 1 else 0, b if y.shape[1] > 1 else 0,
                              b if z.shape[1] > 1 else 0)  # fmt: skip
                br, ba = b if radius.shape[1] > 1 else 0, b if act.shape[1] > 1 else 0
                if not (act[i, ba] and act[j, ba]):
                    continue
                need = radius[i, br] + radius[j, br]
                if (math.hypot(x[i, bx] - x[j, bx], y[i, by] - y[j, by]) < need
                        and abs(z[i, bz] - z[j, bz]) < need):  # fmt: skip
                    if not one:
                        worst[b] = overlap
                        continue
                    for c in range(nb):
                        if worst[c] > overlap:
                            worst[c] = overlap


def validity(f: VariantBlock, act: NDArray[np.bool_]) -> NDArray[np.int8]:
    """Status codes of a block for physically invalid inputs.

    The fields of a kind are checked together (:meth:`VariantBlock.group`: the constant
    fields at once, each varying field over the block), each against its bounds
    (:data:`_CHECKS`); the first failing code is the smallest.

    Parameters
    ----------
    f : VariantBlock
        The block's variants (SI: masses [kg], inertias [kg m^2], buoyancy [N],
        density [kg/m^3], lengths [m], rotor speeds [rad/s], powers [W]).
    act : numpy.ndarray of bool, shape (n, B)
        Which rotors are active.

    Returns
    -------
    numpy.ndarray of int8, shape (B,)
        0 where valid, else the first failing code among :data:`BAD_MASS`,
        :data:`BAD_AIR`, :data:`BAD_ROTOR`, :data:`OVERLAP`.
    """
    nb = act.shape[1]
    worst = np.full(nb, _GOOD)
    _first_failure(f, "s", worst)
    _first_failure(f, "v3", worst)
    _first_failure(f, "r", worst, act)
    # overlapping disks, as the vehicle-file check
    x, y, z, rad = f.r("x"), f.r("y"), f.r("z"), f.r("radius")
    pairs = f.n * (f.n - 1) // 2
    one = act[:, :1] if act.strides[1] == 0 else act  # (one activity for the block: a column)
    run_kernel(_overlap_kernel, pairs * nb, x, y, z, rad, one, worst, OVERLAP)
    worst[worst == _GOOD] = OK
    return worst


@dataclass(frozen=True)
class HoverBatch:
    """The hover analysis of a block of B vehicles (SI, radians).

    Attributes
    ----------
    block : VariantBlock
        The inputs.
    status : numpy.ndarray of int8, shape (B,)
        0 where the analysis holds, else the index into :data:`REASONS`. The
        figures are computed for every vehicle whose inputs are valid and whose
        thrusts trim (:data:`POWER` and :data:`COLLECTIVE` vehicles too, as far as
        they go); a caller uses them where it accepts the status.
    props : MassProperties
        Mass properties and dynamic centers, ``(B,)`` or ``(1,)``.
    x, y, z, spin : numpy.ndarray, shape (n, B) or (n, 1)
        Hub positions from the CG [m] (``x``, ``y`` 0 for inactive rotors) and
        spin senses (+1 counter-clockwise from above) [-].
    active : numpy.ndarray of bool, shape (n, B) or (n, 1)
    reachable : numpy.ndarray of bool, shape (n, B)
        Where the rotor's thrust coefficient is within reach of a collective in the
        limits (meaningful for the rotors trimmed: see :attr:`trimmed`).
    selected : numpy.ndarray of bool, shape (n, B)
        The rotors trimmed (those of vehicles whose inputs are valid and that trim).
    trim_feasible : numpy.ndarray of bool, shape (B,)
        Whether the rotor thrusts balance the moments about the CG.
    thrust_limit : numpy.ndarray, shape (n, B)
        The hover thrust each rotor's installed power gives [N] (0 if inactive).
    rotor : RotorHoverState
        The rotors at their trim thrusts, ``(n, B)`` (0 where not trimmed).
    model : PaperModel
        The paper's models (Eqs. 8-9).
    mixings : dict of str to Mixing
        The Table 2 mixings (:data:`hoverlta.core.mixing.MIXINGS`).
    """

    block: VariantBlock
    status: NDArray[np.int8]
    props: MassProperties
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    z: NDArray[np.float64]
    spin: NDArray[np.float64]
    active: NDArray[np.bool_]
    reachable: NDArray[np.bool_]
    selected: NDArray[np.bool_]
    trim_feasible: NDArray[np.bool_]
    thrust_limit: NDArray[np.float64]
    rotor: RotorHoverState
    model: PaperModel
    mixings: dict[str, Mixing]

    @property
    def size(self) -> int:
        """Number of vehicles B [-]."""
        return int(self.status.size)

    @property
    def trimmed(self) -> NDArray[np.bool_]:
        """Rotors not failing their trim, ``(n, B)``: False for a :data:`COLLECTIVE`
        vehicle's rotors whose thrust no collective within the limits gives."""
        return ~self.selected | self.reachable

    @property
    def max_thrust_untrimmed(self) -> NDArray[np.float64]:
        """Sum of the rotors' hover thrust limits, Table 1's first column [N]."""
        return self.thrust_limit.sum(axis=0)


@python_seconds(0.3e-6)  # measured per rotor and variant in Python (one vehicle: 3 rotors)
def _trim_status_kernel(st, feasible, act, thrust, t_max, sel):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`) of the status after the thrust trim.

    ``st`` ``(B,)``: a valid vehicle whose thrusts do not balance the moments
    (``feasible`` ``(B or 1,)`` False) becomes :data:`NO_TRIM`, one with an active rotor's
    ``|thrust|`` (``(n, B or 1)`` [N]) above its ``t_max`` (``(n, B or 1)`` [N])
    :data:`POWER`. ``sel`` ``(n, B)`` (output): the active rotors (``act``
    ``(n, B or 1)``) of the vehicles that are then :data:`OK` or :data:`POWER`.
    """
    n = thrust.shape[0]
    for b in range(st.shape[0]):
        ba, bf = b if act.shape[1] > 1 else 0, b if feasible.shape[0] > 1 else 0
        bt, bm = b if thrust.shape[1] > 1 else 0, b if t_max.shape[1] > 1 else 0
        if st[b] == OK and not feasible[bf]:
            st[b] = NO_TRIM
        if st[b] == OK:
            for i in range(n):
                if act[i, ba] and abs(thrust[i, bt]) > t_max[i, bm]:
                    st[b] = POWER
        trimmed = st[b] == OK or st[b] == POWER
        for i in range(n):
            sel[i, b] = act[i, ba] and trimmed


def evaluate(
    f: VariantBlock,
    tables: set[BladeKey] | None = frozenset(),
    *,
    table_of: TableBuilder = rotor_table,
    direct: DirectTrim = direct_trim,
) -> HoverBatch:
    """The hover analysis of a block of vehicles.

    Parameters
    ----------
    f : VariantBlock
        The block (SI inputs, :class:`~hoverlta.core.vehicle_arrays.VehicleArrays`).
    tables : set of BladeKey or None
        Annular blades trimmed through a table (:func:`hoverlta.core.rotor.hover.prepare_tables`;
        None: all); default none: every rotor trimmed directly.
    table_of, direct : callable
        The table builder and the direct trim (see
        :func:`hoverlta.core.rotor.hover.hover_coefficients`).

    Returns
    -------
    HoverBatch
        Call in ``numpy.errstate(all="ignore")`` for blocks that may hold
        invalid vehicles (their numbers are not used).
    """
    a, n = f.a, f.n
    act = f.r("active", dtype=bool)
    actf = act.astype(float)
    nb = f.B.stop - f.B.start
    st = validity(f, act if act.shape[1] == nb else np.broadcast_to(act, (n, nb)))
    props = mass_properties(
        mass=f.s("mass"), empty_mass=f.s("empty_mass"), buoyancy=f.s("buoyancy"),
        I_xx=f.s("I_xx"), I_yy=f.s("I_yy"), I_zz=f.s("I_zz"), I_xz=f.s("I_xz"),
        r_B=f.v3("r_B").T, hull_added_mass=f.v3("hull_added_mass").T,
        hull_added_inertia=f.v3("hull_added_inertia").T, r_T=f.v3("r_T").T,
        tail_added_mass=f.v3("tail_added_mass").T,
        tail_added_inertia=f.v3("tail_added_inertia").T, g=a.g, dc_convention=a.dc_convention,
        r_A=f.v3("hull_added_mass_centre").T,
    )  # fmt: skip
    # ---- thrust trim (rotor-major arrays (n, B))
    x = np.where(act, f.r("x"), 0.0)
    y = np.where(act, f.r("y"), 0.0)
    load = -props.Z_A
    if load.shape != (nb,):
        load = np.broadcast_to(load, (nb,))
    trim = thrust_distribution(x, y, load, f.s("X_B") * props.buoyancy, active=actf)
    T = trim.thrust
    # ---- power available (as the boundary check)
    disks = rotor_disks(f.s("rho"), f.r("radius"), f.r("rotor_speed"))
    fm, eta = f.r("figure_of_merit"), f.r("transmission_efficiency")
    installed = np.where(act, f.r("installed_power"), 0.0)
    t_max = np.where(act, hover_thrust_limit(installed, disks.rho, disks.area, fm, eta), 0.0)
    sel = np.empty((n, nb), dtype=bool)  # ---- the rotors trimmed: valid, trimmed vehicles'
    run_kernel(_trim_status_kernel, n * nb, st, trim.feasible, act, T, t_max, sel)
    # ---- rotor hover state
    C_T = T / (disks.force if sel.all() else np.where(sel, disks.force, 1.0))
    coef, in_range = hover_coefficients(
        C_T, sel, model=a.rotor_model, solidity=f.r("solidity"), lift_slope=f.r("lift_slope"),
        twist_law=a.twist_law, twist=f.r("twist"), twist_table_x=a.twist_table_x,
        twist_table=f.twist_table(), tables=tables, table_of=table_of, direct=direct,
    )  # fmt: skip
    st[(st == OK) & (sel & ~in_range).any(axis=0)] = COLLECTIVE
    rotor = hover_state(
        disks, T, C_T, coef, solidity=f.r("solidity"),
        profile_drag_coefficient=f.r("profile_drag_coefficient"), figure_of_merit=fm,
        transmission_efficiency=eta, active=actf,
    )  # fmt: skip
    # ---- the paper's models (Eqs. 8-9) about the DCs and the Table 2 mixings
    spin, z = f.r("spin"), f.r("z")
    model = paper_model(props, rotor, x, y, z, spin)
    return HoverBatch(
        block=f, status=st, props=props, x=x, y=y, z=z, spin=spin, active=act,
        reachable=in_range, selected=sel, trim_feasible=trim.feasible, thrust_limit=t_max,
        rotor=rotor, model=model, mixings=standard_mixings(model.controls, y, model.xi, act),
    )  # fmt: skip


def coupled_model(
    h: HoverBatch, index: NDArray[np.intp] | None = None, in_plane: bool = False
) -> HoverModel:
    """The coupled 8-state model (no simplifications) of the vehicles ``index`` of a batch.

    Built with the general 6x6 and 8x8 formulation, which is its physics: the 6x6
    mass matrix (:func:`hoverlta.core.mass_matrix.mass_matrix`) transformed with the
    batch's dynamic centers, the buoyancy and gravity stiffness, the rotor damping
    and controls of every rotor (:func:`hoverlta.core.linear_model.hover_model`):
    product of inertia, residual coupling and the longitudinal-lateral cross terms
    that the paper's Eqs. 8-9 drop.

    Parameters
    ----------
    h : HoverBatch
    index : numpy.ndarray of int, optional
        The vehicles (default: all of the batch).
    in_plane : bool
        Add the rotors' in-plane (flapping) terms: speed stability, dihedral.

    Returns
    -------
    HoverModel
        ``A`` ``(k, 8, 8)``, ``B`` ``(k, 8, 3 n)``, batch-major.
    """
    f, n, nb = h.block, h.block.n, h.size
    idx = np.arange(nb) if index is None else np.asarray(index)

    def s(name: str):
        return np.broadcast_to(f.s(name), (nb,))[idx]

    def v3(name: str):
        return np.broadcast_to(f.v3(name).T, (nb, 3))[idx]

    def rotor(v):  # rotor-major (n, B) -> batch-major (k, n)
        return np.broadcast_to(v, (n, nb)).T[idx]

    m6 = mass_matrix(
        mass=s("mass"), I_xx=s("I_xx"), I_yy=s("I_yy"), I_zz=s("I_zz"), I_xz=s("I_xz"),
        r_A=v3("hull_added_mass_centre"), hull_added_mass=v3("hull_added_mass"),
        hull_added_inertia=v3("hull_added_inertia"), r_T=v3("r_T"),
        tail_added_mass=v3("tail_added_mass"), tail_added_inertia=v3("tail_added_inertia"),
    )  # fmt: skip
    p, r = h.props, h.rotor
    transform = np.broadcast_to(p.dc_transform, (nb, 3, 3))[idx]
    k_cg = restoring_stiffness(
        np.broadcast_to(p.Z_A, (nb,))[idx], np.broadcast_to(p.buoyancy, (nb,))[idx], v3("r_B")
    )
    extra = {}
    if in_plane:
        a = f.a
        tip = f.r("rotor_speed") * f.r("radius")
        a1_mu = flapping_per_advance_ratio(
            r.theta0, r.induced_velocity / tip, a.twist_law, f.r("twist"), a.twist_table_x,
            f.twist_table(),
        )  # fmt: skip
        extra = dict(a1_mu=rotor(a1_mu), tip_speed=rotor(tip))
    terms = RotorTerms(
        x=rotor(h.x), y=rotor(h.y), z=rotor(h.z), spin=rotor(h.spin), thrust=rotor(r.thrust),
        T_w=rotor(r.T_w), T_theta0=rotor(r.T_theta0), T_Omega=rotor(r.T_Omega), Q_w=rotor(r.Q_w),
        Q_theta0=rotor(r.Q_theta0), Q_Omega=rotor(r.Q_Omega), **extra,
    )  # fmt: skip
    return hover_model(
        m6, transform, k_cg, rotor_damping(terms, in_plane=in_plane), rotor_controls(terms)
    )
