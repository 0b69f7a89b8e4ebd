"""The HTML sections of a vehicle's design-review report (``hoverlta report``).

One reason: the tables of one analysed vehicle (mass properties, trim, thrust
limits, derivatives, modes, control power) as HTML in the user's display units,
from the result objects; the figures are drawn elsewhere.
"""

from __future__ import annotations

import math

from hoverlta.analysis.added_mass import HULL_METHODS
from hoverlta.analysis.hover import HoverAnalysis
from hoverlta.analysis.mass import MassResult
from hoverlta.model.display import derivative_display, to_display
from hoverlta.report.html import esc, num, table
from hoverlta.sweeps.requirements import Requirements

__all__ = [
    "control_power",
    "requirements",
    "derivatives",
    "mass_properties",
    "modes",
    "summary",
    "thrust_limits",
    "trim",
]

_MASS_TITLES = {
    "totals": "Masses and forces",
    "primed": "Masses and inertias with added mass",
    "dynamic_center": "Dynamic centers (Eqs. 4-6) and inertias about them",
    "springs": "Attitude springs and pendulum frequencies",
    "instant_centers": "Instant centers",
}
_RESPONSES = (("u_dot", "accel_per_angle"), ("v_dot", "accel_per_angle"),
              ("w_dot", "accel_per_angle"), ("p_dot", "angaccel_per_angle"),
              ("q_dot", "angaccel_per_angle"), ("r_dot", "angaccel_per_angle"))  # fmt: skip


def _q(value: float | None, kind: str, system: str, digits: int = 5) -> str:
    if value is None or not math.isfinite(value):
        return "&ndash;"
    v, unit = to_display(value, kind, system)
    return f"{num(v, digits)} {esc(unit)}".strip()


def summary(a: HoverAnalysis, mass: MassResult, system: str, source: str) -> str:
    """Who, what and with which settings; the file's notes and physical warnings."""
    v, d = a.vehicle, a.to_dict()
    items = [
        f"<b>{esc(v.name)}</b>: {esc(v.description)}" if v.description else f"<b>{esc(v.name)}</b>",
        f"vehicle file: <code>{esc(source)}</code>",
        f"payload {_q(v.payload_mass, 'mass', system)}, total mass {_q(v.mass, 'mass', system)}, "
        f"buoyancy ratio beta = {num(d['beta'], 4)}",
        f"rotor model <b>{esc(d['rotor_model'])}</b>, dynamic-center convention "
        f"<b>{esc(d['dc_convention'])}</b>, air density {_q(v.rho, 'density', system, 5)}",
        f"{len(v.rotors)} rotors: {esc(', '.join(v.rotor_names))}",
    ]
    notes = "".join(f'<p class="note">{esc(n)}</p>' for n in v.notes)
    warns = "".join(f'<p class="note"><b>warning:</b> {esc(w)}</p>' for w in mass.warnings())
    return (
        "<h2>Vehicle</h2><ul>" + "".join(f"<li>{i}</li>" for i in items) + "</ul>" + notes + warns
    )


def mass_properties(mass: MassResult, system: str) -> str:
    """Every group of :meth:`MassResult.sections` as a table."""
    parts = ["<h2>Mass properties, dynamic and instant centers</h2>"]
    for key, rows in mass.sections().items():
        given = any(r.given is not None for r in rows)
        computed = any(r.computed is not None for r in rows)
        noted = any(r.note for r in rows)
        head = ["quantity", "value"] + ["file"] * given + ["computed"] * computed
        head += ["note"] * noted
        body = []
        for r in rows:
            cells = [esc(r.label), _q(r.value, r.kind, system)]
            if given:
                cells.append("" if r.given is None else _q(r.given, r.kind, system))
            if computed:
                cells.append("" if r.computed is None else _q(r.computed, r.kind, system))
            if noted:
                cells.append(f'<span class="reason">{esc(r.note)}</span>')
            body.append(cells)
        title = _MASS_TITLES.get(key, key.replace("_", " "))
        if key == "added_mass":
            title = f"Added masses (hull: {HULL_METHODS[mass.added.method]}; file values beside)"
        parts.append(f"<h3>{esc(title)}</h3>")
        parts.append(table(head, body))
    return "".join(parts)


def trim(a: HoverAnalysis, system: str) -> str:
    """Per-rotor trim (thrust, C_T, collective, torque-trim cyclic, shaft power)."""
    rows = [
        [esc(r["rotor"]), _q(r["thrust"], "force", system), num(r["C_T"], 4),
         _q(r["collective"], "angle", system, 4), _q(r["longitudinal_cyclic"], "angle", system, 3),
         _q(r["shaft_power"], "power", system, 4), _q(r["torque_power"], "power", system, 4),
         num(r["torque_figure_of_merit"], 3)]
        for r in a.trim()
    ]  # fmt: skip
    return "<h2>Trim in hover</h2>" + table(
        ["rotor", "thrust", "C_T", "collective", "trim cyclic B1", "shaft power",
         "torque power Q&Omega;", "FM of the torque"], rows,
    ) + f'<p class="note">Power: {esc(a.power()["note"])}.</p>'  # fmt: skip


def thrust_limits(a: HoverAnalysis, system: str) -> str:
    """Maximum total thrust from installed power and the margin over the trim load."""
    mt = a.max_thrust()
    load = float(-a.batch.props.Z_A[0])
    rows = []
    for label, key in (("untrimmed (each rotor at its own limit)", "untrimmed"),
                       ("trimmed, shared power (cross-shafted)", "trimmed"),
                       ("trimmed, independent engines", "trimmed_independent")):  # fmt: skip
        t = mt[key]
        margin = None if t is None else t - load
        rows.append([esc(label), _q(t, "force", system), _q(margin, "force", system),
                     "&ndash;" if t is None or load <= 0 else num(t / load, 3)])  # fmt: skip
    why = a.undefined()
    notes = "".join(f'<p class="note">{esc(label)}: not defined: {esc(why[f"max_thrust.{key}"])}'
                    "</p>" for label, key in (("trimmed, shared power", "trimmed"),
                                              ("trimmed, independent engines",
                                               "trimmed_independent"))
                    if f"max_thrust.{key}" in why)  # fmt: skip
    return (
        "<h2>Thrust limits (Table 1 method)</h2>"
        f"<p>Trim load on the rotors M g - F_B = {_q(load, 'force', system)}.</p>"
        + table(["case", "maximum thrust", "margin over trim", "ratio"], rows)
        + notes
    )


def derivatives(a: HoverAnalysis, system: str) -> str:
    """The nonzero normalised derivatives of the paper's Eqs. 8-9."""
    rows = []
    for name, value in a.derivatives().items():
        val, unit = derivative_display(name, value, system)
        rows.append([esc(name), num(val, 5), esc(unit)])
    return "<h2>Stability derivatives (Eqs. 8-9, per unit mass and inertia)</h2>" + table(
        ["derivative", "value", "unit"], rows
    )


def modes(a: HoverAnalysis) -> str:
    """Named modes of the paper's models and of the coupled 8-state model."""
    parts = ["<h2>Modes</h2>"]
    for title, modes_ in (("paper's decoupled models (Eqs. 8-9)", a.modes),
                          ("coupled 8-state model", a.coupled_modes)):  # fmt: skip
        rows = []
        for m in modes_:
            mm = m.mode
            im = f" &plusmn; {mm.eigenvalue.imag:.4g}j" if mm.is_oscillatory else ""
            ev = "0 (origin)" if mm.at_origin else f"{mm.eigenvalue.real:.4g}{im}"
            rows.append([esc(m.axis), esc(mm.name), ev, num(mm.natural_frequency, 4),
                         num(mm.damping_ratio, 3),
                         num(mm.period, 4) if mm.is_oscillatory else "&ndash;",
                         "&ndash;" if mm.is_oscillatory or mm.at_origin else
                         num(mm.time_constant, 4)])  # fmt: skip
        parts.append(f"<h3>{esc(title)}</h3>")
        parts.append(table(["axis", "mode", "eigenvalue [1/s]", "omega_n [rad/s]", "zeta",
                            "period [s]", "time constant [s]"], rows, left=2))  # fmt: skip
    return "".join(parts)


def control_power(a: HoverAnalysis, system: str) -> str:
    """Initial accelerations per degree of each mixing (Table 2 and the file's own)."""
    tu = to_display(1.0, "accel_per_angle", system)[1]
    au = to_display(1.0, "angaccel_per_angle", system)[1]
    user = {m.name for m in a.vehicle.mixings}
    rows = []
    for name, resp in a.control_sensitivity().items():
        label = esc(name) + (" (file)" if name in user else "")
        if resp is None:
            rows.append([label] + ["n/a"] * len(_RESPONSES))
            continue
        rows.append([label] + [num(to_display(resp[r], k, system)[0], 3) for r, k in _RESPONSES])
    return (
        "<h2>Control power</h2>"
        f"<p>Initial accelerations of the dynamic centers ({esc(tu)}) and angular "
        f"accelerations ({esc(au)}) per degree of each mixing, from trim (Table 2 "
        "method); n/a: the layout cannot form the mixing.</p>"
        + table(["mixing", *[r for r, _ in _RESPONSES]], rows)
    )


def requirements(r: Requirements, system: str) -> str:
    """The design requirements, pass or fail, first on the page."""
    rows, classes = [], []
    for c in r.checks:
        rows.append(
            [
                esc(c.limit.shown(system)),
                esc(c.shown_value(system)),
                f'<span class="status">{"pass" if c.passed else "FAIL"}</span>',
            ]
        )
        classes.append("agrees" if c.passed else "differs")
    n_fail = sum(not c.passed for c in r.checks)
    verdict = (
        "every requirement is met"
        if r.passed
        else f"{n_fail} of {len(r.checks)} requirements are not met"
    )
    why = "" if r.reason is None else f'<p class="note">Cannot be trimmed: {esc(r.reason)}.</p>'
    return (f"<h2>Design requirements</h2><p><b>{esc(verdict)}</b> (the figures of a sweep, "
            "docs/sweeps.md section 4; a value that is not defined does not pass).</p>" + why
            + table(["requirement", "value", "result"], rows, classes))  # fmt: skip
