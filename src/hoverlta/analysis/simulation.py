"""A vehicle flies a scenario in the nonlinear 6-DOF model: plan, run, summarise.

Three steps, each usable alone (``hoverlta simulate`` chains them; the station-
keeping control of issue 15 uses :func:`plan_scenario` and :func:`fly_plan` to
fly its turbulence Monte Carlo):

:func:`plan_scenario`
    A vehicle and a validated scenario file (:mod:`hoverlta.model.scenario`)
    become a :class:`ScenarioPlan`: the trimmed nonlinear vehicle
    (:func:`hoverlta.analysis.nonlinear.build_nonlinear`), the initial states
    (trim plus the file's offsets), the per-rotor control offsets from trim at
    every step (the mixings resolved by the linear analysis' names,
    :meth:`~hoverlta.analysis.hover.HoverAnalysis.mixing_weights`), the rotor
    failure times, and the wind (steady + 1-cosine gusts + Dryden turbulence,
    :mod:`hoverlta.core.wind`), one run per turbulence seed. Names the vehicle
    does not have are refused with the field path (exit 2 on the command line).
:func:`fly_plan`
    Integrates all runs at once with :func:`hoverlta.core.nonlinear.simulate.simulate`,
    in pieces of time (the state at the end of a piece starts the next), so that
    memory is bounded by the output samples kept and a progress callback can
    report. Peaks and limit counts are taken at every step; the histories are
    kept every ``output_step``.
:class:`SimulationResult`
    Time histories (``outputs``: position, body velocities and rates, Euler
    angles; the states, controls, rotor thrust and power, wind), a
    :class:`RunSummary` per run (peaks from trim and their times, final values,
    settling times, limits hit) and, for several runs, the Monte Carlo
    statistics; ``to_dict()`` is the JSON summary, ``history_columns()`` the
    table written as Parquet and CSV.

:func:`simulate_scenario` does all three. SI units and radians throughout;
positions north-east-down from the trim point, attitudes from the earth axes.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.rows import finite_or_none
from hoverlta.core import wind as wind_model
from hoverlta.model.errors import FieldProblem
from hoverlta.model.scenario import InputSection, ScenarioError, ScenarioFile, controller_spec
from hoverlta.model.vehicle import Vehicle

__all__ = [
    "LINEAR_OUTPUTS",
    "OUTPUTS",
    "OUTPUT_KINDS",
    "Progress",
    "RunSummary",
    "ScenarioPlan",
    "SimulationResult",
    "control_history",
    "fly_plan",
    "plan_scenario",
    "simulate_scenario",
]

FloatArray = NDArray[np.float64]

#: Outputs derived from the state at every kept sample (SI: m, m/s, rad/s, rad).
OUTPUTS: tuple[str, ...] = ("north", "east", "down", "u", "v", "w", "p", "q", "r",
                            "roll", "pitch", "yaw")  # fmt: skip
#: Kind of each output (display units).
OUTPUT_KINDS: dict[str, str] = {
    **dict.fromkeys(("north", "east", "down"), "length"),
    **dict.fromkeys(("u", "v", "w"), "speed"),
    **dict.fromkeys(("p", "q", "r"), "angular_velocity"),
    **dict.fromkeys(("roll", "pitch", "yaw"), "angle"),
}
#: Outputs compared with the linear model (independent of the reference point: the linear
#: model's velocities are the dynamic centres').
LINEAR_OUTPUTS: tuple[str, ...] = ("roll", "pitch", "yaw", "p", "q", "r")
_LINEAR_NAMES = {"roll": "phi", "pitch": "theta", "yaw": "psi", "p": "p", "q": "q", "r": "r"}
_SI_UNIT = {"length": "m", "speed": "m/s", "angular_velocity": "rad/s", "angle": "rad"}
#: Deviations below these are no motion, for settling times [SI unit of the kind].
_STILL = {"length": 1e-3, "speed": 1e-4, "angular_velocity": 1e-6, "angle": 1e-5}
#: Settling band: this fraction of an output's largest deviation from its final value [-].
SETTLING_BAND = 0.05
#: An output is settled if it stays in its band over at least this last fraction of the run.
SETTLED_TAIL = 0.1
#: A rotor is at a limit where its thrust or power is within this fraction of it [-].
LIMIT_RTOL = 1e-3
#: Values kept per piece of the integration (bounds the memory of a piece) [-].
PIECE_VALUES = 4_000_000
#: Most values the kept histories of one run of ``fly_plan`` may hold (1.6 GB) [-].
MAX_KEPT_VALUES = 200_000_000

#: ``progress(step, done, total)``: a description, and the time steps done of the total.
Progress = Callable[[str, int, int], None]


def _scenario_error(path: str, reason: str, source: str | None) -> ScenarioError:
    return ScenarioError([FieldProblem(path, reason)], source)


# --- the plan ------------------------------------------------------------------------------


@dataclass(frozen=True)
class ScenarioPlan:
    """Everything a batched run of a scenario needs, resolved for one vehicle.

    Attributes
    ----------
    name, description : str
        The scenario's (the file's text).
    vehicle_name : str
    setup : hoverlta.analysis.nonlinear.NonlinearSetup
        The nonlinear vehicle (a batch of one) and its hover trim.
    t : numpy.ndarray, shape (n_t,)
        Sample times ``0, dt, ..., duration`` [s].
    dt : float
        Integration step [s].
    output_every : int
        Keep every this many steps [-].
    seeds : numpy.ndarray of int, shape (B,) or None
        Turbulence seed of each run (None: no turbulence, one run).
    x0 : numpy.ndarray, shape (B, n_x)
        Initial states [SI].
    control_offsets : numpy.ndarray, shape (n_t, n_u)
        Per-rotor inputs from trim at each sample [rad] (held over each step).
    failure_time : numpy.ndarray, shape (n_rotors,)
        When each rotor fails [s] (inf: never).
    steady_wind : numpy.ndarray, shape (3,)
        Earth-axis steady wind [m/s].
    gusts : tuple of (start [s], duration [s], peak (3,) [m/s], hold [s])
    turbulence : hoverlta.core.wind.DrydenParameters or None
    convection_speed : float
        Speed carrying the frozen turbulence and the gusts' lengths past the vehicle [m/s].
    wind_heading : float
        Direction the mean wind blows toward [rad] (the turbulence's u axis).
    linear_comparable : bool
        Whether the linear model can fly the same scenario: control inputs from trim
        alone (no wind, failure, initial offset, payload offset, slung load or controller).
    controller : hoverlta.analysis.control.StationKeepingDesign or None
        The station-keeping design flown in closed loop (the scenario's
        ``[controller]``): its clipped deflections are added to the inputs at every step.
    variants : tuple of dict or None
        With vehicle variants: each variant's parameter values (SI; the runs of a
        variant are its turbulence seeds). Then ``control_offsets`` is
        ``(n_variants, n_t, n_u)`` and ``variant_setups`` and ``variant_designs`` hold
        each variant's trimmed model and controller design (``setup`` is the first's).
    run_variant : numpy.ndarray of int, shape (B,), or None
        The variant of each run.
    """

    name: str
    description: str
    vehicle_name: str
    setup: object
    t: FloatArray
    dt: float
    output_every: int
    seeds: NDArray[np.int64] | None
    x0: FloatArray
    control_offsets: FloatArray
    failure_time: FloatArray
    steady_wind: FloatArray
    gusts: tuple[tuple[float, float, FloatArray, float], ...]
    turbulence: wind_model.DrydenParameters | None
    convection_speed: float
    wind_heading: float
    linear_comparable: bool = False
    controller: object = None
    variants: tuple[dict, ...] | None = None
    run_variant: NDArray[np.intp] | None = None
    variant_setups: tuple = ()
    variant_designs: tuple = ()

    @property
    def runs(self) -> int:
        """Number of runs flown at once [-]."""
        if self.run_variant is not None:
            return int(self.run_variant.size)
        return 1 if self.seeds is None else int(self.seeds.size)

    @property
    def setups(self) -> tuple:
        """The trimmed model of each variant (one without variants)."""
        return self.variant_setups if self.variants is not None else (self.setup,)

    @property
    def designs(self) -> tuple:
        """The controller design of each variant (empty without a controller)."""
        if self.controller is None:
            return ()
        return self.variant_designs if self.variants is not None else (self.controller,)

    def run_index(self) -> NDArray[np.intp]:
        """The variant (setup) of each run (B,) [-] (zeros without variants)."""
        if self.run_variant is not None:
            return self.run_variant
        return np.zeros(self.runs, dtype=np.intp)

    def batch_vehicle(self):
        """The nonlinear vehicle of every run, one batch."""
        if self.variants is None:
            return _batched_vehicle(self.setup, self.runs)
        from hoverlta.core.nonlinear.batch import concatenate_vehicles

        return concatenate_vehicles([s.vehicle for s in self.setups]).take(self.run_variant)

    def trim_inputs(self) -> FloatArray:
        """Each run's trim inputs (B, n_u) [rad]."""
        u = np.concatenate([_trim_controls(s)[None, :] for s in self.setups])
        return u[self.run_index()]

    def trim_states(self) -> FloatArray:
        """Each run's trim state (B, n_x) [SI]."""
        x = np.concatenate([np.asarray(s.trim.state, dtype=float) for s in self.setups])
        return x[self.run_index()]

    def offsets(self, k0: int, k1: int) -> FloatArray:
        """The per-rotor offsets from trim of samples ``k0 .. k1 - 1``: ``(B, k1 - k0, n_u)``
        with variants, else ``(1, k1 - k0, n_u)`` [rad]."""
        if self.variants is None:
            return self.control_offsets[None, k0:k1, :]
        return self.control_offsets[:, k0:k1, :][self.run_variant]

    def rotor_limits(self) -> tuple[FloatArray, FloatArray]:
        """Each run's rotor thrust limits [N] (inf: none) and installed powers [W], (B, n)."""
        n_r = self.failure_time.size
        lim = [_rotor_limits(s, n_r) for s in self.setups]
        idx = self.run_index()
        return np.stack([t for t, _ in lim])[idx], np.stack([p for _, p in lim])[idx]

    @property
    def steps(self) -> int:
        """Integration steps [-]."""
        return int(self.t.size - 1)

    @property
    def input_names(self) -> tuple[str, ...]:
        """Per-rotor inputs of the nonlinear model (``<rotor>_<control>``)."""
        return tuple(self.setup.input_names)

    def wind_pieces(self, rows: int) -> Iterator[FloatArray]:
        """The wind at every sample, ``(B, rows, 3)`` pieces in time order [m/s]."""
        B, n_t = self.runs, self.t.size
        turb = None
        if self.turbulence is not None:
            turb = wind_model.dryden_chunks(self.turbulence, self.convection_speed,
                                            self.wind_heading, self.dt, n_t, self.seeds,
                                            rows=rows)  # fmt: skip
        for k0 in range(0, n_t, rows):
            t = self.t[k0 : k0 + rows]
            w = np.broadcast_to(self.steady_wind, (B, t.size, 3)).copy()
            for start, duration, peak, hold in self.gusts:
                w += wind_model.gust_history(t, start, duration, peak, hold)
            if turb is not None:
                w += next(turb)
            yield w


def _signal(s: InputSection, t: FloatArray) -> FloatArray:
    """The scalar history of one input at the sample times [rad]."""
    if s.shape == "table":
        times = np.array([p[0] for p in s.table])
        values = np.array([p[1] for p in s.table])
        return np.interp(t, times, values)  # held before the first and after the last point
    on = t >= s.start - 1e-9 * max(1.0, s.start)
    if s.shape == "step":
        if s.duration is not None:
            on &= t < s.start + s.duration - 1e-9 * max(1.0, s.start + s.duration)
        return np.where(on, s.amplitude, 0.0)
    half = s.start + 0.5 * s.duration
    end = s.start + s.duration
    first = on & (t < half - 1e-9 * max(1.0, half))
    second = (t >= half - 1e-9 * max(1.0, half)) & (t < end - 1e-9 * max(1.0, end))
    return np.where(first, s.amplitude, 0.0) - np.where(second, s.amplitude, 0.0)


def control_history(analysis, inputs: list[InputSection], t: FloatArray,
                    input_names: tuple[str, ...],
                    source: str | None = None) -> FloatArray:  # fmt: skip
    """Per-rotor control offsets from trim of a scenario's inputs [rad].

    Parameters
    ----------
    analysis : hoverlta.analysis.hover.HoverAnalysis
        The vehicle's linear analysis: its mixings (Table 2's and the file's) and names.
    inputs : list of InputSection
        The scenario's ``[[inputs]]``.
    t : numpy.ndarray, shape (n_t,)
        Sample times [s].
    input_names : tuple of str
        The nonlinear model's per-rotor inputs, ``<rotor>_<control>``.
    source : str, optional
        The scenario file, for messages.

    Returns
    -------
    numpy.ndarray, shape (n_t, n_u)

    Raises
    ------
    ScenarioError
        A mixing or rotor the vehicle does not have (the valid names listed), or a
        mixing its layout cannot form.
    """
    from hoverlta.analysis.mixing_design.accelerations import named_control_vector

    linear_names = analysis.input_names
    column = {n: input_names.index(n) for n in linear_names if n in input_names}
    if len(column) != len(linear_names):
        missing = [n for n in linear_names if n not in column]
        raise ValueError(f"the nonlinear model lacks the inputs {missing}")
    rotors = analysis.vehicle.rotor_names
    out = np.zeros((t.size, len(input_names)))
    for i, s in enumerate(inputs):
        if s.mixing is not None:
            weights = analysis.mixing_weights()
            if s.mixing not in weights:
                raise _scenario_error(f"inputs[{i}].mixing", f"{s.mixing!r} is not a mixing of "
                                      f"{analysis.vehicle.name!r}: give one of "
                                      f"{', '.join(weights)}, or a rotor and its control",
                                      source)  # fmt: skip
            if weights[s.mixing] is None:
                formable = [k for k, w in weights.items() if w is not None]
                raise _scenario_error(f"inputs[{i}].mixing", f"{s.mixing!r} cannot be formed "
                                      "for this rotor layout: give one of "
                                      f"{', '.join(formable)}", source)  # fmt: skip
            vec = named_control_vector(analysis, s.mixing)
        else:
            if s.rotor not in rotors:
                raise _scenario_error(f"inputs[{i}].rotor", f"{s.rotor!r} is not a rotor of "
                                      f"{analysis.vehicle.name!r}: give one of "
                                      f"{', '.join(rotors)}", source)  # fmt: skip
            vec = np.zeros(len(linear_names))
            vec[linear_names.index(f"{s.rotor}_{s.control}")] = 1.0
        a = _signal(s, t)
        for j, name in enumerate(linear_names):
            if vec[j] != 0.0:
                out[:, column[name]] += vec[j] * a
    return out


def _convection_speed(sc: ScenarioFile) -> float:
    """The mean wind carrying turbulence and gusts past the hovering vehicle [m/s]."""
    turb = sc.turbulence
    if turb is not None and turb.convection_speed is not None:
        return float(turb.convection_speed)
    if sc.wind is not None and sc.wind.speed > 0.0:
        speed = float(sc.wind.speed)
    elif turb is not None:
        w20 = (wind_model.TURBULENCE_LEVELS[turb.level] if turb.level is not None
               else turb.wind_speed_20ft)  # fmt: skip
        speed = float(wind_model.log_profile_speed(w20, turb.altitude))
    else:
        speed = 0.0
    return max(speed, wind_model.MIN_CONVECTION_SPEED)


def plan_scenario(vehicle: Vehicle, scenario: ScenarioFile, *, runs: int | None = None,
                  source: str | None = None, analysis=None,
                  calibration_vehicle: Vehicle | None = None,
                  variants=None, setup=None) -> ScenarioPlan:  # fmt: skip
    """Resolve a scenario for a vehicle: trim, initial states, controls, failures, wind.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle at its payload (the scenario's ``[payload]`` offset and
        ``[slung_load]`` are applied here).
    scenario : ScenarioFile
        A validated scenario (:func:`hoverlta.model.scenario.load_scenario`).
    runs : int, optional
        Monte Carlo runs (turbulence seeds ``seed, seed + 1, ...``), overriding
        ``[turbulence] runs``; needs a ``[turbulence]`` table.
    source : str, optional
        The scenario file, for messages.
    analysis : hoverlta.analysis.hover.HoverAnalysis, optional
        The linear analysis whose mixings name the inputs (default: the one the
        nonlinear model was built from).
    calibration_vehicle : Vehicle, optional
        The vehicle at the payload of the hull-drag calibration (Fig. 4's claim: the
        file's full payload; default ``vehicle``), for the model and the
        ``[controller]`` design.
    variants : sequence of (dict, Vehicle) or (dict, Vehicle, Vehicle), optional
        Vehicle variants to fly in the same batch (each with its parameter values,
        e.g. from a sweep file: :func:`hoverlta.sweeps.scenario_variants.scenario_variants`;
        the third its drag calibration vehicle):
        each is built and trimmed on its own, and flies every turbulence seed. At most
        :data:`MAX_VARIANTS`; ``vehicle`` then only names the batch.
    setup : hoverlta.analysis.nonlinear.NonlinearSetup, optional
        The vehicle's trimmed nonlinear model, built already with the scenario's
        ``[model]``, payload offset and slung load (several scenarios flown on one
        model; default: built here).

    Returns
    -------
    ScenarioPlan

    Raises
    ------
    ScenarioError
        Names the vehicle does not have, runs without turbulence, or a controller
        that cannot be designed or is sampled too coarsely.
    """
    sc = scenario.scenario
    if runs is not None and scenario.turbulence is None and runs != 1:
        raise _scenario_error("--seeds", "Monte Carlo runs need a [turbulence] table (each run "
                              "is one turbulence seed)", source)  # fmt: skip
    if runs is not None and not 1 <= runs <= 10_000:
        raise _scenario_error("--seeds", f"must be between 1 and 10000, got {runs}", source)
    n_steps = int(round(sc.duration / sc.step))
    t = sc.step * np.arange(n_steps + 1, dtype=float)
    every = 1 if sc.output_step is None else int(round(sc.output_step / sc.step))
    if variants is None:
        if setup is None:
            setup = _build(vehicle, scenario, source, calibration_vehicle)
        a = analysis if analysis is not None else setup.analysis
        offsets = control_history(a, scenario.inputs, t, tuple(setup.input_names), source)
        design = _design(setup, scenario, calibration_vehicle, source)
        setups, designs, labels = (setup,), (design,), None
    else:
        setups, designs, labels, offsets = _variant_setups(variants, scenario, t,
                                                           calibration_vehicle, source)  # fmt: skip
        setup, design = setups[0], designs[0]

    rotors = vehicle.rotor_names
    failure = np.full(len(rotors), np.inf)
    for i, f in enumerate(scenario.rotor_failures):
        if f.rotor not in rotors:
            raise _scenario_error(f"rotor_failures[{i}].rotor", f"{f.rotor!r} is not a rotor of "
                                  f"{vehicle.name!r}: give one of {', '.join(rotors)}",
                                  source)  # fmt: skip
        j = rotors.index(f.rotor)
        failure[j] = min(failure[j], f.time)

    speed = _convection_speed(scenario)
    w = scenario.wind
    steady = (wind_model.steady_wind_vector(w.speed, w.direction_from, w.vertical)
              if w is not None else np.zeros(3))  # fmt: skip
    heading = (float(w.direction_from) if w is not None else 0.0) + math.pi
    gusts = []
    for g in scenario.gusts:
        duration = g.duration if g.duration is not None else g.length / speed
        peak = wind_model.steady_wind_vector(g.speed, g.direction_from, g.vertical)
        gusts.append((float(g.start), float(duration), peak, float(g.hold)))

    turb, seeds = None, None
    if scenario.turbulence is not None:
        tb = scenario.turbulence
        w20 = (wind_model.TURBULENCE_LEVELS[tb.level] if tb.level is not None
               else tb.wind_speed_20ft)  # fmt: skip
        turb = wind_model.dryden_low_altitude(tb.altitude, w20)
        n = runs if runs is not None else tb.runs
        if tb.seed + n - 1 >= 2**63:
            raise _scenario_error("turbulence.seed", "seed + runs must stay below 2^63", source)
        seeds = np.arange(tb.seed, tb.seed + n, dtype=np.int64)
    per_variant = 1 if seeds is None else seeds.size
    B = per_variant * len(setups)
    if B > MAX_RUNS:
        raise _scenario_error("--seeds", f"{len(setups)} variants x {per_variant} seeds = {B} "
                              f"runs (at most {MAX_RUNS} in one batch)", source)  # fmt: skip
    n_kept = (t.size - 1) // every + 1
    per_sample = (setup.vehicle.n_states + 2 * setup.vehicle.n_inputs
                  + 2 * setup.vehicle.n_rotors + 3 + len(OUTPUTS))  # fmt: skip
    if B * n_kept * per_sample > MAX_KEPT_VALUES:
        need = B * n_kept * per_sample * 8 / 1e9
        raise _scenario_error("scenario.output_step", f"{B} runs x {n_kept} kept samples need "
                              f"{need:.1f} GB for the histories (at most "
                              f"{MAX_KEPT_VALUES * 8 / 1e9:.1f}): keep fewer samples (a larger "
                              "output_step) or fly fewer runs", source)  # fmt: skip
    x0 = np.concatenate([_initial_state(s, scenario, per_variant) for s in setups])
    run_variant = None
    if labels is not None:
        run_variant = np.repeat(np.arange(len(setups), dtype=np.intp), per_variant)
        if seeds is not None:
            seeds = np.tile(seeds, len(setups))
    ini = scenario.initial
    calm = (turb is None and not gusts and not np.any(steady)
            and not np.any(np.isfinite(failure)) and scenario.slung_load is None
            and (scenario.payload is None or not any(scenario.payload.offset))
            and not any(any(v) for v in (ini.position, ini.attitude, ini.velocity,
                                         ini.angular_velocity)))  # fmt: skip
    return ScenarioPlan(name=sc.name, description=sc.description, vehicle_name=vehicle.name,
                        setup=setup, t=t, dt=float(sc.step), output_every=every, seeds=seeds,
                        x0=x0, control_offsets=offsets, failure_time=failure,
                        steady_wind=steady, gusts=tuple(gusts), turbulence=turb,
                        convection_speed=speed, wind_heading=heading,
                        linear_comparable=bool(calm and np.any(offsets) and design is None
                                               and labels is None),
                        controller=design, variants=labels, run_variant=run_variant,
                        variant_setups=setups if labels is not None else (),
                        variant_designs=designs if labels is not None and design is not None
                        else ())  # fmt: skip


#: Most vehicle variants of one batch (each is built and trimmed on its own) [-].
MAX_VARIANTS = 500
#: Most runs (variants x seeds) of one batch [-].
MAX_RUNS = 10_000


def _variant_setups(variants, scenario: ScenarioFile, t: FloatArray, calibration_vehicle,
                    source: str | None):  # fmt: skip
    """Each variant built, trimmed and resolved: setups, designs, labels, offsets (V, n_t, n_u)."""
    variants = list(variants)
    if not 1 <= len(variants) <= MAX_VARIANTS:
        raise _scenario_error("--variants", f"{len(variants)} variants: give 1 to "
                              f"{MAX_VARIANTS}", source)  # fmt: skip
    setups, designs, labels, offsets = [], [], [], []
    for i, (label, v, *calibration) in enumerate(variants):
        cal = calibration[0] if calibration else calibration_vehicle
        named = ", ".join(f"{k}={x:.6g}" if isinstance(x, float) else f"{k}={x}"
                          for k, x in label.items())  # fmt: skip
        try:
            s = _build(v, scenario, source, cal)
        except ScenarioError:
            raise
        except ValueError as exc:
            raise _scenario_error("--variants", f"variant {i} ({named}): {exc}",
                                  source) from None  # fmt: skip
        if setups and tuple(s.vehicle.rotor_names) != tuple(setups[0].vehicle.rotor_names):
            raise _scenario_error("--variants", f"variant {i} ({named}) has other rotors than "
                                  "variant 0: the variants of one batch share the layout",
                                  source)  # fmt: skip
        offsets.append(control_history(s.analysis, scenario.inputs, t, tuple(s.input_names),
                                       source))  # fmt: skip
        try:
            designs.append(_design(s, scenario, cal, source))
        except ScenarioError as exc:
            p = exc.problems[0]
            raise _scenario_error(p.path, f"variant {i} ({named}): {p.reason}",
                                  source) from None  # fmt: skip
        setups.append(s)
        labels.append(dict(label))
    return tuple(setups), tuple(designs), tuple(labels), np.stack(offsets)


#: The controller is sampled at most this over its fastest closed-loop pole [s rad].
CONTROL_STEP_FACTOR = 0.5


def _design(setup, scenario: ScenarioFile, calibration_vehicle, source: str | None):
    """The ``[controller]``'s station-keeping design for the trimmed vehicle (or None)."""
    spec = controller_spec(scenario, source)
    if spec is None:
        return None
    from hoverlta.analysis.control import design_station_keeping
    from hoverlta.core.control_design import ControlDesignError

    try:
        design = design_station_keeping(setup.analysis, spec, calibration_vehicle)
    except (ControlDesignError, ValueError) as exc:
        raise _scenario_error("controller", str(exc), source) from None
    fastest = float(np.max(np.abs(design.poles)))
    most = CONTROL_STEP_FACTOR / fastest
    if scenario.scenario.step > most * (1 + 1e-9):
        raise _scenario_error("scenario.step", f"{scenario.scenario.step:g} s is too coarse for "
                              f"the controller (its fastest closed-loop pole is {fastest:.3g} "
                              f"rad/s): use a step of at most {most:.3g} s", source)  # fmt: skip
    return design


# --- the nonlinear model (hoverlta.analysis.nonlinear, hoverlta.core.nonlinear) -----------


def _build(vehicle: Vehicle, scenario: ScenarioFile, source: str | None,
           calibration_vehicle: Vehicle | None = None):  # fmt: skip
    """The trimmed nonlinear model with the scenario's payload, load and model options (the
    hull drag calibrated at ``calibration_vehicle``'s payload, default the vehicle's)."""
    from hoverlta.analysis.nonlinear import build_nonlinear

    m = scenario.model
    options: dict = dict(drag=m.drag, drag_coefficient=m.drag_coefficient,
                         inflow_dynamics=m.inflow_dynamics,
                         actuator_time_constant=m.actuator_time_constant,
                         thrust_limits=m.thrust_limits, cyclic_force=m.cyclic_force)  # fmt: skip
    if m.flapping:
        options["flapping"] = True
    if calibration_vehicle is not None and m.drag and m.drag_coefficient is None:
        options["calibration_vehicle"] = calibration_vehicle
    if m.actuator_rate_limit is not None:
        options["actuator_rate_limit"] = m.actuator_rate_limit
    if m.cyclic_limit is not None:
        options["cyclic_limit"] = m.cyclic_limit
    if scenario.payload is not None:
        options["payload_offset"] = tuple(scenario.payload.offset)
    if scenario.slung_load is not None:
        sl = scenario.slung_load
        load: dict = {"length": sl.cable_length}
        if sl.mass is not None:
            load["mass"] = sl.mass
        if sl.hook is not None:
            load["hook"] = tuple(sl.hook)
        options["slung_load"] = load
    try:
        return build_nonlinear(vehicle, **options)
    except ValueError as exc:
        text = str(exc)
        if "slung_load" in text:
            raise _scenario_error("slung_load", text.replace("slung_load.", ""), source) from None
        raise


def _initial_state(setup, scenario: ScenarioFile, runs: int) -> FloatArray:
    """Trim plus the scenario's initial offsets, one row per run."""
    from hoverlta.core.nonlinear.rigid_body import (
        euler_from_quaternion,
        quaternion_from_euler,
        rotation_matrix,
    )

    ini = scenario.initial
    x = np.array(setup.trim.state, dtype=float)  # (1, n_x)
    names = setup.state_names
    ix = {n: names.index(n) for n in names}
    q_old = x[:, 3:7].copy()
    pos_old = x[:, 0:3].copy()
    euler = euler_from_quaternion(q_old) + np.asarray(ini.attitude)[None, :]
    q_new = quaternion_from_euler(euler[:, 0], euler[:, 1], euler[:, 2]).reshape(1, 4)
    x[:, 0:3] += np.asarray(ini.position)[None, :]
    x[:, 3:7] = q_new
    for j, n in enumerate(("u", "v", "w")):
        x[:, ix[n]] += ini.velocity[j]
    for j, n in enumerate(("p", "q", "r")):
        x[:, ix[n]] += ini.angular_velocity[j]
    veh = setup.vehicle
    if veh.slung is not None:
        ls = veh.load_slice
        hook = veh.slung.hook
        hook_old = pos_old + np.einsum("bij,bj->bi", rotation_matrix(q_old), hook)
        hook_new = x[:, 0:3] + np.einsum("bij,bj->bi", rotation_matrix(q_new), hook)
        x[:, ls.start : ls.start + 3] += hook_new - hook_old  # the same place below the hook
        v_earth = np.einsum("bij,bj->bi", rotation_matrix(q_new), x[:, 7:10])
        x[:, ls.start + 3 : ls.start + 6] = v_earth
    return np.repeat(x, runs, axis=0)


def _trim_controls(setup) -> FloatArray:
    """Trim inputs (n_u,) [rad]."""
    return np.asarray(setup.trim.inputs, dtype=float)[0]


def _batched_vehicle(setup, runs: int):
    """The nonlinear vehicle repeated for ``runs`` runs."""
    return setup.vehicle if runs == 1 else setup.vehicle.take(np.zeros(runs, dtype=np.intp))


def _fly(vehicle, x0: FloatArray, controls: FloatArray, wind: FloatArray, dt: float,
         failure: FloatArray, controller=None):  # fmt: skip
    """One piece of the batched integration."""
    from hoverlta.core.nonlinear.simulate import simulate

    return simulate(vehicle, x0, np.ascontiguousarray(controls), np.ascontiguousarray(wind), dt,
                    rotor_failure_time=np.ascontiguousarray(failure),
                    controller=controller)  # fmt: skip


class _Feedback:
    """The plan's controller over the pieces of :func:`fly_plan`, with its statistics."""

    def __init__(self, plan: ScenarioPlan, runs: int) -> None:
        from hoverlta.analysis.control_simulation import StationKeepingController

        self.design = plan.controller
        self.designs = plan.designs
        self.ctrl = StationKeepingController(plan.designs, plan.setups, plan.run_index(),
                                             plan.dt)  # fmt: skip
        self.steps = 0
        self.clipped = np.zeros(runs, dtype=np.int64)
        self.peak_fraction = np.zeros(runs)

    def at(self, k0: int):
        """The callback of the piece starting at step ``k0``."""

        def callback(k: int, t: float, x: FloatArray) -> FloatArray:
            delta = self.ctrl(k0 + k, t, x)
            self.steps += 1
            self.clipped += self.ctrl.last_clipped
            frac = self.ctrl.limit_fraction(self.ctrl.last_wanted)
            self.peak_fraction = np.maximum(self.peak_fraction, frac)
            return delta

        return callback

    def summary(self) -> dict:
        """The design's gains and modes and what the feedback asked for in each run (with
        vehicle variants: the first variant's design, then each variant's in ``designs``)."""
        steps = max(self.steps, 1)
        out = self._design_summary(self.design)
        out["runs"] = [{"clipped_fraction": float(c / steps), "peak_limit_fraction": float(f)}
                       for c, f in zip(self.clipped, self.peak_fraction, strict=True)]  # fmt: skip
        if len(self.designs) > 1:
            out["designs"] = [self._design_summary(d) for d in self.designs]
        return out

    @staticmethod
    def _design_summary(d) -> dict:
        spec = d.spec
        return {
            "design": "station-keeping LQR with integral action (hoverlta control)",
            "model": spec.model,
            "input_set": spec.inputs if isinstance(spec.inputs, str) else list(spec.inputs),
            "spec": spec.source,
            "inputs": list(d.inputs.names),
            "states": list(_design_states()),
            "K": d.K.tolist(),
            "input_weights": {"rotor_inputs": list(d.analysis.input_names),
                              "W": d.inputs.weights.tolist()},  # fmt: skip
            "input_limits": dict(zip(d.inputs.names, d.inputs.limits.tolist(), strict=True)),
            "rotor_limits": dict(zip(d.analysis.input_names, d.inputs.rotor_limits.tolist(),
                                     strict=True)),  # fmt: skip
            "closed_loop_poles": [[float(p.real), float(p.imag)] for p in d.poles],
            "controlled_poles": [[float(p.real), float(p.imag)] for p in d.kept_poles],
            "uncontrollable": [{"state": st, "reason": why} for st, why in d.uncontrollable],
            "bandwidth_scale": d.bandwidth,
            "modes": d.modes(),
            "margins": d.margins_dict(),
            "notes": list(d.inputs.notes),
        }  # fmt: skip


def _design_states() -> tuple[str, ...]:
    from hoverlta.analysis.control import STATES

    return STATES


def _outputs(setup, states: FloatArray) -> dict[str, FloatArray]:
    """:data:`OUTPUTS` from states ``(B, n, n_x)`` (yaw as atan2 gives it, in (-pi, pi])."""
    from hoverlta.core.nonlinear.rigid_body import euler_from_quaternion

    names = setup.state_names
    out = {o: states[..., names.index(s)] for o, s in
           (("north", "x"), ("east", "y"), ("down", "z"), ("u", "u"), ("v", "v"), ("w", "w"),
            ("p", "p"), ("q", "q"), ("r", "r"))}  # fmt: skip
    euler = euler_from_quaternion(states[..., 3:7])
    out["roll"], out["pitch"], out["yaw"] = euler[..., 0], euler[..., 1], euler[..., 2]
    return {o: out[o] for o in OUTPUTS}


def _rotor_limits(setup, n_r: int) -> tuple[FloatArray, FloatArray]:
    """Each rotor's thrust limit [N] (inf: none) and installed power [W]."""
    thrust = np.asarray(setup.vehicle.rotors.thrust_limit, dtype=float)[0]
    power = np.array([r.installed_power for r in setup.analysis.vehicle.rotors], dtype=float)
    return thrust[:n_r], power[:n_r]


def _rotor_names(setup, n_r: int) -> tuple[str, ...]:
    return tuple(setup.vehicle.rotor_names)[:n_r]


# --- the run -------------------------------------------------------------------------------


@dataclass(frozen=True)
class RunSummary:
    """What one run did.

    Attributes
    ----------
    seed : int or None
        Its turbulence seed.
    peak : dict of str to float
        Largest deviation of each output from trim, signed [SI].
    peak_time : dict of str to float
        When it happened [s].
    final : dict of str to float
        Each output at the end [SI].
    settling_time : dict of str to float or None
        Time after which the output stays within 5 % of its largest deviation from
        its final value [s]; None if it was still outside in the last 10 % of the run.
    max_thrust_ratio, max_power_ratio : dict of str to float
        Each rotor's largest thrust over its limit (NaN without thrust limits) and
        power over its installed power [-].
    thrust_limit_fraction, power_limit_fraction : float
        Fraction of the steps with some rotor at its thrust or power limit [-].
    saturation_fraction : float
        Fraction of the steps with some actuator at a position or rate limit [-].
    saturation_by_input : dict of str to float
        The same per input, for the inputs that saturated [-].
    final_state : dict of str to float
        The whole state vector at the end, by state name [SI].
    variant : int or None
        Its vehicle variant (None without variants).
    parameters : dict or None
        That variant's parameter values [SI].
    """

    seed: int | None
    peak: dict[str, float]
    peak_time: dict[str, float]
    final: dict[str, float]
    settling_time: dict[str, float | None]
    max_thrust_ratio: dict[str, float]
    max_power_ratio: dict[str, float]
    thrust_limit_fraction: float
    power_limit_fraction: float
    saturation_fraction: float
    saturation_by_input: dict[str, float] = field(default_factory=dict)
    final_state: dict[str, float] = field(default_factory=dict)
    variant: int | None = None
    parameters: dict | None = None

    @property
    def limits_hit(self) -> list[str]:
        """``"thrust"``, ``"power"``, ``"actuator"``: the limits reached in the run."""
        out = []
        if self.thrust_limit_fraction > 0:
            out.append("thrust")
        if self.power_limit_fraction > 0:
            out.append("power")
        if self.saturation_fraction > 0:
            out.append("actuator")
        return out

    def to_dict(self) -> dict:
        """JSON-ready (SI, radians; None for a non-finite value)."""
        def clean(d: dict) -> dict:
            return {k: finite_or_none(v) for k, v in d.items()}

        label = {} if self.variant is None else {"variant": self.variant,
                                                  "parameters": self.parameters}  # fmt: skip
        return {**label, "seed": self.seed, "peak": clean(self.peak),
                "peak_time": clean(self.peak_time),
                "final": clean(self.final), "settling_time": clean(self.settling_time),
                "limits_hit": self.limits_hit,
                "max_thrust_ratio": clean(self.max_thrust_ratio),
                "max_power_ratio": clean(self.max_power_ratio),
                "thrust_limit_fraction": self.thrust_limit_fraction,
                "power_limit_fraction": self.power_limit_fraction,
                "saturation_fraction": self.saturation_fraction,
                "saturation_by_input": clean(self.saturation_by_input),
                "final_state": clean(self.final_state)}  # fmt: skip


@dataclass(frozen=True)
class SimulationResult:
    """Time histories and summaries of a scenario's runs.

    Attributes
    ----------
    plan : ScenarioPlan
    time : numpy.ndarray, shape (n_s,)
        Kept sample times [s].
    outputs : dict of str to numpy.ndarray, shape (B, n_s)
        :data:`OUTPUTS` [SI].
    trim_outputs : dict of str to float
        The outputs at trim [SI].
    states : numpy.ndarray, shape (B, n_s, n_x)
    state_names : tuple of str
    controls : numpy.ndarray, shape (B, n_s, n_u)
        Applied per-rotor inputs (after actuator limits) [rad].
    input_names : tuple of str
    thrust, power : numpy.ndarray, shape (B, n_s, n_rotors)
        Per rotor [N], [W].
    rotor_names : tuple of str
    thrust_limit : numpy.ndarray, shape (B, n_rotors)
        Each run's rotor thrust limits [N] (inf: none).
    installed_power : numpy.ndarray, shape (B, n_rotors)
        Each run's rotor installed powers [W].
    wind : numpy.ndarray, shape (B, n_s, 3)
        Earth-axis wind [m/s].
    summaries : tuple of RunSummary
    seconds : float
        Wall time of the integration [s].
    linear : dict of str to numpy.ndarray, shape (n_s,), or None
        Where the plan is linear-comparable: :data:`LINEAR_OUTPUTS` of the coupled
        linear model (``hoverlta response --model coupled``) flown with the same
        per-rotor inputs, from trim [rad, rad/s].
    controller : dict or None
        With a ``[controller]``: the design (inputs, gains ``K``, closed-loop poles and
        modes, margins) and per run the fraction of steps with a command clipped at its
        limit and the largest command over its limit [-].
    """

    plan: ScenarioPlan
    time: FloatArray
    outputs: dict[str, FloatArray]
    trim_outputs: dict[str, float]
    states: FloatArray
    state_names: tuple[str, ...]
    controls: FloatArray
    input_names: tuple[str, ...]
    thrust: FloatArray
    power: FloatArray
    rotor_names: tuple[str, ...]
    thrust_limit: FloatArray
    installed_power: FloatArray
    wind: FloatArray
    summaries: tuple[RunSummary, ...]
    seconds: float
    linear: dict[str, FloatArray] | None = None
    controller: dict | None = None

    @property
    def runs(self) -> int:
        """Number of runs [-]."""
        return self.states.shape[0]

    def monte_carlo(self) -> dict | None:
        """Statistics over the runs (None for one run): per output, the mean, standard
        deviation, median, 95th percentile and largest of the peak magnitudes [SI];
        the mean and largest limit fractions [-]."""
        if self.runs < 2:
            return None
        out: dict = {"runs": self.runs, "peak_magnitude": {}, "final": {}}
        for o in OUTPUTS:
            x = np.abs([s.peak[o] for s in self.summaries])
            out["peak_magnitude"][o] = {"mean": float(x.mean()), "std": float(x.std(ddof=1)),
                                        "p50": float(np.percentile(x, 50)),
                                        "p95": float(np.percentile(x, 95)),
                                        "max": float(x.max())}  # fmt: skip
            f = np.array([s.final[o] for s in self.summaries])
            out["final"][o] = {"mean": float(f.mean()), "std": float(f.std(ddof=1))}
        for key in ("thrust_limit_fraction", "power_limit_fraction", "saturation_fraction"):
            x = np.array([getattr(s, key) for s in self.summaries])
            out[key] = {"mean": float(x.mean()), "max": float(x.max()),
                        "runs_hit": int(np.count_nonzero(x > 0))}  # fmt: skip
        return out

    def to_dict(self) -> dict:
        """The JSON summary (SI units, radians)."""
        p = self.plan
        return {
            "scenario": p.name,
            "description": p.description,
            "vehicle": p.vehicle_name,
            "duration": float(p.t[-1]),
            "step": p.dt,
            "output_step": p.dt * p.output_every,
            "runs": self.runs,
            "seeds": None if p.seeds is None else [int(s) for s in p.seeds],
            "units": {o: _SI_UNIT[OUTPUT_KINDS[o]] for o in OUTPUTS},
            "wind": {"steady": [float(x) for x in p.steady_wind],
                     "gusts": [{"start": g[0], "duration": g[1], "peak": [float(x) for x in g[2]],
                                "hold": g[3]} for g in p.gusts],  # fmt: skip
                     "turbulence": None if p.turbulence is None else {
                         k: float(getattr(p.turbulence, k)) for k in
                         ("sigma_u", "sigma_v", "sigma_w", "L_u", "L_v", "L_w")},
                     "convection_speed": p.convection_speed},  # fmt: skip
            "rotor_limits": {n: {"thrust_limit": finite_or_none(float(t)),
                                 "installed_power": float(pw)}
                             for n, t, pw in zip(self.rotor_names, self.thrust_limit[0],
                                                 self.installed_power[0], strict=True)},
            "variants": self.variants_summary(),
            "rotor_failures": {n: float(x) for n, x in zip(self.rotor_names, p.failure_time,
                                                            strict=True) if math.isfinite(x)},
            "trim": {"outputs": self.trim_outputs,
                     "controls": dict(zip(self.input_names,
                                          (float(x) for x in _trim_controls(p.setup)),
                                          strict=True))},  # fmt: skip
            "runs_summary": [s.to_dict() for s in self.summaries],
            "monte_carlo": self.monte_carlo(),
            "linear": self.linear_comparison(),
            "controller": self.controller,
            "seconds": self.seconds,
        }

    def variants_summary(self) -> list[dict] | None:
        """Per vehicle variant (None without): its parameters, runs, trim, rotor limits, and
        over its runs the largest peak magnitude of each output [SI] and the limits hit."""
        p = self.plan
        if p.variants is None:
            return None
        out = []
        for i, (label, setup) in enumerate(zip(p.variants, p.setups, strict=True)):
            runs = [b for b in range(self.runs) if p.run_variant[b] == i]
            summ = [self.summaries[b] for b in runs]
            out.append({
                "variant": i, "parameters": label, "runs": runs,
                "trim_controls": dict(zip(self.input_names,
                                          (float(x) for x in _trim_controls(setup)),
                                          strict=True)),
                "rotor_limits": {n: {"thrust_limit": finite_or_none(float(t)),
                                     "installed_power": float(pw)}
                                 for n, t, pw in zip(self.rotor_names,
                                                     self.thrust_limit[runs[0]],
                                                     self.installed_power[runs[0]], strict=True)},
                "peak_magnitude": {o: float(max(abs(s.peak[o]) for s in summ)) for o in OUTPUTS},
                "limits_hit": sorted({h for s in summ for h in s.limits_hit}),
            })  # fmt: skip
        return out

    def linear_comparison(self) -> dict | None:
        """The linear model's answer beside the nonlinear one (None where not comparable):
        per output of :data:`LINEAR_OUTPUTS` its signed peak and time, and the largest
        difference of the nonlinear deviation from trim, absolute [SI] and over the
        linear peak [-] (at the kept samples)."""
        if self.linear is None:
            return None
        out: dict = {"model": "coupled", "peak": {}, "peak_time": {}, "max_difference": {},
                     "relative_difference": {}}  # fmt: skip
        for o in LINEAR_OUTPUTS:
            lin = self.linear[o]
            k = int(np.argmax(np.abs(lin)))
            nl = self.outputs[o][0] - self.trim_outputs[o]
            diff = float(np.abs(nl - lin).max())
            peak = float(np.abs(lin).max())
            out["peak"][o] = float(lin[k])
            out["peak_time"][o] = float(self.time[k])
            out["max_difference"][o] = diff
            out["relative_difference"][o] = diff / peak if peak > 0 else None
        return out

    def history_columns(self) -> dict[str, NDArray]:
        """The kept time histories as columns of one table, run after run.

        Columns: ``run``, ``seed`` (-1 without turbulence), ``variant`` (-1 without
        variants), ``time`` [s], the
        :data:`OUTPUTS`, the states, ``wind_north/east/down`` [m/s], the applied
        inputs [rad], ``<rotor>_thrust`` [N] and ``<rotor>_power`` [W].
        """
        B, n = self.runs, self.time.size
        seeds = self.plan.seeds if self.plan.seeds is not None else np.full(B, -1)
        cols: dict[str, NDArray] = {
            "run": np.repeat(np.arange(B), n),
            "seed": np.repeat(np.asarray(seeds, dtype=np.int64), n),
            "variant": np.repeat(np.asarray(self.plan.run_variant if self.plan.run_variant
                                            is not None else np.full(B, -1), np.int64), n),
            "time": np.tile(self.time, B),
        }
        for o in OUTPUTS:
            cols[o] = self.outputs[o].reshape(-1)
        for j, s in enumerate(self.state_names):
            key = s if s not in cols else f"state_{s}"
            cols[key] = self.states[:, :, j].reshape(-1)
        for j, c in enumerate(("north", "east", "down")):
            cols[f"wind_{c}"] = self.wind[:, :, j].reshape(-1)
        for j, s in enumerate(self.input_names):
            cols[s] = self.controls[:, :, j].reshape(-1)
        for j, r in enumerate(self.rotor_names):
            cols[f"{r}_thrust"] = self.thrust[:, :, j].reshape(-1)
            cols[f"{r}_power"] = self.power[:, :, j].reshape(-1)
        return cols


def _settling(t: FloatArray, y: FloatArray, still: float) -> list[float | None]:
    """Settling times of kept histories ``y`` (B, n_s) (see :class:`RunSummary`) [s]."""
    dev = np.abs(y - y[:, -1:])
    band = np.maximum(SETTLING_BAND * dev.max(axis=1), still)
    outside = dev > band[:, None]
    # the sample after the last one outside the band (0 if none is)
    last = np.where(outside.any(axis=1), t.size - np.argmax(outside[:, ::-1], axis=1), 0)
    ts = t[np.minimum(last, t.size - 1)]
    ok = ts <= t[-1] * (1.0 - SETTLED_TAIL)
    return [float(x) if good else None for x, good in zip(ts, ok, strict=True)]


def fly_plan(plan: ScenarioPlan, progress: Progress | None = None) -> SimulationResult:
    """Integrate every run of a plan at once; keep histories and summaries.

    Parameters
    ----------
    plan : ScenarioPlan
    progress : callable, optional
        ``progress(step, done, total)`` after each piece of time (steps done of all).

    Returns
    -------
    SimulationResult
    """
    import time as _time
    from concurrent.futures import ThreadPoolExecutor

    from hoverlta.core.nonlinear.running import OUTPUT_STATES, piece_statistics

    start_clock = _time.perf_counter()
    setup = plan.setup
    B, n_t, every = plan.runs, plan.t.size, plan.output_every
    state_names = tuple(setup.state_names)
    input_names = plan.input_names
    n_x, n_u = len(state_names), len(input_names)
    n_r = plan.failure_time.size
    u_trim = plan.trim_inputs()
    vehicle_b = plan.batch_vehicle()
    # pieces: bounded memory, and about 100 of them so that progress moves
    fit = PIECE_VALUES // max(1, B * (n_x + 2 * n_u + 4 * n_r + 4))
    rows = int(max(2, min(n_t, fit, max(50, math.ceil(n_t / 100)))))
    kept = np.arange(0, n_t, every)
    n_s = kept.size
    states = np.empty((B, n_s, n_x))
    controls = np.empty((B, n_s, n_u))
    thrust = np.empty((B, n_s, n_r))
    power = np.empty((B, n_s, n_r))
    wind_kept = np.empty((B, n_s, 3))
    kept_out = {o: np.empty((B, n_s)) for o in OUTPUTS}
    yaw_prev = None
    x = plan.x0.copy()
    trim_run = _outputs(setup, plan.trim_states()[:, None, :])  # each run's own trim (B, 1)
    trim_outputs = {o: float(v[0, 0]) for o, v in trim_run.items()}
    # the running statistics (core/nonlinear/running.py), one column per output
    trim_table = np.ascontiguousarray(np.stack([trim_run[o][:, 0] for o in OUTPUTS], axis=1))
    state_index = np.array([state_names.index(s) for s in OUTPUT_STATES], dtype=np.int64)
    peak_table, peak_time_table = np.zeros((B, len(OUTPUTS))), np.zeros((B, len(OUTPUTS)))
    peak = {o: peak_table[:, i] for i, o in enumerate(OUTPUTS)}
    peak_time = {o: peak_time_table[:, i] for i, o in enumerate(OUTPUTS)}
    max_thrust = np.zeros((B, n_r))
    max_power = np.zeros((B, n_r))
    thrust_hits = np.zeros(B, dtype=np.int64)
    power_hits = np.zeros(B, dtype=np.int64)
    sat_hits = np.zeros(B, dtype=np.int64)
    sat_by_input = np.zeros((B, n_u), dtype=np.int64)
    thrust_limit, power_limit = plan.rotor_limits()  # (B, n_r)
    per_limit = np.where(np.isfinite(thrust_limit), thrust_limit, np.nan)  # no limit: no ratio
    limits = tuple(np.require(np.broadcast_to(v, (B, n_r)), float, ("C", "W"))
                   for v in (per_limit, thrust_limit, power_limit))  # fmt: skip
    # the wind in longer pieces (fewer draws of each run's random numbers: the same numbers)
    winds = plan.wind_pieces(int(max(rows, min(n_t, PIECE_VALUES // max(1, 8 * B)))))
    feedback = None if plan.controller is None else _Feedback(plan, B)
    def absorb(h, w, k0, k1, need):
        """Peaks, limits and the kept samples of one flown piece (in order)."""
        nonlocal yaw_prev
        # the steps of this piece: samples k0 .. k1-1 (k1 is the next piece's first)
        count = need if k1 == n_t - 1 else need - 1
        idx = np.arange(k0, k0 + count)
        outs = np.empty((B, count, len(OUTPUTS)))
        has_prev = yaw_prev is not None
        yaw_prev = np.zeros(B) if yaw_prev is None else yaw_prev
        piece_statistics(h.state, h.thrust, h.power, h.saturated, count,
                         np.ascontiguousarray(plan.t[k0 : k0 + count]), trim_table, state_index,
                         yaw_prev, has_prev, limits[0], limits[1], limits[2], 1 - LIMIT_RTOL,
                         peak_table, peak_time_table, max_thrust, max_power, thrust_hits,
                         power_hits, sat_hits, sat_by_input, outs)  # fmt: skip
        keep = slice((-k0) % every, count, every)  # the kept samples: k0 + j, j in keep
        pos = slice((k0 + keep.start) // every, (k0 + keep.start) // every + len(idx[keep]))
        states[:, pos] = h.state[:, keep]
        controls[:, pos] = h.controls[:, keep]
        thrust[:, pos] = h.thrust[:, keep]
        power[:, pos] = h.power[:, keep]
        wind_kept[:, pos] = w[:, keep]
        for i, o in enumerate(OUTPUTS):
            kept_out[o][:, pos] = outs[:, keep, i]

    # pieces share their end sample: piece [k0, k1] starts from the state at k0
    # the integration of a piece runs in a thread (the kernel releases the GIL) while
    # this one keeps the statistics of the piece before and draws the next one's wind
    k0 = 0
    buffer = next(winds)
    pending = None
    pool = ThreadPoolExecutor(max_workers=1)
    try:
        while k0 < n_t - 1:
            k1 = min(k0 + rows, n_t - 1)
            need = k1 - k0 + 1
            while buffer.shape[1] < need:
                buffer = np.concatenate([buffer, next(winds)], axis=1)
            w = buffer[:, :need]
            u = u_trim[:, None, :] + plan.offsets(k0, k1 + 1)
            u = np.broadcast_to(u, (B, need, n_u))
            fail = np.broadcast_to(plan.failure_time - plan.t[k0], (B, n_r))
            job = pool.submit(_fly, vehicle_b, x, u, w, plan.dt, fail,
                              None if feedback is None else feedback.at(k0))  # fmt: skip
            if pending is not None:
                absorb(*pending)  # the piece before, while this one flies
            more = None  # and the next piece's wind, if the buffer does not hold it
            if buffer.shape[1] - (need - 1) < min(rows, n_t - 1 - k1) + 1:
                more = next(winds, None)
            h = job.result()
            pending = (h, w, k0, k1, need)
            if more is not None:
                buffer = np.concatenate([buffer, more], axis=1)
            x = h.state[:, -1]
            buffer = buffer[:, need - 1 :]
            k0 = k1
            if progress is not None:
                progress("flying", k0, n_t - 1)
    finally:
        pool.shutdown(cancel_futures=True)
    if pending is not None:
        absorb(*pending)
    t_kept = plan.t[kept]
    outputs = kept_out
    samples = n_t  # the limit fractions count every sample (every step and the end)
    summaries = []
    names = _rotor_names(setup, n_r)
    settling = {o: _settling(t_kept, outputs[o], _STILL[OUTPUT_KINDS[o]]) for o in OUTPUTS}
    for b in range(B):
        settle = {o: settling[o][b] for o in OUTPUTS}
        summaries.append(RunSummary(
            seed=None if plan.seeds is None else int(plan.seeds[b]),
            variant=None if plan.run_variant is None else int(plan.run_variant[b]),
            parameters=None if plan.variants is None else plan.variants[plan.run_variant[b]],
            peak={o: float(peak[o][b]) for o in OUTPUTS},
            peak_time={o: float(peak_time[o][b]) for o in OUTPUTS},
            final={o: float(outputs[o][b, -1]) for o in OUTPUTS},
            settling_time=settle,
            max_thrust_ratio=dict(zip(names, map(float, max_thrust[b]), strict=True)),
            max_power_ratio=dict(zip(names, map(float, max_power[b]), strict=True)),
            thrust_limit_fraction=float(thrust_hits[b] / samples),
            power_limit_fraction=float(power_hits[b] / samples),
            saturation_fraction=float(sat_hits[b] / samples),
            saturation_by_input={n: float(sat_by_input[b, j] / samples)
                                 for j, n in enumerate(input_names) if sat_by_input[b, j]},
            final_state=dict(zip(state_names, map(float, states[b, -1]), strict=True)),
        ))  # fmt: skip
    return SimulationResult(plan=plan, time=t_kept, outputs=outputs, trim_outputs=trim_outputs,
                            states=states, state_names=state_names, controls=controls,
                            input_names=input_names, thrust=thrust, power=power,
                            rotor_names=names, thrust_limit=thrust_limit,
                            installed_power=power_limit, wind=wind_kept,
                            summaries=tuple(summaries),
                            seconds=_time.perf_counter() - start_clock,
                            linear=_linear(plan, kept),
                            controller=None if feedback is None
                            else feedback.summary())  # fmt: skip


def _linear(plan: ScenarioPlan, kept: NDArray) -> dict[str, FloatArray] | None:
    """The coupled linear model flown with the plan's per-rotor inputs (kept samples)."""
    if not plan.linear_comparable:
        return None
    from hoverlta.analysis.responses import forced_responses

    a = plan.setup.analysis
    cols = [plan.input_names.index(n) for n in a.input_names]
    r = forced_responses(a, None, plan.t, plan.control_offsets[:, cols],
                         model="coupled").responses[0]  # fmt: skip
    return {o: np.asarray(r.outputs[_LINEAR_NAMES[o]])[kept] for o in LINEAR_OUTPUTS}


def simulate_scenario(vehicle: Vehicle, scenario: ScenarioFile, *, runs: int | None = None,
                      progress: Progress | None = None,
                      source: str | None = None) -> SimulationResult:  # fmt: skip
    """Plan and fly a scenario (:func:`plan_scenario`, then :func:`fly_plan`).

    Parameters
    ----------
    vehicle : Vehicle
    scenario : ScenarioFile
    runs : int, optional
        Monte Carlo runs (turbulence seeds), overriding the file's.
    progress : callable, optional
        ``progress(step, done, total)``.
    source : str, optional
        The scenario file, for messages.

    Returns
    -------
    SimulationResult
    """
    if progress is not None:
        progress("trimming", 0, 1)
    plan = plan_scenario(vehicle, scenario, runs=runs, source=source)
    return fly_plan(plan, progress)
