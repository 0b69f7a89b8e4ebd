"""``hoverlta mix``: design a per-rotor control mix for desired accelerations about the DC."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Annotated

import typer
from rich.markup import escape
from rich.table import Table

from hoverlta.cli.common import (
    FormatOpt,
    OutputFormat,
    PayloadOpt,
    UnitsOpt,
    VehicleArg,
    console,
    fmt,
    load_checked,
    print_json,
    print_warnings,
    run_guarded,
)
from hoverlta.cli.response import parse_quantity
from hoverlta.model.errors import problem

if TYPE_CHECKING:
    from hoverlta.analysis.mixing_design.design import MixDesign

_TRANSLATIONAL = ("u_dot", "v_dot", "w_dot")


def _acceleration_si(key: str, text: str) -> float:
    """``r_dot=0.01 deg/s^2`` -> rad/s^2; a bare number is SI (m/s^2 or rad/s^2)."""
    from hoverlta.model.units import UnitError, read_quantity

    try:
        q = read_quantity(text)
    except UnitError as exc:
        raise problem("--want", f"{key}: {exc}") from None
    try:
        if not q.has_unit:
            value = q.si()
        elif key in _TRANSLATIONAL:
            if not q.fits("m/s^2"):
                raise problem(
                    "--want", f"{key}: {text!r} is not an acceleration (e.g. 0.01 ft/s^2)"
                )
            value = q.to("m/s^2")
        else:
            if not q.fits("rad/s^2", angles=False):
                raise problem("--want", f"{key}: {text!r} is not an angular acceleration (deg/s^2)")
            value = q.to("rad/s^2", angles=False)
    except UnitError as exc:
        raise problem("--want", f"{key}: {exc}") from None
    return value


def parse_want(items: list[str]) -> str | dict[str, float]:
    """``["yaw"]`` or ``["r_dot=0.01 deg/s^2", "v_dot=0"]`` -> a direction or targets (SI)."""
    from hoverlta.analysis.mixing_design.accelerations import DIRECTIONS
    from hoverlta.core.linear_model import ACCELERATIONS

    if not items:
        raise problem("--want", f"give a direction ({', '.join(DIRECTIONS)}) or key=value")
    if len(items) == 1 and "=" not in items[0]:
        name = items[0].strip()
        if name.lstrip("+-") not in DIRECTIONS:
            raise problem("--want", f"unknown direction {name!r} (use {', '.join(DIRECTIONS)})")
        return name
    out: dict[str, float] = {}
    for item in items:
        for part in item.split(","):
            if not part.strip():
                continue
            if "=" not in part:
                raise problem("--want", f"{part!r}: use key=value, e.g. r_dot=0.01deg/s^2")
            key, value = (s.strip() for s in part.split("=", 1))
            if key not in ACCELERATIONS:
                raise problem(
                    "--want", f"unknown acceleration {key!r} ({', '.join(ACCELERATIONS)})"
                )
            out[key] = _acceleration_si(key, value)
    return out


def _disp_acc(key: str, value: float, system: str) -> tuple[float, str]:
    from hoverlta.model.display import to_display

    kind = "acceleration" if key in _TRANSLATIONAL else "angular_acceleration"
    return to_display(value, kind, system)


def _table(title: str, *columns: str) -> Table:
    t = Table(title=escape(title), title_justify="left", show_edge=False, pad_edge=False)
    for i, c in enumerate(columns):
        t.add_column(escape(c), justify="left" if i == 0 else "right")
    return t


def _print(d: MixDesign, system: str) -> None:
    from hoverlta.core.linear_model import ACCELERATIONS
    from hoverlta.model.display import to_display

    out = console()
    per_unit = d.direction is not None and d.limit is None
    head = f"[bold]{escape(d.vehicle)}[/]: mix for "
    head += f"pure {d.direction}" if d.direction else "the requested accelerations"
    head += f" ({d.model} model, {d.method}; exact: {'yes' if d.exact else 'no'}"
    head += f"; limit {math.degrees(d.limit):g} deg per variable)" if d.limit else ")"
    out.print(head)
    if d.note:
        out.print(escape(d.note))
    unit = "per unit (largest 1)" if per_unit else "deg"
    t = _table(f"Per-rotor controls [{unit}]", "rotor", "collective", "long. cyclic", "lat. cyclic")
    f = 1.0 if per_unit else math.degrees(1.0)
    for name, row in zip(d.rotor_names, d.mix, strict=True):
        t.add_row(escape(name), *[fmt(f * float(x), 4) for x in row])
    out.print(t)
    scale = math.radians(1.0) if per_unit else 1.0
    note = " per deg of the mix" if per_unit else ""
    t = _table(
        "Initial accelerations about the DC" + note,
        "acceleration",
        "achieved",
        "target",
        "residual",
        "unit",
    )
    for i, key in enumerate(ACCELERATIONS):
        ach, u = _disp_acc(key, scale * float(d.achieved[i]), system)
        tgt = d.target[i]
        res = d.residual[i]
        t.add_row(
            key,
            fmt(ach, 4),
            "free" if math.isnan(tgt) else fmt(_disp_acc(key, scale * float(tgt), system)[0], 4),
            "-" if math.isnan(res) else fmt(_disp_acc(key, scale * float(res), system)[0], 4),
            u + ("/deg" if per_unit else ""),
        )
    out.print(t)
    if d.rotation_point is not None:
        x, lu = to_display(d.rotation_point, "length", system)
        out.print(
            f"yaw rotation point (zero initial lateral acceleration): {fmt(x, 4)} {lu} ahead of "
            "the lateral DC"
        )


def _mix(vehicle, payload, want, free, controls, base, limit, model, output, units, maximize):
    from hoverlta.analysis.hover import analyze
    from hoverlta.analysis.mixing_design.design import design_mix

    if model not in ("paper", "coupled"):
        raise problem("--model", "must be 'paper' or 'coupled'")
    target = parse_want(want)
    lim = None if limit is None else parse_quantity(limit, "angle", "--limit")
    if lim is not None and lim <= 0.0:
        raise problem("--limit", "must be positive")
    if maximize and (lim is None or not isinstance(target, str)):
        raise problem("--maximize", "needs a direction (--want yaw) and --limit")
    free_rows = tuple(s.strip() for item in free for s in item.split(",") if s.strip())
    ctrls = [c for item in controls for c in item.split(",") if c.strip()] or None
    v = load_checked(vehicle, payload)
    a = analyze(v)
    d = design_mix(
        a,
        target,
        free=free_rows,
        controls=ctrls,
        base=base,
        limit=lim,
        model=model,
        maximize=maximize,
    )
    if output is OutputFormat.json:
        print_json(d.to_dict())
    else:
        _print(d, units.value if units is not None else v.display_units)
    print_warnings(a.warnings())


def mix_cmd(
    vehicle: VehicleArg,
    want: Annotated[
        list[str],
        typer.Option(
            "--want",
            "-w",
            help="A direction (longitudinal, side, vertical, roll, pitch, "
            "yaw; '-' reverses) or key=value targets, e.g. 'r_dot=0.01 deg/s^2' "
            "(repeatable; unnamed accelerations are held at zero).",
        ),
    ],
    free: Annotated[
        list[str], typer.Option("--free", help="Accelerations left free, e.g. r_dot (repeatable).")
    ] = [],  # noqa: B006 - typer needs a literal default
    controls: Annotated[
        list[str],
        typer.Option(
            "--controls",
            help="Design variables: inputs, globs ('*_collective') or "
            "mixings (tied); default every per-rotor input (repeatable).",
        ),
    ] = [],  # noqa: B006
    base: Annotated[
        str | None, typer.Option("--base", help="Fixed mix the design adds to (1 rad of it).")
    ] = None,
    limit: Annotated[
        str | None, typer.Option("--limit", help='Bound per design variable, e.g. "10 deg".')
    ] = None,
    model: Annotated[str, typer.Option("--model", help="paper (Table 2) or coupled.")] = "paper",
    payload: PayloadOpt = None,
    output: FormatOpt = OutputFormat.table,
    units: UnitsOpt = None,
    maximize: Annotated[
        bool,
        typer.Option(
            "--maximize",
            help="With a direction and --limit: the largest pure "
            "acceleration within the limits (linear program).",
        ),
    ] = False,
) -> None:
    """Per-rotor control mix for a pure force or moment about the dynamic center."""
    run_guarded(
        _mix, vehicle, payload, want, free, controls, base, limit, model, output, units, maximize
    )
