"""The nonlinear model against the linear one: the paper's step responses and large inputs.

Two uses, both flown through ``hoverlta simulate``'s machinery
(:func:`hoverlta.analysis.simulation.plan_scenario` and
:func:`~hoverlta.analysis.simulation.fly_plan`, the scenario written as its TOML text):

:func:`nonlinear_response_set`
    The same per-rotor step inputs as a linear :class:`ResponseSet` (e.g. the paper's
    Figs. 6-9, :func:`hoverlta.paper.figures.paper_figure_responses`), flown in the
    nonlinear 6-DOF model (the full model: hull drag, thrust limits, the thrust that
    tilts with the cyclic), as a response set of the same outputs, labels and times,
    to draw over the linear one.
:func:`large_input_cases`
    Where a large input departs from the linear answer, for one vehicle: a 10-deg
    lateral cyclic step (against the coupled linear model, the simulation's own
    comparison), the paper's 6.5-knot lateral gust against the station-keeping
    controller of ``hoverlta control`` (the linear closed loop with the hull's
    quadratic drag, :meth:`~hoverlta.analysis.control.StationKeepingDesign.wind_response`,
    against the nonlinear closed loop) and a rotor failure (against the linear model
    given the collective step that removes that rotor's trim thrust, to first order).

The DC velocities of the nonlinear state are ``v_DC = v + omega x r_CG + T omega`` (body
axes; ``T`` the DC transform of the linear model), as the station-keeping controller
measures them (:func:`hoverlta.analysis.control_simulation.dc_velocity`). SI units and radians.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.control_simulation import dc_velocity
from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.analysis.response_results import ControlInput, ResponseSet, VehicleResponse
from hoverlta.core.constants import KNOT
from hoverlta.model.vehicle import Vehicle

__all__ = [
    "LargeInputCase",
    "large_input_cases",
    "nonlinear_response_set",
    "nonlinear_setup",
]

FloatArray = NDArray[np.float64]

#: The nonlinear outputs of the linear model's names (Euler angles, body rates).
_ANGLES = {"phi": "roll", "theta": "pitch", "psi": "yaw", "p": "p", "q": "q", "r": "r"}
_SETUPS: dict = {}


def nonlinear_setup(analysis: HoverAnalysis, calibration_vehicle: Vehicle | None = None):
    """The vehicle's trimmed nonlinear model (the full model), built once per process.

    Keyed by the vehicle's name and payload, so that the figures of one report share it.
    ``calibration_vehicle`` (the file's vehicle, at its payload) calibrates the hull drag
    where the vehicle's own payload cannot (no rotor thrust at 0 lbf); a call without it
    gets the model built before for the same analysis, whichever calibration it had.
    """
    from hoverlta.analysis.nonlinear import build_nonlinear

    v = analysis.vehicle
    key = (v.name, float(v.payload_mass), id(analysis))
    known = _SETUPS.get(key)
    if known is None or (calibration_vehicle is not None and known[0] is not calibration_vehicle):
        setup = build_nonlinear(v, calibration_vehicle=calibration_vehicle)
        _SETUPS[key] = known = (calibration_vehicle, setup)
    return known[1]


def _toml(s: str) -> str:
    return json.dumps(s)  # a TOML basic string


def _scenario(name: str, duration: float, dt: float, rotor_names: Sequence[str],
              offsets: FloatArray, extra: str = "") -> str:  # fmt: skip
    """A scenario's TOML: per-rotor steps of ``offsets`` (n, 3) [rad] from t = 0."""
    from hoverlta.core.linear_model import CONTROLS

    lines = ["[scenario]", f"name = {_toml(name)}", f'duration = "{duration!r} s"',
             f'step = "{dt!r} s"']  # fmt: skip
    for r, row in zip(rotor_names, offsets, strict=True):
        for c, a in zip(CONTROLS, row, strict=True):
            if a != 0.0:
                lines += ["[[inputs]]", f"rotor = {_toml(r)}", f"control = {_toml(c)}",
                          f'amplitude = "{float(a)!r} rad"']  # fmt: skip
    return "\n".join(lines) + "\n" + extra


def _fly(analysis: HoverAnalysis, text: str, setup=None,
         calibration_vehicle: Vehicle | None = None):  # fmt: skip
    from hoverlta.analysis.simulation import fly_plan, plan_scenario
    from hoverlta.model.scenario import read_scenario_text

    sc = read_scenario_text(text)
    setup = nonlinear_setup(analysis) if setup is None else setup
    plan = plan_scenario(analysis.vehicle, sc, setup=setup,
                         calibration_vehicle=calibration_vehicle)  # fmt: skip
    return plan, fly_plan(plan)


def _outputs(analysis: HoverAnalysis, result, names: Sequence[str]) -> dict[str, FloatArray]:
    """The linear model's outputs from the nonlinear run, deviations from trim [SI]."""
    setup = result.plan.setup
    out: dict[str, FloatArray] = {}
    v_dc = None
    for o in names:
        if o in _ANGLES:
            k = _ANGLES[o]
            out[o] = result.outputs[k][0] - result.trim_outputs[k]
        else:
            if v_dc is None:
                transform = np.asarray(analysis.props.dc_transform).reshape(-1, 3, 3)[0]
                cg = np.asarray(setup.vehicle.cg).reshape(-1, 3)[0]
                trim = dc_velocity(np.asarray(setup.x0, dtype=float)[0], cg, transform)
                v_dc = dc_velocity(result.states[0], cg, transform) - trim
            out[o] = v_dc[:, ("u_DC", "v_DC", "w_DC").index(o)]
    return out


def nonlinear_response_set(rs: ResponseSet, analyses: Sequence[HoverAnalysis]) -> ResponseSet:
    """The step responses of a linear response set flown in the nonlinear model.

    Parameters
    ----------
    rs : ResponseSet
        Step responses from trim (every series a step of ``input.amplitude`` times its
        per-rotor weights from t = 0, sampled uniformly).
    analyses : sequence of HoverAnalysis
        The vehicle of each series, in order.

    Returns
    -------
    ResponseSet
        The same outputs, labels and sample times, ``model = "nonlinear"``; the time
        step of the integration is the set's sample interval.
    """
    out = []
    for r, a in zip(rs.responses, analyses, strict=True):
        t = np.asarray(r.t, dtype=float)
        dt = float(t[1] - t[0])
        amp = 1.0 if r.input.amplitude is None else float(r.input.amplitude)
        text = _scenario(r.label, float(t[-1]), dt, a.vehicle.rotor_names,
                         amp * np.asarray(r.input.weights, dtype=float))  # fmt: skip
        _, result = _fly(a, text)
        out.append(VehicleResponse(label=r.label, vehicle=r.vehicle, beta=r.beta,
                                   model="nonlinear", t=result.time,
                                   outputs=_outputs(a, result, rs.outputs),
                                   input=r.input))  # fmt: skip
    return ResponseSet(title=rs.title, input_description=rs.input_description,
                       responses=tuple(out), outputs=rs.outputs, figure=rs.figure,
                       note="nonlinear 6-DOF model (hull drag, thrust limits, tilting "
                       "thrust), the same per-rotor steps")  # fmt: skip


@dataclass(frozen=True)
class LargeInputCase:
    """One large input flown both ways.

    Attributes
    ----------
    key : str
        ``"lateral_cyclic_10deg"``, ``"gust_6.5knot"`` or ``"rotor_failure"``.
    title, description : str
    linear, nonlinear : ResponseSet
        One series each, the same outputs and times [SI].
    rows : list of dict
        Per output: ``output``, ``linear_peak``, ``nonlinear_peak`` (signed, from trim),
        ``peak_ratio`` (nonlinear over linear peak magnitude) and ``relative_difference``
        (largest ``|nonlinear - linear|`` over the linear peak magnitude) [SI, -].
    notes : tuple of str
    """

    key: str
    title: str
    description: str
    linear: ResponseSet
    nonlinear: ResponseSet
    rows: list[dict]
    notes: tuple[str, ...] = ()


def _rows(lin: Mapping[str, FloatArray], nl: Mapping[str, FloatArray]) -> list[dict]:
    rows = []
    for o in lin:
        a, b = np.asarray(lin[o]), np.asarray(nl[o])
        ka, kb = int(np.argmax(np.abs(a))), int(np.argmax(np.abs(b)))
        peak = float(abs(a[ka]))
        rows.append({
            "output": o, "linear_peak": float(a[ka]), "nonlinear_peak": float(b[kb]),
            "peak_ratio": float(abs(b[kb]) / peak) if peak > 0 else None,
            "relative_difference": float(np.max(np.abs(b - a)) / peak) if peak > 0 else None,
        })  # fmt: skip
    return rows


def _set(label: str, vehicle: str, beta: float, model: str, t, outputs: dict, title: str,
         weights=None, n: int = 1) -> ResponseSet:  # fmt: skip
    ci = ControlInput(name=label, weights=np.zeros((n, 3)) if weights is None else weights,
                      rotor_names=tuple(f"r{i}" for i in range(n)) if weights is None
                      else tuple(f"r{i}" for i in range(len(weights))))  # fmt: skip
    r = VehicleResponse(label=label, vehicle=vehicle, beta=beta, model=model,
                        t=np.asarray(t, dtype=float), outputs=outputs, input=ci)  # fmt: skip
    return ResponseSet(title=title, input_description=label, responses=(r,),
                       outputs=tuple(outputs))  # fmt: skip


def _lateral_cyclic(a: HoverAnalysis, beta: float) -> LargeInputCase:
    from hoverlta.analysis.mixing_design.accelerations import named_control_vector
    from hoverlta.analysis.responses import forced_responses

    amp, duration, dt = math.radians(10.0), 120.0, 0.1
    w = np.asarray(named_control_vector(a, "lateral_cyclic"), dtype=float).reshape(-1, 3)
    plan, result = _fly(a, _scenario("lateral cyclic 10 deg", duration, dt, a.vehicle.rotor_names,
                                     amp * w))  # fmt: skip
    names = ("v_DC", "p", "r", "phi", "psi")
    nl = _outputs(a, result, names)
    cols = [plan.input_names.index(n) for n in a.input_names]
    lin_set = forced_responses(a, None, plan.t, plan.control_offsets[:, cols], model="coupled")
    lin = {o: np.asarray(lin_set.responses[0].outputs[o]) for o in names}
    title = f"{a.vehicle.name}: 10-deg lateral cyclic step"
    return LargeInputCase(
        key="lateral_cyclic_10deg", title=title,
        description="10 deg of lateral cyclic on every rotor from t = 0, controls held; "
        "linear: the coupled model (hoverlta response --model coupled), the same per-rotor "
        "inputs; nonlinear: the full 6-DOF model (hull drag, thrust limits, tilting thrust)",
        linear=_set("linear (coupled)", a.vehicle.name, beta, "coupled", plan.t, lin, title),
        nonlinear=_set("nonlinear 6-DOF", a.vehicle.name, beta, "nonlinear", result.time, nl,
                       title),
        rows=_rows(lin, nl),
    )  # fmt: skip


def _gust(a: HoverAnalysis, beta: float, calibration_vehicle) -> LargeInputCase:
    from hoverlta.analysis.control import STATES, design_station_keeping
    from hoverlta.analysis.control_simulation import StationKeepingController
    from hoverlta.analysis.simulation import CONTROL_STEP_FACTOR
    from hoverlta.model.control_spec import DEFAULTS

    speed, rise, duration = 6.5 * KNOT, 20.0, 200.0
    design = design_station_keeping(a, DEFAULTS, calibration_vehicle)
    dt = float(min(0.2, CONTROL_STEP_FACTOR / float(np.max(np.abs(design.poles)))))
    dt = duration / math.ceil(duration / dt)
    gust = (f'[[gusts]]\nstart = "0 s"\nduration = "{2 * rise!r} s"\n'
            f'hold = "{duration!r} s"\nspeed = "{speed!r} m/s"\ndirection_from = "90 deg"\n'
            '[controller]\ndesign = "default"\n')  # fmt: skip
    text = _scenario("6.5-knot gust", duration, dt, a.vehicle.rotor_names,
                     np.zeros((a.n, 3)), extra=gust)  # fmt: skip
    plan, result = _fly(a, text, calibration_vehicle=calibration_vehicle)
    wind = next(plan.wind_pieces(plan.t.size))[0]  # the gust the nonlinear run flew (n_t, 3)
    z_lin = design.wind_response(wind, dt)
    samples = np.zeros(result.time.size, np.intp)  # the samples measured as one batch
    z_nl = StationKeepingController([plan.controller], [plan.setup], samples,
                                    dt).measure(result.states[0])  # fmt: skip
    names = ("y", "v_DC", "phi", "psi")
    lin = {o: z_lin[:, STATES.index(o)] for o in names}
    nl = {o: z_nl[:, STATES.index(o)] for o in names}
    clipped = result.controller["runs"][0]["clipped_fraction"]
    title = f"{a.vehicle.name}: 6.5-knot lateral gust, station keeping"
    return LargeInputCase(
        key="gust_6.5knot", title=title,
        description="the paper's 6.5-knot gust from the right (1-cosine over 20 s, then "
        "held) against the station-keeping LQR of hoverlta control (default Bryson "
        "limits, DC mixings); linear: the closed loop of the design model with the hull's "
        "quadratic drag, no limits; nonlinear: the same controller flying the 6-DOF model, "
        f"commands clipped at the 10-deg limits (in {100 * clipped:.0f} % of the steps)",
        linear=_set("linear closed loop", a.vehicle.name, beta, "coupled", plan.t, lin,
                    title),
        nonlinear=_set("nonlinear closed loop", a.vehicle.name, beta, "nonlinear",
                       result.time, nl, title),
        rows=_rows(lin, nl),
    )  # fmt: skip


def _failure(a: HoverAnalysis, beta: float) -> LargeInputCase:
    from hoverlta.analysis.responses import forced_responses

    duration, dt = 60.0, 0.1
    thrust = np.asarray(a.rotors.thrust, dtype=float).reshape(-1)[: a.n]
    slope = np.asarray(a.rotors.T_theta0, dtype=float).reshape(-1)[: a.n]
    j = int(np.argmax(thrust))
    rotor = a.vehicle.rotor_names[j]
    fail = f'[[rotor_failures]]\nrotor = {_toml(rotor)}\ntime = "0 s"\n'
    text = _scenario("rotor failure", duration, dt, a.vehicle.rotor_names, np.zeros((a.n, 3)),
                     extra=fail)  # fmt: skip
    plan, result = _fly(a, text)
    names = ("phi", "theta", "p", "q", "r")
    nl = _outputs(a, result, names)
    step = np.zeros((plan.t.size, 3 * a.n))
    step[:, 3 * j] = -thrust[j] / slope[j]  # the collective that takes its trim thrust away
    lin_set = forced_responses(a, None, plan.t, step, model="coupled")
    lin = {o: np.asarray(lin_set.responses[0].outputs[o]) for o in names}
    title = f"{a.vehicle.name}: {rotor} fails"
    return LargeInputCase(
        key="rotor_failure", title=title,
        description=f"{rotor} (the largest trim thrust, {thrust[j]:.4g} N) stops at t = 0, "
        "the other controls held; linear: the coupled model given the collective step "
        f"that removes its trim thrust to first order ({math.degrees(step[0, 3 * j]):.3g} "
        "deg); nonlinear: thrust and torque gone",
        linear=_set("linear (coupled)", a.vehicle.name, beta, "coupled", plan.t, lin, title),
        nonlinear=_set("nonlinear 6-DOF", a.vehicle.name, beta, "nonlinear", result.time, nl,
                       title),
        rows=_rows(lin, nl),
    )  # fmt: skip


def large_input_cases(analysis: HoverAnalysis, calibration_vehicle=None) -> list[LargeInputCase]:
    """The three large inputs of the reports, linear against nonlinear.

    Parameters
    ----------
    analysis : HoverAnalysis
        The vehicle at its payload.
    calibration_vehicle : Vehicle, optional
        The vehicle at the payload of the hull-drag calibration (the file's).

    Returns
    -------
    list of LargeInputCase
        The 10-deg lateral cyclic step, the 6.5-knot gust in closed loop (left out where
        no controller can be designed, e.g. without rotor thrust) and a rotor failure.
    """
    from hoverlta.core.control_design import ControlDesignError

    beta = float(np.asarray(analysis.batch.props.beta).reshape(-1)[0])
    nonlinear_setup(analysis, calibration_vehicle)  # the model the cases fly
    cases = [_lateral_cyclic(analysis, beta)]
    try:
        cases.append(_gust(analysis, beta, calibration_vehicle))
    except (ControlDesignError, ValueError):
        pass
    cases.append(_failure(analysis, beta))
    return cases
