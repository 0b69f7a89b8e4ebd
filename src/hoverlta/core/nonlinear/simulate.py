"""Fixed-step simulation of B vehicles at once (classical fourth-order Runge-Kutta).

Inputs are held over each step (zero-order hold, as a flight computer applies
them); the wind is linear between its samples, so its rate over a step is
``(W_{k+1} - W_k) / dt``. After each step the attitude quaternion is normalised
(the projection keeps ``|q| = 1`` to rounding). A rotor fails at the first stage
time at or after its failure time. A ``controller`` callback closes a feedback loop:
its inputs for each step are computed from the states at the step's start.

Open loop with the rotor table (the default) the whole run is one call of the
compiled kernel (:func:`hoverlta.core.nonlinear.kernel.simulate_batch`: a loop over the
vehicles and, inside, over the steps); with a controller, one call per step
(:func:`~hoverlta.core.nonlinear.kernel.first_step_batch`); with the rotor model
evaluated directly, per RK4 stage the same kernel's stage and derivative over the
batch, the rotor model called between.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear import kernel
from hoverlta.core.nonlinear.equations import evaluate_rows
from hoverlta.core.nonlinear.vehicle import NonlinearVehicle

__all__ = [
    "Controller", "MIN_PER_THREAD", "SimulationHistory", "default_threads", "simulate", "step",
]  # fmt: skip

FloatArray = NDArray[np.float64]
#: ``controller(k, t, x (B, n_x)) -> (B, 3 n)``: feedback inputs of step ``k`` [rad].
Controller = Callable[[int, float, FloatArray], FloatArray]


@dataclass(frozen=True)
class SimulationHistory:
    """Time histories of a batched simulation (SI, radians).

    Attributes
    ----------
    time : numpy.ndarray, shape (n_t,)
        ``k dt`` [s].
    state : numpy.ndarray, shape (B, n_t, n_x)
        States at the samples (``state_names``).
    controls : numpy.ndarray, shape (B, n_t, 3 n)
        Inputs as applied (after the position limits or the actuators) [rad].
    thrust, torque, power : numpy.ndarray, shape (B, n_t, n)
        Rotor thrust [N], aerodynamic torque [N m], shaft power [W].
    saturated : numpy.ndarray of bool, shape (B, n_t, 3 n)
        Input at a position or rate limit, or (collective) rotor at its thrust limit.
    inflow_clipped : numpy.ndarray of bool, shape (B, n_t, n)
        Shaft inflow beyond the rotor model's range (held at its margin).
    tension : numpy.ndarray, shape (B, n_t)
        Slung-load cable tension [N] (0 without a load).
    state_names, input_names : tuple of str
    """

    time: FloatArray
    state: FloatArray
    controls: FloatArray
    thrust: FloatArray
    torque: FloatArray
    power: FloatArray
    saturated: NDArray[np.bool_]
    inflow_clipped: NDArray[np.bool_]
    tension: FloatArray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]

    def series(self, name: str) -> FloatArray:
        """One state's history ``(B, n_t)`` by name."""
        return self.state[:, :, self.state_names.index(name)]


def _rows(a, shape):
    return kernel.arg(np.broadcast_to(np.asarray(a, dtype=float), shape))


def _one_step(veh, x, u, has_wind, w0, w1, dt, t, fail, advance=True):
    """RK4's first stage (the derivative at ``t`` and what goes with it) and, if
    ``advance``, the states at ``t + dt`` (batch-first, C-contiguous arrays)."""
    nb, nx = x.shape
    n, m = veh.n_rotors, veh.n_inputs
    if veh.rotors.table is not None:
        out = np.empty_like(x)
        applied, sat = np.empty((nb, m)), np.empty((nb, m), dtype=bool)
        thrust, torque, power = np.empty((nb, n)), np.empty((nb, n)), np.empty((nb, n))
        clipped, tension = np.empty((nb, n), dtype=bool), np.empty(nb)
        kernel.first_step_batch(veh.packed, x, u, has_wind, w0, w1, dt, t, fail, advance, out,
                                applied, sat, thrust, torque, power, clipped, tension,
                                kernel.workspace(n, nx))  # fmt: skip
        return out, _Recorded(applied, sat, thrust, torque, power, clipped, tension)
    # the rotor model evaluated directly: per stage, the kernel's stage and the derivative
    ks = np.empty((4, nb, nx))
    xs, work = np.empty_like(x), np.empty((nb, n), dtype=bool)
    wj, rate = np.zeros((nb, 3)), np.zeros((nb, 3))
    first = None
    for j in range(4 if advance else 1):
        kernel.rk4_stage_batch(j, x, ks, dt, t, fail, has_wind, w0, w1, xs, work, wj, rate)
        ev = evaluate_rows(veh, xs, u, has_wind, wj, rate, work)
        ks[j] = ev.derivative
        first = ev if j == 0 else first
    out = np.empty_like(x)
    if advance:
        kernel.rk4_combine_batch(x, ks, dt, out)
    return out, first


@dataclass(frozen=True)
class _Recorded:
    """What the first stage records, in the fields of :class:`~.equations.Evaluation`."""

    applied: FloatArray
    saturated: NDArray[np.bool_]
    thrust: FloatArray
    torque: FloatArray
    power: FloatArray
    inflow_clipped: NDArray[np.bool_]
    tension: FloatArray

    @property
    def rotors(self):
        return self


def step(
    vehicle: NonlinearVehicle,
    x: FloatArray,
    controls: FloatArray,
    wind: FloatArray | None,
    dt: float,
    *,
    wind_next: FloatArray | None = None,
    time: float = 0.0,
    rotor_failure_time: FloatArray | None = None,
) -> FloatArray:
    """One RK4 step of B vehicles (as :func:`simulate`, without the histories).

    For a loop that closes around the model (a controller computing the inputs of each
    step from the states): four state derivatives per step.

    Parameters
    ----------
    vehicle : NonlinearVehicle
    x : numpy.ndarray, shape (B, n_x)
    controls : numpy.ndarray, shape (B, 3 n)
        Held over the step [rad].
    wind : numpy.ndarray, shape (B, 3), or None
        At the step's start, earth axes [m/s].
    dt : float
        [s].
    wind_next : numpy.ndarray, shape (B, 3), optional
        At its end (default: ``wind``, steady over the step).
    time : float
        The step's start [s] (for the failure times).
    rotor_failure_time : numpy.ndarray, shape (B, n), optional
        [s].

    Returns
    -------
    numpy.ndarray, shape (B, n_x)
        The states at ``time + dt``.
    """
    veh = vehicle
    x = np.asarray(x, dtype=float)
    u = np.asarray(controls, dtype=float)
    if x.shape != (veh.size, veh.n_states) or u.shape != (veh.size, veh.n_inputs):
        raise ValueError(
            f"x and controls must have shapes ({veh.size}, {veh.n_states}) and "
            f"({veh.size}, {veh.n_inputs}), got {x.shape} and {u.shape}"
        )
    if not (np.isfinite(dt) and dt > 0.0):
        raise ValueError(f"dt must be positive and finite, got {dt}")

    nb, n = veh.size, veh.n_rotors
    has_wind = wind is not None
    x, u = _rows(x, x.shape), _rows(u, u.shape)
    w0 = _rows(wind if has_wind else 0.0, (nb, 3))
    w1 = w0 if wind_next is None or not has_wind else _rows(wind_next, (nb, 3))
    fail = _rows(np.inf if rotor_failure_time is None else rotor_failure_time, (nb, n))
    return _one_step(veh, x, u, has_wind, w0, w1, float(dt), float(time), fail)[0]


def _check(veh: NonlinearVehicle, x0, controls, wind, dt, failure):
    nb = veh.size
    x0 = np.asarray(x0, dtype=float)
    controls = np.asarray(controls, dtype=float)
    if x0.shape != (nb, veh.n_states):
        raise ValueError(f"x0 must have shape ({nb}, {veh.n_states}), got {x0.shape}")
    if controls.ndim != 3 or controls.shape[0] != nb or controls.shape[2] != veh.n_inputs:
        raise ValueError(
            f"controls must have shape ({nb}, n_t, {veh.n_inputs}), got {controls.shape}"
        )
    nt = controls.shape[1]
    if nt < 1:
        raise ValueError("controls need at least one time step")
    if wind is not None:
        wind = np.asarray(wind, dtype=float)
        if wind.shape != (nb, nt, 3):
            raise ValueError(f"wind must have shape ({nb}, {nt}, 3), got {wind.shape}")
    if not (np.isfinite(dt) and dt > 0.0):
        raise ValueError(f"dt must be positive and finite, got {dt}")
    if failure is not None:
        failure = np.asarray(failure, dtype=float)
        if failure.shape != (nb, veh.n_rotors):
            raise ValueError(
                f"rotor_failure_time must have shape ({nb}, {veh.n_rotors}), got {failure.shape}"
            )
    for name, v in (("x0", x0), ("controls", controls), ("wind", wind)):
        if v is not None and not np.all(np.isfinite(v)):
            raise ValueError(f"{name} must be finite")
    return x0, controls, wind, failure


def simulate(
    vehicle: NonlinearVehicle,
    x0: FloatArray,
    controls: FloatArray,
    wind: FloatArray | None,
    dt: float,
    *,
    rotor_failure_time: FloatArray | None = None,
    controller: Controller | None = None,
    threads: int | None = None,
) -> SimulationHistory:
    """Simulate B vehicles with RK4 at a fixed step.

    Parameters
    ----------
    vehicle : NonlinearVehicle
    x0 : numpy.ndarray, shape (B, n_x)
        Initial states (e.g. the trim, :func:`hoverlta.core.nonlinear.trim.hover_trim`).
    controls : numpy.ndarray, shape (B, n_t, 3 n)
        Commanded absolute inputs at each sample, rotor-major: collective,
        longitudinal cyclic, lateral cyclic [rad]; held over each step.
    wind : numpy.ndarray, shape (B, n_t, 3), or None
        Wind velocity, earth axes (north, east, down) [m/s], at each sample (None: calm).
    dt : float
        Step [s].
    rotor_failure_time : numpy.ndarray, shape (B, n), optional
        When each rotor fails [s] (``inf``: never).
    controller : callable, optional
        A feedback loop closed around the model: ``controller(k, t, x)`` with the step
        ``k`` [-], its start ``t = k dt`` [s] and the states ``x`` ``(B, n_x)`` at it,
        returns inputs ``(B, 3 n)`` [rad] that are added to ``controls[:, k]`` and held
        over the step. Called once per step, in order (``n_t - 1`` calls; the last
        sample is recorded with the last step's feedback held).
    threads : int, optional
        Threads the batch is split over without a controller (default: one per core,
        :func:`default_threads`, at least :data:`MIN_PER_THREAD` vehicles each); the
        result does not depend on it.

    Returns
    -------
    SimulationHistory
        ``n_t`` samples from ``t = 0``.
    """
    veh = vehicle
    x0, controls, wind, failure = _check(veh, x0, controls, wind, dt, rotor_failure_time)
    nb, nt, n = veh.size, controls.shape[1], veh.n_rotors
    state = np.empty((nb, nt, veh.n_states))
    applied = np.empty((nb, nt, veh.n_inputs))
    saturated = np.empty((nb, nt, veh.n_inputs), dtype=bool)
    thrust, torque, power = (np.empty((nb, nt, n)) for _ in range(3))
    clipped = np.empty((nb, nt, n), dtype=bool)
    tension = np.empty((nb, nt))
    time = np.arange(nt) * dt
    has_wind = wind is not None
    fail = _rows(np.inf if failure is None else failure, (nb, n))
    dt = float(dt)
    if controller is None and veh.rotors.table is not None:
        x0, controls = kernel.arg(x0), kernel.arg(controls)
        wind = kernel.arg(wind) if has_wind else None

        def run(start, stop):
            sl = slice(start, stop)
            kernel.simulate_batch(kernel.part(veh.packed, start, stop), x0[sl], controls[sl],
                                  has_wind, wind[sl] if has_wind else np.zeros((1, 1, 3)), dt,
                                  fail[sl], state[sl], applied[sl], saturated[sl], thrust[sl],
                                  torque[sl], power[sl], clipped[sl], tension[sl],
                                  kernel.workspace(n, veh.n_states))  # fmt: skip

        _in_threads(run, nb, threads)
        return _history(veh, time, state, applied, thrust, torque, power, saturated, clipped,
                        tension)  # fmt: skip
    x = kernel.arg(x0)
    calm = np.zeros((nb, 3))
    feedback = None
    for k in range(nt):
        t = float(time[k])
        if controller is not None and k + 1 < nt:
            feedback = np.asarray(controller(k, t, x.copy()), dtype=float)
            if feedback.shape != (nb, veh.n_inputs) or not np.all(np.isfinite(feedback)):
                raise ValueError(f"the controller must return finite inputs of shape "
                                 f"({nb}, {veh.n_inputs}), got {feedback.shape}")  # fmt: skip
        u = kernel.arg(controls[:, k] if feedback is None else controls[:, k] + feedback)
        w0 = kernel.arg(wind[:, k]) if has_wind else calm
        w1 = kernel.arg(wind[:, k + 1]) if has_wind and k + 1 < nt else w0
        state[:, k] = x
        x_next, ev = _one_step(veh, x, u, has_wind, w0, w1, dt, t, fail, advance=k + 1 < nt)
        lo = ev.rotors
        applied[:, k], saturated[:, k], tension[:, k] = ev.applied, ev.saturated, ev.tension
        thrust[:, k], torque[:, k], power[:, k] = lo.thrust, lo.torque, lo.power
        clipped[:, k] = lo.inflow_clipped
        x = x_next
    return _history(veh, time, state, applied, thrust, torque, power, saturated, clipped, tension)


def default_threads() -> int:
    """Threads a batch is split over: the cores this process may run on [-]."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


MIN_PER_THREAD = 16
"""Fewest vehicles a thread of :func:`simulate` is given [-]."""


def _in_threads(run, nb: int, threads: int | None) -> None:
    """``run(start, stop)`` over the batch, split into equal parts run at once (the
    kernel releases the GIL); the first part in this thread."""
    k = default_threads() if threads is None else int(threads)
    k = max(1, min(k, nb // MIN_PER_THREAD))
    edges = [round(i * nb / k) for i in range(k + 1)]
    if k == 1:
        run(0, nb)
        return
    with ThreadPoolExecutor(max_workers=k - 1) as pool:
        futures = [pool.submit(run, edges[i], edges[i + 1]) for i in range(1, k)]
        run(edges[0], edges[1])
        for f in futures:
            f.result()


def _history(veh, time, state, applied, thrust, torque, power, saturated, clipped, tension):
    return SimulationHistory(
        time=time, state=state, controls=applied, thrust=thrust, torque=torque, power=power,
        saturated=saturated, inflow_clipped=clipped, tension=tension,
        state_names=veh.state_names, input_names=veh.input_names,
    )  # fmt: skip
