"""``hoverlta control``: station-keeping LQR with integral action, margins and gust hold.

One design (:func:`design_station_keeping`) of one vehicle at one payload:

1. the design model (:func:`design_model`, :func:`hoverlta.core.control_design.
   station_keeping_model`): the hover model about the DCs (coupled, or the paper's
   Eqs. 8-9) with the CG position, height and heading, wind velocity and acceleration
   and a hull force as disturbances;
2. the inputs (:func:`control_inputs`): mixings acting about the DC (each gives one
   acceleration, solved with :func:`hoverlta.analysis.mixing_design.design.design_mix`),
   the same about the CG, the paper's Table 2 mixings, the per-rotor controls, or named
   ones; each with its deflection limit;
3. the LQR with integral action on position and heading, weights by Bryson's rule from
   the limits of :class:`~hoverlta.model.control_spec.ControlSpec`;
4. closed-loop modes, loop-at-a-time margins at each input and each rotor actuator,
   the steady gust each axis holds within the deflection and installed-power limits
   (hull drag quadratic in the gust, :func:`hull_drag`), and the closed loop in a
   1-cosine build-up of the checked gust and in the discrete gust, up and back down
   (the *linear* model with the hull drag on the air's relative velocity;
   :mod:`hoverlta.analysis.control_simulation` flies the design on issue 14's
   nonlinear model).

At zero rotor thrust the horizontal states no input moves are left out of the design
(:func:`_stabilisable_part`); ``spec.bandwidth == "gust_limited"`` searches the largest
bandwidth factor on Bryson's weights keeping the discrete gust within every actuator
limit (:func:`_gust_limited`).

:func:`compare_input_sets` runs the same requirements over the input sets side by side,
with :func:`single_axis` (each input closed on its own axis only). SI units and
radians; the derivations are in ``docs/control.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.drag_calibration import DragCalibration, calibrate_drag_area, given_drag
from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.analysis.rows import finite_or_none
from hoverlta.core.control_design import (
    DESIGN_STATES,
    DISTURBANCES,
    INTEGRATED,
    ControlDesignError,
    LoopMargins,
    StationKeepingModel,
    closed_loop,
    driven_closure,
    first_limit,
    hull_force_columns,
    integral_augment,
    largest_feasible,
    loop_margins,
    lqr,
    simulate,
    stabilizability,
    station_keeping_model,
    steady_state,
    wind_acceleration_columns,
)
from hoverlta.core.dynamic_center import transformed_mass_matrix
from hoverlta.core.mass_matrix import cross_matrix, mass_matrix, rigid_body_matrix
from hoverlta.core.wind import gust_history
from hoverlta.model.control_spec import DEFAULTS, INPUT_SETS, ControlSpec
from hoverlta.model.vehicle import Vehicle

__all__ = [
    "AXES",
    "BANDWIDTH_RANGE",
    "HORIZONTAL_STATES",
    "NO_THRUST_REASON",
    "STATES",
    "ControlInputs",
    "StationKeepingDesign",
    "compare_input_sets",
    "control_inputs",
    "design_model",
    "design_station_keeping",
    "hull_drag",
    "single_axis",
]

AXES = ("x", "y", "z")
"""Gust axes: north (along the hull), east (lateral), down."""
STATES = DESIGN_STATES + tuple(f"int_{s}" for s in INTEGRATED)
"""States of the augmented design: the 12 design states and the integrals of x, y, h, psi
[m s, rad s]."""
HORIZONTAL_STATES = ("u_DC", "v_DC", "x", "y", "int_x", "int_y")
"""States a zero-thrust design may leave out: horizontal velocity, position, integrals."""
NO_THRUST_REASON = "the rotors carry no thrust at this payload: cyclic gives no horizontal force"
BANDWIDTH_RANGE = (0.01, 1.0)
"""Bandwidth factors the gust-limited design searches [-] (1: Bryson's rule)."""
_BANDWIDTH_POWERS = {
    **dict.fromkeys(("u_DC", "v_DC", "w_DC", "r"), 2),
    **dict.fromkeys(("x", "y", "h", "psi"), 4),
    **dict.fromkeys(tuple(f"int_{s}" for s in INTEGRATED), 6),
}
"""Power of the bandwidth factor ``k`` on each Bryson weight: the chain velocity ->
position -> integral keeps its pole pattern, scaled by ``k`` (section 4 of
docs/control.md)."""
_RETURN_SHARE = 0.1
"""The discrete gust's return time: the position error back within this share of its
peak for good [-]."""
_DC_DIRECTIONS = ("longitudinal", "side", "vertical", "roll", "pitch", "yaw")
_TABLE2 = (
    "longitudinal_cyclic", "geared_collective", "differential_longitudinal_collective",
    "lateral_cyclic", "differential_lateral_collective", "differential_cyclic",
)  # fmt: skip


@dataclass(frozen=True)
class ControlInputs:
    """The inputs of a design: per-rotor weights and limits.

    Attributes
    ----------
    names : tuple of str
        Input names (mixings, ``dc_<direction>`` or ``<rotor>_<control>``).
    weights : numpy.ndarray, shape (3 n, m)
        Per-rotor deflection per unit input, rotor by rotor (collective, B1, A1)
        [rad per unit]; every column's largest entry is 1.
    limits : numpy.ndarray, shape (m,)
        Largest input magnitude keeping every rotor within its deflection limits [unit].
    rotor_limits : numpy.ndarray, shape (3 n,)
        Each rotor control's limit [rad]: the collective's also within the installed
        power (see :func:`control_inputs`).
    notes : tuple of str
        What could not be formed or is not exact.
    """

    names: tuple[str, ...]
    weights: NDArray[np.float64]
    limits: NDArray[np.float64]
    rotor_limits: NDArray[np.float64]
    notes: tuple[str, ...] = ()


def _rotor_limits(analysis: HoverAnalysis, spec: ControlSpec) -> NDArray[np.float64]:
    """Per-rotor limits (3 n,): collective min(spec, the installed-power margin), cyclic."""
    r, b = analysis.rotors, analysis.batch
    t_max = np.asarray(b.thrust_limit)[: analysis.n, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        power = np.where(r.T_theta0 > 0.0, (t_max - r.thrust) / r.T_theta0, np.inf)
    col = np.minimum(spec.limit("collective"), np.where(power > 0.0, power, np.inf))
    out = np.empty((analysis.n, 3))
    out[:, 0] = col
    out[:, 1:] = spec.limit("cyclic")
    return out.reshape(-1)


def _normalised(vec: NDArray) -> NDArray:
    peak = float(np.max(np.abs(vec)))
    return vec / peak if peak > 0.0 else vec


def control_inputs(analysis: HoverAnalysis, spec: ControlSpec = DEFAULTS) -> ControlInputs:
    """The inputs of ``spec.inputs`` for a vehicle.

    ``"dc_mixings"``: for each of the six directions (surge, sway, heave, roll, pitch,
    yaw about the DC) the minimum-norm per-rotor mix giving that acceleration alone
    (:func:`~hoverlta.analysis.mixing_design.design.design_mix`); where the layout ties
    accelerations together they are freed and noted, and a direction adding nothing
    new (the birotor's pitch) is left out. ``"cg_mixings"``: the same about the CG
    (zero moment about the CG for a force: the naive mixing, :func:`_cg_mixings`).
    ``"table2_mixings"``: the paper's six (the plain collective where the geared one
    cannot be formed; those the layout cannot form left out). ``"rotors"``: every
    rotor's three controls. A name list: mixings (Table 2's, the file's) and per-rotor
    inputs.

    The collective's limit is also the installed-power margin, ``(T_max - T) /
    T_theta0`` (the thrust the rotor's power gives in hover); an input's limit is the
    largest magnitude keeping every rotor it moves within its limits.
    """
    from hoverlta.analysis.mixing_design.accelerations import DIRECTIONS, named_control_vector
    from hoverlta.analysis.mixing_design.design import design_mix
    from hoverlta.core.linear_model import ACCELERATIONS

    n3 = 3 * analysis.n
    rot = _rotor_limits(analysis, spec)
    names: list[str] = []
    cols: list[NDArray] = []
    notes: list[str] = []
    which = spec.inputs
    if which == "rotors":
        names, cols = list(analysis.input_names), list(np.eye(n3))
    elif which == "cg_mixings":
        names, cols, notes = _cg_mixings(analysis, spec.model)
    elif which == "dc_mixings":
        _, b_rot = analysis.state_space("coupled", spec.model)
        b6 = np.asarray(b_rot[:6], dtype=float)
        row_scale = np.array([1.0] * 3 + [0.5 * analysis.vehicle.hull.length] * 3)[:, None]
        for d in _DC_DIRECTIONS:
            tie_note = None
            try:
                mix = design_mix(analysis, d, model=spec.model)
                if not mix.exact:  # free the accelerations the layout ties to this one
                    ach = np.abs(np.asarray(mix.achieved, dtype=float))
                    tied = [ACCELERATIONS[i] for i in np.flatnonzero(ach > 1e-6 * ach.max())
                            if ACCELERATIONS[i] != DIRECTIONS[d][0]]  # fmt: skip
                    mix = design_mix(analysis, d, model=spec.model, free=tied)
                    tie_note = (f"dc_{d}: also gives {', '.join(tied)} (the layout cannot "
                                "separate them)")  # fmt: skip
            except ValueError as exc:
                notes.append(f"dc_{d}: {exc}")
                continue
            vec = _normalised(np.asarray(mix.mix, dtype=float).reshape(-1))
            effect = np.stack([b6 @ c for c in cols + [vec]], axis=1) * row_scale
            rank = np.linalg.matrix_rank(effect, tol=1e-9 * np.abs(effect).max())
            if not mix.exact or rank <= len(cols):  # nothing new about the DC
                notes.append(f"dc_{d}: no mix gives it apart from the others (left out)")
                continue
            if tie_note is not None:
                notes.append(tie_note)
            names.append(f"dc_{d}")
            cols.append(vec)
    else:
        wanted = _TABLE2 if which == "table2_mixings" else tuple(which)
        weights = analysis.mixing_weights()
        for name in wanted:
            use = name
            if which == "table2_mixings" and weights.get(name) is None:
                if name == "geared_collective":
                    use = "collective"
                else:
                    notes.append(f"{name}: the rotor layout cannot form it (left out)")
                    continue
            cols.append(_normalised(named_control_vector(analysis, use)))
            names.append(use)
    if not cols:
        raise ControlDesignError("no inputs: " + "; ".join(notes))
    w = np.stack(cols, axis=1)
    with np.errstate(divide="ignore"):
        lim = np.array([np.min(np.where(np.abs(c) > 0, rot / np.abs(c), np.inf)) for c in w.T])
    return ControlInputs(tuple(names), w, lim, rot, tuple(notes))


def hull_drag(
    analysis: HoverAnalysis, spec: ControlSpec, calibration_vehicle: Vehicle | None = None
) -> tuple[DragCalibration, NDArray[np.float64], str]:
    """Hull drag areas ``C_D S`` along x, y, z [m^2] and where they came from.

    Cross flow (y and z, the hull planform): ``spec.cross_flow_drag_coefficient``, or
    calibrated from the paper's claim (10 deg of lateral cyclic balances 6.5 knots at
    the file's full payload, ``calibration_vehicle``) as ``hoverlta steady`` does.
    Axial (x): ``spec.axial_drag_coefficient`` on ``Vol^(2/3)``.
    """
    v = analysis.vehicle
    if spec.cross_flow_drag_coefficient is None:
        cal = calibrate_drag_area(calibration_vehicle or v)
    else:
        cal = given_drag(v, spec.cross_flow_drag_coefficient)
    axial = spec.axial_drag_coefficient * v.hull.volume ** (2.0 / 3.0)
    note = (
        f"{cal.calibration_note}; axial C_D = {spec.axial_drag_coefficient:g} on "
        f"Vol^(2/3) = {v.hull.volume ** (2.0 / 3.0):.4g} m^2"
    )
    return cal, np.array([axial, cal.drag_area, cal.drag_area]), note


def _mass_terms(analysis: HoverAnalysis, model: str):
    """``(M_DC, M_A about the CG, T, r_B)`` of the model: the full DC mass matrix, or the
    paper's diagonal one [kg, kg m, kg m^2], the added masses, the DC transform [m] and
    the CB [m]."""
    b = analysis.batch
    f = b.block
    p = b.props

    def s(name):
        return np.ravel(f.s(name))[0]

    def v3(name):
        return np.asarray(f.v3(name)).reshape(3, -1)[:, 0]

    m6 = mass_matrix(
        mass=s("mass"), I_xx=s("I_xx"), I_yy=s("I_yy"), I_zz=s("I_zz"), I_xz=s("I_xz"),
        r_A=v3("hull_added_mass_centre"), hull_added_mass=v3("hull_added_mass"),
        hull_added_inertia=v3("hull_added_inertia"), r_T=v3("r_T"),
        tail_added_mass=v3("tail_added_mass"), tail_added_inertia=v3("tail_added_inertia"),
    )  # fmt: skip
    added = m6 - rigid_body_matrix(s("mass"), s("I_xx"), s("I_yy"), s("I_zz"), s("I_xz"))
    transform = np.asarray(p.dc_transform).reshape(-1, 3, 3)[0]
    if model == "paper":
        m_dc = np.diag([float(np.ravel(getattr(p, k))[0]) for k in
                        ("M_x", "M_y", "M_z", "I_xx_DC", "I_yy_DC", "I_zz_DC")])  # fmt: skip
    else:
        m_dc = transformed_mass_matrix(m6, transform)
    return m_dc, added, transform, v3("r_B")


def design_model(analysis: HoverAnalysis, model: str = "coupled") -> StationKeepingModel:
    """The 12-state design model with per-rotor inputs (:data:`DESIGN_STATES`)."""
    m_dc, added, transform, r_b = _mass_terms(analysis, model)
    # the displaced air the buoyancy implies, F_B / g (as the nonlinear model has it): a
    # body as heavy as that air, without added mass, moves with the air's acceleration
    displaced = float(np.ravel(analysis.props.buoyancy)[0]) / analysis.vehicle.g
    acc = wind_acceleration_columns(transform, m_dc, added, displaced, r_b)
    force = hull_force_columns(transform, m_dc, r_b)
    a8, b8 = analysis.state_space("coupled", model)
    return station_keeping_model(a8, b8, transform, acc, force, decoupled=model == "paper")


def _cg_mixings(analysis: HoverAnalysis, model: str):
    """Per direction, the minimum-norm per-rotor mix giving a pure force or moment about
    the *CG* (the naive mixing the paper warns against): ``(names, columns, notes)``.

    The generalised force of the controls about the DC is ``G_DC = M_DC B6``; about the
    CG the moments are ``G_DC + T^T F`` (``P^T G_DC``). Each mix solves ``G_CG delta =
    e_k`` (angular rows over half the hull length) in the least-norm sense; a direction
    no mix gives exactly, or one adding nothing new, is left out.
    """
    m_dc, _, transform, _ = _mass_terms(analysis, model)
    _, b_rot = analysis.state_space("coupled", model)
    g = m_dc @ np.asarray(b_rot[:6], dtype=float)
    g[3:] += transform.T @ g[:3]
    scale = np.array([1.0] * 3 + [2.0 / analysis.vehicle.hull.length] * 3)
    names, cols, notes = [], [], []
    for k, d in enumerate(_DC_DIRECTIONS):
        e = np.zeros(6)
        e[k] = 1.0
        delta = np.linalg.lstsq(g * scale[:, None], e * scale, rcond=None)[0]
        got = g @ delta
        if abs(got[k]) == 0.0 or np.max(np.abs(got / got[k] - e)) > 1e-6:
            notes.append(f"cg_{d}: no mix gives a pure {d} force or moment about the CG")
            continue
        vec = _normalised(delta)
        effect = np.stack([g @ c for c in cols + [vec]], axis=1) * scale[:, None]
        if np.linalg.matrix_rank(effect, tol=1e-9 * np.abs(effect).max()) <= len(cols):
            notes.append(f"cg_{d}: no mix gives it apart from the others (left out)")
            continue
        names.append(f"cg_{d}")
        cols.append(vec)
    return names, cols, notes


def _bryson(
    spec: ControlSpec, inputs: ControlInputs, bandwidth: float = 1.0
) -> tuple[NDArray, NDArray]:
    """Bryson's weights ``(Q, R)``, the translational and heading chains scaled by the
    bandwidth factor: velocities and yaw rate ``k^2``, positions and heading ``k^4``, their
    integrals ``k^6``."""
    lim = {
        "u_DC": ("speed",), "v_DC": ("speed",), "w_DC": ("speed",),
        "p": ("rate",), "q": ("rate",), "r": ("rate",),
        "phi": ("attitude",), "theta": ("attitude",),
        "x": ("position",), "y": ("position",), "h": ("height",), "psi": ("heading",),
    }  # fmt: skip
    q = []
    for st in STATES:
        if st.startswith("int_"):
            base = lim[st[4:]][0]
            mx = spec.limit(base) * spec.limit("integral_time")
            q.append(spec.weight("integral") * spec.weight(base) / mx**2)
        else:
            name = lim[st][0]
            q.append(spec.weight(name) / spec.limit(name) ** 2)
        q[-1] *= bandwidth ** _BANDWIDTH_POWERS.get(st, 0)
    r = []
    for j in range(len(inputs.names)):
        col = inputs.weights[:, j].reshape(-1, 3)
        kind = "collective" if np.max(np.abs(col[:, 0])) >= np.max(np.abs(col[:, 1:])) else "cyclic"
        r.append(spec.weight(kind) / inputs.limits[j] ** 2)
    return np.diag(q), np.diag(r)


@dataclass(frozen=True)
class StationKeepingDesign:
    """A station-keeping design of one vehicle (SI, rad).

    Attributes
    ----------
    analysis : HoverAnalysis
    spec : ControlSpec
    inputs : ControlInputs
    model : StationKeepingModel
        The 12-state design model with per-rotor inputs.
    A, B, E : numpy.ndarray
        The augmented model (states :data:`STATES`), inputs ``inputs.names``,
        disturbances :data:`~hoverlta.core.control_design.DISTURBANCES`.
    Q, R, K : numpy.ndarray
        Weights and the gain ``u = -K z``.
    drag_area : numpy.ndarray, shape (3,)
        Hull ``C_D S`` along x, y, z [m^2].
    drag_note : str
    calibration : DragCalibration
    kept : numpy.ndarray of int, optional
        Indices of the states designed on (None: all). The others have zero gains and
        are driven by nothing kept (:func:`~hoverlta.core.control_design.driven_closure`).
    uncontrollable : tuple of (str, str)
        The states left out and why.
    bandwidth : float
        Bandwidth factor on Bryson's weights (:func:`_bryson`) [-].
    gust_limited : dict or None
        The gust-limited search (``spec.bandwidth == "gust_limited"``), else None.
    """

    analysis: HoverAnalysis
    spec: ControlSpec
    inputs: ControlInputs
    model: StationKeepingModel
    A: NDArray[np.float64]
    B: NDArray[np.float64]
    E: NDArray[np.float64]
    Q: NDArray[np.float64]
    R: NDArray[np.float64]
    K: NDArray[np.float64]
    drag_area: NDArray[np.float64]
    drag_note: str
    calibration: DragCalibration
    kept: NDArray[np.intp] | None = None
    uncontrollable: tuple[tuple[str, str], ...] = ()
    bandwidth: float = 1.0
    gust_limited: dict | None = None

    @property
    def kept_index(self) -> NDArray[np.intp]:
        """Indices of the states designed on [-]."""
        return np.arange(self.A.shape[0]) if self.kept is None else self.kept

    @property
    def dropped_index(self) -> NDArray[np.intp]:
        """Indices of the states left out (zero gains) [-]."""
        return np.setdiff1d(np.arange(self.A.shape[0]), self.kept_index)

    @cached_property
    def kept_poles(self) -> NDArray[np.complex128]:
        """Closed-loop eigenvalues of the states designed on [1/s] (all when none is left
        out), sorted as :attr:`poles`."""
        k = self.kept_index
        lam = np.linalg.eigvals(self.A_cl[np.ix_(k, k)])
        return lam[np.lexsort((lam.imag, lam.real))]

    @property
    def A_cl(self) -> NDArray[np.float64]:
        """``A - B K``."""
        return closed_loop(self.A, self.B, self.K)

    @cached_property
    def poles(self) -> NDArray[np.complex128]:
        """Closed-loop eigenvalues, sorted by real part then imaginary part [1/s]."""
        lam = np.linalg.eigvals(self.A_cl)
        return lam[np.lexsort((lam.imag, lam.real))]

    def modes(self) -> list[dict]:
        """One entry per real pole or conjugate pair: frequency, damping, dominant state.

        The dominant state is the largest entry of the eigenvector scaled by each state's
        Bryson limit (so metres and radians compare as fractions of their limits), among
        the states designed on. The states left out (:attr:`uncontrollable`) drive none of
        those, so the closed loop is block triangular: their poles are those of their own
        block, one entry per distinct pole with its ``multiplicity`` and all the left-out
        states named (a repeated pole of a chain such as ``u -> x -> int_x`` has one
        eigenvector per chain, which would name one state several times).
        """
        k = self.kept_index
        lam, vec = np.linalg.eig(self.A_cl[np.ix_(k, k)])
        scale = 1.0 / np.sqrt(np.diag(self.Q)[k])
        out = []
        for i in np.lexsort((lam.imag, lam.real)):
            ev = lam[i]
            if ev.imag < -1e-12 * max(abs(ev), 1e-300):
                continue
            shape = np.abs(vec[:, i]) / scale
            out.append(_mode_entry(ev, STATES[k[int(np.argmax(shape))]], True, 1))
        d = self.dropped_index
        if d.size:
            left = np.linalg.eigvals(self.A_cl[np.ix_(d, d)])
            left = left[np.lexsort((left.imag, left.real))]
            names = ", ".join(STATES[j] for j in d)
            tol = 1e-9 * max(1.0, float(np.max(np.abs(left))))
            distinct: list[list] = []
            for ev in left:
                if ev.imag < -tol:
                    continue
                for entry in distinct:
                    if abs(entry[0] - ev) <= tol:
                        entry[1] += 1
                        break
                else:
                    distinct.append([ev, 1])
            out += [_mode_entry(ev, names, False, m) for ev, m in distinct]
        return out

    @cached_property
    def margins(self) -> list[LoopMargins]:
        """Each input's loop broken with the others closed (:func:`loop_margins`)."""
        k = self.kept_index
        return loop_margins(self.A[np.ix_(k, k)], self.B[k], self.K[:, k])

    @cached_property
    def actuator_margins(self) -> dict[int, LoopMargins]:
        """Each rotor control's loop broken (``delta_i = -(W K)_i z``), the others closed.

        For a mixing design these are the loops a rotor actuator sees (the LQR's 60-deg
        guarantee holds for the design's own inputs, :attr:`margins`, not for these).
        """
        rotor_b = np.vstack([self.model.B, np.zeros((len(INTEGRATED), self.model.B.shape[1]))])
        gain = self.inputs.weights @ self.K
        used = np.flatnonzero(np.any(gain != 0.0, axis=1) & np.any(rotor_b != 0.0, axis=0))
        k = self.kept_index
        loops = loop_margins(self.A[np.ix_(k, k)], rotor_b[np.ix_(k, used)], gain[np.ix_(used, k)])
        return dict(zip(used.tolist(), loops, strict=True))

    def _steady(self, d: NDArray) -> tuple[NDArray, NDArray, NDArray]:
        """Steady (states, inputs, per-rotor deflections) under constant disturbances
        ``d`` (9, k), of the states designed on (the others 0)."""
        k = self.kept_index
        z = np.zeros((self.A.shape[0], d.shape[1]))
        z[k] = steady_state(self.A_cl[np.ix_(k, k)], self.E[k], d)
        u = -self.K @ z
        return z, u, self.inputs.weights @ u

    def _drifts(self, d: NDArray) -> NDArray[np.bool_]:
        """Per column of ``d`` (9, k): whether the states left out keep moving in the
        steady state (their rates ``A_cl z + E d`` not zero): the station is not held."""
        drop = self.dropped_index
        if drop.size == 0:
            return np.zeros(d.shape[1], dtype=bool)
        z, _, _ = self._steady(d)
        rate = self.A_cl[drop] @ z + self.E[drop] @ d
        scale = np.maximum(np.max(np.abs(self.E @ d), axis=0), 1e-300)
        return np.max(np.abs(rate), axis=0) > 1e-9 * scale

    def _not_held(self) -> str:
        """Why a steady gust is not held when states are left out."""
        states = ", ".join(s for s, _ in self.uncontrollable)
        reason = self.uncontrollable[0][1] if self.uncontrollable else ""
        return f"not held: {states} left out ({reason})"

    def _thrust_change(self, delta: NDArray, wind_z: NDArray) -> NDArray:
        """Rotor thrust change (n, k) [N]: collective and the relative shaft velocity
        ``-wind_z`` (station held: the hull's own velocity is zero)."""
        r = self.analysis.rotors
        col = delta.reshape(self.analysis.n, 3, -1)[:, 0]
        return r.T_theta0[:, None] * col - r.T_w[:, None] * wind_z[None, :]

    def _axis_disturbance(self, axis: int, speed: float) -> NDArray:
        d = np.zeros(9)
        d[axis] = speed
        d[6 + axis] = 0.5 * self.analysis.vehicle.rho * self.drag_area[axis] * speed * abs(speed)
        return d

    @cached_property
    def gust_hold(self) -> dict:
        """The steady gust each axis holds (position and heading held by the integrators).

        Per axis and sense the smallest speed at which a rotor control reaches its
        deflection limit or a rotor's thrust the installed-power limit; each steady
        quantity is ``a V + b V |V|`` (wind through the rotors, hull drag).
        """
        a_v = self.analysis
        n = a_v.n
        t_lim = np.asarray(a_v.batch.thrust_limit)[:n, 0] - a_v.rotors.thrust
        rot_lim = self.inputs.rotor_limits
        power_bound = (np.arange(rot_lim.size) % 3 == 0) & (rot_lim < self.spec.limit("collective"))
        labels = [
            f"{nm} ({'installed-power margin' if pb else 'deflection limit'})"
            for nm, pb in zip(a_v.input_names, power_bound, strict=True)
        ] + [f"{r} thrust (installed power)" for r in a_v.vehicle.rotor_names]
        out = {}
        for k, axis in enumerate(AXES):
            d = np.zeros((9, 2))
            d[k, 0] = 1.0  # unit wind velocity
            d[6 + k, 1] = 0.5 * a_v.vehicle.rho * self.drag_area[k]  # per V |V|
            if np.any(self._drifts(d)):  # the gust carries the vehicle away: none is held
                nothing = {"speed": 0.0, "limited_by": self._not_held()}
                out[axis] = {**nothing, "positive": dict(nothing), "negative": dict(nothing)}
                continue
            _, _, delta = self._steady(d)
            wz = np.array([1.0, 0.0]) if k == 2 else np.zeros(2)
            thrust = self._thrust_change(delta, wz)
            lin = np.concatenate([delta[:, 0], thrust[:, 0]])
            quad = np.concatenate([delta[:, 1], thrust[:, 1]])
            up = np.concatenate([rot_lim, t_lim])
            low = np.concatenate([-rot_lim, np.full(n, -np.inf)])
            senses = {}
            for sense, sign in (("positive", 1.0), ("negative", -1.0)):
                v, i = first_limit(sign * lin, sign * quad, up, low)
                senses[sense] = {"speed": finite_or_none(v),
                                 "limited_by": labels[i] if i >= 0 else None}  # fmt: skip
            worst = min(senses.values(), key=lambda e: np.inf if e["speed"] is None else e["speed"])
            out[axis] = {"speed": worst["speed"], "limited_by": worst["limited_by"], **senses}
        return out

    def steady_gust(self, axis: int, speed: float) -> dict:
        """Steady state in a gust ``speed`` along ``axis``: inputs, rotor deflections, thrust
        and attitude, with the largest fraction of a limit used."""
        a_v = self.analysis
        n = a_v.n
        d = self._axis_disturbance(axis, speed)[:, None]
        if self._drifts(d)[0]:
            return {"speed": float(speed), "held": False, "reason": self._not_held(),
                    "inputs": None, "deflections": None, "thrust_change": None, "phi": None,
                    "theta": None, "largest_limit_fraction": None}  # fmt: skip
        z, u, delta = self._steady(d)
        thrust = self._thrust_change(delta, np.array([speed if axis == 2 else 0.0]))[:, 0]
        t_lim = np.asarray(a_v.batch.thrust_limit)[:n, 0] - a_v.rotors.thrust
        frac_d = np.abs(delta[:, 0]) / self.inputs.rotor_limits
        with np.errstate(divide="ignore", invalid="ignore"):
            frac_t = np.where(t_lim > 0, np.maximum(thrust, 0.0) / t_lim,
                              np.where(thrust > 0, np.inf, 0.0))  # fmt: skip
        return {
            "speed": float(speed),
            "held": True,
            "reason": None,
            "inputs": dict(zip(self.inputs.names, u[:, 0].tolist(), strict=True)),
            "deflections": dict(zip(a_v.input_names, delta[:, 0].tolist(), strict=True)),
            "thrust_change": dict(zip(a_v.vehicle.rotor_names, thrust.tolist(), strict=True)),
            "phi": float(z[DESIGN_STATES.index("phi"), 0]),
            "theta": float(z[DESIGN_STATES.index("theta"), 0]),
            "largest_limit_fraction": finite_or_none(float(max(frac_d.max(), frac_t.max()))),
        }

    def _cb_velocity(self) -> NDArray[np.float64]:
        """(3, n_z): the CB's velocity ``v_DC - T omega + omega x r_B`` from the state."""
        a_v = self.analysis
        transform = np.asarray(a_v.props.dc_transform).reshape(-1, 3, 3)[0]
        r_b = np.asarray(a_v.batch.block.v3("r_B"))
        r_b = r_b.reshape(3, -1)[:, 0]
        out = np.zeros((3, self.A.shape[0]))
        out[:, :3] = np.eye(3)
        out[:, 3:6] = -transform - cross_matrix(r_b)
        return out

    def wind_response(
        self, wind: NDArray, dt: float, z0: NDArray | None = None
    ) -> NDArray[np.float64]:
        """The linear closed loop in a wind history: states (n_t, 16).

        The wind velocity (n_t, 3) [m/s], NED, linear between its samples (as the
        nonlinear simulation takes it); over each step its rate ``(W_k+1 - W_k) / dt``
        is the air's acceleration, and the hull force is ``0.5 rho C_D S V_r |V_r|``
        per axis, with ``V_r`` the air's velocity relative to the CB at the step's start
        and the wind at its middle (quadratic: the one nonlinear term kept).
        """
        n_t = wind.shape[0]
        d = np.zeros((n_t, 9))
        d[:, :3] = wind
        rate = np.zeros((n_t, 3))
        rate[:-1] = np.diff(wind, axis=0) / dt
        half_rho_cds = 0.5 * self.analysis.vehicle.rho * self.drag_area
        cb = self._cb_velocity()

        def held(z, i):  # over step i: the air's acceleration and the hull drag
            rel = 0.5 * (wind[i] + wind[i + 1]) - cb @ z
            out = np.zeros(9)
            out[3:6] = rate[i]
            out[6:] = half_rho_cds * rel * np.abs(rel)
            return out

        return simulate(self.A_cl, self.E, d, dt, held, z0=z0)

    def _limit_history(self, z: NDArray, wind_z: NDArray) -> tuple[NDArray, NDArray]:
        """Rotor deflections (n_t, 3 n) [rad] of states ``z`` (n_t, 16) and the share of a
        limit (n_t,) [-]: the largest ``|deflection| / limit`` and ``thrust increase /
        installed-power margin`` (a downdraft ``wind_z`` (n_t,) [m/s] through the rotors)."""
        u = -(z @ self.K.T)
        delta = u @ self.inputs.weights.T
        a_v = self.analysis
        n = a_v.n
        thrust = self._thrust_change(delta.T, wind_z).T
        t_lim = np.asarray(a_v.batch.thrust_limit)[:n, 0] - a_v.rotors.thrust
        frac = np.abs(delta) / self.inputs.rotor_limits
        with np.errstate(divide="ignore", invalid="ignore"):
            frac_t = np.where(t_lim > 0, np.maximum(thrust, 0.0) / t_lim,
                              np.where(thrust > 0, np.inf, 0.0))  # fmt: skip
        return delta, np.maximum(frac.max(axis=1), frac_t.max(axis=1, initial=0.0))

    def gust_response(self, axis: int, speed: float | None = None) -> dict:
        """The closed loop in a 1-cosine build-up of a gust along ``axis`` (linear model).

        ``V(t) = V/2 (1 - cos(pi t / t_rise))`` up to ``t_rise``, then ``V``
        (:func:`~hoverlta.core.wind.gust_history` held at its peak,
        :meth:`wind_response`). Peaks over ``spec.duration``.
        """
        sp = self.spec
        v0 = sp.gust_speed if speed is None else speed
        lam = np.abs(self.poles)
        dt = float(min(0.5, 0.2 / max(float(lam.max()), 1e-9), sp.rise_time / 20.0))
        t = np.arange(0.0, sp.duration + 0.5 * dt, dt)
        peak_v = np.zeros(3)
        peak_v[axis] = v0
        wind = gust_history(t, 0.0, 2.0 * sp.rise_time, peak_v, hold=sp.duration)[0]
        z = self.wind_response(wind, dt)
        delta, share = self._limit_history(z, wind[:, 2])
        peak = {s: float(np.max(np.abs(z[:, DESIGN_STATES.index(s)])))
                for s in ("x", "y", "h", "phi", "theta", "psi")}  # fmt: skip
        return {
            "model": "linear closed loop, hull drag quadratic in the air's velocity relative "
            "to the CB (not the nonlinear simulation)",
            "axis": AXES[axis],
            "speed": float(v0),
            "rise_time": sp.rise_time,
            "duration": sp.duration,
            "time_step": dt,
            "peak": peak,
            "peak_deflection": float(np.max(np.abs(delta))),
            "peak_limit_fraction": finite_or_none(float(share.max())),
            "rms_deflection": float(np.sqrt(np.mean(delta**2))),
            "saturated_fraction": float(np.mean(share > 1.0)),
            "within_limits": bool(share.max() <= 1.0),
        }  # fmt: skip

    def discrete_gust(
        self, axis: int, speed: float | None = None, horizon: float | None = None
    ) -> dict:
        """The closed loop in the discrete gust along ``axis``: 1-cosine up and back down.

        ``V(t) = V/2 (1 - cos(2 pi t / T))`` for ``0 <= t <= T`` (``T`` =
        ``spec.discrete_duration``; MIL-F-8785C 3.7.4, :func:`~hoverlta.core.wind.
        gust_history`), zero after; the linear closed loop with the hull's quadratic drag
        (:meth:`wind_response`), step ``min(0.5 s, T / 80)``.

        Parameters
        ----------
        axis : int
            0, 1, 2: north, east, down.
        speed : float, optional
            Peak [m/s] (default ``spec.gust_speed``).
        horizon : float, optional
            Time simulated [s]; default ``T + 6 / |Re|`` of the slowest pole designed
            on, at least ``spec.duration`` and at most 10 h.

        Returns
        -------
        dict
            Peaks of position, attitude and heading [m, rad] and of the CG's distance from
            the station, of the share of a limit (deflection and installed power), the
            return time (from the gust's start until that distance stays within 10 % of
            its peak; None if not within the horizon, or never: a drift), and for the
            states left out the drift they are carried by (final displacement, final
            speed, whether it came to rest).
        """
        sp = self.spec
        v0 = sp.gust_speed if speed is None else speed
        duration = sp.discrete_duration
        if horizon is None:
            slow = float(np.max(self.kept_poles.real))
            settle = 6.0 / abs(slow) if slow < 0.0 else np.inf
            horizon = float(min(max(sp.duration, duration + settle), 36000.0))
        dt = float(min(0.5, duration / 80.0))
        t = np.arange(0.0, horizon + 0.5 * dt, dt)
        peak_v = np.zeros(3)
        peak_v[axis] = v0
        wind = gust_history(t, 0.0, duration, peak_v)[0]
        z = self.wind_response(wind, dt)
        delta, share = self._limit_history(z, wind[:, 2])
        peak = {s: float(np.max(np.abs(z[:, DESIGN_STATES.index(s)])))
                for s in ("x", "y", "h", "phi", "theta", "psi")}  # fmt: skip
        error = np.linalg.norm(z[:, [STATES.index(s) for s in ("x", "y", "h")]], axis=1)
        beyond = np.flatnonzero(error > _RETURN_SHARE * error.max())
        back = None  # a drift that comes to rest away from the station never returns
        if error.max() > 0.0 and beyond.size and beyond[-1] < t.size - 1:
            back = float(t[beyond[-1] + 1])
        drift = None
        if self.dropped_index.size:
            pos = [STATES.index(s) for s in ("x", "y") if STATES.index(s) in self.dropped_index]
            vel = [STATES.index(s) for s in ("u_DC", "v_DC")
                   if STATES.index(s) in self.dropped_index]  # fmt: skip
            final_speed = float(np.linalg.norm(z[-1, vel])) if vel else 0.0
            drift = {
                "states": [STATES[i] for i in pos],
                "final": [float(z[-1, i]) for i in pos],
                "peak": float(np.max(np.linalg.norm(z[:, pos], axis=1))) if pos else 0.0,
                "final_speed": final_speed,
                "at_rest": bool(final_speed <= 1e-3 * v0),
            }  # fmt: skip
        i_peak = int(np.argmax(share))
        return {
            "model": "linear closed loop, hull drag quadratic in the air's velocity relative "
            "to the CB (not the nonlinear simulation)",
            "shape": "1-cosine up and back down (MIL-F-8785C 3.7.4)",
            "axis": AXES[axis],
            "speed": float(v0),
            "duration": float(duration),
            "horizon": float(t[-1]),
            "time_step": dt,
            "peak": peak,
            "peak_position_error": float(error.max()),
            "peak_deflection": float(np.max(np.abs(delta))),
            "peak_limit_fraction": finite_or_none(float(share[i_peak])),
            "peak_limit_time": float(t[i_peak]),
            "within_limits": bool(share.max() <= 1.0),
            "return_time": back,
            "drift": drift,
        }

    def coupling(self) -> dict[str, float]:
        """Per input, the share of its initial acceleration off its main axis [-].

        ``1 - max_k a_k^2 / sum_k a_k^2`` of the six accelerations about the DC per unit
        input, the angular ones times half the hull length (tangential acceleration at
        the hull's ends): 0 for an input that moves one axis only.
        """
        b6 = self.model.B[:6] @ self.inputs.weights
        scale = np.array([1, 1, 1] + [0.5 * self.analysis.vehicle.hull.length] * 3)[:, None]
        a = (b6 * scale) ** 2
        tot = a.sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            share = np.where(tot > 0, 1.0 - a.max(axis=0) / tot, 0.0)
        return dict(zip(self.inputs.names, share.tolist(), strict=True))

    def to_control(self, closed: bool = False):
        """The augmented model as a python-control ``StateSpace`` with signal names.

        Inputs: the design's inputs then :data:`DISTURBANCES` (open loop), or the
        disturbances alone (``closed=True``, ``u = -K z`` closed); outputs: the states.
        """
        import control

        n = self.A.shape[0]
        if closed:
            a, b, ins = self.A_cl, self.E, list(DISTURBANCES)
        else:
            a, b = self.A, np.hstack([self.B, self.E])
            ins = list(self.inputs.names) + list(DISTURBANCES)
        tag = "closed" if closed else "open"
        base = self.analysis.model_name("coupled", self.spec.model).removesuffix("_8state")
        name = f"{base}_station_keeping_{tag}"  # <vehicle>_<model>_station_keeping_<tag>
        return control.ss(a, b, np.eye(n), np.zeros((n, b.shape[1])), states=list(STATES),
                          inputs=ins, outputs=list(STATES), name=name)  # fmt: skip

    def margins_dict(self, actuators: bool = False) -> list[dict]:
        """JSON-ready margins per input, or per rotor control (``actuators``): gain factors
        [-] and dB, phase [deg]."""
        out = []
        if actuators:
            names = self.analysis.input_names
            pairs = [(names[i], m) for i, m in self.actuator_margins.items()]
        else:
            pairs = list(zip(self.inputs.names, self.margins, strict=True))
        for name, m in pairs:
            out.append({
                "input": name,
                "gain_margin_lower": m.gain_margin_lower,
                "gain_margin_lower_db": finite_or_none(20 * np.log10(m.gain_margin_lower))
                if m.gain_margin_lower > 0 else None,
                "gain_margin_upper": finite_or_none(m.gain_margin_upper),
                "phase_margin_deg": finite_or_none(np.degrees(m.phase_margin)),
                "crossover_frequency": finite_or_none(m.crossover_frequency),
                "phase_crossovers": m.phase_crossovers.tolist(),
            })  # fmt: skip
        return out

    def to_dict(self, responses: bool = True) -> dict:
        """The JSON output of ``hoverlta control --format json`` (SI, rad)."""
        a = self.analysis
        sp = self.spec
        gust_k = 1  # the paper's lateral gust
        out = {
            "vehicle": a.vehicle.name,
            "payload_mass": a.vehicle.payload_mass,
            "units": "SI; angles and controls in radians",
            "model": sp.model,
            "input_set": sp.inputs if isinstance(sp.inputs, str) else list(sp.inputs),
            "states": list(STATES),
            "inputs": list(self.inputs.names),
            "disturbances": list(DISTURBANCES),
            "input_weights": {
                "rotor_inputs": a.input_names,
                "W": self.inputs.weights.tolist(),
            },  # fmt: skip
            "input_limits": dict(
                zip(self.inputs.names, self.inputs.limits.tolist(), strict=True)
            ),  # fmt: skip
            "rotor_limits": dict(
                zip(a.input_names, self.inputs.rotor_limits.tolist(), strict=True)
            ),  # fmt: skip
            "notes": list(self.inputs.notes),
            "uncontrollable": [{"state": st, "reason": why} for st, why in self.uncontrollable],
            "bandwidth": sp.bandwidth,
            "bandwidth_scale": self.bandwidth,
            "gust_limited": self.gust_limited,
            "A": self.A.tolist(),
            "B": self.B.tolist(),
            "E": self.E.tolist(),
            "Q": np.diag(self.Q).tolist(),
            "R": np.diag(self.R).tolist(),
            "K": self.K.tolist(),
            "closed_loop_poles": [[float(p.real), float(p.imag)] for p in self.poles],
            "controlled_poles": [[float(p.real), float(p.imag)] for p in self.kept_poles],
            "modes": self.modes(),
            "margins": self.margins_dict(),
            "actuator_margins": self.margins_dict(actuators=True),
            "coupling": self.coupling(),
            "hull_drag": {"drag_area": self.drag_area.tolist(), "note": self.drag_note},
            "gust_hold": self.gust_hold,
            "gust_check": self.steady_gust(gust_k, sp.gust_speed),
            "turbulence": None,
            "undefined": {
                "turbulence": "not computed: the Dryden Monte Carlo on the nonlinear model "
                "(hoverlta.analysis.control_simulation.turbulence_monte_carlo; hoverlta control "
                "--turbulence)"
            },
        }
        if responses:
            out["gust_response"] = [self.gust_response(k) for k in range(3)]
            out["discrete_gust"] = [self.discrete_gust(k) for k in range(3)]
        return out


def _mode_entry(ev: complex, dominant: str, controlled: bool, multiplicity: int) -> dict:
    """A closed-loop mode as :meth:`StationKeepingDesign.modes` lists it."""
    wn = float(abs(ev))
    return {
        "eigenvalue": [float(ev.real), float(ev.imag)],
        "natural_frequency": wn,
        "damping_ratio": float(-ev.real / wn) if wn > 0 else None,
        "period": float(2 * np.pi / ev.imag) if ev.imag > 0 else None,
        "dominant_state": dominant,
        "controlled": controlled,
        "multiplicity": multiplicity,
    }


def design_station_keeping(
    analysis: HoverAnalysis,
    spec: ControlSpec = DEFAULTS,
    calibration_vehicle: Vehicle | None = None,
    bandwidth: float | None = None,
) -> StationKeepingDesign:
    """Design the station-keeping LQR with integral action for one vehicle.

    Weights by Bryson's rule from ``spec``'s limits, at the bandwidth ``spec.bandwidth``
    asks for: Bryson's own (``"bryson"``), or the largest factor on it keeping the
    discrete gust within every actuator limit (``"gust_limited"``, :func:`_gust_limited`).

    Parameters
    ----------
    analysis : HoverAnalysis
    spec : ControlSpec
    calibration_vehicle : Vehicle, optional
        The vehicle at the payload the drag calibration refers to (default: the
        analysed one; the CLI passes the file's, full payload).
    bandwidth : float, optional
        Design at this bandwidth factor on Bryson's weights instead (:func:`_bryson`:
        velocities and yaw rate ``k^2``, positions and heading ``k^4``, integrals
        ``k^6``) [-].

    Returns
    -------
    StationKeepingDesign

    Raises
    ------
    ControlDesignError
        A mode no input can move, other than the horizontal states at zero rotor
        thrust (those are left out of the design: ``uncontrollable``).
    """
    inputs = control_inputs(analysis, spec)
    model = design_model(analysis, spec.model)
    b = model.B @ inputs.weights
    c = np.zeros((len(INTEGRATED), len(DESIGN_STATES)))
    for i, s in enumerate(INTEGRATED):
        c[i, DESIGN_STATES.index(s)] = 1.0
    aa, ba = integral_augment(model.A, b, c)
    ea = np.vstack([model.E, np.zeros((len(INTEGRATED), model.E.shape[1]))])
    kept, uncontrollable = _stabilisable_part(analysis, spec, aa, ba)
    cal, area, note = hull_drag(analysis, spec, calibration_vehicle)

    def solve(bandwidth: float) -> StationKeepingDesign:
        q, r = _bryson(spec, inputs, bandwidth)
        k = np.zeros((ba.shape[1], aa.shape[0]))
        k[:, kept], _ = lqr(aa[np.ix_(kept, kept)], ba[kept], q[np.ix_(kept, kept)], r)
        return StationKeepingDesign(
            analysis=analysis, spec=spec, inputs=inputs, model=model, A=aa, B=ba, E=ea, Q=q,
            R=r, K=k, drag_area=area, drag_note=note, calibration=cal,
            kept=None if kept.size == aa.shape[0] else kept, uncontrollable=uncontrollable,
            bandwidth=bandwidth,
        )  # fmt: skip

    if bandwidth is not None:
        if not (np.isfinite(bandwidth) and bandwidth > 0.0):
            raise ValueError(f"bandwidth factor must be positive and finite, got {bandwidth!r}")
        return solve(float(bandwidth))
    if spec.bandwidth != "gust_limited":
        return solve(1.0)
    return _gust_limited(solve, spec)


def _stabilisable_part(
    analysis: HoverAnalysis, spec: ControlSpec, aa: NDArray, ba: NDArray
) -> tuple[NDArray[np.intp], tuple[tuple[str, str], ...]]:
    """The states to design on and those left out with the reason.

    Every mode with ``Re >= 0`` must be movable (:func:`stabilizability`). When the
    rotors carry no thrust and the only modes no input moves are horizontal (velocity,
    position and their integrals, :data:`HORIZONTAL_STATES`), those states and all they
    drive are left out (:func:`driven_closure`); anything else is refused.

    Raises
    ------
    ControlDesignError
        Naming the states no input can stabilise.
    """
    everything = np.arange(aa.shape[0])
    bad = stabilizability(aa, ba)
    if not bad:
        return everything, ()
    names: list[str] = []
    for _, w in bad:
        for i in np.flatnonzero(w > 0.3 * w.max()):
            if STATES[i] not in names:
                names.append(STATES[i])
    thrust = np.abs(np.asarray(analysis.rotors.thrust, dtype=float))
    weight = abs(float(np.ravel(analysis.props.mass)[0])) * analysis.vehicle.g
    no_thrust = bool(np.all(thrust <= 1e-9 * weight))
    hint = f" ({NO_THRUST_REASON})" if no_thrust else ""
    refusal = ControlDesignError(
        f"{analysis.vehicle.name}: no input of {spec.inputs!r} can stabilise "
        f"{', '.join(names)}{hint}"
    )
    if not (no_thrust and set(names) <= set(HORIZONTAL_STATES)):
        raise refusal
    drop = driven_closure(aa, [STATES.index(n) for n in names])
    kept = np.setdiff1d(everything, drop)
    if not set(STATES[i] for i in drop) <= set(HORIZONTAL_STATES):
        raise refusal
    if stabilizability(aa[np.ix_(kept, kept)], ba[kept]):
        raise refusal
    return kept, tuple((STATES[i], NO_THRUST_REASON) for i in drop)


def _gust_limited(solve, spec: ControlSpec) -> StationKeepingDesign:
    """The largest bandwidth factor in :data:`BANDWIDTH_RANGE` whose design keeps the
    discrete gust along each axis within every actuator limit (bisection in ``log k``,
    :func:`largest_feasible`).

    The search measures the gust over ``max(spec.duration, 2 T)``; the design found is
    then checked over the full horizon of :meth:`StationKeepingDesign.discrete_gust` (a
    late peak as the integrators unwind), searching again below it on that horizon if it
    fails.
    """
    designs: dict[float, StationKeepingDesign] = {}

    def design(k: float) -> StationKeepingDesign:
        if k not in designs:
            designs[k] = solve(k)
        return designs[k]

    def worst(k: float, horizon: float | None) -> float:
        d = design(k)
        shares = [d.discrete_gust(ax, horizon=horizon)["peak_limit_fraction"] for ax in range(3)]
        return float(max(np.inf if x is None else x for x in shares))

    short = max(spec.duration, 2.0 * spec.discrete_duration)
    low, high = BANDWIDTH_RANGE
    k, _, n = largest_feasible(lambda x: worst(x, short), low, high)
    full = worst(k, None)
    if full > 1.0 and k > low:
        k, full, m = largest_feasible(lambda x: worst(x, None), low, k)
        n += m
    gusts = [design(k).discrete_gust(ax) for ax in range(3)]
    axis = int(np.argmax([g["peak_limit_fraction"] or np.inf for g in gusts]))
    info = {
        "bandwidth_scale": k,
        "weight_scales": {
            "velocities_and_yaw_rate": k**2,
            "positions_and_heading": k**4,
            "integrals": k**6,
        },  # fmt: skip
        "search": list(BANDWIDTH_RANGE),
        "evaluations": n,
        "design_gust": {
            "speed": spec.gust_speed,
            "duration": spec.discrete_duration,
            "axes": list(AXES),
        },  # fmt: skip
        "peak_limit_fraction": finite_or_none(full),
        "limiting_axis": AXES[axis],
        "within_limits": bool(full <= 1.0),
        "peak_position_error": max(g["peak_position_error"] for g in gusts),
        "peak_heading_error": max(g["peak"]["psi"] for g in gusts),
        # the slowest axis back; None if one is not back within its horizon, or drifts
        "return_time": None if any(g["return_time"] is None for g in gusts)
        else max(g["return_time"] for g in gusts),
        "drift": max((g["drift"]["peak"] for g in gusts if g["drift"] is not None),
                     default=None),
    }  # fmt: skip
    return replace(design(k), gust_limited=info)


_AXIS_STATES = {
    "longitudinal": ("u_DC", "x", "int_x"), "side": ("v_DC", "y", "int_y"),
    "vertical": ("w_DC", "h", "int_h"), "roll": ("p", "phi"), "pitch": ("q", "theta"),
    "yaw": ("r", "psi", "int_psi"),
}  # fmt: skip
_TABLE2_AXIS = {
    "longitudinal_cyclic": "longitudinal", "geared_collective": "vertical",
    "collective": "vertical", "differential_longitudinal_collective": "pitch",
    "lateral_cyclic": "side", "differential_lateral_collective": "roll",
    "differential_cyclic": "yaw",
}  # fmt: skip


def single_axis(design: StationKeepingDesign) -> StationKeepingDesign | None:
    """The design with each input closed on its own axis only (a decentralised controller).

    Each input keeps the gains on the states of its axis (surge: ``u_DC, x, int_x``;
    sway, heave and yaw likewise; roll: ``p, phi``; pitch: ``q, theta``) and drops the
    others. None where an input has no axis (per-rotor inputs, the file's mixings).
    """
    mask = np.zeros_like(design.K)
    for j, name in enumerate(design.inputs.names):
        axis = name[3:] if name[:3] in ("dc_", "cg_") else _TABLE2_AXIS.get(name)
        if axis not in _AXIS_STATES:
            return None
        for st in _AXIS_STATES[axis]:
            mask[j, STATES.index(st)] = 1.0
    return replace(design, K=design.K * mask)


def compare_input_sets(
    analysis: HoverAnalysis,
    spec: ControlSpec = DEFAULTS,
    calibration_vehicle: Vehicle | None = None,
    sets: tuple[str, ...] = INPUT_SETS,
) -> list[dict]:
    """The same requirements over several input sets, side by side.

    Per set: the number of inputs, the lateral gust held, the control used and the
    errors in the checked lateral gust (linear closed loop), the bandwidth factor and the
    lateral discrete gust's share of a limit, position error and return time (with
    ``spec.bandwidth == "gust_limited"`` each set's own search), the mean coupling share of
    its inputs, the smallest phase margin, and whether the inputs closed each on its
    own axis only (:func:`single_axis`) still stabilise and what lateral gust they
    hold; or why no design exists.
    """
    rows = []
    for name in sets:
        try:
            d = design_station_keeping(analysis, spec.with_inputs(name), calibration_vehicle)
        except ControlDesignError as exc:
            rows.append({"inputs": name, "design": None, "reason": str(exc)})
            continue
        resp = d.gust_response(1)
        discrete = d.discrete_gust(1)
        pm = [m.phase_margin for m in d.margins if np.isfinite(m.phase_margin)]
        coupling = d.coupling()
        axis_only = single_axis(d)
        axis_row = None
        if axis_only is not None:
            slow = float(np.max(axis_only.kept_poles.real))
            axis_row = {"stable": slow < 0.0, "slowest_pole": slow,
                        "lateral_gust_hold": axis_only.gust_hold["y"]["speed"]
                        if slow < 0.0 else None}  # fmt: skip
        rows.append({
            "inputs": name,
            "n_inputs": len(d.inputs.names),
            "single_axis_loops": axis_row,
            "lateral_gust_hold": d.gust_hold["y"]["speed"],
            "limited_by": d.gust_hold["y"]["limited_by"],
            "peak_limit_fraction": resp["peak_limit_fraction"],
            "rms_deflection": resp["rms_deflection"],
            "peak": resp["peak"],
            "mean_coupling": float(np.mean(list(coupling.values()))),
            "min_phase_margin_deg": float(np.degrees(min(pm))) if pm else None,
            "slowest_pole": float(np.max(d.kept_poles.real)),
            "bandwidth_scale": d.bandwidth,
            "discrete_gust": {k: discrete[k] for k in
                              ("peak_limit_fraction", "peak_position_error", "return_time")},
            "notes": list(d.inputs.notes),
        })  # fmt: skip
    return rows
