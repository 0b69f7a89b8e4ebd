"""Write a :class:`~hoverlta.model.vehicle.Vehicle` as a vehicle file (TOML, SI units).

One reason: the inverse of :func:`hoverlta.model.loader.read_vehicle_text`, so
that any vehicle hoverlta holds — a sweep variant, a vehicle with a command-line
payload — becomes a file every command reads. Values are written in SI units
with ``repr`` floats, so reading the file back gives the same vehicle exactly
(tested on the bundled vehicles, the metric example and sweep variants).
"""

from __future__ import annotations

import json
import math

from hoverlta.model.vehicle import Rotor, Tail, Vehicle

__all__ = ["vehicle_to_toml"]

_AXES = ("roll", "pitch", "yaw")


def _s(text: str) -> str:
    """A TOML basic string (JSON's escapes are TOML's)."""
    return json.dumps(text, ensure_ascii=False)


def _q(value: float, unit: str) -> str:
    if not math.isfinite(value):
        raise ValueError(f"cannot write a non-finite value {value!r} ({unit})")
    return _s(f"{float(value)!r} {unit}")


def _n(value: float) -> str:
    if not math.isfinite(value):
        raise ValueError(f"cannot write a non-finite number {value!r}")
    return repr(float(value))


def _tail(t: Tail) -> list[str]:
    out = ["[tail]", f"arm = {_q(t.arm, 'm')}"]
    if t.added_mass is not None:
        out.append(f"added_mass = {_q(t.added_mass, 'kg')}")
    if t.added_inertia is not None:
        given = [(ax, v) for ax, v in zip(_AXES, t.added_inertia, strict=True) if v is not None]
        values = {v for _, v in given}
        if len(values) > 1:
            raise ValueError("the tail's added inertia differs between axes: a vehicle file "
                             "gives one value and the axes it acts in")  # fmt: skip
        if given:
            out.append(f"added_inertia = {_q(given[0][1], 'kg*m^2')}")
            out.append(f"added_inertia_axes = [{', '.join(_s(ax) for ax, _ in given)}]")
    if t.fins is not None:
        f = t.fins
        out += ["", "[tail.fins]", f"root_chord = {_q(f.root_chord, 'm')}",
                f"tip_chord = {_q(f.tip_chord, 'm')}", f"span = {_q(f.span, 'm')}",
                f"vertical = {int(f.vertical)}", f"horizontal = {int(f.horizontal)}",
                f"factor_3d = {_n(f.factor_3d)}"]  # fmt: skip
    return out


def _rotor(r: Rotor) -> list[str]:
    out = [
        "[[rotors]]", f"name = {_s(r.name)}", f"x = {_q(r.x, 'm')}", f"y = {_q(r.y, 'm')}",
        f"z = {_q(r.z, 'm')}", f"spin = {_s('ccw' if r.spin > 0 else 'cw')}",
        f"diameter = {_q(r.diameter, 'm')}", f"blades = {int(r.blades)}",
        f"solidity = {_n(r.solidity)}", f"lift_slope = {_q(r.lift_slope, '1/rad')}",
        f"rotor_speed = {_q(r.rotor_speed, 'rad/s')}", f"twist_law = {_s(r.twist_law)}",
    ]  # fmt: skip
    if r.twist_law == "tabulated":
        pairs = ", ".join(f"[{_n(x)}, {_q(a, 'rad')}]" for x, a in r.twist_table or ())
        out.append(f"twist_table = [{pairs}]")
    else:
        out.append(f"twist = {_q(r.twist, 'rad')}")
    out += [
        f"figure_of_merit = {_n(r.figure_of_merit)}",
        f"transmission_efficiency = {_n(r.transmission_efficiency)}",
        f"installed_power = {_q(r.installed_power, 'W')}",
        f"profile_drag_coefficient = {_n(r.profile_drag_coefficient)}",
    ]
    return out


def vehicle_to_toml(v: Vehicle, comment: str = "") -> str:
    """The vehicle file of ``v`` (SI units), which reads back to the same vehicle.

    Parameters
    ----------
    v : Vehicle
    comment : str, optional
        Lines written as TOML comments at the top (provenance).

    Returns
    -------
    str
        TOML text (docs/vehicle-file.md).

    Raises
    ------
    ValueError
        A value a vehicle file cannot hold (non-finite, or a tail inertia that
        differs between axes).
    """
    lines = [f"# {line}".rstrip() for line in comment.splitlines()]
    lines += ["# hoverlta vehicle file, written by hoverlta in SI units (docs/vehicle-file.md).",
              "# Body axes from the CG: x forward, y right, z down.", "", "[vehicle]",
              f"name = {_s(v.name)}", f"description = {_s(v.description)}",
              f"units = {_s(v.display_units)}", f"rotor_model = {_s(v.rotor_model)}",
              f"dc_convention = {_s(v.dc_convention)}",
              f"notes = [{', '.join(_s(n) for n in v.notes)}]", "", "[atmosphere]",
              f"density = {_q(v.rho, 'kg/m^3')}", "", "[hull]",
              f"shape = {_s(v.hull.shape)}", f"length = {_q(v.hull.length, 'm')}",
              f"max_diameter = {_q(v.hull.max_diameter, 'm')}",
              f"volume = {_q(v.hull.volume, 'm^3')}"]  # fmt: skip
    if v.hull.profile is not None:
        lines.append("profile = [" + ", ".join(f"[{_n(x)}, {_n(r)}]" for x, r in v.hull.profile)
                     + "]")  # fmt: skip
    lines += ["", "[mass]", f"empty_mass = {_q(v.empty_mass, 'kg')}",
              f"payload = {_q(v.payload_mass, 'kg')}", f"I_xx = {_q(v.I_xx, 'kg*m^2')}",
              f"I_yy = {_q(v.I_yy, 'kg*m^2')}", f"I_zz = {_q(v.I_zz, 'kg*m^2')}",
              f"I_xz = {_q(v.I_xz, 'kg*m^2')}", "", "[buoyancy]",
              f"buoyant_force = {_q(v.buoyancy, 'N')}", f"Z_B = {_q(v.Z_B, 'm')}",
              f"X_B = {_q(v.X_B, 'm')}"]  # fmt: skip
    am = v.added_mass
    given = [(k, getattr(am, k)) for k in ("M_Ax", "M_Ay", "M_Az", "I_A")]
    if any(x is not None for _, x in given):
        lines += ["", "[added_mass]"]
        lines += [f"{k} = {_q(x, 'kg*m^2' if k == 'I_A' else 'kg')}"
                  for k, x in given if x is not None]  # fmt: skip
    lines += ["", *_tail(v.tail)]
    for r in v.rotors:
        lines += ["", *_rotor(r)]
    for m in v.mixings:
        lines += ["", "[[mixings]]", f"name = {_s(m.name)}", f"description = {_s(m.description)}"]
        for control in ("collective", "longitudinal_cyclic", "lateral_cyclic"):
            weights = getattr(m, control)
            if weights:
                body = ", ".join(f"{_s(k)} = {_n(w)}" for k, w in weights.items())
                lines.append(f"{control} = {{ {body} }}")
    return "\n".join(lines) + "\n"
