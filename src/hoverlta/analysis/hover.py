"""``hoverlta analyze``: trim, derivatives, models, modes and control power of one vehicle.

A :class:`HoverAnalysis` is a batch-of-one :func:`hoverlta.analysis.batch.evaluate`
plus what only one vehicle needs: names of states, inputs and rotors, mode
shapes with physical names, instant centers from the eigenvectors, and the
vehicle file's own mixings.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from hoverlta.analysis.batch import BatchResult, evaluate, vehicle_arrays
from hoverlta.analysis.mass import spring_cause, static_stability_warnings, undefined_frequencies
from hoverlta.analysis.rows import finite_or_none
from hoverlta.core.instant_center import InstantCenter
from hoverlta.core.linear_model import (
    ACCELERATIONS,
    CONTROLS,
    LAT_IDX,
    LATERAL,
    LON_IDX,
    LONGITUDINAL,
    STATES,
)
from hoverlta.core.mixing import MIXINGS, mixing_sensitivity
from hoverlta.core.modes import Mode, classify_modes, eigen_decomposition, instant_center_height
from hoverlta.core.rotor.trim import TrimError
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


def _clean_row(s: np.ndarray) -> dict[str, float]:
    """Accelerations by name, with rounding noise (< 1e-12 of the row's largest) as 0."""
    tiny = 1e-12 * float(np.max(np.abs(s[:6])))
    return {key: (0.0 if abs(s[i]) <= tiny else float(s[i])) for key, i in ACCELERATIONS.items()}


def _axis_states(axis: str) -> tuple[str, ...]:
    return {"longitudinal": LONGITUDINAL, "lateral": LATERAL, "coupled": STATES}[axis]


@dataclass(frozen=True)
class HoverAnalysis:
    """The hover analysis of one vehicle (SI units, radians).

    Attributes
    ----------
    vehicle : Vehicle
    batch : BatchResult
        The batch-of-one result; index ``[0]`` and rotors ``[:n]``.
    """

    vehicle: Vehicle
    batch: BatchResult

    @property
    def n(self) -> int:
        """Number of rotors [-]."""
        return len(self.vehicle.rotors)

    @property
    def input_names(self) -> list[str]:
        """Per-rotor inputs, ``"<rotor>_collective"`` etc.: one naming for the JSON, the
        python-control export (which allows no dots), mixing design and responses."""
        return [f"{r}_{c}" for r in self.vehicle.rotor_names for c in CONTROLS]

    def _ab(self, model: str, axis: str):
        m = getattr(self.batch, model)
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
    def modes(self) -> list[ModeResult]:
        """Named modes of the paper's longitudinal and lateral models."""
        out = []
        for axis in ("longitudinal", "lateral"):
            a, _ = self._ab("paper", axis)
            lam, vec = eigen_decomposition(a)
            out += [ModeResult(axis, m) for m in classify_modes(lam, vec, axis=axis, A=a)]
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
        """Initial accelerations per unit mixing [m/s^2/rad, rad/s^2/rad] (Table 2)."""
        b = self.batch
        out: dict[str, dict[str, float] | None] = {}
        for k, name in enumerate(MIXINGS):
            if not b.mixing_available[0, k]:
                out[name] = None
                continue
            out[name] = _clean_row(b.sensitivity[0, k])
        for name, vec in self.user_mixings().items():
            w = np.zeros((1, 1, b.mixing_weights.shape[2], 3))
            w[0, 0, : self.n] = vec
            out[name] = _clean_row(mixing_sensitivity(b.paper.B, w)[0, 0])
        return out

    def user_mixings(self) -> dict[str, np.ndarray]:
        """The vehicle file's mixings as per-rotor weights (n, 3) [rad per unit]."""
        return self.vehicle.mixing_weights()

    def mixing_weights(self) -> dict[str, np.ndarray | None]:
        """Per-rotor weights of every named mixing (n, 3) [rad per unit]."""
        b = self.batch
        out: dict[str, np.ndarray | None] = {}
        for k, name in enumerate(MIXINGS):
            out[name] = b.mixing_weights[0, k, : self.n] if b.mixing_available[0, k] else None
        out.update(self.user_mixings())
        return out

    def trim(self) -> list[dict]:
        """Per-rotor trim: thrust [N], collective [rad], torque-trim cyclic [rad]."""
        b, n = self.batch, self.n
        return [
            {
                "rotor": r.name,
                "thrust": float(b.thrust[0, i]),
                "collective": float(b.rotor.theta0[0, i]),
                "longitudinal_cyclic": float(b.torque_trim_cyclic[0, i]),
                "C_T": float(b.rotor.C_T[0, i]),
                "torque": float(b.rotor.torque[0, i]),
                "shaft_power": float(b.rotor.shaft_power[0, i]),
            }
            for i, r in zip(range(n), self.vehicle.rotors, strict=True)
        ]

    def rotor_derivatives(self) -> list[dict]:
        """Per-rotor hover state and the six derivatives (SI)."""
        s = self.batch.rotor
        keys = ("thrust", "C_T", "theta0", "induced_velocity", "C_Q", "torque",
                "induced_power", "shaft_power", "T_theta0", "T_w", "T_Omega", "Q_theta0",
                "Q_w", "Q_Omega")  # fmt: skip
        return [
            {"rotor": r.name, **{k: float(getattr(s, k)[0, i]) for k in keys}}
            for i, r in enumerate(self.vehicle.rotors)
        ]

    def max_thrust(self) -> dict[str, float | None]:
        """Maximum total rotor thrust from installed power (Table 1) [N]."""
        b = self.batch
        return {
            "untrimmed": float(b.max_thrust_untrimmed[0]),
            "trimmed": finite_or_none(float(b.max_thrust_trimmed["shared"][0])),
            "trimmed_independent": finite_or_none(float(b.max_thrust_trimmed["independent"][0])),
            "trimmed_model": "shared (cross-shafted power pool); see trimmed_independent",
        }

    def warnings(self) -> list[str]:
        """Physical warnings about the vehicle (not input errors), as ``hoverlta mass``
        gives them: static instability in pitch or roll."""
        return static_stability_warnings(self.batch.props, 0)

    def to_dict(self) -> dict:
        """The JSON output contract of ``hoverlta analyze --format json`` (SI, rad)."""
        p = self.batch.props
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
            "rotor_model": self.batch.arrays.rotor_model,
            "dc_convention": self.batch.arrays.dc_convention,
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
        p, v = self.batch.props, self.vehicle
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
        The vehicle cannot be trimmed; a :class:`~hoverlta.model.errors.VehicleError`
        naming ``rotors[i]`` when a rotor's blade cannot give its trim thrust.
    """
    try:
        batch = evaluate(vehicle_arrays([vehicle], rotor_model), in_plane=in_plane)
    except TrimError as exc:
        i = int(exc.index[-1]) if exc.index else 0
        name = vehicle.rotors[i].name if i < len(vehicle.rotors) else "?"
        detail = re.sub(r" ?\(element \([^)]*\), ", " (", str(exc))
        raise problem(f"rotors[{i}]", f"rotor {name!r} cannot give its trim thrust in hover: "
                      f"{detail}; a larger rotor_speed, diameter or solidity gives more",
                      vehicle.name) from None  # fmt: skip
    if not bool(batch.trim_feasible[0]):
        raise ValueError(
            f"{vehicle.name}: the rotors cannot trim the pitching moment about the CG "
            "(their positions give no pitch control, or the CB is off the CG)"
        )
    return HoverAnalysis(vehicle=vehicle, batch=batch)


__all__ = ["HoverAnalysis", "ModeResult", "analyze", "derivative_name", "LON_IDX", "LAT_IDX"]
