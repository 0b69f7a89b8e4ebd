"""Every published number of the paper beside hoverlta's, computed from first principles.

The paper's values come from ``data/published-values.csv`` (a copy of the
project's reference table, each row with an ``id``); they are read only to be
*compared with*. Each row's hoverlta value is computed by the analysis API from
the bundled vehicles, in a stated setting:

``default``
    hoverlta's defaults: annular inflow (valid at every thrust) and the dynamic
    center of the loaded vehicle.
``paper``
    the paper's own method: Eq. 10 (uniform inflow) derivatives at full payload
    and the dynamic center placed with the empty vehicle (model-notes).

A row *agrees* when the difference is within half a unit of the paper's last
printed digit; otherwise the row carries the reason for the difference.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from decimal import Decimal
from functools import cached_property
from importlib import resources

import numpy as np

from hoverlta.analysis.hover import HoverAnalysis, analyze
from hoverlta.analysis.mass import MassResult, analyze_mass
from hoverlta.core.constants import FT, LBF
from hoverlta.model.loader import load_vehicle
from hoverlta.paper.mixing_statements import paper_mixing_statements
from hoverlta.paper.notes import REASONS, UPPER_BOUNDS

SLUG = 14.593902937206364
HP = 745.6998715822702
DEG = math.pi / 180.0

CONFIGS = {"bi": "birotor", "tri": "trirotor", "quad": "quadrotor"}
SETTINGS = {
    "default": {},
    "paper": {"rotor_model": "uniform", "dc_convention": "paper"},
}


@dataclass(frozen=True)
class PublishedValue:
    """One row of the paper's published values."""

    id: str
    source: str
    configuration: str
    quantity: str
    text: str
    unit: str
    note: str

    @property
    def value(self) -> float:
        """The published value as a number, in the paper's ``unit``."""
        return float(self.text)

    @property
    def tolerance(self) -> float:
        """Half a unit of the last printed digit (integers: trailing zeros not significant)."""
        d = Decimal(self.text)
        if "." not in self.text and "e" not in self.text.lower():
            d = d.normalize()
        return 0.5 * 10.0 ** d.as_tuple().exponent


def published_values() -> dict[str, PublishedValue]:
    """The paper's published values by id."""
    text = resources.files("hoverlta.paper").joinpath("data/published-values.csv")
    with text.open(encoding="utf-8") as fh:
        return {
            r["id"]: PublishedValue(
                r["id"], r["source"], r["configuration"], r["quantity"], r["value"], r["unit"],
                r["note"],
            )
            for r in csv.DictReader(fh)
        }  # fmt: skip


@dataclass(frozen=True)
class Comparison:
    """The paper's value beside hoverlta's.

    Attributes
    ----------
    status : str
        ``"agrees"`` (within the printed precision), ``"differs"``, ``"input"``
        (a value hoverlta takes from the paper as an input) or ``"not computed"``.
    hoverlta : float or None
        hoverlta's value in the paper's unit.
    setting : str
        ``"default"``, ``"paper"`` or a short description of how it was computed.
    reason : str
        Why it differs (empty when it agrees).
    """

    id: str
    source: str
    configuration: str
    quantity: str
    paper: float
    paper_text: str
    unit: str
    hoverlta: float | None
    tolerance: float
    status: str
    setting: str
    reason: str

    @property
    def difference(self) -> float | None:
        """hoverlta's value minus the paper's, in the paper's unit; ``None`` if not computed."""
        return None if self.hoverlta is None else self.hoverlta - self.paper

    def to_dict(self) -> dict:
        """JSON-ready dictionary of the fields plus ``difference`` (the paper's units)."""
        out = asdict(self)
        out["difference"] = self.difference
        return out


class Context:
    """The analyses the comparisons draw on, computed once, lazily."""

    def __init__(self, progress: Callable[[str], None] | None = None):
        self._progress = progress or (lambda _msg: None)
        self._cache: dict = {}

    def hover(
        self, cfg: str, setting: str = "default", payload: str | None = None
    ) -> HoverAnalysis:
        """The hover analysis of a bundled configuration, computed once.

        Parameters
        ----------
        cfg : str
            ``"bi"``, ``"tri"`` or ``"quad"`` (keys of :data:`CONFIGS`).
        setting : str
            ``"default"`` (hoverlta's model) or ``"paper"`` (the paper's method),
            keys of :data:`SETTINGS`.
        payload : str, optional
            Payload override as a mass or a weight (``"2000 kg"``, ``"5000 lbf"``);
            ``None`` keeps the file's.

        Returns
        -------
        HoverAnalysis
        """
        key = ("hover", cfg, setting, payload)
        if key not in self._cache:
            self._progress(f"analysing {CONFIGS[cfg]} ({setting}, payload {payload or 'file'})")
            v = load_vehicle(CONFIGS[cfg], payload).with_options(**SETTINGS[setting])
            self._cache[key] = analyze(v)
        return self._cache[key]

    def mass(self, setting: str = "default") -> MassResult:
        """Mass properties of the bundled birotor, computed once.

        Parameters
        ----------
        setting : str
            ``"default"`` or ``"paper"``: selects the dynamic-center convention.

        Returns
        -------
        MassResult
        """
        key = ("mass", setting)
        if key not in self._cache:
            v = load_vehicle("birotor").with_options(
                dc_convention=SETTINGS[setting].get("dc_convention", "consistent")
            )
            self._cache[key] = analyze_mass(v)
        return self._cache[key]

    def value(self, id_: str) -> float:
        """A published value, where the paper's claim is an *input* (a calibration)."""
        return published_values()[id_].value

    def mode(self, cfg: str, axis: str, name: str):
        """One named mode of a configuration (default setting, the file's payload).

        Parameters
        ----------
        cfg : str
            ``"bi"``, ``"tri"`` or ``"quad"``.
        axis : str
            ``"longitudinal"`` or ``"lateral"``.
        name : str
            Mode name, e.g. ``"heave"`` or ``"pitch oscillation"``.

        Returns
        -------
        hoverlta.core.modes.Mode

        Raises
        ------
        KeyError
            If the configuration has no such mode.
        """
        for m in self.hover(cfg).modes:
            if m.axis == axis and m.mode.name == name:
                return m.mode
        raise KeyError(f"{cfg} has no {axis} mode {name!r}")


_T2_MIX = {
    "lc": "longitudinal_cyclic", "col": "collective", "geared": "geared_collective",
    "dlc": "differential_longitudinal_collective", "latc": "lateral_cyclic",
    "dlatc": "differential_lateral_collective", "dcyc": "differential_cyclic",
}  # fmt: skip


def _table2(ctx: Context, id_: str) -> float | None:
    _, mix, resp, cfg = id_.split("_")
    row = ctx.hover(cfg, "paper").control_sensitivity()[_T2_MIX[mix]]
    if row is None:
        return None
    key = resp[:-3] + "_dot"
    value = row[key] / FT * DEG if key in ("u_dot", "v_dot", "w_dot") else row[key]
    return abs(value) if id_ == "t2_dcyc_vdot_tri" else value


def _section_rows(result: MassResult, section: str) -> dict[str, float]:
    return {r.key: r.value for r in result.sections()[section]}


def _input(ctx: Context, id_: str) -> float:
    """Values hoverlta takes as inputs: read back from the bundled vehicle."""
    v = ctx.hover("bi").vehicle
    tri = ctx.hover("tri").vehicle
    quad = ctx.hover("quad").vehicle
    rotor = v.rotors[0]
    return {
        "app_weight_empty": v.empty_mass * v.g / LBF,
        "app_buoyant_force": v.buoyancy / LBF,
        "app_hull_volume": v.hull.volume / FT**3,
        "app_hull_length": v.hull.length / FT,
        "app_hull_diameter": v.hull.max_diameter / FT,
        "app_MAT": (v.tail.added_mass or 0.0) / SLUG,
        "app_Ixx": v.I_xx / (SLUG * FT**2),
        "app_Iyy": v.I_yy / (SLUG * FT**2),
        "app_Izz": v.I_zz / (SLUG * FT**2),
        "app_Ixz": v.I_xz / (SLUG * FT**2),
        "app_IT": (v.tail.added_inertia or (0.0,))[0] / (SLUG * FT**2),
        "app_XB": v.X_B / FT,
        "app_ZB": v.Z_B / FT,
        "app_lT": v.tail.arm / FT,
        "app_rotor_diameter": rotor.diameter / FT,
        "app_blades": rotor.blades,
        "app_solidity": rotor.solidity,
        "app_lift_slope": rotor.lift_slope,
        "app_rotor_speed": rotor.rotor_speed,
        "app_transmission": rotor.transmission_efficiency,
        "app_figure_of_merit": rotor.figure_of_merit,
        "app_twist": -rotor.twist / DEG,
        "txt_payload": v.payload_mass * v.g / LBF,
        "txt_power": sum(r.installed_power for r in v.rotors) / HP,
        "fig1_spacing_bi": (v.rotors[1].y - v.rotors[0].y) / FT,
        "fig1_spacing_tri": (tri.rotors[1].y - tri.rotors[0].y) / FT,
        "fig1_spacing_quad": (quad.rotors[1].y - quad.rotors[0].y) / FT,
    }[id_]


def _lamb(ctx: Context, key: str) -> float:
    a = ctx.mass().added
    value = {"M_Ax": a.M_Ax.computed, "M_Ay": a.M_Ay.computed, "I_A": a.I_A.computed}[key]
    return value / (SLUG * FT**2 if key == "I_A" else SLUG)


def _climb_ft_s_per_deg(a: HoverAnalysis) -> float:
    A, B = a.state_space("longitudinal")
    col = a.mixing_weights()["collective"].reshape(-1)
    sub = np.ix_([1, 2, 3], [1, 2, 3])  # w, q and theta settle; u ramps
    x = np.linalg.solve(A[sub], -(B @ col)[[1, 2, 3]])
    return float(-x[0] * DEG / FT)


def _yaw_accel(a: HoverAnalysis) -> float:
    return a.control_sensitivity()["differential_cyclic"]["r_dot"]


def _time_to_yaw_90(a: HoverAnalysis, cyclic_deg: float = 10.0) -> float:
    """Time to yaw 90 deg with a constant yaw acceleration from ``cyclic_deg`` of cyclic [s]."""
    r_dot = _yaw_accel(a) * cyclic_deg  # deg/s^2 (per-degree sensitivity is deg/s^2/deg)
    return math.sqrt(2.0 * 90.0 / r_dot)


def _helicopter_ratio(a: HoverAnalysis) -> float:
    """g over the DC's forward acceleration per radian of longitudinal cyclic [-]."""
    return a.vehicle.g / a.control_sensitivity()["longitudinal_cyclic"]["u_dot"]


def _zero_thrust_factor(ctx: Context) -> float:
    full = ctx.hover("bi").control_sensitivity()["collective"]["w_dot"]
    empty = ctx.hover("bi", payload="0 lbf").control_sensitivity()["collective"]["w_dot"]
    return empty / full


COMPUTED: dict[str, tuple[str, Callable[[Context], float | None]]] = {
    "app_MAx": ("Lamb's k1 with rho V", lambda c: _lamb(c, "M_Ax")),
    "app_MAy": ("Lamb's k2 with rho V", lambda c: _lamb(c, "M_Ay")),
    "app_IA": ("Lamb's k' with the displaced air's inertia", lambda c: _lamb(c, "I_A")),
    "t1_untrimmed_bi": ("momentum theory, FM, eta",
                        lambda c: c.hover("bi").max_thrust()["untrimmed"] / LBF),
    "t1_untrimmed_tri": ("momentum theory, FM, eta",
                         lambda c: c.hover("tri").max_thrust()["untrimmed"] / LBF),
    "t1_untrimmed_quad": ("momentum theory, FM, eta",
                          lambda c: c.hover("quad").max_thrust()["untrimmed"] / LBF),
    "t1_trimmed_bi": ("shared power pool, zero M_CG",
                      lambda c: c.hover("bi").max_thrust()["trimmed"] / LBF),
    "t1_trimmed_tri": ("shared power pool, zero M_CG",
                       lambda c: c.hover("tri").max_thrust()["trimmed"] / LBF),
    "t1_trimmed_quad": ("shared power pool, zero M_CG",
                        lambda c: c.hover("quad").max_thrust()["trimmed"] / LBF),
    "t2_gearing_tri": ("paper; tail-rotor collective for zero q_dot",
                       lambda c: c.hover("tri", "paper").mixing_weights()["geared_collective"][
                           2, 0]),
    "t2_gearing_quad": ("paper; front-rotor collective for zero q_dot",
                        lambda c: c.hover("quad", "paper").mixing_weights()["geared_collective"][
                            0, 0]),
    "t2_zero_thrust_factor": ("default; birotor collective w_dot, empty / full",
                              _zero_thrust_factor),
    "txt_twist_factor": ("default; birotor collective w_dot, full / empty",
                         lambda c: 1.0 / _zero_thrust_factor(c)),
    "txt_long_period": ("default; birotor pitch oscillation",
                        lambda c: c.mode("bi", "longitudinal", "pitch oscillation").period),
    "txt_long_damping": ("default; largest of birotor and quadrotor", lambda c: max(
        c.mode(k, "longitudinal", "pitch oscillation").damping_ratio for k in ("bi", "quad"))),
    "txt_long_damping_tri": ("default", lambda c: c.mode(
        "tri", "longitudinal", "pitch oscillation").damping_ratio),
    "txt_heave_tau_quad": ("default", lambda c: c.mode("quad", "longitudinal", "heave")
                           .time_constant),
    "txt_heave_tau_bi": ("default", lambda c: c.mode("bi", "longitudinal", "heave")
                         .time_constant),
    "txt_lat_period": ("default; birotor roll-sway oscillation",
                       lambda c: c.mode("bi", "lateral", "roll-sway oscillation").period),
    "txt_yaw_pole": ("default; birotor yaw eigenvalue",
                     lambda c: c.mode("bi", "lateral", "yaw").eigenvalue.real),
    "txt_surge_pole": ("default; birotor surge eigenvalue",
                       lambda c: c.mode("bi", "longitudinal", "surge").eigenvalue.real),
    "txt_ZIC": ("default (loaded-vehicle DC)",
                lambda c: _section_rows(c.mass(), "instant_centers")["Z_IC"] / FT),
    "txt_ZIC_envelope": ("paper (empty-vehicle DC)", lambda c: _section_rows(
        c.mass("paper"), "instant_centers")["Z_IC_above_envelope"] / FT),
    "txt_ZICstar": ("default (loaded-vehicle DC)",
                    lambda c: _section_rows(c.mass(), "instant_centers")["Z_IC_lateral"] / FT),
    "txt_ZICstar_axis": ("paper (empty-vehicle DC)", lambda c: _section_rows(
        c.mass("paper"), "instant_centers")["Z_IC_lateral_below_axis"] / FT),
    "txt_climb_rate": ("default; birotor, 1 deg collective on all rotors",
                       lambda c: _climb_ft_s_per_deg(c.hover("bi"))),
    "txt_cyclic_ratio_long": ("default; g / u_dot of longitudinal cyclic",
                              lambda c: _helicopter_ratio(c.hover("bi"))),
    "txt_tilt_equiv": ("default; 10 deg / that ratio",
                       lambda c: 10.0 / _helicopter_ratio(c.hover("bi"))),
    "txt_yaw_accel": ("default; birotor differential cyclic",
                      lambda c: _yaw_accel(c.hover("bi"))),
    "txt_yaw_90": ("default; birotor, 10 deg differential cyclic, constant r_dot",
                   lambda c: _time_to_yaw_90(c.hover("bi"))),
}  # fmt: skip


def _mixing_statements(ctx: Context) -> dict[str, float | None]:
    """The paper's mixing statements (mixing design), in the paper's units, by id."""
    key = ("mixing",)
    if key not in ctx._cache:
        analyses = {name: ctx.hover(cfg, "paper") for cfg, name in CONFIGS.items()}
        rows = paper_mixing_statements(analyses)
        out = {}
        for r in rows:
            if r.published_id is None or r.value is None:
                continue
            value = r.value
            if r.kind == "length":
                value /= FT
            elif r.kind == "accel_per_angle":
                value = value / FT * DEG
            out[r.published_id] = value
        ctx._cache[key] = out
    return ctx._cache[key]


def _statement(id_: str) -> Callable[[Context], float | None]:
    return lambda c: _mixing_statements(c).get(id_)


_HOW = "paper; mixing design (least-norm mix for the stated accelerations)"
EXTRA: dict[str, tuple[str, Callable[[Context], float | None]]] = {
    id_: (_HOW, _statement(id_))
    for id_ in (
        "txt_tri_yaw_gain",
        "txt_tri_roll_yaw",
        "txt_quad_yaw_eff",
        "txt_quad_yaw_point",
        "txt_tri_yaw_point",
    )
}
EXTRA["txt_gust_balance"] = (
    "input: calibrates the hull's cross-flow drag area (Fig. 4)",
    lambda c: c.value("txt_gust_balance"),
)


def _compare(pv: PublishedValue, ctx: Context) -> Comparison:
    if pv.id.startswith("t2_") and pv.id not in COMPUTED and not pv.id.startswith("t2_gearing"):
        setting, value = "paper", _table2(ctx, pv.id)
        if value is None and pv.value == 0.0:
            value = 0.0  # a mixing the configuration cannot form: no control, as printed
            setting = "paper; the configuration cannot form this mixing"
    elif pv.id in COMPUTED or pv.id in EXTRA:
        setting, fn = COMPUTED.get(pv.id) or EXTRA[pv.id]
        value = fn(ctx)
    else:
        try:
            value, setting = _input(ctx, pv.id), "input (bundled vehicle file)"
        except KeyError:
            value, setting = None, ""
    status: str
    if value is None:
        status = "not computed"
    elif setting.startswith("input"):
        status = "input"
    elif pv.id in UPPER_BOUNDS:
        status = "agrees" if value <= pv.value + pv.tolerance else "differs"
        setting += " (the paper states an upper bound)"
    else:
        status = "agrees" if abs(value - pv.value) <= pv.tolerance * (1 + 1e-9) else "differs"
    reason = "" if status in ("agrees", "input") else REASONS.get(pv.id, "")
    return Comparison(
        id=pv.id, source=pv.source, configuration=pv.configuration, quantity=pv.quantity,
        paper=pv.value, paper_text=pv.text, unit=pv.unit,
        hoverlta=None if value is None else float(value), tolerance=pv.tolerance,
        status=status, setting=setting, reason=reason,
    )  # fmt: skip


@dataclass
class Reproduction:
    """All comparisons with the paper."""

    comparisons: list[Comparison]

    @cached_property
    def counts(self) -> dict[str, int]:
        """Number of comparisons by status (``"agrees"``, ``"differs"``, ...) [-]."""
        out: dict[str, int] = {}
        for c in self.comparisons:
            out[c.status] = out.get(c.status, 0) + 1
        return out

    def to_dict(self) -> dict:
        """JSON-ready dictionary: ``counts`` and every comparison (the paper's units)."""
        return {"counts": self.counts, "comparisons": [c.to_dict() for c in self.comparisons]}


def compare_with_paper(ctx: Context | None = None) -> Reproduction:
    """Compare every published value of the paper with hoverlta's (see module doc).

    Parameters
    ----------
    ctx : Context, optional
        Shared analyses (pass one to reuse them for figures).
    """
    ctx = ctx or Context()
    return Reproduction([_compare(pv, ctx) for pv in published_values().values()])
