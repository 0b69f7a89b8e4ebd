"""The paper's Figs. 6-9: which step, which vehicles and which panels.

:data:`PAPER_FIGURES` names each response figure's control, outputs, default
duration and caption; :func:`paper_figure_responses` runs it for the three
bundled configurations at full payload with
:func:`hoverlta.analysis.responses.step_responses` (SI: m/s, rad/s, rad).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.hover import HoverAnalysis, analyze
from hoverlta.analysis.response_results import ResponseSet
from hoverlta.analysis.responses import step_responses
from hoverlta.model.loader import load_vehicle

__all__ = [
    "PAPER_CONFIGURATIONS",
    "PAPER_FIGURES",
    "paper_figure_nonlinear",
    "paper_figure_responses",
]

#: The paper's response figures: figure -> (control, outputs, default duration [s], caption).
PAPER_FIGURES: dict[int, tuple[str, tuple[str, ...], float, str]] = {
    6: ("collective", ("w_DC", "u_DC", "q", "theta"), 300.0,
        "Fig. 6: longitudinal response to a 1-deg collective step on all rotors"),
    7: ("longitudinal_cyclic", ("u_DC", "w_DC", "q", "theta"), 300.0,
        "Fig. 7: longitudinal response to a 1-deg longitudinal cyclic step on all rotors"),
    8: ("lateral_cyclic", ("v_DC", "p", "r", "phi"), 300.0,
        "Fig. 8: lateral response to a 1-deg lateral cyclic step on all rotors"),
    9: ("differential_cyclic", ("r", "psi", "v_DC", "p"), 120.0,
        "Fig. 9: directional response to a 1-deg differential cyclic step"),
}  # fmt: skip
PAPER_CONFIGURATIONS = ("birotor", "trirotor", "quadrotor")


def paper_figure_responses(
    figure: int,
    analyses: Mapping[str, HoverAnalysis] | None = None,
    amplitude: float = np.radians(1.0),
    duration: float | None = None,
    dt: float = 0.2,
    model: str = "paper",
    quadrotor_lateral_yaw: bool = True,
) -> ResponseSet:
    """The data of the paper's Figs. 6-9: the three configurations at full payload.

    Parameters
    ----------
    figure : {6, 7, 8, 9}
        6: collective on all rotors; 7: longitudinal cyclic on all rotors;
        8: lateral cyclic on all rotors; 9: each configuration's yaw control,
        the differential cyclic (birotor and quadrotor: opposite fore-aft
        cyclic on the left and right rotors; trirotor: plus lateral cyclic on
        the tail rotor), with r, psi (the integral of r), v_DC and p.
    analyses : mapping of str to HoverAnalysis, optional
        Keyed by ``"birotor"``, ``"trirotor"``, ``"quadrotor"``; default the
        bundled vehicles at full payload (beta = 0.854).
    amplitude : float
        Step size [rad] (the paper: 1 deg).
    duration : float, optional
        [s]; default 300 s for Figs. 6-8 and 120 s for Fig. 9 (r ramps: psi
        grows with t^2).
    dt : float
        Sample interval [s] (0.2 s resolves the 6-s roll-sway oscillation).
    model : {"paper", "coupled"}
    quadrotor_lateral_yaw : bool
        Fig. 9 only: add the quadrotor's yaw by equal lateral cyclic (front
        pair right, rear pair left), which the text says gives "the response
        shown in Fig. 9" with a rotation point ahead of the DC.

    Returns
    -------
    ResponseSet
    """
    if figure not in PAPER_FIGURES:
        raise ValueError(f"figure must be one of {sorted(PAPER_FIGURES)}, got {figure!r}")
    control, outputs, default_duration, caption = PAPER_FIGURES[figure]
    if analyses is None:
        analyses = {n: analyze(load_vehicle(n)) for n in PAPER_CONFIGURATIONS}
    items = [analyses[n] for n in PAPER_CONFIGURATIONS]
    controls: list[str | NDArray] = [control] * len(items)
    labels = list(PAPER_CONFIGURATIONS)
    note = "bundled vehicles at full payload; the paper's model (Eqs. 8-9) unless stated"
    if figure == 9 and quadrotor_lateral_yaw:
        quad = analyses["quadrotor"]
        w = np.zeros((quad.n, 3))
        w[:, 2] = [1.0 if r.x > 0 else -1.0 for r in quad.vehicle.rotors]
        items.append(quad)
        controls.append(w)
        labels.append("quadrotor, lateral cyclic (front right, rear left)")
        note += "; the fourth series is the quadrotor's yaw by equal lateral cyclic"
    beta = float(items[0].batch.props.beta[0])
    result = step_responses(
        items,
        controls,
        amplitude=amplitude,
        duration=default_duration if duration is None else duration,
        dt=dt,
        model=model,
        labels=labels,
        title=f"{caption} (beta = {beta:.2f})",
        outputs=outputs,
        description=f"{np.degrees(amplitude):g}-deg {control.replace('_', ' ')} step",
    )
    return ResponseSet(
        title=result.title,
        input_description=result.input_description,
        responses=result.responses,
        outputs=result.outputs,
        figure=figure,
        note=note,
    )


def paper_figure_nonlinear(
    rs: ResponseSet, analyses: Mapping[str, HoverAnalysis] | None = None
) -> ResponseSet:
    """The steps of one of Figs. 6-9 flown in the nonlinear 6-DOF model.

    :func:`hoverlta.analysis.nonlinear_comparison.nonlinear_response_set` with each
    series' vehicle (the configuration its label names).

    Parameters
    ----------
    rs : ResponseSet
        :func:`paper_figure_responses`' set.
    analyses : mapping of str to HoverAnalysis, optional
        As for :func:`paper_figure_responses` (default: the bundled vehicles).

    Returns
    -------
    ResponseSet
    """
    from hoverlta.analysis.nonlinear_comparison import nonlinear_response_set

    if analyses is None:
        analyses = {n: analyze(load_vehicle(n)) for n in PAPER_CONFIGURATIONS}
    items = [analyses[next(n for n in PAPER_CONFIGURATIONS if r.label.startswith(n))]
             for r in rs.responses]  # fmt: skip
    return nonlinear_response_set(rs, items)
