"""The result objects of time responses: the input, one vehicle's response, a set.

:class:`ControlInput` (per-rotor weights and the kind of history),
:class:`VehicleResponse` (outputs against time with steady values and drift
rates) and :class:`ResponseSet` (several vehicles, e.g. one paper figure),
with the output names and their SI units (m/s, rad/s, rad; w_DC positive
down) and JSON forms.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.rows import finite_or_none
from hoverlta.core.linear_model import STATES

__all__ = ["OUTPUTS", "OUTPUT_KINDS", "ControlInput", "ResponseSet", "VehicleResponse"]

#: Output names: the 8 model states and the heading psi.
OUTPUTS: tuple[str, ...] = (*STATES, "psi")
#: Kind of each output (for display units: speed m/s, angular velocity rad/s, angle rad).
OUTPUT_KINDS: dict[str, str] = {
    "u_DC": "speed", "v_DC": "speed", "w_DC": "speed", "p": "angular_velocity",
    "q": "angular_velocity", "r": "angular_velocity", "phi": "angle", "theta": "angle",
    "psi": "angle",
}  # fmt: skip
_SI_UNIT = {"speed": "m/s", "angular_velocity": "rad/s", "angle": "rad"}


@dataclass(frozen=True)
class ControlInput:
    """What drives a response: a per-rotor control vector and its history.

    Attributes
    ----------
    name : str
        Mixing or per-rotor input name (or ``"custom"``).
    weights : numpy.ndarray, shape (n, 3)
        Per-rotor deflection per unit of the input [rad per unit]:
        collective, longitudinal cyclic, lateral cyclic.
    rotor_names : tuple of str
    kind : str
        ``"step"`` or ``"history"``.
    amplitude : float or None
        Step size [rad] (steps only).
    description : str
    """

    name: str
    weights: NDArray[np.float64]
    rotor_names: tuple[str, ...]
    kind: str = "step"
    amplitude: float | None = None
    description: str = ""

    def to_dict(self) -> dict:
        """JSON-ready dictionary; per-rotor weights by control [rad per unit]."""
        return {
            "name": self.name,
            "kind": self.kind,
            "amplitude": self.amplitude,
            "description": self.description,
            "weights": {
                r: {
                    "collective": finite_or_none(w[0]),
                    "longitudinal_cyclic": finite_or_none(w[1]),
                    "lateral_cyclic": finite_or_none(w[2]),
                }
                for r, w in zip(self.rotor_names, self.weights, strict=True)
            },
        }


@dataclass(frozen=True)
class VehicleResponse:
    """Time response of one vehicle (SI: m/s, rad/s, rad; w_DC positive down).

    Attributes
    ----------
    label : str
        Series label (the vehicle name, or a variant of it).
    vehicle : str
    beta : float
        Buoyancy ratio F_B / (M g) [-].
    model : str
        ``"paper"`` or ``"coupled"``.
    t : numpy.ndarray, shape (N,)
        Sample times [s].
    outputs : dict of str to numpy.ndarray, shape (N,)
        :data:`OUTPUTS` at the sample times.
    input : ControlInput
    steady_value : dict of str to float
        Final value of each output from trim under the final input level
        (NaN where the output ramps or never settles) [SI].
    drift_rate : dict of str to float
        Coefficient of t in the secular drift of outputs that do not settle
        (e.g. u_DC under cyclic: the steady acceleration) [SI/s]; 0 otherwise.
    growth_order : dict of str to int
        0 settles, 1 ramps, 2 parabola, -1 nothing claimed.
    settling_time_constant : float
        Slowest time constant of the non-integrator poles [s].
    """

    label: str
    vehicle: str
    beta: float
    model: str
    t: NDArray[np.float64]
    outputs: dict[str, NDArray[np.float64]]
    input: ControlInput
    steady_value: dict[str, float] = field(default_factory=dict)
    drift_rate: dict[str, float] = field(default_factory=dict)
    growth_order: dict[str, int] = field(default_factory=dict)
    settling_time_constant: float = float("nan")

    @staticmethod
    def unit(output: str) -> str:
        """SI unit of an output."""
        return _SI_UNIT[OUTPUT_KINDS[output]]

    def final(self) -> dict[str, float]:
        """Values at the last sample [SI]."""
        return {k: float(v[-1]) for k, v in self.outputs.items()}

    def final_rate(self) -> dict[str, float]:
        """Rate of change over the last sample interval [SI/s] (e.g. r_dot at the end)."""
        dt = float(self.t[-1] - self.t[-2])
        return {k: float(v[-1] - v[-2]) / dt for k, v in self.outputs.items()}

    def at(self, time: float) -> dict[str, float]:
        """Values at the sample nearest to ``time`` [s] (SI)."""
        i = int(np.argmin(np.abs(self.t - time)))
        return {k: float(v[i]) for k, v in self.outputs.items()}

    def to_dict(self, every: int = 1) -> dict:
        """JSON-ready dictionary (SI); ``every``: keep every k-th sample."""
        sl = slice(None, None, max(1, int(every)))
        return {
            "label": self.label,
            "vehicle": self.vehicle,
            "beta": self.beta,
            "model": self.model,
            "units": {k: self.unit(k) for k in self.outputs},
            "input": self.input.to_dict(),
            "t": self.t[sl].tolist(),
            "outputs": {k: v[sl].tolist() for k, v in self.outputs.items()},
            "final": self.final(),
            "final_rate": self.final_rate(),
            "steady_value": {k: finite_or_none(v) for k, v in self.steady_value.items()},
            "drift_rate": {k: finite_or_none(v) for k, v in self.drift_rate.items()},
            "growth_order": dict(self.growth_order),
            "settling_time_constant": finite_or_none(self.settling_time_constant),
        }


@dataclass(frozen=True)
class ResponseSet:
    """Responses of several vehicles to one kind of input, e.g. one paper figure.

    Attributes
    ----------
    title : str
    input_description : str
    responses : list of VehicleResponse
    outputs : tuple of str
        The outputs to show, in order (the paper's panels).
    figure : int or None
        The paper's figure number.
    note : str
    """

    title: str
    input_description: str
    responses: list[VehicleResponse]
    outputs: tuple[str, ...]
    figure: int | None = None
    note: str = ""

    def __getitem__(self, label: str) -> VehicleResponse:
        for r in self.responses:
            if r.label == label:
                return r
        raise KeyError(label)

    @property
    def labels(self) -> list[str]:
        """Labels of the responses, in order."""
        return [r.label for r in self.responses]

    def to_dict(self, every: int = 1) -> dict:
        """JSON-ready dictionary of the set and its responses (SI).

        Parameters
        ----------
        every : int
            Keep every k-th time sample of each response [-].

        Returns
        -------
        dict
        """
        return {
            "title": self.title,
            "figure": self.figure,
            "input": self.input_description,
            "outputs": list(self.outputs),
            "note": self.note,
            "responses": [r.to_dict(every) for r in self.responses],
        }
