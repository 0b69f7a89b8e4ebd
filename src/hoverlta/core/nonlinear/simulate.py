"""Fixed-step simulation of B vehicles at once (classical fourth-order Runge-Kutta).

Inputs are held over each step (zero-order hold, as a flight computer applies
them); the wind is linear between its samples, so its rate over a step is
``(W_{k+1} - W_k) / dt``. After each step the attitude quaternion is normalised
(the projection keeps ``|q| = 1`` to rounding). A rotor fails at the first stage
time at or after its failure time. One Python iteration per time step, none per
vehicle; inside, the states are held with the batch last (``(n_x, B)``), so that each
operation of :func:`hoverlta.core.nonlinear.equations.rates` runs over the batch.
A ``controller`` callback closes a feedback loop: its inputs for each step are computed
from the states at the step's start.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear.equations import rates
from hoverlta.core.nonlinear.vehicle import NonlinearVehicle

__all__ = ["Controller", "SimulationHistory", "simulate", "step"]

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


def _advance(veh, x, u, w0, w1, dt, t, fail, k1=None):
    """One RK4 step of the batch-last states ``x`` (n_x, B); ``k1`` the derivative at
    the step's start if already computed. Wind linear from ``w0`` to ``w1`` (3, B)."""

    def working(at):
        return None if fail is None else fail > at

    wm = rate = None
    if w0 is not None:
        wm, rate = 0.5 * (w0 + w1), (w1 - w0) / dt
    if k1 is None:
        k1 = rates(veh, x, u, w0, rate, working(t)).derivative
    k2 = rates(veh, x + (0.5 * dt) * k1, u, wm, rate, working(t + 0.5 * dt)).derivative
    k3 = rates(veh, x + (0.5 * dt) * k2, u, wm, rate, working(t + 0.5 * dt)).derivative
    k4 = rates(veh, x + dt * k3, u, w1, rate, working(t + dt)).derivative
    x = x + (dt / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)
    q = x[3:7]
    x[3:7] = q / np.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    return x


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

    def rows(a):
        return None if a is None else np.ascontiguousarray(np.asarray(a, dtype=float).T)

    w0 = rows(wind)
    w1 = w0 if wind_next is None else rows(wind_next)
    fail = rows(rotor_failure_time)
    return _advance(veh, rows(x), rows(u), w0, w1, dt, time, fail).T.copy()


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
    x = np.ascontiguousarray(x0.T)  # batch last: every operation runs over the batch
    fail = None if failure is None else np.ascontiguousarray(failure.T)

    def rows(a):
        return np.ascontiguousarray(a.T)

    def record(k, ev):
        lo = ev.rotors
        applied[:, k], saturated[:, k] = ev.applied.T, ev.saturated.T
        thrust[:, k], torque[:, k], power[:, k] = lo.thrust.T, lo.torque.T, lo.power.T
        clipped[:, k], tension[:, k] = lo.inflow_clipped.T, ev.tension

    w1 = None if wind is None else rows(wind[:, 0])
    feedback = None
    for k in range(nt):
        t = time[k]
        if controller is not None and k + 1 < nt:
            feedback = np.asarray(controller(k, t, x.T.copy()), dtype=float)
            if feedback.shape != (nb, veh.n_inputs) or not np.all(np.isfinite(feedback)):
                raise ValueError(f"the controller must return finite inputs of shape "
                                 f"({nb}, {veh.n_inputs}), got {feedback.shape}")  # fmt: skip
        u = rows(controls[:, k] if feedback is None else controls[:, k] + feedback)
        rate = None
        if wind is not None:
            w0 = w1
            w1 = rows(wind[:, k + 1]) if k + 1 < nt else w0
            rate = (w1 - w0) / dt
        else:
            w0 = None
        e1 = rates(veh, x, u, w0, rate, None if fail is None else fail > t)
        state[:, k] = x.T
        record(k, e1)
        if k + 1 == nt:
            break
        x = _advance(veh, x, u, w0, w1, dt, t, fail, e1.derivative)
    return SimulationHistory(
        time=time, state=state, controls=applied, thrust=thrust, torque=torque, power=power,
        saturated=saturated, inflow_clipped=clipped, tension=tension,
        state_names=veh.state_names, input_names=veh.input_names,
    )  # fmt: skip
