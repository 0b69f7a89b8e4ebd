"""Units at the boundary: quantity strings read by a small, bounded grammar, converted to SI.

Every dimensional value in a vehicle file is a string with its unit
(``"324 ft"``, ``"98.8 m"``, ``"0.89e6 ft^3"``, ``"6.5 deg"``). Each field has a
*kind* that fixes its dimension and the SI unit it is converted to; below the
boundary only floats in SI units and radians exist.

A quantity is one number and a unit, never an expression to evaluate::

    quantity := number [unit]
    number   := [+-] digits [. digits] [(e|E) [+-] digits]   (read as a float, never an integer)
    unit     := [/] term { (* | · | / | space) term }        (left to right, as in pint)
    term     := (name | 1 | "(" unit ")") [(^ | **) exponent]
    exponent := [+-] digit, or the same in parentheses        (|exponent| <= MAX_EXPONENT)

``"9.446e6 slug*ft^2"``, ``"0.066 lbf/ft^3"``, ``"5.73 1/rad"``, ``"5.73 /rad"``,
``"1 rad/(s m)"``, ``"2 N m"`` are quantities. A space multiplies, but not after a
``/`` in the same parentheses (``"1 rad/s m"`` is refused: write ``rad/(s m)`` or
``rad*m/s``). Texts longer than :data:`MAX_LENGTH`, exponents beyond
:data:`MAX_EXPONENT`, parentheses deeper than :data:`MAX_DEPTH`, a unit without
a number, a number inside the unit, NaN, infinity and SI values beyond
:data:`MAX_MAGNITUDE` are refused with a :class:`UnitError`; the work done on
any text is bounded by its (bounded) length.

A unit name is looked up in :mod:`hoverlta.model.unit_table` (SI factor and
exponents of length, mass, time and angle), which is generated from pint's
definitions by ``python -m hoverlta.model.unit_names`` and checked against pint
by ``tests/test_units.py``; a name that is not in the table is asked of pint,
imported only then, and accepted if pint defines it as a multiplicative unit of
length, mass, time and angle. The ambiguous ``ton`` is refused
(:data:`AMBIGUOUS`); an unknown name gets a did-you-mean.

Angles are a dimension here (pint treats radians as dimensionless): a field of
kind ``angle`` needs an angle unit, ``angular_velocity`` an angle per time (``"8
Hz"`` is refused), and a length with ``rad`` in its unit is not a length. The
command-line readers that accept bare SI numbers for angular quantities ask for
the pint behaviour with ``angles=False``.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import cache, lru_cache

from hoverlta.model.unit_table import UNITS

__all__ = [
    "AMBIGUOUS",
    "BARE_NUMBER_ALLOWED",
    "KINDS",
    "MAX_DEPTH",
    "MAX_EXPONENT",
    "MAX_LENGTH",
    "MAX_MAGNITUDE",
    "Quantity",
    "Unit",
    "UnitError",
    "from_si",
    "mass_or_weight_to_kg",
    "parse_unit",
    "read_quantity",
    "to_si",
]

#: kind -> (SI unit the value is converted to, example for messages)
KINDS: dict[str, tuple[str, str]] = {
    "length": ("m", "324 ft"),
    "area": ("m^2", "500 m^2"),
    "volume": ("m^3", "0.89e6 ft^3"),
    "mass": ("kg", "2000 kg"),
    "force": ("N", "58700 lbf"),
    "inertia": ("kg*m^2", "9.446e6 slug*ft^2"),
    "density": ("kg/m^3", "1.225 kg/m^3"),
    "angle": ("rad", "6.5 deg"),
    "angular_velocity": ("rad/s", "48 rad/s"),
    "power": ("W", "1250 hp"),
    "speed": ("m/s", "10 knot"),
    "per_angle": ("1/rad", "5.73 1/rad"),
    "specific_lift": ("N/m^3", "0.066 lbf/ft^3"),
}

#: Kinds whose value may be written as a bare number in the SI unit.
BARE_NUMBER_ALLOWED = {"per_angle"}

#: Longest quantity text read [characters].
MAX_LENGTH = 100
#: Largest absolute exponent of a unit (``ft^6``) [-].
MAX_EXPONENT = 6
#: Deepest nesting of parentheses in a unit [-].
MAX_DEPTH = 3
#: Largest absolute SI value accepted [SI unit]; no physical quantity comes near it, and
#: products of a few such values stay finite.
MAX_MAGNITUDE = 1e100

#: Names refused as ambiguous (lower case) -> the reason and what to write instead.
AMBIGUOUS = {
    "ton": "a ton is 1000 kg (tonne), 907.18 kg (US short ton) or 1016.05 kg (long ton): "
    "write t (tonne), short_ton or long_ton",
    "tons": "a ton is 1000 kg (tonne), 907.18 kg (US short ton) or 1016.05 kg (long ton): "
    "write t (tonne), short_tons or long_tons",
}


class UnitError(ValueError):
    """A value's number or unit is missing, unknown, ambiguous, out of range or of the
    wrong dimension."""


_Dims = tuple[int, int, int, int]  # exponents of length, mass, time, angle
_DIMENSIONLESS: _Dims = (0, 0, 0, 0)


@dataclass(frozen=True, slots=True)
class Unit:
    """A unit resolved to SI: ``value * factor`` is in ``m^a kg^b s^c rad^d``.

    Attributes
    ----------
    text : str
        The unit as written (stripped).
    factor : float
        SI value of one unit [SI unit per unit].
    dims : tuple of int
        Exponents of length, mass, time and angle.
    names : tuple of (str, int)
        Each unit name and its offset in ``text`` (for suggestions).
    """

    text: str
    factor: float
    dims: _Dims
    names: tuple[tuple[str, int], ...] = ()

    def fits(self, other: Unit, *, angles: bool = True) -> bool:
        """Whether ``other`` has this unit's dimension (``angles=False``: as in pint,
        angles dimensionless)."""
        if angles:
            return self.dims == other.dims
        return self.dims[:3] == other.dims[:3]


@dataclass(frozen=True, slots=True)
class Quantity:
    """A number and its unit as read from a file or the command line.

    Attributes
    ----------
    magnitude : float
        The number as written [unit].
    unit : Unit or None
        None for a bare number.
    text : str
        The value as given (for messages).
    """

    magnitude: float
    unit: Unit | None
    text: str

    @property
    def has_unit(self) -> bool:
        """Whether a unit was written."""
        return self.unit is not None

    def fits(self, unit: str, *, angles: bool = True) -> bool:
        """Whether the quantity has the dimension of ``unit`` (a bare number fits only ``""``)."""
        target = parse_unit(unit)
        if self.unit is None:
            return target.dims == _DIMENSIONLESS
        return self.unit.fits(target, angles=angles)

    def si(self) -> float:
        """The value in SI units [m, kg, s, rad powers]; a bare number as it is.

        Raises
        ------
        UnitError
            The SI value is beyond :data:`MAX_MAGNITUDE` (or overflows).
        """
        value = self.magnitude if self.unit is None else self.magnitude * self.unit.factor
        return _in_range(value, self.text)

    def to(self, unit: str, *, angles: bool = True) -> float:
        """The value in ``unit`` (pint's ``.to(unit).magnitude``).

        Raises
        ------
        UnitError
            Not of the dimension of ``unit``, or out of range.
        """
        if not self.fits(unit, angles=angles):
            raise UnitError(f"wrong dimension: {self.text!r} is not in units of {unit}")
        return self.si() / parse_unit(unit).factor


def _in_range(value: float, text: object) -> float:
    if not abs(value) <= MAX_MAGNITUDE:  # also NaN
        raise UnitError(f"value out of range: {text!r} is beyond {MAX_MAGNITUDE:.0e} in SI units")
    return value


# --- the grammar -------------------------------------------------------------------------

_NUMBER = re.compile(r"\s*([+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)", re.ASCII)
_NONFINITE = re.compile(r"\s*[+-]?(?:nan|inf(?:inity)?)(?![A-Za-z0-9_])", re.ASCII | re.I)
_TOKEN = re.compile(r"\s*(?:([A-Za-z][A-Za-z0-9_]*)|([0-9]+)|(\*\*|[*·/^()+\-]))", re.ASCII)
_NAME_DIGIT = re.compile(r"^([A-Za-z_]+?)([0-9])$")


class _ReadError(Exception):
    """A unit that cannot be read; ``kind`` in syntax, unknown, ambiguous, unusable."""

    def __init__(self, kind: str, detail: str, name: str = ""):
        super().__init__(detail)
        self.kind, self.detail, self.name = kind, detail, name

    def message(self, text: object) -> str:
        if self.kind == "unknown":
            return f"unknown unit {self.name!r} in {text!r}{self.detail}"
        if self.kind == "ambiguous":
            return f"ambiguous unit {self.name!r} in {text!r}: {self.detail}"
        if self.kind == "unusable":
            return f"unit {self.name!r} in {text!r} {self.detail}"
        return f"cannot read {text!r} as a quantity: {self.detail}"


def _tokens(text: str) -> list[tuple[str, str, int]]:
    """``(kind, token, offset)`` with kind in name, int, op; whitespace is dropped."""
    out: list[tuple[str, str, int]] = []
    pos, end = 0, len(text)
    while pos < end:
        m = _TOKEN.match(text, pos)
        if m is None:
            rest = text[pos:].lstrip()
            if not rest:
                break
            raise _ReadError("syntax", f"unexpected {rest[0]!r} in the unit")
        for kind, group in (("name", 1), ("int", 2), ("op", 3)):
            token = m.group(group)
            if token is not None:
                out.append((kind, token, m.start(group)))
        pos = m.end()
    return out


class _Parser:
    """Recursive descent over at most MAX_LENGTH tokens, MAX_DEPTH levels deep."""

    def __init__(self, text: str):
        self.tokens = _tokens(text)
        self.i = 0
        self.names: list[tuple[str, int]] = []

    def peek(self) -> tuple[str, str, int] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def unit(self, depth: int) -> tuple[float, list[int]]:
        factor, dims = 1.0, [0, 0, 0, 0]
        first, after_slash = True, False
        while (tok := self.peek()) is not None and tok[1] != ")":
            kind, token, _ = tok
            if first and kind == "op" and token not in ("/", "("):
                raise _ReadError(
                    "syntax",
                    f"the unit cannot start with {token!r} (a quantity is one number and a"
                    " unit, not an expression)",
                )
            if kind == "op" and token in ("*", "·", "/"):
                self.i += 1
                divide = token == "/"
            elif kind == "op" and token != "(":
                raise _ReadError("syntax", f"unexpected {token!r} in the unit")
            elif first:
                divide = False
            else:  # a space (or nothing) multiplies
                if after_slash:
                    raise _ReadError(
                        "syntax",
                        "a space after '/' is ambiguous (is 'rad/s m' rad/(s m) or rad*m/s?):"
                        " write the parentheses or '*'",
                    )
                divide = False
            term_factor, term_dims = self.term(depth)
            if divide:
                factor /= term_factor
                dims = [a - b for a, b in zip(dims, term_dims, strict=True)]
                after_slash = True
            else:
                factor *= term_factor
                dims = [a + b for a, b in zip(dims, term_dims, strict=True)]
            first = False
        if first:
            raise _ReadError("syntax", "a unit is missing")
        return factor, dims

    def term(self, depth: int) -> tuple[float, list[int]]:
        tok = self.peek()
        if tok is None:
            raise _ReadError("syntax", "the unit ends with an operator")
        kind, token, offset = tok
        self.i += 1
        if kind == "name":
            factor, *dims = _lookup(token)
            self.names.append((token, offset))
        elif kind == "int" and token == "1":
            factor, dims = 1.0, [0, 0, 0, 0]
        elif kind == "int":
            raise _ReadError("syntax", f"a number ({token}) inside the unit: give one number")
        elif token == "(":
            if depth >= MAX_DEPTH:
                raise _ReadError("syntax", f"parentheses nested deeper than {MAX_DEPTH}")
            factor, dims = self.unit(depth + 1)
            close = self.peek()
            if close is None or close[1] != ")":
                raise _ReadError("syntax", "a '(' is not closed")
            self.i += 1
        else:
            raise _ReadError("syntax", f"unexpected {token!r} in the unit")
        nxt = self.peek()
        if nxt is not None and nxt[1] in ("^", "**"):
            self.i += 1
            n = self.exponent()
            try:
                factor, dims = factor**n, [d * n for d in dims]
            except OverflowError:
                raise _ReadError("syntax", "the unit's size is out of range") from None
            nxt = self.peek()
            if nxt is not None and nxt[1] in ("^", "**"):
                raise _ReadError("syntax", "one exponent per unit (write ft^6, not ft^2^3)")
        return factor, list(dims)

    def exponent(self) -> int:
        paren = self.peek() is not None and self.peek()[1] == "("
        if paren:
            self.i += 1
        sign = 1
        tok = self.peek()
        if tok is not None and tok[1] in ("+", "-"):
            sign = -1 if tok[1] == "-" else 1
            self.i += 1
            tok = self.peek()
        if tok is None or tok[0] != "int":
            raise _ReadError("syntax", "an exponent must be a whole number")
        self.i += 1
        digits = tok[1].lstrip("0") or "0"
        if len(digits) > 1 or int(digits) > MAX_EXPONENT:
            shown = tok[1] if len(tok[1]) <= 8 else tok[1][:8] + "..."
            raise _ReadError(
                "syntax", f"exponent {'-' if sign < 0 else ''}{shown} is beyond ±{MAX_EXPONENT}"
            )
        if paren:
            if self.peek() is None or self.peek()[1] != ")":
                raise _ReadError("syntax", "a '(' is not closed")
            self.i += 1
        return sign * int(digits)


@lru_cache(maxsize=1024)
def _parse_unit(text: str) -> Unit:
    parser = _Parser(text)
    factor, dims = parser.unit(0)
    if parser.peek() is not None:
        raise _ReadError("syntax", f"unexpected {parser.peek()[1]!r} in the unit")
    if not (math.isfinite(factor) and factor != 0.0):
        raise _ReadError("syntax", "the unit's size is out of range")
    return Unit(text, factor, (dims[0], dims[1], dims[2], dims[3]), tuple(parser.names))


def parse_unit(text: str) -> Unit:
    """A unit expression (``"slug*ft^2"``, ``"rad/(s m)"``; ``""``: dimensionless).

    Parameters
    ----------
    text : str
        The unit, in the grammar of this module without the number.

    Returns
    -------
    Unit

    Raises
    ------
    UnitError
        Unknown, ambiguous or unreadable unit.
    """
    text = text.strip()
    if not text:
        return Unit("", 1.0, _DIMENSIONLESS)
    if len(text) > MAX_LENGTH:
        raise UnitError(f"unit too long ({len(text)} characters, at most {MAX_LENGTH})")
    try:
        return _parse_unit(text)
    except _ReadError as exc:
        raise UnitError(exc.message(text)) from None


# --- unit names --------------------------------------------------------------------------

_BY_LOWER: dict[str, tuple[str, ...]] = {}
for _name in UNITS:
    _BY_LOWER[_name.lower()] = (*_BY_LOWER.get(_name.lower(), ()), _name)


def _lookup(name: str) -> tuple[float, int, int, int, int]:
    """SI factor and dimension exponents of one unit name (table, else pint)."""
    if name.lower() in AMBIGUOUS:
        raise _ReadError("ambiguous", AMBIGUOUS[name.lower()], name)
    entry = UNITS.get(name)
    if entry is not None:
        return entry
    found = _pint_lookup(name)
    if isinstance(found, str):
        raise _ReadError("unusable", found + _suggestion(name, close_matches=False), name)
    if found is None:
        raise _ReadError("unknown", _suggestion(name), name)
    return found


def _suggestion(name: str, close_matches: bool = True) -> str:
    """`` (did you mean 'rpm'?)`` for a name not known, or ``""``.

    Names of the table that differ only in case come first; else, with
    ``close_matches``, the names :func:`difflib.get_close_matches` finds.
    """
    close = [c for c in _BY_LOWER.get(name.lower(), ()) if c != name]
    m = _NAME_DIGIT.match(name)
    if not close and m and m.group(1) in UNITS:
        return f" (write a power with ^, e.g. '{m.group(1)}^{m.group(2)}')"
    if not close and close_matches:
        import difflib

        close = difflib.get_close_matches(name, list(UNITS), n=3, cutoff=0.7)
    if not close:
        return ""
    return " (did you mean " + " or ".join(repr(c) for c in close) + "?)"


@lru_cache(maxsize=1)
def _pint_registry():
    import pint

    return pint.UnitRegistry()


@lru_cache(maxsize=256)
def _pint_lookup(name: str) -> tuple[float, int, int, int, int] | str | None:
    """A name pint defines: the table entry, a reason it is refused (str), or None."""
    try:
        from hoverlta.model.unit_names import pint_entry

        ureg = _pint_registry()
        units = ureg.parse_units(name)
    except Exception:  # ImportError, pint's UndefinedUnitError and parser errors
        return None
    try:
        entry = pint_entry(name, ureg)
    except Exception:  # offset (degC), logarithmic (dB) or non-mechanical (A, bit) units
        return f"({units}) is not a unit of length, mass, time or angle that hoverlta can use"
    if entry[1:] == (0, 0, 0, 0):
        return f"({units}) is a pure number in pint, not a unit: write the number"
    return entry


# --- reading values ----------------------------------------------------------------------


def read_quantity(value: object) -> Quantity:
    """Read a number with an optional unit (``"324 ft"``, ``"5.73 1/rad"``, ``5.73``).

    Parameters
    ----------
    value : str, int or float
        A quantity string, or a TOML number (a bare number).

    Returns
    -------
    Quantity

    Raises
    ------
    UnitError
        Not a number and a unit in the grammar of this module, a unit without a
        number, an unknown or ambiguous unit, NaN, infinity or a number too large.
    """
    if isinstance(value, bool):
        raise UnitError("expected a quantity with a unit, got a boolean")
    if isinstance(value, int):
        try:
            number = float(value)
        except OverflowError:
            raise UnitError(
                f"value out of range: a {value.bit_length()}-bit integer is beyond "
                f"{MAX_MAGNITUDE:.0e}"
            ) from None
        return Quantity(number, None, f"{number:g}")
    if isinstance(value, float):
        if not math.isfinite(value):
            raise UnitError(f"value must be finite, got {value!r}")
        return Quantity(value, None, repr(value))
    if not isinstance(value, str):
        raise UnitError(f'expected a quantity string such as "324 ft", got {value!r}')
    text = value.strip()
    if not text:
        raise UnitError("empty value")
    if len(text) > MAX_LENGTH:
        raise UnitError(
            f"value too long ({len(text)} characters, at most {MAX_LENGTH}): "
            f"{text[:30]!r}... is not a number and a unit"
        )
    if _NONFINITE.match(text):
        raise UnitError(f"value must be finite, got {value!r}")
    m = _NUMBER.match(text)
    if m is None:
        try:
            if not text[0].isalpha():
                raise _ReadError("syntax", "not a unit")
            _parse_unit(text)
        except _ReadError:
            raise UnitError(
                f'cannot read {value!r} as a quantity: it must start with a number, e.g. "324 ft"'
            ) from None
        raise UnitError(
            f"missing number: {value!r} is a unit without a value; write the number before it"
        )
    number = float(m.group(1))
    if not math.isfinite(number):
        raise UnitError(f"value out of range: {value!r} is beyond {MAX_MAGNITUDE:.0e}")
    rest = text[m.end() :].strip()
    if not rest:
        return Quantity(number, None, value)
    try:
        unit = _parse_unit(rest)
    except _ReadError as exc:
        raise UnitError(exc.message(value)) from None
    return Quantity(number, unit, value)


def _article(kind: str) -> str:
    return "an" if kind[0] in "aeiou" else "a"


def _case_hint(q: Quantity, target: Unit) -> str:
    """`` (did you mean 'kN'?)`` when the name in another case has the dimension of ``target``."""
    unit = q.unit
    if unit is None:
        return ""
    for name, offset in unit.names:
        for other in _BY_LOWER.get(name.lower(), ()):
            if other == name:
                continue
            text = unit.text[:offset] + other + unit.text[offset + len(name) :]
            try:
                fits = parse_unit(text).fits(target)
            except UnitError:
                continue
            if fits:
                return f" (did you mean {other!r}?)"
    return ""


@cache
def _kind_unit(kind: str) -> Unit:
    return parse_unit(KINDS[kind][0])


def to_si(value: object, kind: str) -> float:
    """Convert a quantity from a file to a float in hoverlta's SI unit.

    Parameters
    ----------
    value : str or float
        ``"324 ft"``; a bare number only for the kinds in
        :data:`BARE_NUMBER_ALLOWED`.
    kind : str
        A key of :data:`KINDS`.

    Returns
    -------
    float
        The value in the SI unit of ``kind``.

    Raises
    ------
    UnitError
        Missing, unknown, ambiguous or wrong unit, or a value that is not finite
        or out of range.
    """
    _, example = KINDS[kind]
    if kind not in BARE_NUMBER_ALLOWED and type(value) in (int, float):
        raise UnitError(f'missing unit: write it with its unit, e.g. "{example}"')
    q = read_quantity(value)
    if q.unit is None:
        if kind not in BARE_NUMBER_ALLOWED:
            raise UnitError(f'missing unit: write it with its unit, e.g. "{example}"')
        return q.si()
    target = _kind_unit(kind)
    if not q.unit.fits(target):
        if kind == "angular_velocity" and q.unit.fits(target, angles=False):
            raise UnitError(
                f'ambiguous unit in {value!r}: write an angle per time ("48 rad/s", "460 rpm");'
                " Hz or 1/s would be read as rad/s"
            )
        noun = kind.replace("_", " ")
        raise UnitError(
            f"wrong dimension: {value!r} is not {_article(kind)} {noun} "
            f'(e.g. "{example}"){_case_hint(q, target)}'
        )
    return q.si()


def mass_or_weight_to_kg(value: object, g: float) -> float:
    """A payload given as a mass (``"2000 kg"``) or a weight (``"5000 lbf"``) [kg].

    Parameters
    ----------
    value : str
        A mass or a force with its unit.
    g : float
        Acceleration that turns a weight into a mass [m/s^2].

    Returns
    -------
    float
        The mass [kg].

    Raises
    ------
    UnitError
        No unit, neither a mass nor a force, or out of range.
    """
    missing = 'missing unit: give a mass ("2000 kg") or a weight ("5000 lbf")'
    if type(value) in (int, float):
        raise UnitError(missing)
    q = read_quantity(value)
    if q.unit is None:
        raise UnitError(missing)
    if q.unit.fits(_kind_unit("mass")):
        return q.si()
    if q.unit.fits(_kind_unit("force")):
        return q.si() / g
    raise UnitError(f"wrong dimension: {value!r} is neither a mass nor a weight")


def from_si(value: float, unit: str) -> float:
    """Convert an SI value (in the SI unit of its dimension) to ``unit``.

    Parameters
    ----------
    value : float
        Value in the SI unit of ``unit``'s dimension [m, kg, s, rad powers].
    unit : str
        Target unit (``"ft"``, ``"lbf*ft/deg"``).

    Returns
    -------
    float
        The value in ``unit``.
    """
    return float(value) / parse_unit(unit).factor
