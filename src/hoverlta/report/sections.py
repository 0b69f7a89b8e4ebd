"""The report's sections as HTML, from the comparison and the analyses."""

from __future__ import annotations

from hoverlta.paper.reproduction import (
    CONFIGS,
    DEG,
    FT,
    LBF,
    Comparison,
    Context,
    Reproduction,
)
from hoverlta.report.html import esc, num, table

STATUS_LABEL = {"agrees": "agrees", "differs": "differs", "input": "input",
                "not computed": "not computed"}  # fmt: skip


def _by_id(rep: Reproduction) -> dict[str, Comparison]:
    return {c.id: c for c in rep.comparisons}


def summary(rep: Reproduction) -> str:
    """The summary: how many published values agree, differ, are inputs or are not computed.

    Parameters
    ----------
    rep : Reproduction
        The comparison with the paper.

    Returns
    -------
    str
        HTML: a heading and its content.
    """
    c = rep.counts
    computed = c.get("agrees", 0) + c.get("differs", 0)
    return (
        "<h2>Summary</h2><p>"
        f"{len(rep.comparisons)} published values: {c.get('agrees', 0)} of the {computed} that "
        f"hoverlta computes agree within the paper's printed precision, {c.get('differs', 0)} "
        f"differ (each with its reason below), {c.get('input', 0)} are inputs taken from the "
        f"paper, {c.get('not computed', 0)} are not computed.</p>"
        '<p class="note">Settings: <b>default</b> is hoverlta\'s own model (annular inflow, '
        "valid at every thrust; dynamic center of the loaded vehicle). <b>paper</b> is the "
        "paper's method: Eq. 10 (uniform inflow) derivatives at full payload and the dynamic "
        "center placed with the empty vehicle (model notes). Rotor x and z positions are "
        "inferred (Fig. 1 is missing from the available copy).</p>"
    )


def _cmp_cells(c: Comparison) -> list[str]:
    return [
        esc(c.paper_text),
        num(c.hoverlta, 5),
        "" if c.status == "input" else num(c.difference, 3),
        f'<span class="status">{esc(c.status)}</span>',
    ]


def table1(rep: Reproduction, ctx: Context) -> str:
    """Table 1: maximum thrust from 2500 installed hp, paper beside hoverlta [lb].

    Parameters
    ----------
    rep : Reproduction
        The comparison with the paper.
    ctx : Context
        The shared analyses.

    Returns
    -------
    str
        HTML: a heading and its content.
    """
    by = _by_id(rep)
    rows = []
    for cfg, name in CONFIGS.items():
        mt = ctx.hover(cfg).max_thrust()
        u, t = by[f"t1_untrimmed_{cfg}"], by[f"t1_trimmed_{cfg}"]
        rows.append(
            [
                esc(name),
                esc(u.paper_text),
                num(u.hoverlta, 5),
                esc(t.paper_text),
                num(t.hoverlta, 5),
                num(mt["trimmed_independent"] / LBF, 5),
            ]
        )
    return (
        "<h2>Table 1: maximum thrust from 2500 installed hp [lb]</h2>"
        + table(
            [
                "configuration",
                "untrimmed, paper",
                "untrimmed, hoverlta",
                "trimmed (M_CG = 0), paper",
                "trimmed, shared power",
                "trimmed, independent",
            ],
            rows,
        )
        + f"<p>{esc(by['t1_trimmed_tri'].reason)}.</p>"
    )


_T2_ROWS = [
    ("Longitudinal cyclic", "lc", "udot", "u_dot_DC"), ("", "lc", "qdot", "q_dot"),
    ("Collective", "col", "wdot", "w_dot_DC"), ("", "col", "qdot", "q_dot"),
    ("Geared collective (q_dot = 0)", "geared", "wdot", "w_dot_DC"),
    ("Differential longitudinal collective", "dlc", "qdot", "q_dot"),
    ("Lateral cyclic", "latc", "vdot", "v_dot_DC"), ("", "latc", "pdot", "p_dot"),
    ("", "latc", "rdot", "r_dot"),
    ("Differential lateral collective", "dlatc", "pdot", "p_dot"),
    ("Differential cyclic (yaw)", "dcyc", "rdot", "r_dot"), ("", "dcyc", "vdot", "v_dot_DC"),
]  # fmt: skip


def table2(rep: Reproduction, ctx: Context) -> str:
    """Table 2: control sensitivity at full payload [ft/s^2/deg, deg/s^2/deg].

    Parameters
    ----------
    rep : Reproduction
        The comparison with the paper.
    ctx : Context
        The shared analyses.

    Returns
    -------
    str
        HTML: a heading and its content.
    """
    by = _by_id(rep)
    rows, classes = [], []
    for label, mix, resp, resp_label in _T2_ROWS:
        cells = [esc(label), esc(resp_label)]
        worst = "agrees"
        for cfg in CONFIGS:
            c = by.get(f"t2_{mix}_{resp}_{cfg}")
            if c is None:
                cells += ["", "", ""]
                continue
            default = _default_t2(ctx, mix, resp, cfg)
            cells += [esc(c.paper_text), num(c.hoverlta, 3), num(default, 3)]
            if c.status == "differs":
                worst = "differs"
        rows.append(cells)
        classes.append(worst)
    heads = ["control", "response"]
    for name in CONFIGS.values():
        heads += [f"{name}: paper", "hoverlta (paper)", "hoverlta (default)"]
    return (
        "<h2>Table 2: control sensitivity at full payload</h2>"
        "<p>Translational accelerations of the dynamic center in ft/s&sup2;/deg, angular "
        "accelerations in deg/s&sup2;/deg. Rows with an entry beyond the printed precision "
        "are marked; the reasons are in the list of all values below.</p>"
        + table(heads, rows, classes, left=2)
    )


def _default_t2(ctx: Context, mix: str, resp: str, cfg: str) -> float | None:
    from hoverlta.paper.reproduction import _T2_MIX

    row = ctx.hover(cfg).control_sensitivity()[_T2_MIX[mix]]
    if row is None:
        return None
    key = resp[:-3] + "_dot"
    value = row[key] / FT * DEG if key in ("u_dot", "v_dot", "w_dot") else row[key]
    return abs(value) if (mix, resp, cfg) == ("dcyc", "vdot", "tri") else value


def modes(ctx: Context) -> str:
    """The modes of every configuration (default setting) with their eigenvalues [1/s].

    Parameters
    ----------
    ctx : Context
        The shared analyses.

    Returns
    -------
    str
        HTML: a heading and its content.
    """
    rows = []
    for cfg, name in CONFIGS.items():
        for m in ctx.hover(cfg).modes:
            mm = m.mode
            ev = (
                "0 (origin)"
                if mm.at_origin
                else (
                    f"{mm.eigenvalue.real:.4g}"
                    + (f" &plusmn; {mm.eigenvalue.imag:.4g}j" if mm.is_oscillatory else "")
                )
            )
            rows.append(
                [
                    esc(name),
                    esc(m.axis),
                    esc(mm.name),
                    ev,
                    num(mm.natural_frequency, 4),
                    num(mm.damping_ratio, 3),
                    num(mm.period, 4),
                    num(mm.time_constant, 4),
                ]
            )
    return "<h2>Modes (default setting, full payload)</h2>" + table(
        [
            "configuration",
            "axis",
            "mode",
            "eigenvalue [1/s]",
            "omega_n [rad/s]",
            "zeta",
            "period [s]",
            "time constant [s]",
        ],
        rows,
        left=3,
    )


def centers(ctx: Context) -> str:
    """Dynamic and instant centers of every configuration, default and paper settings [ft].

    Parameters
    ----------
    ctx : Context
        The shared analyses.

    Returns
    -------
    str
        HTML: a heading and its content.
    """
    rows = []
    for cfg, name in CONFIGS.items():
        for setting in ("default", "paper"):
            d = ctx.hover(cfg, setting).to_dict()
            dc, ic = d["dynamic_center"], d["instant_center"]
            rows.append(
                [
                    esc(name),
                    esc(setting),
                    num(-dc["longitudinal"][0] / FT, 4),
                    num(-dc["longitudinal"][2] / FT, 4),
                    num(-dc["lateral"][2] / FT, 4),
                    num((dc["longitudinal"][2] - ic["longitudinal"][2]) / FT, 4),
                    num(
                        (dc["longitudinal"][2] - ic["from_eigenvectors"]["longitudinal"][2]) / FT, 4
                    ),
                    num((dc["lateral"][2] - ic["lateral"][2]) / FT, 4),
                    num((dc["lateral"][2] - ic["from_eigenvectors"]["lateral"][2]) / FT, 4),
                ]
            )
    return (
        "<h2>Dynamic and instant centers [ft]</h2>"
        "<p>DC positions from the CG (aft, up); instant centers above their DC, from the "
        "closed form -Z_A/(M' omega^2) and from the eigenvector of the oscillatory mode.</p>"
        + table(
            [
                "configuration",
                "setting",
                "X_DC aft",
                "Z_DC up",
                "Z*_DC up",
                "Z_IC closed form",
                "Z_IC eigenvector",
                "Z*_IC closed form",
                "Z*_IC eigenvector",
            ],
            rows,
            left=2,
        )
    )


def all_values(rep: Reproduction) -> str:
    """Every published value beside hoverlta's, with its status, setting and reason.

    Parameters
    ----------
    rep : Reproduction
        The comparison with the paper.

    Returns
    -------
    str
        HTML: a heading and its content.
    """
    rows, classes = [], []
    for c in rep.comparisons:
        rows.append(
            [
                f"<code>{esc(c.id)}</code><br><small>{esc(c.source)}, {esc(c.configuration)}"
                "</small>",
                f"{esc(c.quantity)} [{esc(c.unit)}]",
                *_cmp_cells(c),
                f'<span class="setting">{esc(c.setting)}</span>',
                f'<span class="reason">{esc(c.reason)}</span>',
            ]
        )
        classes.append(c.status.replace(" ", "-"))
    return "<h2>Every published value</h2>" + table(
        [
            "id (source, configuration)",
            "quantity [paper's unit]",
            "paper",
            "hoverlta",
            "difference",
            "status",
            "setting",
            "reason",
        ],
        rows,
        classes,
        left=2,
    )


def mixing(ctx: Context) -> str:
    """The paper's mixing statements regenerated by the mixing design (paper setting)."""
    from hoverlta.model.display import to_display
    from hoverlta.paper.mixing_statements import paper_mixing_statements

    analyses = {name: ctx.hover(cfg, "paper") for cfg, name in CONFIGS.items()}
    rows = []
    for r in paper_mixing_statements(analyses):
        if r.value is None:
            value, unit = None, ""
        elif r.kind in ("dimensionless", "count"):
            value, unit = r.value, r.unit
        else:
            value, unit = to_display(r.value, r.kind, "us")
        rows.append(
            [
                f"<code>{esc(r.published_id or r.key)}</code>",
                esc(r.configuration),
                esc(r.quantity),
                num(value, 4),
                esc(unit),
                f'<span class="setting">{esc(r.how)}</span>',
            ]
        )
    return (
        "<h2>Control mixing: the paper's statements regenerated</h2>"
        "<p>Each mix is designed for the stated accelerations about the dynamic center "
        "(least-norm, exact where possible: the paper's conclusion 5 made into a tool, "
        "<code>hoverlta mix</code>). Rows with a published id are compared in the list "
        "below.</p>"
        + table(["id", "configuration", "quantity", "hoverlta", "unit", "how"], rows, left=3)
    )


def geometry(ctx: Context) -> str:
    """Figs. 1-2 preamble: the rotor positions drawn, which of them are printed."""
    rows = []
    for cfg, name in CONFIGS.items():
        v = ctx.hover(cfg).vehicle
        for r in v.rotors:
            rows.append([esc(name), esc(r.name), num(r.x / FT, 4), num(r.y / FT, 4),
                         num(r.z / FT, 4), num(r.diameter / FT, 3),
                         "ccw" if r.spin > 0 else "cw"])  # fmt: skip
    return (
        "<h2>Figs. 1 and 2: configuration geometry and centers</h2>"
        "<p>The paper's Figs. 1 and 2 are missing from its available copy; hoverlta draws them "
        "from the bundled vehicle files. Only the lateral spacings (88, 70, 85 ft) are printed; "
        "the rotor x and z positions below were inferred from Table 2 and the text (model "
        "notes). Body axes from the CG, x forward, y right, z down; spin seen from above.</p>"
        + table(
            ["configuration", "rotor", "x [ft]", "y [ft]", "z [ft]", "diameter [ft]", "spin"], rows
        )  # fmt: skip
    )


def mode_shapes(figures: str) -> str:
    """The mode-shape sheets under their heading (empty when none were drawn)."""
    if not figures:
        return ""
    return (
        "<h2>Mode shapes</h2><p>Each oscillatory mode of the paper's models as the free "
        "response over one period, drawn from its eigenvector (docs/drawings.md): the hull "
        "swings about the instant center (IC), fixed in space for an undamped mode; the table "
        "gives each state's amplitude and phase relative to the pitch or roll angle.</p>" + figures
    )
