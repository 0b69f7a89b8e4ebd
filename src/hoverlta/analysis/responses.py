"""Time responses of a vehicle's linear hover model to control inputs (Figs. 6-9).

The 8-state hover model about the dynamic centers (``x = [u_DC, v_DC, w_DC, p,
q, r, phi, theta]``, :mod:`hoverlta.core.linear_model`) is augmented with the
heading, ``psi' = r`` (small angles in hover), to 9 states. A control input is
a per-rotor control vector ``w`` (3 n weights [rad per unit], a named mixing
or one rotor's control) times a scalar history ``a(t)`` [rad], so every
vehicle's input enters through one column ``B w``: vehicles with different
numbers of rotors are then batched in one call of
:func:`hoverlta.core.responses.forced_response` (exact zero-order hold by the
block matrix exponential, no fixed-step integrator). Per-rotor histories of
shape (N, 3 n) are accepted for one vehicle.

The outputs are the DC velocities and the attitudes, as plotted in the
paper's Figs. 6-9 (SI: m/s, rad/s, rad; w_DC positive down). Long-time
behaviour comes from :func:`hoverlta.core.steady_state.steady_state` (settling
value, or drift rate of an integrator). The result objects are in
:mod:`hoverlta.analysis.response_results`; the paper's Figs. 6-9 for the
bundled vehicles at full payload in :mod:`hoverlta.paper.figures`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.analysis.mixing_design.accelerations import named_control_vector
from hoverlta.analysis.response_results import (
    OUTPUTS,
    ControlInput,
    ResponseSet,
    VehicleResponse,
)
from hoverlta.core.linear_model import STATES
from hoverlta.core.responses import forced_response
from hoverlta.core.steady_state import steady_state

__all__ = ["augmented_model", "control_input", "forced_responses", "step_responses", "time_vector"]

def augmented_model(
    analysis: HoverAnalysis, model: str = "paper"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The 8-state hover model plus the heading ``psi' = r``: (A (9, 9), B (9, 3 n)).

    Parameters
    ----------
    analysis : HoverAnalysis
    model : {"paper", "coupled"}
        The paper's model (Eqs. 8-9: no longitudinal/lateral cross terms in A)
        or the coupled model.
    """
    if model not in ("paper", "coupled"):
        raise ValueError(f"model must be 'paper' or 'coupled', got {model!r}")
    a8, b8 = analysis.state_space("coupled", model)
    a = np.zeros((9, 9))
    a[:8, :8] = a8
    a[8, STATES.index("r")] = 1.0
    b = np.zeros((9, b8.shape[1]))
    b[:8] = b8
    return a, b


def control_input(
    analysis: HoverAnalysis,
    control: str | ArrayLike,
    amplitude: float | None = None,
    kind: str = "step",
    description: str = "",
) -> ControlInput:
    """Resolve a control (mixing name, ``"<rotor>.<control>"`` or weights) for a vehicle.

    Parameters
    ----------
    analysis : HoverAnalysis
    control : str or array_like, shape (n, 3) or (3 n,)
        A mixing of :meth:`HoverAnalysis.mixing_weights`, a per-rotor input of
        :attr:`HoverAnalysis.input_names`, or per-rotor weights [rad per unit].
    amplitude : float, optional
        Step size [rad].
    kind : {"step", "history"}
    description : str, optional

    Raises
    ------
    ValueError
        Unknown control name or a mixing the vehicle cannot form.
    """
    n = analysis.n
    if isinstance(control, str):
        vec = named_control_vector(analysis, control)
        name = control
    else:
        vec = np.asarray(control, dtype=float).reshape(-1)
        if vec.shape != (3 * n,) or not np.all(np.isfinite(vec)):
            raise ValueError(f"control weights must be finite with shape ({n}, 3) or ({3 * n},)")
        name = "custom"
    if not description:
        description = name.replace("_", " ")
    return ControlInput(
        name=name,
        weights=vec.reshape(n, 3),
        rotor_names=tuple(analysis.vehicle.rotor_names),
        kind=kind,
        amplitude=None if amplitude is None else float(amplitude),
        description=description,
    )


def time_vector(duration: float, dt: float) -> NDArray[np.float64]:
    """Uniform sample times ``0, dt, ..., duration`` [s] (duration rounded to whole steps).

    Raises
    ------
    ValueError
        Non-positive or non-finite duration or step, or fewer than one step.
    """
    if not (np.isfinite(duration) and np.isfinite(dt)) or duration <= 0.0 or dt <= 0.0:
        raise ValueError("duration and dt must be positive and finite")
    steps = int(round(duration / dt))
    if steps < 1:
        raise ValueError(f"dt ({dt:g} s) must not exceed the duration ({duration:g} s)")
    if steps > 2_000_000:
        raise ValueError(f"{steps} time steps: use a larger dt or a shorter duration")
    return dt * np.arange(steps + 1, dtype=float)


def _as_list(analyses: HoverAnalysis | Sequence[HoverAnalysis]) -> list[HoverAnalysis]:
    if isinstance(analyses, HoverAnalysis):
        return [analyses]
    out = list(analyses)
    if not out:
        raise ValueError("no vehicles to simulate")
    return out


def _per_vehicle(value, k: int, what: str) -> list:
    """A control given once for all vehicles, or one per vehicle."""
    if isinstance(value, str) or value is None:
        return [value] * k
    if (
        isinstance(value, list | tuple)
        and len(value) == k
        and all(isinstance(v, str) or np.ndim(v) >= 1 for v in value)
    ):
        return list(value)
    if k == 1:
        return [np.asarray(value, dtype=float)]
    raise ValueError(f"{what}: give one name for all vehicles or one entry per vehicle")


def _snap(x: float) -> float:
    """Rounding noise of the steady-state solve (< 1e-12 in SI units) as 0."""
    x = float(x)
    return 0.0 if abs(x) < 1e-12 else x


def forced_responses(
    analyses: HoverAnalysis | Sequence[HoverAnalysis],
    control: str | ArrayLike | Sequence[str | ArrayLike],
    t: ArrayLike,
    history: ArrayLike,
    model: str = "paper",
    labels: Sequence[str] | None = None,
    title: str = "",
    outputs: Sequence[str] = OUTPUTS,
    kind: str = "history",
    amplitude: float | None = None,
    description: str = "",
) -> ResponseSet:
    """Responses to a control held constant over each sample interval (ZOH).

    Parameters
    ----------
    analyses : HoverAnalysis or sequence of HoverAnalysis
        One or many vehicles; all are simulated in one batched call.
    control : str, array_like or sequence
        The control each vehicle receives: a mixing or per-rotor input name
        (resolved per vehicle), per-rotor weights (n, 3) [rad per unit], or
        one such entry per vehicle.
    t : array_like, shape (N,)
        Uniform, increasing sample times [s] (e.g. :func:`time_vector`).
    history : array_like, shape (N,) or (N, 3 n)
        Amplitude of the control at the samples [rad] (applied over
        ``[t_k, t_(k+1))``); or, for one vehicle with ``control=None``, the
        per-rotor inputs (N, 3 n) [rad].
    model : {"paper", "coupled"}
    labels : sequence of str, optional
        Series labels (default: the vehicle names).
    title : str, optional
    outputs : sequence of str
        Outputs to list as the set's panels (all are always computed).
    kind, amplitude, description
        Input description for the result.

    Returns
    -------
    ResponseSet

    Raises
    ------
    ValueError
        Bad time vector or history, unknown control names.
    """
    items = _as_list(analyses)
    k = len(items)
    t = np.asarray(t, dtype=float)
    hist = np.asarray(history, dtype=float)
    labels = list(labels) if labels is not None else [a.vehicle.name for a in items]
    if len(labels) != k:
        raise ValueError(f"{len(labels)} labels for {k} vehicles")
    for o in outputs:
        if o not in OUTPUTS:
            raise ValueError(f"unknown output {o!r} (outputs: {', '.join(OUTPUTS)})")
    systems = [augmented_model(a, model) for a in items]
    A = np.stack([s[0] for s in systems])
    if control is None:
        if k != 1 or hist.ndim != 2 or hist.shape[1] != 3 * items[0].n:
            raise ValueError(
                "without a named control, give one vehicle and a history of shape (N, 3 n)"
            )
        inputs = [
            ControlInput(
                name="per-rotor",
                weights=np.full((items[0].n, 3), np.nan),
                rotor_names=tuple(items[0].vehicle.rotor_names),
                kind=kind,
                amplitude=None,
                description=description or "per-rotor input history",
            )
        ]
        res = forced_response(A[0], systems[0][1], t, hist)
        states = res.states[None]
        u_final = hist[-1]
        ss = steady_state(A[0], systems[0][1], u_final)
        ss = type(ss)(*(np.asarray(f)[None] for f in ss))
    else:
        if hist.ndim != 1:
            raise ValueError(f"history must have shape (N,) for a named control, got {hist.shape}")
        controls = _per_vehicle(control, k, "control")
        inputs = [
            control_input(a, c, amplitude, kind, description)
            for a, c in zip(items, controls, strict=True)
        ]
        b = np.stack(
            [s[1] @ ci.weights.reshape(-1) for s, ci in zip(systems, inputs, strict=True)]
        )[..., None]  # (k, 9, 1)
        res = forced_response(A, b, t, hist[:, None])
        states = res.states
        ss = steady_state(A, b, np.full((k, 1), hist[-1]))
    out = []
    for i, a in enumerate(items):
        out.append(
            VehicleResponse(
                label=labels[i],
                vehicle=a.vehicle.name,
                beta=float(a.batch.props.beta[0]),
                model=model,
                t=res.t,
                outputs={name: states[i, :, j].copy() for j, name in enumerate(OUTPUTS)},
                input=inputs[i],
                steady_value={n: _snap(ss.x[i, j]) for j, n in enumerate(OUTPUTS)},
                drift_rate={n: _snap(ss.rate[i, j]) for j, n in enumerate(OUTPUTS)},
                growth_order={n: int(ss.growth_order[i, j]) for j, n in enumerate(OUTPUTS)},
                settling_time_constant=float(ss.time_constant[i]),
            )
        )
    desc = inputs[0].description
    return ResponseSet(
        title=title or f"Response to {desc}",
        input_description=desc,
        responses=out,
        outputs=tuple(outputs),
    )


def step_responses(
    analyses: HoverAnalysis | Sequence[HoverAnalysis],
    control: str | ArrayLike | Sequence[str | ArrayLike],
    amplitude: float = np.radians(1.0),
    duration: float = 300.0,
    dt: float = 0.5,
    model: str = "paper",
    labels: Sequence[str] | None = None,
    title: str = "",
    outputs: Sequence[str] = OUTPUTS,
    description: str = "",
) -> ResponseSet:
    """Responses to a step of a control applied at t = 0 from trim (Figs. 6-9).

    Parameters
    ----------
    analyses : HoverAnalysis or sequence of HoverAnalysis
    control : str, array_like or sequence
        As in :func:`forced_responses`.
    amplitude : float
        Step size [rad] (default 1 deg, as in the paper's figures).
    duration : float
        Length of the response [s] (default 300 s: the heave time constant is
        38-67 s and the pitch period 24 s).
    dt : float
        Sample interval [s]; the response is exact at the samples.
    model, labels, title, outputs, description
        As in :func:`forced_responses`.

    Returns
    -------
    ResponseSet
    """
    if not np.isfinite(amplitude):
        raise ValueError("amplitude must be finite")
    t = time_vector(duration, dt)
    return forced_responses(
        analyses,
        control,
        t,
        np.full(t.size, float(amplitude)),
        model=model,
        labels=labels,
        title=title,
        outputs=outputs,
        kind="step",
        amplitude=float(amplitude),
        description=description,
    )
