"""``hoverlta analyze``: trim, derivatives, models, modes and control power of one vehicle.

A :class:`HoverAnalysis` is the one hover analysis, :func:`hoverlta.core.hover.evaluate`,
on a batch of one vehicle (what a sweep runs on its variants), plus what only
one vehicle needs, each computed on first use: names of states, inputs and
rotors, the torque-trim cyclic, mode shapes with physical names, instant
centers from the eigenvectors, the maximum thrusts, the coupled 8-state model
and the vehicle file's own mixings.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from hoverlta.analysis.batch import vehicle_arrays
from hoverlta.analysis.mass import spring_cause, static_stability_warnings, undefined_frequencies
from hoverlta.analysis.rows import finite_or_none
from hoverlta.core.hover import COLLECTIVE, NO_TRIM, OK, POWER, REASONS, HoverBatch, evaluate
from hoverlta.core.hover import coupled_model as _coupled_model
from hoverlta.core.linear_model import (
    ACCELERATIONS,
    CONTROLS,
    LATERAL,
    LONGITUDINAL,
    STATES,
    HoverModel,
)
from hoverlta.core.max_thrust import trimmed_max_thrusts
from hoverlta.core.mixing import MIXINGS, sensitivity_table, weights_mixing
from hoverlta.core.mode_motion import InstantCenter, instant_center_height
from hoverlta.core.modes import Mode, classify_modes, eigen_decomposition
from hoverlta.core.paper_modes import AxisModes, axis_mode_list, paper_modes
from hoverlta.core.rotor.coefficients import COLLECTIVE_LIMITS, reachable_thrust_coefficients
from hoverlta.core.rotor.state import RotorHoverState
from hoverlta.core.trim import torque_trim_cyclic
from hoverlta.core.vehicle_arrays import VariantBlock
from hoverlta.model.errors import problem
from hoverlta.model.vehicle import Vehicle

_FORCE = {"u": "X", "v": "Y", "w": "Z", "p": "L", "q": "M", "r": "N"}
_SUB = {"u_DC": "u", "v_DC": "v", "w_DC": "w", "p": "p", "q": "q", "r": "r", "phi": "phi",
        "theta": "theta"}  # fmt: skip


def derivative_name(row_state: str, col_state: str) -> str:
    """Name of the normalised derivative ``d(row_state')/d(col_state)``, e.g. ``Z_w``."""
    return f"{_FORCE[_SUB[row_state]]}_{_SUB[col_state]}"


@dataclass(frozen=True)
class ModeResult:
    """One named mode of one axis, for tables and JSON."""

    axis: str
    mode: Mode

    def to_dict(self) -> dict:
        """JSON-ready mode (SI, rad): eigenvalue ``[re, im]`` [1/s]; ``None`` where undefined."""
        m = self.mode
        return {
            "axis": self.axis,
            "name": m.name,
            "eigenvalue": [float(m.eigenvalue.real), float(m.eigenvalue.imag)],
            "natural_frequency": finite_or_none(m.natural_frequency),
            "damping_ratio": finite_or_none(m.damping_ratio),
            "period": finite_or_none(m.period) if m.is_oscillatory else None,
            "time_constant": None
            if (m.is_oscillatory or m.at_origin)
            else finite_or_none(m.time_constant),
            "at_origin": bool(m.at_origin),
            "oscillatory": bool(m.is_oscillatory),
            "dominant_state": m.dominant_state,
            "shape": {
                s: [float(c.real), float(c.imag)]
                for s, c in zip(_axis_states(self.axis), m.eigenvector, strict=True)
            },
        }


def _axis_states(axis: str) -> tuple[str, ...]:
    return {"longitudinal": LONGITUDINAL, "lateral": LATERAL, "coupled": STATES}[axis]


@dataclass(frozen=True)
class HoverAnalysis:
    """The hover analysis of one vehicle (SI units, radians).

    Attributes
    ----------
    vehicle : Vehicle
    batch : HoverBatch
        The hover analysis as a batch of one: per-vehicle arrays ``(1,)``,
        per-rotor arrays rotor-major ``(n, 1)``.
    in_plane : bool
        Whether the coupled model has the rotors' in-plane terms.
    """

    vehicle: Vehicle
    batch: HoverBatch
    in_plane: bool = False

    @property
    def n(self) -> int:
        """Number of rotors [-]."""
        return len(self.vehicle.rotors)

    @property
    def props(self):
        """Mass properties and dynamic centers (:class:`~hoverlta.core.mass_properties.
        MassProperties`, arrays of shape (1,))."""
        return self.batch.props

    @property
    def rotor_model(self) -> str:
        """The rotor inflow model used, ``"annular"`` or ``"uniform"``."""
        return self.batch.block.a.rotor_model

    @cached_property
    def rotors(self) -> RotorHoverState:
        """The rotors at their trim thrusts, one entry per rotor (arrays of shape (n,))."""
        r = self.batch.rotor
        return RotorHoverState(**{k: np.asarray(v)[:, 0] for k, v in vars(r).items()})

    @property
    def input_names(self) -> list[str]:
        """Per-rotor inputs, ``"<rotor>_collective"`` etc.: one naming for the JSON, the
        python-control export (which allows no dots), mixing design and responses."""
        return [f"{r}_{c}" for r in self.vehicle.rotor_names for c in CONTROLS]

    @cached_property
    def _paper(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        return {}

    def _paper_a(self, axis: str) -> np.ndarray:
        """``A`` of the paper's longitudinal or lateral model (the modes need no ``B``)."""
        if axis in self._paper:
            return self._paper[axis][0]
        return self.batch.model.state_matrix(axis)[0]

    def _paper_ab(self, axis: str) -> tuple[np.ndarray, np.ndarray]:
        if axis not in self._paper:
            a, b = getattr(self.batch.model, "full" if axis == "coupled" else axis)
            self._paper[axis] = (a[0], b[0][:, : 3 * self.n])
        return self._paper[axis]

    @cached_property
    def coupled_model(self) -> HoverModel:
        """The coupled 8-state model (:func:`hoverlta.core.hover.coupled_model`), batch of one."""
        return _coupled_model(self.batch, in_plane=self.in_plane)

    def _ab(self, model: str, axis: str):
        if model == "paper":
            return self._paper_ab(axis)
        m = self.coupled_model
        a, b = (
            (m.longitudinal if axis == "longitudinal" else m.lateral)
            if axis != "coupled"
            else (m.A, m.B)
        )
        return a[0], b[0][:, : 3 * self.n]

    def state_space(self, axis: str, model: str = "paper") -> tuple[np.ndarray, np.ndarray]:
        """``(A, B)`` of ``axis`` ("longitudinal", "lateral" or "coupled")."""
        return self._ab(model, axis)

    def to_control(self, axis: str = "longitudinal", model: str = "paper"):
        """The linear model as a python-control ``StateSpace`` with signal names.

        Parameters
        ----------
        axis : {"longitudinal", "lateral", "coupled"}
        model : {"paper", "coupled"}
            The paper's simplified model (Eqs. 8-9) or the coupled one.

        Returns
        -------
        control.StateSpace
            States named as in :data:`~hoverlta.core.linear_model.STATES`, inputs
            :attr:`input_names` (``"<rotor>_collective"`` etc.) [rad],
            outputs equal to the states (SI, rad).
        """
        import control  # python-control: export and cross-checks

        a, b = self.state_space(axis, model)
        states = list(_axis_states(axis))
        n = a.shape[0]
        return control.ss(
            a, b, np.eye(n), np.zeros((n, b.shape[1])), states=states,
            inputs=self.input_names, outputs=states,
            name=self.model_name(axis, model),
        )  # fmt: skip

    def model_name(self, axis: str = "longitudinal", model: str = "paper") -> str:
        """A distinct name for each exported model: ``<vehicle>_<model>_<axis>``.

        ``<axis>`` is ``longitudinal``, ``lateral`` or ``8state`` (both axes together),
        ``<model>`` is ``paper`` (Eqs. 8-9) or ``coupled``; characters other than letters,
        digits and ``_`` in the vehicle's name become ``_`` (python-control allows no dots).
        """
        if axis not in ("longitudinal", "lateral", "coupled"):
            raise ValueError(f"axis must be longitudinal, lateral or coupled, got {axis!r}")
        if model not in ("paper", "coupled"):
            raise ValueError(f"model must be paper or coupled, got {model!r}")
        vehicle = re.sub(r"\W", "_", self.vehicle.name, flags=re.ASCII)
        return f"{vehicle}_{model}_{'8state' if axis == 'coupled' else axis}"

    @cached_property
    def paper_modes(self) -> dict[str, AxisModes]:
        """The paper's models' modes as a sweep has them (roots, slots, names), per axis."""
        return paper_modes(self.batch.model, np.ones(1, dtype=bool))

    @cached_property
    def modes(self) -> list[ModeResult]:
        """Named modes of the paper's longitudinal and lateral models."""
        out = []
        for axis, am in self.paper_modes.items():
            out += [ModeResult(axis, m) for m in axis_mode_list(am, self._paper_a(axis))]
        return out

    @cached_property
    def coupled_modes(self) -> list[ModeResult]:
        """Named modes of the coupled 8-state model (no simplifications)."""
        a, _ = self._ab("coupled", "coupled")
        lam, vec = eigen_decomposition(a)
        return [ModeResult("coupled", m) for m in classify_modes(lam, vec, axis="coupled", A=a)]

    def oscillation_pivots(self) -> dict[str, tuple[Mode, InstantCenter] | None]:
        """Per axis, the oscillatory mode and its instant center from the eigenvector.

        Each axis' 3x3 block (the DC velocity is an integrator) has at most one
        conjugate pair, so at most one oscillatory mode.

        Returns
        -------
        dict
            ``"longitudinal"``, ``"lateral"`` -> (mode, :class:`InstantCenter`:
            height above the DC [m] and ``Im/Re`` of the ratio [-]), or None.
        """
        out: dict[str, tuple[Mode, InstantCenter] | None] = {"longitudinal": None,
                                                             "lateral": None}  # fmt: skip
        for mr in self.modes:
            if mr.mode.is_oscillatory and out[mr.axis] is None:
                args = (0, 2, +1.0) if mr.axis == "longitudinal" else (0, 1, -1.0)
                out[mr.axis] = (mr.mode, instant_center_height(mr.mode.eigenvector, *args))
        return out

    def instant_centers_from_modes(self) -> dict[str, float | None]:
        """Height of each oscillatory mode's instant center above its DC [m]."""
        return {axis: None if p is None else finite_or_none(float(p[1].height))
                for axis, p in self.oscillation_pivots().items()}  # fmt: skip

    def derivatives(self) -> dict[str, float]:
        """Nonzero normalised stability derivatives of the paper's models (A entries)."""
        out = {}
        for axis, states in (("longitudinal", LONGITUDINAL), ("lateral", LATERAL)):
            a, _ = self._ab("paper", axis)
            for i, si in enumerate(states):
                if si in ("theta", "phi"):
                    continue
                for j, sj in enumerate(states):
                    if a[i, j] != 0.0:
                        out[derivative_name(si, sj)] = float(a[i, j])
        return out

    def control_sensitivity(self) -> dict[str, dict[str, float] | None]:
        """Initial accelerations per unit mixing [m/s^2/rad, rad/s^2/rad] (Table 2), of
        the Table 2 mixings (None where the layout cannot form one) and the file's own."""
        return self._control_sensitivity

    @cached_property
    def _control_sensitivity(self) -> dict[str, dict[str, float] | None]:
        mixings = self.batch.mixings
        formed = [k for k in MIXINGS if mixings[k].available.ravel()[0]]
        user = self.user_mixings()
        table = sensitivity_table(self.batch.model.controls,
                                  [mixings[k] for k in formed]
                                  + [weights_mixing(w) for w in user.values()])  # fmt: skip
        rows = table[:, :, 0].tolist()  # one vehicle: all mixings' floats at once
        out: dict[str, dict[str, float] | None] = dict.fromkeys(MIXINGS)
        for name, row in zip(formed + list(user), rows, strict=True):
            out[name] = dict(zip(ACCELERATIONS, row, strict=True))
        return out

    def user_mixings(self) -> dict[str, np.ndarray]:
        """The vehicle file's mixings as per-rotor weights (n, 3) [rad per unit]."""
        return self.vehicle.mixing_weights()

    def mixing_weights(self) -> dict[str, np.ndarray | None]:
        """Per-rotor weights of every named mixing (n, 3) [rad per unit]."""
        out: dict[str, np.ndarray | None] = {}
        for name in MIXINGS:
            m = self.batch.mixings[name]
            w = m.per_rotor(self.batch.active)[: self.n, :, 0]
            out[name] = w if bool(np.ravel(m.available)[0]) else None
        out.update(self.user_mixings())
        return out

    @cached_property
    def torque_trim_cyclic(self) -> np.ndarray:
        """Longitudinal cyclic per rotor that cancels the unbalanced rotor torque [rad]."""
        b, r = self.batch, self.rotors
        return torque_trim_cyclic(b.x[:, 0], b.y[:, 0], b.z[:, 0], r.thrust,
                                  b.spin[:, 0] * r.torque)  # fmt: skip

    def trim(self) -> list[dict]:
        """Per-rotor trim: thrust [N], collective [rad], torque-trim cyclic [rad]."""
        r, b1 = self.rotors, self.torque_trim_cyclic
        return [
            {
                "rotor": rotor.name,
                "thrust": float(r.thrust[i]),
                "collective": float(r.theta0[i]),
                "longitudinal_cyclic": float(b1[i]),
                "C_T": float(r.C_T[i]),
                "torque": float(r.torque[i]),
                "shaft_power": float(r.shaft_power[i]),
                "torque_power": float(r.torque_power[i]),
                "torque_figure_of_merit": float(r.torque_figure_of_merit[i]),
            }
            for i, rotor in enumerate(self.vehicle.rotors)
        ]

    def rotor_derivatives(self) -> list[dict]:
        """Per-rotor hover state and the six derivatives (SI)."""
        s = self.rotors
        keys = ("thrust", "C_T", "theta0", "induced_velocity", "C_Q", "torque",
                "induced_power", "shaft_power", "torque_power", "torque_figure_of_merit",
                "T_theta0", "T_w", "T_Omega", "Q_theta0", "Q_w", "Q_Omega")  # fmt: skip
        return [
            {"rotor": r.name, **{k: float(getattr(s, k)[i]) for k in keys}}
            for i, r in enumerate(self.vehicle.rotors)
        ]

    def power(self) -> dict:
        """The rotors' power in hover, both estimates and which one sets the limits [W].

        ``shaft_power``: installed power drawn, momentum theory with the file's
        figure of merit and transmission efficiency (``T v_i / (FM eta)``), the power
        behind the thrust limits (:meth:`max_thrust`, Table 1) and the installed-power
        check. ``torque_power``: the blade-element torque times the rotor speed
        (``Q Omega``, induced plus profile drag), which the yaw trim and the torque
        derivatives use; ``torque_figure_of_merit`` = ``sum T v_i / sum Q Omega``, the
        figure of merit that torque implies, beside the file's ``figure_of_merit``.
        """
        r, v = self.rotors, self.vehicle
        induced, torque_p = float(np.sum(r.induced_power)), float(np.sum(r.torque_power))
        fm = sorted({rotor.figure_of_merit for rotor in v.rotors})
        fm_t = induced / torque_p if torque_p else 0.0
        given = f"{fm[0]:.3g}" if len(fm) == 1 else ", ".join(f"{f:.3g}" for f in fm)
        return {
            "shaft_power": float(np.sum(r.shaft_power)),
            "torque_power": torque_p,
            "torque_figure_of_merit": fm_t,
            "figure_of_merit": fm[0] if len(fm) == 1 else fm,
            "note": f"thrust limits and the power check use the shaft power (figure of merit "
            f"{given} from the file); the blade-element torque implies a figure of merit of "
            f"{fm_t:.3f}",
            "limits_from": "shaft_power",
            "model": "the installed power drawn (shaft_power, momentum theory with the "
            "file's figure of merit and transmission efficiency) sets the thrust limits and "
            "the power check; torque_power is the blade-element torque times the rotor "
            "speed (induced + profile), used for the yaw trim and the torque derivatives",
        }

    def max_thrust(self) -> dict[str, float | None]:
        """Maximum total rotor thrust from installed power (Table 1) [N]."""
        return self._max_thrust

    @cached_property
    def trimmed_max_thrusts(self) -> dict[str, np.ndarray]:
        """Trimmed maximum thrusts, ``"shared"`` and ``"independent"`` power, shape (1,) [N]
        (NaN: no trim; :func:`hoverlta.core.max_thrust.trimmed_max_thrusts`)."""
        return trimmed_max_thrusts(self.batch.block.a, np.zeros(1, dtype=np.intp))

    @cached_property
    def _max_thrust(self) -> dict[str, float | None]:
        b = self.batch
        trimmed = self.trimmed_max_thrusts
        return {
            "untrimmed": float(b.max_thrust_untrimmed[0]),
            "trimmed": finite_or_none(float(trimmed["shared"][0])),
            "trimmed_independent": finite_or_none(float(trimmed["independent"][0])),
            "trimmed_model": "shared (cross-shafted power pool); see trimmed_independent",
        }

    def warnings(self) -> list[str]:
        """Physical warnings about the vehicle (not input errors), as ``hoverlta mass``
        gives them: static instability in pitch or roll."""
        return static_stability_warnings(self.props, 0)

    def to_dict(self) -> dict:
        """The JSON output contract of ``hoverlta analyze --format json`` (SI, rad)."""
        p = self.props
        dc = p
        lon_dc = dc.longitudinal_position[0].tolist()
        lat_dc = dc.lateral_position[0].tolist()
        ic_modes = self.instant_centers_from_modes()

        def above(pos, h):
            return None if h is None or not np.isfinite(h) else [pos[0], 0.0, pos[2] - h]

        state_space = {}
        for axis, states in (("longitudinal", LONGITUDINAL), ("lateral", LATERAL)):
            a, bm = self.state_space(axis)
            state_space[axis] = {
                "states": list(states),
                "inputs": self.input_names,
                "A": a.tolist(),
                "B": bm.tolist(),
            }
        a8, b8 = self.state_space("coupled", "coupled")
        state_space["coupled"] = {
            "states": list(STATES),
            "inputs": self.input_names,
            "A": a8.tolist(),
            "B": b8.tolist(),
        }
        return {
            "vehicle": self.vehicle.name,
            "units": "SI; angles and controls in radians",
            "rotor_model": self.rotor_model,
            "dc_convention": self.batch.block.a.dc_convention,
            "payload_mass": self.vehicle.payload_mass,
            "beta": float(p.beta[0]),
            "Z_A": float(p.Z_A[0]),
            "trim": self.trim(),
            "rotors": self.rotor_derivatives(),
            "derivatives": self.derivatives(),
            "omega_theta": float(p.omega_theta[0]),
            "omega_phi": float(p.omega_phi[0]),
            "modes": [m.to_dict() for m in self.modes],
            "coupled_modes": [m.to_dict() for m in self.coupled_modes],
            "control_sensitivity": self.control_sensitivity(),
            "mixings": {
                k: (None if v is None else v.tolist()) for k, v in self.mixing_weights().items()
            },
            "dynamic_center": {
                "longitudinal": lon_dc,
                "lateral": lat_dc,
                "frame": "body axes from the CG, x fwd, y right, z down [m]",
            },
            "instant_center": {
                "longitudinal": above(lon_dc, float(p.Z_IC[0])),
                "lateral": above(lat_dc, float(p.Z_IC_lateral[0])),
                "from_eigenvectors": {
                    "longitudinal": above(lon_dc, ic_modes["longitudinal"]),
                    "lateral": above(lat_dc, ic_modes["lateral"]),
                },
                "frame": "body axes from the CG [m]; closed form -Z_A/(M' omega^2) above the DC",
            },
            "state_space": state_space,
            "max_thrust": self.max_thrust(),
            "power": self.power(),
            "warnings": self.warnings(),
            "undefined": self.undefined(),
        }

    def undefined(self) -> dict[str, str]:
        """Why a figure of :meth:`to_dict` is null: JSON path -> reason.

        The undamped frequencies and closed-form instant centers without a
        positive attitude spring, the eigenvector instant centers without an
        oscillatory mode, the trimmed maximum thrusts the rotors cannot trim and
        the Table 2 mixings the layout cannot form. (Modes' period, damping ratio
        and time constant are null by their definition: a real root has no
        period, an oscillation no time constant, a root at the origin neither.)
        """
        p, v = self.props, self.vehicle
        out: dict[str, str] = {}
        why = undefined_frequencies(p, v)
        springs = {"pitch": float(p.pitch_stiffness[0]), "roll": float(p.roll_stiffness[0])}
        closed = {"longitudinal": float(p.Z_IC[0]), "lateral": float(p.Z_IC_lateral[0])}
        for axis, what, omega in (("longitudinal", "pitch", "omega_theta"),
                                  ("lateral", "roll", "omega_phi")):  # fmt: skip
            if what in why and not np.isfinite(float(getattr(p, omega)[0])):
                out[omega] = why[what]
            if not np.isfinite(closed[axis]):
                out[f"instant_center.{axis}"] = why.get(what, f"no {what} frequency")
        for axis, h in self.instant_centers_from_modes().items():
            if h is not None:
                continue
            what = "pitch" if axis == "longitudinal" else "roll"
            if self.oscillation_pivots()[axis] is None:
                cause = spring_cause(what, springs[what], v)
                out[f"instant_center.from_eigenvectors.{axis}"] = f"no oscillatory {axis} mode" + (
                    "" if cause is None else f" ({cause})"
                )
            else:
                out[f"instant_center.from_eigenvectors.{axis}"] = (
                    f"the {axis} oscillation's eigenvector has no {what} rate"
                )
        thrust = self.max_thrust()
        for key, model in (("trimmed", "shared"), ("trimmed_independent", "independent")):
            if thrust[key] is None:
                out[f"max_thrust.{key}"] = (
                    f"no rotor thrusts within the installed power ({model} power) balance the "
                    "moments about the CG"
                )
        for name, resp in self.control_sensitivity().items():
            if resp is None:
                out[f"control_sensitivity.{name}"] = "the rotor layout cannot form this mixing"
                out[f"mixings.{name}"] = "the rotor layout cannot form this mixing"
        return out


def analyze(
    vehicle: Vehicle, rotor_model: str | None = None, in_plane: bool = False
) -> HoverAnalysis:
    """Analyse one vehicle in hover.

    Parameters
    ----------
    vehicle : Vehicle
    rotor_model : {"annular", "uniform"}, optional
        Override of the vehicle file's rotor model.
    in_plane : bool
        Include rotor in-plane (flapping) terms in the coupled model.

    Returns
    -------
    HoverAnalysis

    Raises
    ------
    ValueError
        The vehicle cannot be trimmed (or its numbers are not physical); a
        :class:`~hoverlta.model.errors.VehicleError` naming ``rotors[i]`` when a
        rotor's blade cannot give its trim thrust.
    """
    a = vehicle_arrays([vehicle], rotor_model)
    with np.errstate(all="ignore"):
        batch = evaluate(VariantBlock(a, slice(0, 1)))
    status = int(batch.status[0])
    if status == NO_TRIM:
        raise ValueError(
            f"{vehicle.name}: the rotors cannot trim the pitching moment about the CG "
            "(their positions give no pitch control, or the CB is off the CG)"
        )
    if status == COLLECTIVE:
        raise _unreachable_thrust(vehicle, batch)
    if status not in (OK, POWER):
        raise ValueError(f"{vehicle.name}: {REASONS[status]}")
    return HoverAnalysis(vehicle=vehicle, batch=batch, in_plane=in_plane)


def _unreachable_thrust(vehicle: Vehicle, batch: HoverBatch) -> Exception:
    """The error for the first rotor no collective within the limits trims (``rotors[i]``)."""
    i = int(np.flatnonzero(batch.active[:, 0] & ~batch.trimmed[:, 0])[0])
    r, a = vehicle.rotors[i], batch.block.a
    law = a.twist_law
    blade = dict(solidity=r.solidity, lift_slope=r.lift_slope, twist_law=law,
                 twist=None if law == "tabulated" else r.twist,
                 twist_table_x=a.twist_table_x,
                 twist_table=None if a.twist_table is None else a.twist_table[0, i])  # fmt: skip
    lo, hi = reachable_thrust_coefficients(model=a.rotor_model, **blade)
    c, thrust = float(batch.rotor.C_T[i, 0]), float(batch.rotor.thrust[i, 0])
    return problem(
        f"rotors[{i}]",
        f"rotor {r.name!r} cannot give its trim thrust in hover: rotor trim failed for "
        f"thrust T = {thrust:.6g} N: no collective within limits [{COLLECTIVE_LIMITS[0]:g}, "
        f"{COLLECTIVE_LIMITS[1]:g}] rad gives C_T = {c:.6g} ({a.rotor_model} inflow): the "
        f"reachable range there is [{float(lo):.6g}, {float(hi):.6g}]; a larger "
        "rotor_speed, diameter or solidity gives more",
        vehicle.name,
    )


__all__ = ["HoverAnalysis", "ModeResult", "analyze", "derivative_name"]
