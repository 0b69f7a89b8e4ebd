"""One sweep parameter of the file, validated: its grid, list or distribution in SI units.

One reason: turn one ``[[parameters]]`` table (already shape-checked by
:mod:`hoverlta.sweeps.schema`) into a :class:`~hoverlta.sweeps.definition.Parameter`
— values converted to SI units and range-checked, grids expanded, distribution
arguments checked — collecting every problem with its field path
(``parameters[1].stop``) in :class:`Problems` instead of stopping at the first.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

from hoverlta.core.constants import G0
from hoverlta.model.errors import FieldProblem
from hoverlta.model.parameters import ParameterInfo, parameter_info
from hoverlta.model.units import MAX_MAGNITUDE, UnitError, mass_or_weight_to_kg, to_si
from hoverlta.sweeps.definition import Grid, Parameter
from hoverlta.sweeps.schema import MAX_VARIANTS, ParameterSection

__all__ = ["DRAW_Z", "Problems", "section_parameter"]

DRAW_Z = 8.3
"""Largest ``|z|`` of a standard normal draw of a sweep's random streams (uniform numbers
in ``[2**-54, 1 - 2**-53]``: ``ndtri`` gives -8.29 to 8.21) [-]."""


def _convert(value: object, info: ParameterInfo) -> float:
    """A file value in SI units (raises ValueError with a readable reason)."""
    if info.kind == "number":
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ValueError(f"expected a plain number, got {value!r}")
        x = float(value)
        if not math.isfinite(x):
            raise ValueError(f"value must be finite, got {value!r}")
        if abs(x) > MAX_MAGNITUDE:
            raise ValueError(f"value out of range: {value!r} is beyond {MAX_MAGNITUDE:.0e}")
        return x
    if info.kind == "mass_or_weight":
        return mass_or_weight_to_kg(value, G0)
    return to_si(value, info.kind)


def _check_sign(x: float, sign: str | None) -> None:
    if sign == "positive" and not x > 0:
        raise ValueError(f"must be greater than zero, got {x:g} (SI)")
    if sign == "nonnegative" and not x >= 0:
        raise ValueError(f"must not be negative, got {x:g} (SI)")
    if sign == "fraction" and not 0 < x <= 1:
        raise ValueError(f"must satisfy 0 < value <= 1, got {x:g}")


class Problems:
    """The problems found so far in a sweep file, each with its field path.

    Attributes
    ----------
    items : list of FieldProblem
        In the order found.
    """

    def __init__(self):
        self.items: list[FieldProblem] = []

    def add(self, path: str, reason: str) -> None:
        """Record a problem at the field path ``path`` (``""`` for the whole file)."""
        self.items.append(FieldProblem(path, reason))

    def value(self, path: str, raw: object, info: ParameterInfo, signed: bool = True):
        """A file value in SI units, or None after recording why it is invalid.

        Parameters
        ----------
        path : str
            Field path for the message.
        raw : str, int or float
            The value as written (a quantity string such as ``"6 ft"`` or a number).
        info : ParameterInfo
            Its unit kind and allowed sign.
        signed : bool, optional
            Check ``info.sign`` (default True).

        Returns
        -------
        float or None
            The value in the SI unit of ``info`` [SI], None if invalid.
        """
        try:
            x = _convert(raw, info)
            if not math.isfinite(x):
                raise ValueError(f"value must be finite, got {raw!r}")
            if signed:
                _check_sign(x, info.sign)
            return x
        except (UnitError, ValueError) as exc:
            self.add(path, str(exc))
            return None


def _grid(p: ParameterSection, info: ParameterInfo, path: str, probs: Problems) -> Grid | None:
    start = probs.value(f"{path}.start", p.start, info)
    stop = probs.value(f"{path}.stop", p.stop, info)
    if start is None or stop is None:
        return None
    if (p.num is None) == (p.step is None):
        probs.add(path, "a grid needs exactly one of 'num' or 'step'")
        return None
    if p.spacing == "log":
        if p.num is None:
            probs.add(f"{path}.spacing", "a logarithmic grid needs 'num', not 'step'")
            return None
        if not (start > 0 and stop > 0):
            probs.add(f"{path}.spacing", "a logarithmic grid needs start and stop > 0")
            return None
        return Grid(start, stop, p.num, "log")
    if p.num is not None:
        return Grid(start, stop, p.num)
    step = probs.value(f"{path}.step", p.step, replace(info, sign=None))
    if step is None:
        return None
    if not step > 0:
        probs.add(f"{path}.step", f"must be greater than zero, got {step:g} (SI)")
        return None
    if stop < start:
        probs.add(f"{path}.stop", "must not be below start when a step is given")
        return None
    count = math.floor((stop - start) / step * (1 + 1e-12)) + 1
    if count > MAX_VARIANTS:
        probs.add(f"{path}.step", f"gives {count:.3g} values (at most {MAX_VARIANTS:.0e} "
                  "per parameter)")  # fmt: skip
        return None
    return Grid(start, stop, count, "linear", step)


_KIND_FIELDS = {
    "grid": {"start", "stop", "num", "step", "spacing"},
    "list": {"values"},
    "random": {"distribution", "low", "high", "mean", "std", "median", "sigma"},
}
_DIST_FIELDS = {
    "uniform": ({"low", "high"}, set()),
    "normal": ({"mean", "std"}, {"low", "high"}),
    "lognormal": ({"median", "sigma"}, set()),
}


def section_parameter(
    p: ParameterSection, i: int, probs: Problems, base_dir: Path | None
) -> Parameter | None:
    """The validated parameter of the ``i``-th ``[[parameters]]`` table, or None.

    Parameters
    ----------
    p : ParameterSection
        The table as read.
    i : int
        Its index, for the field paths ``parameters[i]...`` [-].
    probs : Problems
        Where every problem found is recorded.
    base_dir : pathlib.Path or None
        Directory of the sweep file (vehicle names are resolved later, by the caller).

    Returns
    -------
    Parameter or None
        None when a problem was recorded.
    """
    path = f"parameters[{i}]"
    info = parameter_info(p.name)
    if info is None:
        hint = ""
        if p.name in ("rotor.x", "rotor.y"):
            hint = " (to move every rotor use rotor.x_shift, rotor.x_scale or rotor.y_scale)"
        probs.add(f"{path}.name", f"unknown parameter {p.name!r}{hint}; see docs/sweeps.md")
        return None
    given = {k for k in ParameterSection.model_fields if k != "name"} & p.model_fields_set
    kinds = [k for k, fields in _KIND_FIELDS.items() if given & fields]
    if len(kinds) != 1:
        probs.add(
            path,
            "give one of: a grid (start, stop, num or step), a list (values) or "
            "a random distribution (distribution and its arguments)",
        )
        return None
    mode = kinds[0]
    if info.kind == "vehicle" and mode != "list":
        probs.add(path, "the 'vehicle' parameter takes a list of vehicles (values)")
        return None
    if mode == "grid":
        if p.start is None or p.stop is None:
            probs.add(path, "a grid needs 'start' and 'stop'")
            return None
        values = _grid(p, info, path, probs)
        return Parameter(p.name, info, "grid", values) if values is not None else None
    if mode == "list":
        if info.kind == "vehicle":
            return Parameter(p.name, info, "list", tuple(str(v) for v in p.values))
        values = [probs.value(f"{path}.values[{j}]", v, info) for j, v in enumerate(p.values)]
        if any(v is None for v in values):
            return None
        return Parameter(p.name, info, "list", tuple(values))
    if p.distribution is None:
        probs.add(f"{path}.distribution", "missing field (uniform, normal or lognormal)")
        return None
    need, optional = _DIST_FIELDS[p.distribution]
    extra = (given & _KIND_FIELDS["random"]) - need - optional - {"distribution"}
    for k in sorted(extra):
        probs.add(f"{path}.{k}", f"not an argument of the {p.distribution} distribution")
    for k in sorted(need - given):
        probs.add(f"{path}.{k}", f"missing field (the {p.distribution} distribution needs it)")
    if extra or need - given:
        return None
    args: dict[str, float] = {}
    free = replace(info, sign=None)  # draws outside the range become invalid variants
    for k in sorted((need | optional) & given):
        if k == "sigma":
            args[k] = float(p.sigma)
            continue
        v = probs.value(f"{path}.{k}", getattr(p, k), free)
        if v is None:
            return None
        args[k] = v
    if p.distribution == "uniform" and not args["low"] < args["high"]:
        probs.add(f"{path}.high", "must be greater than low")
        return None
    if p.distribution == "normal":
        if not args["std"] > 0:
            probs.add(f"{path}.std", "must be greater than zero")
            return None
        if "low" in args and "high" in args and not args["low"] < args["high"]:
            probs.add(f"{path}.high", "must be greater than low")
            return None
    if p.distribution == "lognormal" and not args["median"] > 0:
        probs.add(f"{path}.median", "must be greater than zero")
        return None
    if not _draws_in_range(p.distribution, args, f"{path}.", probs):
        return None
    return Parameter(p.name, info, "random", (), p.distribution, args)


def _draws_in_range(distribution: str, args: dict[str, float], path: str, probs: Problems) -> bool:
    """Whether every draw (``|z| <= DRAW_Z``) stays within the values a file may give."""
    if distribution == "normal":
        lo = max(args.get("low", -math.inf), args["mean"] - DRAW_Z * args["std"])
        hi = min(args.get("high", math.inf), args["mean"] + DRAW_Z * args["std"])
        reach, field = max(abs(lo), abs(hi)), "std"
    elif distribution == "lognormal":
        log_reach = math.log(args["median"]) + DRAW_Z * args["sigma"]
        reach = math.exp(min(log_reach, 700.0))
        field = "sigma"
    else:
        return True
    if reach <= MAX_MAGNITUDE:
        return True
    probs.add(
        path + field,
        f"the draws would reach {reach:.3g} (SI; {DRAW_Z} standard deviations), beyond "
        f"{MAX_MAGNITUDE:.0e}: no quantity comes near it",
    )
    return False
