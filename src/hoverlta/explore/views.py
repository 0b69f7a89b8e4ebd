"""The explorer's views of one edited vehicle, as JSON for the page (display units).

One reason: put the analysis of the edited vehicle into the shapes the page draws:
the controls with their values and ranges, the three views' geometry (from
:func:`hoverlta.drawing.layout.vehicle_layout`, projected as the drawings of
``hoverlta draw`` project it: side view nose right with height up, top view nose
right with the right side down, front view looking aft with the right side on the
left), the roots in the s-plane of the paper's decoupled models and the coupled
model, the modes (``hoverlta analyze --format json``'s ``modes``), Table 2, the
thrust margins (the figures ``hoverlta check`` uses) and a step response. Every
number comes from :func:`hoverlta.analyze` and the analysis layer; this module
converts units and arranges. Each view's computing time is measured and returned
(``timing_ms``) so the page and the benchmark can show it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np

from hoverlta.analysis.hover import HoverAnalysis, analyze
from hoverlta.analysis.response_results import OUTPUT_KINDS, OUTPUTS
from hoverlta.analysis.responses import step_responses
from hoverlta.core.constants import G0
from hoverlta.drawing.layout import VehicleLayout, vehicle_layout
from hoverlta.explore.controls import (
    GROUP_SET,
    Control,
    ExploreState,
    edited_vehicle,
    vehicle_controls,
)
from hoverlta.explore.store import StoredVehicle
from hoverlta.model.display import display_unit, to_display
from hoverlta.model.errors import InputError, problem
from hoverlta.model.vehicle import Vehicle
from hoverlta.sweeps.requirements import vehicle_figures

__all__ = ["TABLE2_COLUMNS", "explore_view"]

TABLE2_COLUMNS = (("u_dot", "accel_per_angle"), ("w_dot", "accel_per_angle"),
                  ("q_dot", "angaccel_per_angle"), ("v_dot", "accel_per_angle"),
                  ("p_dot", "angaccel_per_angle"), ("r_dot", "angaccel_per_angle"))  # fmt: skip
"""Table 2's columns (as ``hoverlta analyze`` prints them) and their kinds."""

RESPONSE_SAMPLES = 300
"""Sample intervals of the step response [-] (exact at the samples)."""


class _Units:
    """SI -> display conversion of one unit system (angular velocity in deg/s)."""

    def __init__(self, system: str):
        self.system = system

    def unit(self, kind: str) -> str:
        if kind == "angular_velocity":
            return "deg/s"
        if kind == "payload":
            return "lbf" if self.system == "us" else "kg"
        return display_unit(kind, self.system) if kind != "number" else ""

    def __call__(self, value: float | None, kind: str) -> float | None:
        if value is None or not math.isfinite(value):
            return None
        if kind == "number":
            return float(value)
        if kind == "angular_velocity":
            return float(value) * to_display(1.0, "angle", self.system)[0]
        if kind == "payload":  # a weight in US units (the paper's lbf), a mass in SI
            return to_display(value * G0, "force", "us")[0] if self.system == "us" else value
        return to_display(float(value), kind, self.system)[0]


def _timed(timing: dict[str, float], name: str, fn: Callable):
    t0 = time.perf_counter()
    out = fn()
    timing[name] = round((time.perf_counter() - t0) * 1e3, 3)
    return out


# --------------------------------------------------------------------------- controls


def _display_kind(c: Control) -> str:
    return "payload" if c.kind == "mass_or_weight" else c.kind


def _base_value(c: Control, v: Vehicle) -> float | None:
    """A control's value in the base vehicle [SI]; None: the rotors differ (group)."""
    if c.rotor is not None:
        return float(getattr(v.rotors[v.rotor_names.index(c.rotor)], c.field))
    if c.key in GROUP_SET:
        values = {float(getattr(r, c.key.split(".")[1])) for r in v.rotors}
        return values.pop() if len(values) == 1 else None
    return {"payload": v.payload_mass, "Z_B": v.Z_B, "X_B": v.X_B, "tail_arm": v.tail.arm,
            "rotor.x_shift": 0.0, "rotor.x_scale": 1.0, "rotor.y_scale": 1.0}[c.key]  # fmt: skip


def _range(c: Control, v: Vehicle, base: float | None, payload_max: float) -> tuple[float, float]:
    """The slider's range [SI] (the field takes any value the vehicle file allows)."""
    length = v.hull.length
    if c.key == "payload":
        return 0.0, max(payload_max, 1.25 * v.payload_mass, 1.0)
    if c.kind == "number":
        return 0.25, 2.0
    if c.field == "diameter" or c.key == "rotor.diameter":
        d = max(r.diameter for r in v.rotors) if base is None else base
        return 0.25 * d, min(2.5 * d, length)
    if c.kind == "angle":
        return math.radians(-40.0), math.radians(40.0)
    span = {"Z_B": 0.25, "X_B": 0.1, "tail_arm": 0.5, "rotor.x_shift": 0.25}.get(c.key, 0.6)
    lo, hi = -span * length, span * length
    if c.key == "tail_arm":
        lo = 0.0
    if base is not None:
        lo, hi = min(lo, base), max(hi, base)
    return lo, hi


def _nice_step(lo: float, hi: float) -> float:
    raw = (hi - lo) / 400.0
    if raw <= 0:
        return 1.0
    p = 10.0 ** math.floor(math.log10(raw))
    return next(m * p for m in (1.0, 2.0, 5.0, 10.0) if m * p >= raw)


def _controls(base: Vehicle, edited: Vehicle | None, state: ExploreState, u: _Units,
              payload_max: float) -> list[dict]:  # fmt: skip
    out = []
    for c in vehicle_controls(base):
        item = {"key": c.key, "label": c.label, "kind": c.kind, "group": c.group,
                "description": c.description, "rotor": c.rotor, "field": c.field,
                "text": state.texts.get(c.key)}  # fmt: skip
        if c.kind == "choice":
            default = base.rotor_model if c.key == "rotor_model" else base.dc_convention
            item.update(choices=list(c.choices), default=default,
                        value=state.options.get(c.key, default))  # fmt: skip
            out.append(item)
            continue
        kind = _display_kind(c)
        b = _base_value(c, base)
        lo, hi = _range(c, base, b, payload_max)
        value = state.edits.get(c.key, b)
        if value is not None:  # a value typed beyond the slider's range widens it
            lo, hi = min(lo, value), max(hi, value)
        lo_d, hi_d = u(lo, kind), u(hi, kind)
        item.update(unit=u.unit(kind), default=u(b, kind), value=u(value, kind), min=lo_d,
                    max=hi_d, step=_nice_step(lo_d, hi_d))  # fmt: skip
        if c.rotor is not None and edited is not None:  # the hub after the group placement
            j = edited.rotor_names.index(c.rotor)
            item["result"] = u(float(getattr(edited.rotors[j], c.field)), kind)
        out.append(item)
    return out


# --------------------------------------------------------------------------- drawing


def _project(view: str, p) -> tuple[float, float]:
    """Body point (x, y, z) -> the view's plot coordinates (see the module docstring)."""
    x, y, z = (float(c) for c in p)
    return {"side": (x, -z), "top": (x, y), "front": (y, -z)}[view]


def _rounded(x: np.ndarray, digits: int = 6) -> list[float]:
    """Values to ``digits`` significant digits of the largest (what a plot can show) [-]."""
    x = np.asarray(x, dtype=float)
    top = float(np.max(np.abs(x))) if x.size else 0.0
    if not math.isfinite(top) or top == 0.0:
        return x.tolist()
    return np.round(x, digits - 1 - math.floor(math.log10(top))).tolist()


def _polyline(view: str, pts, f: float) -> dict:
    p = np.asarray(pts, dtype=float) * f
    h, v = {"side": (p[:, 0], -p[:, 2]), "top": (p[:, 0], p[:, 1]),
            "front": (p[:, 1], -p[:, 2])}[view]  # fmt: skip
    return {"x": _rounded(h), "y": _rounded(v)}


def _drawing(lay: VehicleLayout, u: _Units) -> dict:
    f = u(1.0, "length")
    h = lay.hull
    views: dict[str, list[dict]] = {"side": [], "top": [], "front": []}
    x, r = np.asarray(h.x), np.asarray(h.radius)
    xs = np.concatenate([x, x[::-1], x[:1]])
    off = np.concatenate([r, -r[::-1], r[:1]])
    zero = np.zeros_like(xs)
    for view, ys, zs in (("side", zero + h.axis_y, h.axis_z + off),
                         ("top", h.axis_y + off, zero + h.axis_z)):  # fmt: skip
        views[view].append({"part": "hull", "name": "hull",
                            **_polyline(view, np.stack([xs, ys, zs], axis=1), f)})  # fmt: skip
    t = np.linspace(0.0, 2.0 * np.pi, 73)
    rmax = float(r.max())
    ring = np.stack([zero[:73], h.axis_y + rmax * np.cos(t), h.axis_z + rmax * np.sin(t)], axis=1)
    views["front"].append({"part": "hull", "name": "hull", **_polyline("front", ring, f)})
    for i, fin in enumerate(lay.fins):
        dy, dz = fin.direction
        r0, r1 = fin.root_radius, fin.root_radius + fin.span
        root = (h.axis_y + dy * r0, h.axis_z + dz * r0)
        tip = (h.axis_y + dy * r1, h.axis_z + dz * r1)
        xr = fin.root_x
        corners = [(xr - fin.root_chord / 2, *root), (xr + fin.root_chord / 2, *root),
                   (xr + fin.tip_chord / 2, *tip), (xr - fin.tip_chord / 2, *tip),
                   (xr - fin.root_chord / 2, *root)]  # fmt: skip
        for view in views:
            views[view].append({"part": "fin", "name": f"fin {i + 1}",
                                **_polyline(view, corners, f)})  # fmt: skip
    for rd in lay.rotors:
        c, rad = rd.center, rd.radius
        spin = "ccw" if rd.spin > 0 else "cw"
        info = f"{rd.name}: D = {2 * rad * f:.4g} {u.unit('length')}, {spin}"
        disk = np.stack([c[0] + rad * np.cos(t), c[1] + rad * np.sin(t), c[2] + 0 * t], axis=1)
        views["top"].append({"part": "rotor", "name": rd.name, "info": info,
                             **_polyline("top", disk, f)})  # fmt: skip
        views["side"].append({"part": "rotor", "name": rd.name, "info": info, **_polyline(
            "side", [(c[0] - rad, c[1], c[2]), (c[0] + rad, c[1], c[2])], f)})  # fmt: skip
        views["front"].append({"part": "rotor", "name": rd.name, "info": info, **_polyline(
            "front", [(c[0], c[1] - rad, c[2]), (c[0], c[1] + rad, c[2])], f)})  # fmt: skip
        if rd.strut_end is not None:
            for view in views:
                views[view].append({"part": "strut", "name": f"{rd.name} strut",
                                    **_polyline(view, [c, rd.strut_end], f)})  # fmt: skip
    points = [{"key": p.key, "label": p.label, "description": p.description,
               "position": [float(c) * f for c in p.position],
               **{view: [a * f for a in _project(view, p.position)] for view in views}}
              for p in lay.points]  # fmt: skip
    hubs = [{"name": rd.name, "position": [float(c) * f for c in rd.center],
             **{view: [a * f for a in _project(view, rd.center)] for view in views}}
            for rd in lay.rotors]  # fmt: skip
    xs_all = [x for view in ("side", "top") for part in views[view] for x in part["x"]]
    xs_all += [p["side"][0] for p in points]
    lo, hi = min(xs_all), max(xs_all)
    pad = 0.04 * (hi - lo)
    return {"unit": u.unit("length"), "views": views, "points": points, "hubs": hubs,
            "x_range": [lo - pad, hi + pad],
            "hull": lay.hull.description, "notes": list(lay.notes)}  # fmt: skip


# --------------------------------------------------------------------------- dynamics


def _roots(modes: list[dict]) -> list[dict]:
    """Each mode's eigenvalue and, for an oscillation, its conjugate [1/s]."""
    out = []
    for m in modes:
        re, im = m["eigenvalue"]
        for sign in ((1.0, -1.0) if im else (1.0,)):
            out.append({"re": re, "im": sign * im, "axis": m["axis"], "name": m["name"],
                        "damping_ratio": m["damping_ratio"]})  # fmt: skip
    return out


def _mode_rows(modes: list[dict]) -> list[dict]:
    keys = ("axis", "name", "eigenvalue", "natural_frequency", "damping_ratio", "period",
            "time_constant", "at_origin", "oscillatory", "dominant_state")  # fmt: skip
    return [{k: m[k] for k in keys} for m in modes]


def _table2(d: dict, u: _Units) -> dict:
    rows = []
    for name, resp in d["control_sensitivity"].items():
        rows.append({"mixing": name, "values": None if resp is None else
                     [u(resp[k], kind) for k, kind in TABLE2_COLUMNS]})  # fmt: skip
    return {"columns": [k for k, _ in TABLE2_COLUMNS],
            "units": [u.unit(kind) for _, kind in TABLE2_COLUMNS], "rows": rows}  # fmt: skip


def _margins(a: HoverAnalysis, u: _Units) -> dict:
    figures, _ = vehicle_figures(a)
    load = figures["rotor_load"]
    cases = []
    for label, key in (("untrimmed", "max_thrust_untrimmed"),
                       ("trimmed, shared power", "max_thrust_trimmed"),
                       ("trimmed, independent engines", "max_thrust_trimmed_independent")):
        t = figures[key]
        margin = figures["thrust_margin"] if key == "max_thrust_trimmed" else (
            None if t is None or load is None else t - load)  # fmt: skip
        cases.append({"case": label, "max_thrust": u(t, "force"), "margin": u(margin, "force")})
    rotors = []
    for r, trim in zip(a.vehicle.rotors, a.trim(), strict=True):
        rotors.append({"rotor": r.name, "thrust": u(trim["thrust"], "force"),
                       "shaft_power": u(trim["shaft_power"], "power"),
                       "installed_power": u(r.installed_power, "power"),
                       "power_used": trim["shaft_power"] / r.installed_power
                       if r.installed_power > 0 else None})  # fmt: skip
    return {"rotor_load": u(load, "force"), "force_unit": u.unit("force"),
            "power_unit": u.unit("power"), "cases": cases, "rotors": rotors}  # fmt: skip


def _mixing_names(a: HoverAnalysis) -> list[str]:
    return [k for k, w in a.mixing_weights().items() if w is not None]


def _response(a: HoverAnalysis, state: ExploreState, u: _Units) -> dict:
    s = state.response
    names = _mixing_names(a)
    mixing = s.mixing or ("collective" if "collective" in names else names[0])
    if mixing not in names and mixing not in a.input_names:
        raise problem("mixing", f"{mixing!r} is not a mixing this vehicle can form nor a "
                                f"rotor input (mixings: {', '.join(names)})", a.vehicle.name)
    rs = step_responses(a, mixing, amplitude=s.amplitude, duration=s.duration,
                        dt=s.duration / RESPONSE_SAMPLES, model=s.model)  # fmt: skip
    r = rs.responses[0]
    outputs = {o: {"unit": u.unit(OUTPUT_KINDS[o]),
                   "values": _rounded(np.asarray(r.outputs[o]) * u(1.0, OUTPUT_KINDS[o]))}
               for o in OUTPUTS}  # fmt: skip
    return {"mixing": mixing, "model": s.model, "amplitude_deg": math.degrees(s.amplitude),
            "duration": s.duration, "t": _rounded(r.t), "outputs": outputs,
            "choices": {"mixings": names, "inputs": a.input_names}}  # fmt: skip


def _analysis_json(a: HoverAnalysis) -> dict:
    """The parts of ``hoverlta analyze --format json`` the page shows (its own functions)."""
    return {"modes": [m.to_dict() for m in a.modes],
            "coupled_modes": [m.to_dict() for m in a.coupled_modes],
            "control_sensitivity": a.control_sensitivity(), "warnings": a.warnings(),
            "undefined": a.undefined(), "rotor_model": a.rotor_model,
            "dc_convention": a.batch.block.a.dc_convention, "beta": float(a.props.beta[0])}


def _payload_max(a: HoverAnalysis) -> float:
    """The payload the rotors' untrimmed maximum thrust could carry [kg] (the slider's end)."""
    v = a.vehicle
    t = a.max_thrust()["untrimmed"]
    return max((v.buoyancy + t) / v.g - v.empty_mass, 0.0)


def _slider_payload_max(item: StoredVehicle, edited: HoverAnalysis) -> float:
    """The payload slider's end from the base vehicle (the edited one if the base cannot trim)."""
    try:
        return _payload_max(item.analysis)
    except (InputError, ValueError):
        return _payload_max(edited)


def explore_view(item: StoredVehicle, state: ExploreState) -> dict:
    """Everything the page shows for a vehicle and its edits (display units).

    Parameters
    ----------
    item : StoredVehicle
        The base vehicle.
    state : ExploreState
        The page's edits and settings.

    Returns
    -------
    dict
        ``vehicle``, ``units``, ``controls``, ``drawing``, ``roots``, ``modes``,
        ``coupled_modes``, ``table2``, ``margins``, ``response``, ``warnings``,
        ``undefined`` and ``timing_ms`` (each view's computing time [ms]); the
        edited vehicle's file is ``/api/download``'s.

    Raises
    ------
    InputError
        An edit the vehicle file refuses (field path), a vehicle the rotors cannot
        trim, an unknown mixing.
    ValueError
        The analysis cannot trim the vehicle.
    """
    timing: dict[str, float] = {}
    base = item.vehicle
    v, _ = _timed(timing, "edit", lambda: edited_vehicle(base, state, item.label))
    a = _timed(timing, "analyze", lambda: analyze(v))
    d = _timed(timing, "modes", lambda: _analysis_json(a))
    u = _Units(state.units or base.display_units)
    out = {
        "vehicle": {"key": item.key, "label": item.label, "name": v.name,
                    "description": v.description, "rotors": list(v.rotor_names),
                    "display_units": base.display_units, "rotor_model": d["rotor_model"],
                    "dc_convention": d["dc_convention"], "beta": d["beta"],
                    "payload": u(v.payload_mass, "payload")},  # fmt: skip
        "units": {"system": u.system, "payload": u.unit("payload"),
                  **{k: u.unit(k) for k in ("length", "force", "power", "speed", "angle")}},
        "controls": _timed(timing, "controls",
                           lambda: _controls(base, v, state, u, _slider_payload_max(item, a))),
        "drawing": _timed(timing, "drawing", lambda: _drawing(vehicle_layout(a), u)),
        "roots": _timed(timing, "roots", lambda: {"decoupled": _roots(d["modes"]),
                                                  "coupled": _roots(d["coupled_modes"])}),
        "modes": _mode_rows(d["modes"]),
        "coupled_modes": _mode_rows(d["coupled_modes"]),
        "table2": _timed(timing, "table2", lambda: _table2(d, u)),
        "margins": _timed(timing, "margins", lambda: _margins(a, u)),
        "response": _timed(timing, "response", lambda: _response(a, state, u)),
        "warnings": d["warnings"],
        "undefined": d["undefined"],
    }
    out["timing_ms"] = timing
    return out


def base_controls(item: StoredVehicle, state: ExploreState | None, units: str | None) -> list:
    """The controls at the base vehicle's values (for a page whose edits were refused)."""
    s = state or ExploreState(item.key)
    u = _Units(units or item.vehicle.display_units)
    try:
        pmax = _payload_max(item.analysis)
    except (InputError, ValueError):
        pmax = 2.0 * item.vehicle.payload_mass
    return _controls(item.vehicle, None, s, u, pmax)
