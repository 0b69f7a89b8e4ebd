"""The station-keeping controller flying the nonlinear model: closed loop and turbulence.

The design of :mod:`hoverlta.analysis.control` (an LQR on the linear model about the
DCs) closed around issue 14's nonlinear 6-DOF model
(:func:`hoverlta.core.nonlinear.simulate.simulate`, RK4 at a fixed step): at every
step the design states are measured from the nonlinear state,

- DC velocities ``v_DC = v_CG + T omega`` (body axes), rates, roll and pitch from the
  attitude quaternion (3-2-1 Euler angles) less those of the nonlinear trim, the CG's
  north and east displacement and height, the heading;
- the integrals of position and heading errors (rectangle rule at the step),

and the controls ``u = u_trim - W K z``, each clipped to its limit (the design's
deflection limits), are held over the step (:class:`StationKeepingController`, the
simulation's ``controller`` callback; ``hoverlta simulate`` flies it too, the scenario's
``[controller]``). While a command is clipped the integrators stop (conditional
integration, against wind-up). Runs are batched: one nonlinear vehicle per turbulence
seed. The turbulence is issue 14's low-altitude Dryden model
(:func:`hoverlta.core.wind.dryden_turbulence`, frozen turbulence carried by the mean
wind). ``docs/control.md`` describes the outputs.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.control import StationKeepingDesign
from hoverlta.core.constants import FT, KNOT
from hoverlta.core.control_design import DESIGN_STATES, INTEGRATED

__all__ = [
    "ClosedLoopRun",
    "StationKeepingController",
    "dc_velocity",
    "TurbulenceCase",
    "nonlinear_closed_loop",
    "turbulence_monte_carlo",
]



@dataclass(frozen=True)
class TurbulenceCase:
    """Dryden turbulence for the Monte Carlo (SI).

    Attributes
    ----------
    wind_speed_20ft : float
        Sets the intensity (MIL-F-8785C: 15, 30, 45 knots light, moderate, severe) [m/s].
    altitude : float
        Hover height above the ground [m].
    mean_wind : float
        Steady wind carried with the turbulence [m/s] (0: the turbulence about the held
        station alone; it is convected at the model's minimum speed).
    wind_from : float
        Compass direction the mean wind blows from [rad] (pi/2: from the east, lateral).
    seeds : int
        Runs [-] (seeds 0 .. seeds - 1).
    duration : float
        Simulated time [s].
    step : float or None
        Step [s]; None: ``0.5 / |fastest closed-loop pole|``, at most 0.1 s (the
        controller is sampled and held over the step).
    """

    wind_speed_20ft: float = 15.0 * KNOT
    altitude: float = 100.0 * FT
    mean_wind: float = 0.0
    wind_from: float = 0.5 * np.pi
    seeds: int = 8
    duration: float = 300.0
    step: float | None = None

    @classmethod
    def from_spec(cls, fields: dict) -> TurbulenceCase:
        """The case of a control specification's ``[turbulence]`` fields (SI)."""
        return cls(**{k: (int(v) if k == "seeds" else float(v)) for k, v in fields.items()})


@dataclass(frozen=True)
class ClosedLoopRun:
    """A batched closed-loop run of the nonlinear model (SI, rad).

    Attributes
    ----------
    time : numpy.ndarray, shape (n_t,)
    design_states : numpy.ndarray, shape (B, n_t, 16)
        :data:`hoverlta.analysis.control.STATES` measured from the nonlinear state.
    deflections : numpy.ndarray, shape (B, n_t, 3 n)
        Controls the feedback asks for, minus the trim's, before clipping [rad].
    limit_fraction : numpy.ndarray, shape (B, n_t)
        Largest ``|deflection| / limit`` over the rotor controls (the design's limits;
        above 1: clipped).
    saturated : numpy.ndarray of bool, shape (B, n_t)
        A control beyond the design's limit, or at the nonlinear model's position or
        thrust limit.
    """

    time: NDArray[np.float64]
    design_states: NDArray[np.float64]
    deflections: NDArray[np.float64]
    limit_fraction: NDArray[np.float64]
    saturated: NDArray[np.bool_]


def _setup(design: StationKeepingDesign, calibration_vehicle, rotor_nodes: int):
    from hoverlta.analysis.nonlinear import build_nonlinear

    sp = design.spec
    return build_nonlinear(
        design.analysis.vehicle,
        drag_coefficient=sp.cross_flow_drag_coefficient,
        calibration_vehicle=calibration_vehicle,
        axial_drag_coefficient=sp.axial_drag_coefficient,
        rotor_nodes=rotor_nodes,
        rotor_model=design.analysis.rotor_model,
    )


def dc_velocity(x: NDArray, cg: NDArray, transform: NDArray) -> NDArray:
    """DC velocities ``v_DC = v + omega x r_CG + T omega`` (..., 3) [m/s] (body axes).

    Parameters
    ----------
    x : numpy.ndarray, shape (..., n_x)
        Nonlinear states (body-origin velocity ``u, v, w`` and rates ``p, q, r``).
    cg : numpy.ndarray, shape (..., 3) or (3,)
        The CG from the body origin [m].
    transform : numpy.ndarray, shape (..., 3, 3) or (3, 3)
        The linear model's DC transform ``T`` (``v_DC = v_CG + T omega``) [m].
    """
    omega = x[..., 10:13]
    return x[..., 7:10] + np.cross(omega, cg) + np.einsum("...ij,...j->...i", transform, omega)


class StationKeepingController:
    """A station-keeping design as the controller of the nonlinear simulation.

    The callback of :func:`hoverlta.core.nonlinear.simulate.simulate` (``controller``):
    ``controller(k, t, x)`` measures the design states of B runs from their nonlinear
    states ``x`` (B, n_x) (see the module's description), returns the clipped
    deflections ``delta = clip(-W K z)`` (B, 3 n) [rad] that the simulation adds to the
    trim inputs, and then integrates the position and heading errors over the step
    (stopped for a run while one of its commands is clipped). Stateful: one instance per
    run of the simulation, called once per step in order.

    Parameters
    ----------
    designs : sequence of StationKeepingDesign
        One per vehicle of the batch (one for all runs: repeat it).
    setups : sequence of NonlinearSetup
        The trimmed nonlinear models flown (trim: the station and the attitude held).
    index : numpy.ndarray of int, shape (B,)
        Which design and setup each run uses.
    dt : float
        Step [s].

    Attributes
    ----------
    integral : numpy.ndarray, shape (B, 4)
        Integrals of the x, y, h, psi errors [m s, rad s].
    last_state, last_wanted : numpy.ndarray
        The design states ``z`` (B, 16) and the deflections asked for before clipping
        (B, 3 n) [rad] of the last call.
    last_clipped : numpy.ndarray of bool, shape (B,)
        A command of the last call beyond its limit.
    """

    def __init__(self, designs, setups, index, dt: float) -> None:
        from hoverlta.core.nonlinear.rigid_body import euler_from_quaternion

        idx = np.asarray(index, dtype=np.intp).reshape(-1)
        gains = np.stack([d.inputs.weights @ d.K for d in designs])  # (n_d, 3 n, 16)
        self.gain = gains[idx]
        self.limits = np.stack([d.inputs.rotor_limits for d in designs])[idx]
        self.transform = np.stack([
            np.asarray(d.analysis.props.dc_transform).reshape(-1, 3, 3)[0] for d in designs
        ])[idx]  # fmt: skip
        self.cg = np.concatenate([np.asarray(s.vehicle.cg).reshape(-1, 3) for s in setups])[idx]
        x0 = np.concatenate([s.x0 for s in setups])
        self.position0 = x0[idx, :3]
        self.attitude0 = euler_from_quaternion(x0[:, 3:7])[idx]
        self.dt = float(dt)
        b = idx.size
        self.integral = np.zeros((b, len(INTEGRATED)))
        self.last_state = np.zeros((b, len(DESIGN_STATES) + len(INTEGRATED)))
        self.last_wanted = np.zeros((b, self.gain.shape[1]))
        self.last_clipped = np.zeros(b, dtype=bool)

    def measure(self, x: NDArray) -> NDArray:
        """The design states ``z`` (B, 16) of nonlinear states ``x`` (B, n_x) [SI, rad]."""
        from hoverlta.core.nonlinear.rigid_body import euler_from_quaternion

        q = x[:, 3:7]
        e = euler_from_quaternion(q)
        omega = x[:, 10:13]
        v_dc = dc_velocity(x, self.cg, self.transform)
        p_cg = x[:, :3] + np.einsum("bij,bj->bi", _body_to_earth(q), self.cg) - self.position0
        z = np.empty((x.shape[0], self.last_state.shape[1]))
        z[:, 0:3] = v_dc
        z[:, 3:6] = omega
        z[:, 6] = e[:, 0] - self.attitude0[:, 0]
        z[:, 7] = e[:, 1] - self.attitude0[:, 1]
        z[:, 8] = p_cg[:, 0]
        z[:, 9] = p_cg[:, 1]
        z[:, 10] = -p_cg[:, 2]
        z[:, 11] = np.angle(np.exp(1j * (e[:, 2] - self.attitude0[:, 2])))
        z[:, 12:] = self.integral
        return z

    def wanted(self, z: NDArray) -> NDArray:
        """Deflections the feedback asks for, ``-W K z`` (B, 3 n) [rad], before clipping."""
        return -np.einsum("bij,bj->bi", self.gain, z)

    def __call__(self, k: int, t: float, x: NDArray) -> NDArray:
        """The clipped deflections of step ``k`` (B, 3 n) [rad]; integrates the errors."""
        z = self.measure(x)
        wanted = self.wanted(z)
        delta = np.clip(wanted, -self.limits, self.limits)  # the actuators' limits
        clipped = np.any(delta != wanted, axis=1)
        self.last_state, self.last_wanted, self.last_clipped = z, wanted, clipped
        # conditional integration (anti-windup): no integration while a command is clipped
        self.integral = self.integral + self.dt * np.where(clipped[:, None], 0.0,
                                                           z[:, [8, 9, 10, 11]])  # fmt: skip
        return delta

    def limit_fraction(self, wanted: NDArray) -> NDArray:
        """Largest ``|deflection| / limit`` over the rotor controls [-] of deflections
        ``(B, 3 n)`` or ``(B, n_t, 3 n)``: ``(B,)`` or ``(B, n_t)``."""
        lim = self.limits if wanted.ndim == 2 else self.limits[:, None, :]
        return np.max(np.abs(wanted) / lim, axis=-1)


def nonlinear_closed_loop(
    design: StationKeepingDesign,
    wind: NDArray | None,
    dt: float,
    n_t: int,
    *,
    offset: NDArray | None = None,
    calibration_vehicle=None,
    rotor_nodes: int = 16,
    setup=None,
) -> ClosedLoopRun:
    """Fly the design's controller on the nonlinear model, B runs at once.

    :func:`hoverlta.core.nonlinear.simulate.simulate` with a
    :class:`StationKeepingController`.

    Parameters
    ----------
    design : StationKeepingDesign
    wind : numpy.ndarray, shape (B, n_t, 3), or None
        Wind, earth axes NED [m/s] (None: calm, B = 1 unless ``offset`` has more rows).
    dt : float
        Step [s].
    n_t : int
        Samples [-].
    offset : numpy.ndarray, shape (B, 4), optional
        Initial CG displacement north, east, up [m] and heading [rad] from the station.
    calibration_vehicle : Vehicle, optional
        For the hull-drag calibration (the file's full payload).
    rotor_nodes : int
        Quadrature nodes of the nonlinear rotor model [-].
    setup : NonlinearSetup, optional
        A trimmed nonlinear model to reuse (batch of one).

    Returns
    -------
    ClosedLoopRun
    """
    from hoverlta.core.nonlinear.rigid_body import euler_from_quaternion, quaternion_from_euler
    from hoverlta.core.nonlinear.simulate import simulate

    if setup is None:
        setup = _setup(design, calibration_vehicle, rotor_nodes)
    b = wind.shape[0] if wind is not None else (1 if offset is None else offset.shape[0])
    veh = setup.vehicle.take(np.zeros(b, dtype=np.intp)) if b > 1 else setup.vehicle
    x = np.repeat(setup.x0, b, axis=0)
    if offset is not None:
        x[:, 0] += offset[:, 0]
        x[:, 1] += offset[:, 1]
        x[:, 2] -= offset[:, 2]
        e = euler_from_quaternion(x[:, 3:7])
        x[:, 3:7] = quaternion_from_euler(e[:, 0], e[:, 1], e[:, 2] + offset[:, 3])
    ctrl = StationKeepingController([design], [setup], np.zeros(b, dtype=np.intp), dt)
    n_z = len(DESIGN_STATES) + len(INTEGRATED)
    states = np.zeros((b, n_t, n_z))
    deflections = np.zeros((b, n_t, ctrl.gain.shape[1]))
    clipped = np.zeros((b, n_t), dtype=bool)

    def record(k, t, xk):
        delta = ctrl(k, t, xk)
        states[:, k], deflections[:, k], clipped[:, k] = (ctrl.last_state, ctrl.last_wanted,
                                                          ctrl.last_clipped)  # fmt: skip
        return delta

    u0 = np.repeat(setup.u0[:, None, :], n_t, axis=1)
    w = np.zeros((b, n_t, 3)) if wind is None else wind
    h = simulate(veh, x, np.repeat(u0, b, axis=0), w, dt, controller=record)
    states[:, -1] = ctrl.measure(h.state[:, -1])  # the last sample: measured, not applied
    deflections[:, -1] = ctrl.wanted(states[:, -1])
    saturated = np.any(h.saturated, axis=2) | clipped
    saturated[:, -1] = False  # no step follows the last sample
    frac = ctrl.limit_fraction(deflections)
    return ClosedLoopRun(
        time=np.arange(n_t) * dt,
        design_states=states,
        deflections=deflections,
        limit_fraction=frac,
        saturated=saturated | (frac > 1.0),
    )


def _body_to_earth(q: NDArray) -> NDArray:
    """Rotation matrices (B, 3, 3) of unit quaternions (scalar first)."""
    q0, q1, q2, q3 = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    return np.stack(
        [
            np.stack(
                [1 - 2 * (q2**2 + q3**2), 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)], 1
            ),
            np.stack(
                [2 * (q1 * q2 + q0 * q3), 1 - 2 * (q1**2 + q3**2), 2 * (q2 * q3 - q0 * q1)], 1
            ),
            np.stack(
                [2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), 1 - 2 * (q1**2 + q2**2)], 1
            ),
        ],
        axis=1,
    )


def turbulence_monte_carlo(
    design: StationKeepingDesign,
    case: TurbulenceCase = TurbulenceCase(),
    *,
    calibration_vehicle=None,
    rotor_nodes: int = 16,
) -> dict:
    """RMS and peak position and attitude errors in Dryden turbulence over seeds.

    Returns
    -------
    dict
        Per state (``x``, ``y``, ``h`` [m], ``phi``, ``theta``, ``psi`` [rad]): the RMS
        over time and runs and the largest peak; the largest share of a control limit;
        the fraction of time any actuator is beyond its limit (or the nonlinear model's
        position or thrust limit), over all runs; and the case.
    """
    from hoverlta.core.wind import (
        MIN_CONVECTION_SPEED,
        dryden_low_altitude,
        dryden_turbulence,
        steady_wind_vector,
    )

    step = case.step
    if step is None:  # sampled control: at most 0.5 / |fastest pole|, at most 0.1 s
        step = float(min(0.1, 0.5 / float(np.max(np.abs(design.poles)))))
    n_t = int(round(case.duration / step)) + 1
    params = dryden_low_altitude(case.altitude, case.wind_speed_20ft)
    toward = case.wind_from + np.pi
    seeds = np.arange(case.seeds)
    gusts = dryden_turbulence(params, max(case.mean_wind, MIN_CONVECTION_SPEED), toward,
                              step, n_t, seeds)  # fmt: skip
    mean = np.asarray(steady_wind_vector(case.mean_wind, case.wind_from), dtype=float)
    wind = gusts + mean.reshape(1, 1, 3)
    run = nonlinear_closed_loop(design, wind, step, n_t,
                                calibration_vehicle=calibration_vehicle,
                                rotor_nodes=rotor_nodes)  # fmt: skip
    out: dict = {"model": "nonlinear 6-DOF (issue 14) with the design's controller",
                 "states": {}}  # fmt: skip
    for s in ("x", "y", "h", "phi", "theta", "psi"):
        series = run.design_states[:, :, DESIGN_STATES.index(s)]
        out["states"][s] = {
            "rms": float(np.sqrt(np.mean(series**2))),
            "peak": float(np.max(np.abs(series))),
        }
    out["peak_limit_fraction"] = float(run.limit_fraction.max())
    out["saturated_fraction"] = float(np.mean(run.saturated))
    out["case"] = {**dataclasses.asdict(case), "step": step}
    out["sigma"] = [float(params.sigma_u), float(params.sigma_v), float(params.sigma_w)]
    return out
