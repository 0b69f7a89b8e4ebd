"""Requirements ``COLUMN OP VALUE`` on sweep results (``--where``, ``--limit``).

Parsing a requirement (a unit may follow the value; a bare number is SI), testing
it on a column, and, for the feasible-region picture, which requirement each
variant misses first.
"""

from __future__ import annotations

import difflib
import math
import re
from typing import TYPE_CHECKING

import numpy as np

from hoverlta.core.constants import G0
from hoverlta.model.display import SI_UNIT, UNIT_SYSTEMS, display_unit
from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.model.units import UnitError, mass_or_weight_to_kg, read_quantity
from hoverlta.sweeps.columns import EXTRA_KINDS, UNIT_KIND, column_kind, kind_unit
from hoverlta.sweeps.display_units import display_unit_of, format_value, valid_kind

if TYPE_CHECKING:
    from hoverlta.sweeps.results import SweepResults

__all__ = ["EQUAL_ATOL", "EQUAL_RTOL", "Limit", "limit_status", "no_column_error", "parse_limit"]

EQUAL_RTOL = 1e-9
"""Relative difference [-] within which a number column equals the value of an ``==`` or
``!=`` limit or of a ``--where`` selection (equal to rounding)."""
EQUAL_ATOL = 1e-12
"""Absolute difference [SI unit of the column] added to the :data:`EQUAL_RTOL` one."""

_OPS = {
    ">=": np.greater_equal,
    "<=": np.less_equal,
    ">": np.greater,
    "<": np.less,
    "==": None,
    "!=": None,
}
_LIMIT = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_.]*)\s*(>=|<=|==|!=|>|<)\s*(.+?)\s*$")


def _units_hint(kind: str) -> str:
    """Units a value of ``kind`` may be written in, for messages."""
    if kind == "weight":
        return "a weight or a mass, e.g. '5000 lbf' or '2000 kg' (a bare number is kg)"
    si = kind_unit(kind)
    shown = []
    for system in UNIT_SYSTEMS:
        u = display_unit(kind, system) if kind in SI_UNIT else EXTRA_KINDS[kind]
        if u and u not in shown:
            shown.append(u)
    if si and si not in shown:
        shown.append(si)
    if not shown:
        return "a plain number"
    return f"a value in {' or '.join(shown)} (a bare number is {si or 'a plain number'})"


def _value_si(text: str, kind: str | None, column: str, where: str) -> float:
    """A limit's value in the column's SI unit: a bare number is SI, else converted."""

    def bad(reason: str) -> InputError:
        return InputError([FieldProblem(where, f"{column}: cannot read {text!r}: {reason}")])

    try:
        number = float(text)
    except ValueError:
        number = None
    if number is not None:
        if not math.isfinite(number):  # nan, inf, 1e400: no variant could meet it
            raise bad("the value must be a finite number")
        return number

    if kind is None:
        raise bad("the unit of this column is not known; give a bare number in SI units")
    if kind in ("text", "flag", "index"):
        raise bad("give a plain number")
    if kind == "weight":
        try:
            return mass_or_weight_to_kg(text, G0)
        except UnitError:
            raise bad(f"expected {_units_hint(kind)}") from None
    target = kind_unit(kind)
    try:
        q = read_quantity(text)
    except UnitError as exc:
        raise bad(f"{exc}; expected {_units_hint(kind)}") from None
    if not q.fits(target):
        raise bad(f"expected {_units_hint(kind)}")
    try:
        return q.to(target)
    except UnitError as exc:  # beyond MAX_MAGNITUDE
        raise bad(str(exc)) from None


class Limit:
    """A requirement ``column OP value`` on sweep results (SI value).

    Attributes
    ----------
    column, op : str
    value : float or str
        SI value (text for text columns).
    text : str
        As written by the user.
    kind : str or None
        The column's kind of quantity (None: unknown).
    """

    def __init__(self, column: str, op: str, value, text: str, kind: str | None = None):
        self.column, self.op, self.value, self.text = column, op, value, text
        self.kind = kind

    def shown(self, system: str) -> str:
        """The requirement in display units, e.g. ``"Z_B>=24 ft"``.

        Parameters
        ----------
        system : {"si", "us"}
            Display units.

        Returns
        -------
        str
        """
        if isinstance(self.value, str):
            return f"{self.column}{self.op}{self.value}"
        f, unit = display_unit_of(self.kind, system)
        return f"{self.column}{self.op}{format_value(self.value * f, unit)}"

    def holds(self, v: np.ndarray) -> np.ndarray:
        """Where the requirement is met (a null value never meets it).

        Parameters
        ----------
        v : numpy.ndarray
            The column's stored values [SI unit of the column]; NaN or None for null.

        Returns
        -------
        numpy.ndarray of bool
        """
        if isinstance(self.value, str):  # text columns: == and != only
            eq = np.array([x == self.value for x in v], dtype=bool)
            return eq if self.op == "==" else ~eq & np.array([x is not None for x in v])
        with np.errstate(invalid="ignore"):
            if self.op == "==":
                ok = np.isclose(v, self.value, rtol=EQUAL_RTOL, atol=EQUAL_ATOL)
            elif self.op == "!=":
                ok = ~np.isclose(v, self.value, rtol=EQUAL_RTOL, atol=EQUAL_ATOL)
            else:
                ok = _OPS[self.op](v, self.value)
        return ok & np.isfinite(v)


def no_column_error(name: str, columns, parameters, where: str) -> InputError:
    """The error for a column not in the results, with close names and the parameters.

    Parameters
    ----------
    name : str
        The column asked for.
    columns : iterable of str
        The columns of the results.
    parameters : tuple of str
        The sweep's parameters.
    where : str
        The option, for the message.

    Returns
    -------
    InputError
    """
    close = difflib.get_close_matches(name, list(columns), n=3, cutoff=0.6)
    hint = f" (did you mean {' or '.join(repr(c) for c in close)}?)" if close else ""
    params = f"; parameters: {', '.join(parameters)}" if parameters else ""
    return InputError(
        [
            FieldProblem(
                where,
                f"no column {name!r} in the results{hint}{params}; "
                "figure columns: docs/sweeps.md section 4",
            )
        ]
    )


def parse_limit(
    text: str,
    units: dict[str, str],
    where: str = "--limit",
    strings: frozenset = frozenset(),
    kinds: dict[str, str | None] | None = None,
    parameters: tuple[str, ...] = (),
) -> Limit:
    """Parse ``"pitch_damping_ratio>=0.05"``; a unit may follow (``"Z_B==24 ft"``,
    ``"payload==5000 lbf"``, ``"rotor.twist==6.5 deg"``), a bare number is SI.

    Parameters
    ----------
    text : str
        ``COLUMN OP VALUE``, ``OP`` one of ``>=``, ``<=``, ``>``, ``<``, ``==``, ``!=``.
    units : dict of str to str
        Column -> SI unit (the columns of the results).
    where : str
        The option, for messages.
    strings : frozenset
        Text columns (``==`` and ``!=`` only).
    kinds : dict of str to str or None, optional
        Column -> kind of quantity; by default from the name
        (:func:`hoverlta.sweeps.columns.column_kind`) or the unit.
    parameters : tuple of str
        The sweep's parameters, for the message about an unknown column.

    Returns
    -------
    Limit
        The requirement, its value in the column's SI unit.

    Raises
    ------
    InputError
        Bad syntax, an unknown column, a value in the wrong unit.
    """
    m = _LIMIT.match(text)
    if not m:
        raise InputError(
            [
                FieldProblem(
                    where,
                    f"cannot read {text!r}: write COLUMN OP VALUE "
                    "with OP one of >=, <=, >, <, ==, != "
                    "(e.g. pitch_damping_ratio>=0.05)",
                )
            ]
        )
    col, op, value = m.groups()
    if col not in units:
        raise no_column_error(col, units, parameters, where)
    if col in strings:
        if op not in ("==", "!="):
            raise InputError([FieldProblem(where, f"{col!r} is text: use == or !=")])
        return Limit(col, op, value.strip("\"'"), text.strip(), "text")
    if any(c in value for c in "<>=!"):  # "x>=0.05>=1" is not a range: one comparison each
        raise InputError([FieldProblem(where, f"cannot read {text!r}: one comparison per "
                                       f"requirement; for a range give two: {where} "
                                       f"'{col}>=LOW' {where} '{col}<=HIGH'")])  # fmt: skip
    if kinds is not None:
        kind = kinds.get(col)
    else:
        kind = valid_kind(column_kind(col) or UNIT_KIND.get(units[col]))
    return Limit(col, op, _value_si(value, kind, col, where), text.strip(), kind)


def limit_status(d: SweepResults, limits: list[Limit]) -> tuple[np.ndarray, list[str]]:
    """Per variant: 0 meets every limit, k fails limit k first, L+1 infeasible.

    Parameters
    ----------
    d : SweepResults
        The results (with any ``--where`` selection applied).
    limits : list of Limit
        The requirements, in the order given (L of them).

    Returns
    -------
    category : numpy.ndarray of int
        Per variant, 0 to L+1 as above.
    labels : list of str
        A legend label per category, the limits in display units.
    """
    feasible = d.column("feasible", "--kind") > 0.5
    cat = np.zeros(feasible.size, dtype=int)
    open_ = feasible.copy()
    for k, lim in enumerate(limits, start=1):
        fail = open_ & ~lim.holds(d.column(lim.column, "--limit"))
        cat[fail] = k
        open_ &= ~fail
    cat[~feasible] = len(limits) + 1
    labels = ["meets all limits"] + [f"misses {lim.shown(d.system)}" for lim in limits]
    labels.append("cannot hover (untrimmable or invalid)")
    return cat, labels
