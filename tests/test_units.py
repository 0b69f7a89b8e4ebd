"""The unit layer: hoverlta's own quantity grammar and unit table, checked against pint.

pint stays the source of truth: every table entry, every unit string the repository
ships (bundled vehicles, examples, sweep files, the docs' TOML) and random unit
expressions must give pint's SI value to 1e-12 relative. Hostile texts are refused
with a clear message, never evaluated.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pint
import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.core.constants import G0
from hoverlta.model.display import DISPLAY, SI_UNIT, to_display
from hoverlta.model.unit_names import BASE_UNITS, UNIT_NAMES, pint_entry
from hoverlta.model.unit_table import UNITS
from hoverlta.model.units import (
    AMBIGUOUS,
    BARE_NUMBER_ALLOWED,
    KINDS,
    MAX_EXPONENT,
    MAX_LENGTH,
    MAX_MAGNITUDE,
    UnitError,
    from_si,
    mass_or_weight_to_kg,
    parse_unit,
    read_quantity,
    to_si,
)

ROOT = Path(__file__).resolve().parents[1]
UREG = pint.UnitRegistry()
REL = 1e-12


def _pint_si(text: str) -> tuple[float, tuple[int, int, int, int]]:
    """SI value and (length, mass, time, angle) exponents of a quantity, by pint."""
    q = UREG.Quantity(text).to_base_units()
    dims = [0, 0, 0, 0]
    for name, exponent in q.unit_items():
        dims[BASE_UNITS[name]] = int(exponent)
    return float(q.magnitude), tuple(dims)


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= REL * max(abs(a), abs(b))


# --- the table against pint ----------------------------------------------------------------


def test_table_has_exactly_the_listed_names():
    assert list(UNITS) == list(UNIT_NAMES)


@pytest.mark.parametrize("name", list(UNIT_NAMES))
def test_table_entry_equals_pint(name):
    factor, *dims = UNITS[name]
    pint_factor, *pint_dims = pint_entry(UNIT_NAMES[name], UREG)
    assert _close(factor, pint_factor), (name, factor, pint_factor)
    assert dims == pint_dims, name
    # where pint knows the name itself, it means the same unit (t = tonne, kt = knot, ...)
    try:
        own = pint_entry(name, UREG)
    except pint.errors.UndefinedUnitError:
        assert name in ("lbm", "rev", "psf"), f"{name} is not a pint name"
    else:
        assert _close(own[0], factor) and list(own[1:]) == dims, name


def test_table_names_are_names_of_the_grammar_and_unambiguous():
    for name in UNITS:
        assert re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", name), name
        assert name.lower() not in AMBIGUOUS
        assert parse_unit(name).factor == UNITS[name][0]


def test_common_units_are_in_the_table():
    common = """mm cm m km g kg t N kN MN W kW MW Pa kPa s min h hr rad deg degree rev rpm Hz
    in ft yd mi nmi lb lbm lbf slug kip hp knot kt kn mph psf short_ton long_ton""".split()
    assert not [u for u in common if u not in UNITS]


# --- every unit string of the repository parses as pint reads it -------------------------

_QUANTITY = re.compile(
    r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*[A-Za-z/(][A-Za-z0-9_*/^() ·-]*$"
)
#: quantity strings the docs show as refused -> the kind they are refused for
_DOCUMENTED_REFUSALS = {
    "20 tons": "mass",
    "20 ton": "mass",
    "380 RPM": "angular_velocity",
    "460 RPM": "angular_velocity",
    "900 kw": "power",
    "1 rad/s m": "per_length_time",
    "1 ft**-1000": "length",
    "1 ft^7": "length",
    "1 m^0.5": "length",
    "1e308 slug*ft^2": "inertia",
    "8 Hz": "angular_velocity",
    "48 /s": "angular_velocity",
}


def _string_leaves(doc: object):
    if isinstance(doc, dict):
        for v in doc.values():
            yield from _string_leaves(v)
    elif isinstance(doc, list):
        for v in doc:
            yield from _string_leaves(v)
    elif isinstance(doc, str) and _QUANTITY.match(doc):
        yield doc


def _repository_quantities() -> tuple[set[str], set[str]]:
    """Quantity strings of the TOML files, and those of the docs (TOML blocks, code spans)."""
    files = sorted((ROOT / "src/hoverlta/model/bundled").glob("*.toml"))
    files += sorted((ROOT / "examples").rglob("*.toml"))
    in_files: set[str] = set()
    for path in files:
        in_files |= set(_string_leaves(tomllib.loads(path.read_text(encoding="utf-8"))))
    in_docs: set[str] = set()
    for path in [*sorted((ROOT / "docs").glob("*.md")), ROOT / "README.md"]:
        text = path.read_text(encoding="utf-8")
        for block in re.findall(r"```toml\n(.*?)```", text, flags=re.S):
            in_docs |= {s for s in re.findall(r'"([^"\n]*)"', block) if _QUANTITY.match(s)}
        in_docs |= {s for s in re.findall(r'`"([^"`\n]*)"`', text) if _QUANTITY.match(s)}
    return in_files, in_docs


def test_every_repository_quantity_reads_as_pint_reads_it():
    in_files, in_docs = _repository_quantities()
    assert len(in_files) > 50 and len(in_docs) > 30  # the collection found them
    for text in sorted(in_files | in_docs):
        if text in _DOCUMENTED_REFUSALS and text not in in_files:
            kind = _DOCUMENTED_REFUSALS[text]
            with pytest.raises(UnitError):
                to_si(text, kind) if kind in KINDS else read_quantity(text)
            continue
        q = read_quantity(text)
        value, dims = _pint_si(text)
        assert _close(q.si(), value), (text, q.si(), value)
        assert (q.unit.dims if q.unit else (0, 0, 0, 0)) == dims, text


def test_bundled_and_example_vehicles_load_without_pint():
    code = """
import sys
from pathlib import Path
from hoverlta.model.loader import BUNDLED, load_vehicle
from hoverlta.sweeps.parse import load_sweep
for name in BUNDLED:
    load_vehicle(name)
    load_vehicle(name, payload="10000 lbf")
load_vehicle("examples/metric-quadrotor.toml", payload="8 t")
for path in sorted(Path("examples/sweeps").glob("*.toml")):
    load_sweep(path)
print("pint" in sys.modules, "hoverlta.model.unit_names" in sys.modules)
"""
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True
    )
    assert done.stdout.split() == ["False", "False"], done.stderr


def test_random_unit_expressions_agree_with_pint(rng):
    names = list(UNIT_NAMES)
    for _ in range(400):
        ours, theirs = [], []
        slash = False
        for k in range(int(rng.integers(1, 5))):
            name = names[int(rng.integers(len(names)))]
            exponent = int(rng.integers(-3, 4))
            power = "" if exponent == 1 else str(rng.choice(["^", "**"])) + str(exponent)
            pint_term = f"({UNIT_NAMES[name]})" + (f"**{exponent}" if power else "")
            if rng.random() < 0.2:  # a parenthesised group
                other = names[int(rng.integers(len(names)))]
                term, pint_term = (
                    f"({name}/{other})",
                    f"(({UNIT_NAMES[name]})/({UNIT_NAMES[other]}))",
                )
            else:
                term = name + power
            if k == 0:
                op = str(rng.choice(["", "/"]))
            else:
                op = str(rng.choice(["*", "/", "·"] + ([] if slash else [" "])))
            slash |= op == "/"
            ours.append(f"{op}{term}" if op != " " else f" {term}")
            theirs.append(("/" if op == "/" else "*" if k else "") + pint_term)
        text, pint_text = "".join(ours), "".join(theirs)
        if len(text) > MAX_LENGTH:
            continue
        if pint_text.startswith("/"):
            pint_text = "1" + pint_text
        unit = parse_unit(text)
        factor, dims = _pint_si(f"1 * {pint_text}")
        assert _close(unit.factor, factor), (text, pint_text, unit.factor, factor)
        assert unit.dims == dims, (text, pint_text)


# --- numbers and the grammar ---------------------------------------------------------------


@pytest.mark.parametrize(
    "text, si",
    [
        ("-1.5e-3 m", -1.5e-3),
        ("+2 ft", 0.6096),
        (".5 m", 0.5),
        ("5. m", 5.0),
        ("1E3 mm", 1.0),
        ("324ft", 324 * 0.3048),
        ("  324   ft  ", 324 * 0.3048),
        ("-0 ft", 0.0),
        ("1e100 m", 1e100),
    ],
)
def test_numbers(text, si):
    assert to_si(text, "length") == pytest.approx(si, rel=1e-15, abs=0)


@pytest.mark.parametrize(
    "text, pint_text",
    [
        ("1 ft^-1", "1 ft**-1"),
        ("1 ft**-2", "1 ft**-2"),
        ("1 ft^(-2)", "1 ft**-2"),
        ("1 ft**(+3)", "1 ft**3"),
        ("5.73 /rad", "5.73 1/rad"),
        ("1 rad/(s m)", "1 rad/s/m"),
        ("2 N m", "2 N*m"),
        ("2 kg m/s^2", "2 kg*m/s**2"),
        ("1 lbf·ft", "1 lbf*ft"),
        ("1 (m/s)^2", "1 m**2/s**2"),
        ("1 m/s/rad", "1 m/s/rad"),
        ("1 lbf*s/ft", "1 lbf*s/ft"),
        ("1 ft/s^2/deg", "1 ft/s**2/deg"),
    ],
)
def test_grammar_agrees_with_pint(text, pint_text):
    q = read_quantity(text)
    value, dims = _pint_si(pint_text)
    assert _close(q.si(), value) and q.unit.dims == dims


# --- hostile input: refused with a reason, never evaluated --------------------------------

HOSTILE = [
    ("10**10**10 ft", "cannot read"),
    ("9**9**9**9**9 ft", "cannot read"),  # would not finish if it were evaluated
    ("1 ft**-1000", f"beyond ±{MAX_EXPONENT}"),
    ("1 ft^" + "9" * 90, f"beyond ±{MAX_EXPONENT}"),
    ("1 ft^7", f"beyond ±{MAX_EXPONENT}"),
    ("1 ft^2^3", "one exponent per unit"),
    ("1 m^0.5", "unexpected '.'"),
    ("ft**-1000", "cannot read"),
    ("slug*ft^2", "missing number"),
    ("ft", "missing number"),
    ("(1 ft)", "must start with a number"),
    ("1/0 ft", "a number (0) inside the unit"),
    ("2**3 ft", "cannot read"),
    ("1 ft + 2 m", "unexpected '+'"),
    ("1_000 ft", "unexpected '_'"),
    ("1 rad/s m", "ambiguous"),
    ("1 ((((m))))", "deeper than 3"),
    ("1 (m", "not closed"),
    ("1 m)", "unexpected ')'"),
    ("1 *m", "cannot start with '*'"),
    ("1 m/", "ends with an operator"),
    ("1 " + "m*" * 60 + "m", "too long"),
    ("nan ft", "finite"),
    ("-inf m", "finite"),
    ("1e400 m", "out of range"),
    ("[/] ft", "cannot read"),
    ("$x^", "cannot read"),
    ("", "empty"),
    ("1 degC", "not a unit of length, mass, time or angle"),
    ("1 percent", "pure number"),
]


@pytest.mark.parametrize("text, words", HOSTILE, ids=[h[0][:30] for h in HOSTILE])
def test_hostile_text_refused(text, words):
    with pytest.raises(UnitError) as info:
        to_si(text, "length")
    assert words in str(info.value)


@pytest.mark.parametrize(
    "value, kind, words",
    [
        ("1e308 slug*ft^2", "inertia", "out of range"),
        ("1e308 slug", "mass", "out of range"),  # overflows to inf in SI
        ("-1e308 ft", "length", "out of range"),
        (f"{1.1 * MAX_MAGNITUDE} m", "length", "out of range"),
        (10**400, "per_angle", "out of range"),
        (-(10**400), "per_angle", "out of range"),
        (10**400, "length", "missing unit"),
        (float("nan"), "per_angle", "finite"),
        (float("inf"), "per_angle", "finite"),
        (True, "per_angle", "boolean"),
        ([1, 2], "length", "quantity string"),
    ],
    ids=lambda v: repr(v)[:24] if not isinstance(v, int) or abs(v) < 1e9 else "big-int",
)
def test_values_out_of_range_or_of_the_wrong_type(value, kind, words):
    """Huge TOML integers, SI values beyond MAX_MAGNITUDE, NaN and other types."""
    with pytest.raises(UnitError) as info:
        to_si(value, kind)
    assert words in str(info.value)


def test_huge_toml_integer_in_a_vehicle_file_is_a_field_error():
    from hoverlta.model.errors import VehicleError
    from hoverlta.model.loader import bundled_text, read_vehicle_text

    original = bundled_text("birotor")
    text = original.replace('lift_slope = "5.73 1/rad"', "lift_slope = " + "9" * 400)
    assert text != original
    with pytest.raises(VehicleError) as info:
        read_vehicle_text(text, "big.toml")
    reasons = {p.path: p.reason for p in info.value.problems}
    assert "rotor_defaults.lift_slope" in reasons, info.value.message  # a field error


# --- helpful refusals ----------------------------------------------------------------------


@pytest.mark.parametrize("text", ["20 ton", "20 tons", "20 Ton", "20 TONS", "1 ton*m^2"])
def test_ton_is_refused_naming_the_three_tons(text):
    with pytest.raises(UnitError) as info:
        read_quantity(text)
    message = str(info.value)
    assert "ambiguous unit" in message
    assert all(w in message for w in ("t (tonne)", "short_ton", "long_ton")), message


def test_ton_refused_on_the_command_line_and_tonne_accepted():
    runner = CliRunner()
    result = runner.invoke(app, ["mass", "birotor", "--payload", "20 tons"])
    assert result.exit_code == 2 and "--payload" in result.output, result.output
    assert "short_tons" in result.output and "t (tonne)" in result.output
    assert "Traceback" not in result.output
    assert mass_or_weight_to_kg("20 t", G0) == 20000.0
    assert mass_or_weight_to_kg("20 short_tons", G0) == pytest.approx(20 * 907.18474, rel=1e-12)
    assert mass_or_weight_to_kg("20 long_ton", G0) == pytest.approx(20 * 1016.0469088, rel=1e-12)


@pytest.mark.parametrize(
    "text, kind, suggestion",
    [
        ("380 RPM", "angular_velocity", "did you mean 'rpm'?"),
        ("900 kw", "power", "did you mean 'kW'?"),
        ("900 KW", "power", "did you mean 'kW'?"),
        ("3 Ft", "length", "did you mean 'ft'?"),
        ("3 fot", "length", "'ft'"),
        ("5 slgu*ft^2", "inertia", "'slug'"),
        ("3 ft2", "area", "'ft^2'"),
        ("5 kn", "force", "did you mean 'kN'?"),  # knot: the wrong dimension, kN fits
        ("1 PA", "specific_lift", "did you mean 'Pa'?"),  # petaampere in pint
    ],
)
def test_unknown_or_miscased_units_get_a_suggestion(text, kind, suggestion):
    with pytest.raises(UnitError) as info:
        to_si(text, kind)
    assert suggestion in str(info.value)


def test_unknown_unit_without_a_close_name_says_so():
    with pytest.raises(UnitError) as info:
        to_si("3 furlongz", "length")
    assert "unknown unit 'furlongz'" in str(info.value)


def test_names_outside_the_table_are_asked_of_pint():
    # pint's furlong and arcminute: not in the table, accepted through pint
    assert "furlong" not in UNITS and "arcmin" not in UNITS
    assert to_si("2 furlong", "length") == pytest.approx(_pint_si("2 furlong")[0], rel=REL)
    assert to_si("30 arcmin", "angle") == pytest.approx(math.radians(0.5), rel=REL)
    with pytest.raises(UnitError, match="wrong dimension"):
        to_si("2 furlong", "mass")


# --- kinds, angles and conversions back ----------------------------------------------------


@pytest.mark.parametrize("kind", list(KINDS))
def test_every_kind_reads_its_example_and_refuses_the_rest(kind):
    si_unit, example = KINDS[kind]
    value, _ = _pint_si(example)
    assert _close(to_si(example, kind), value)
    assert to_si(f"2.5 {si_unit}", kind) == 2.5
    if kind in BARE_NUMBER_ALLOWED:
        assert to_si(2.5, kind) == 2.5 and to_si("2.5", kind) == 2.5
    else:
        for bare in (2.5, 3, "2.5"):
            with pytest.raises(UnitError, match="missing unit"):
                to_si(bare, kind)
    wrong = "3 s" if kind != "angular_velocity" else "3 m"
    with pytest.raises(UnitError, match="wrong dimension"):
        to_si(wrong, kind)


def test_angles_are_a_dimension_for_file_values():
    assert to_si("5.73 1/deg", "per_angle") == pytest.approx(5.73 * 180 / math.pi, rel=1e-15)
    assert to_si("460 rpm", "angular_velocity") == pytest.approx(460 * math.pi / 30, rel=1e-15)
    for text, kind in [("1 m*rad", "length"), ("5 m/m", "angle"), ("5 1/s*s", "per_angle")]:
        with pytest.raises(UnitError, match="wrong dimension"):
            to_si(text, kind)
    with pytest.raises(UnitError, match="ambiguous unit"):
        to_si("8 Hz", "angular_velocity")
    # the command-line readers of bare SI accelerations treat angles as pint does
    assert read_quantity("2 1/s^2").to("rad/s^2", angles=False) == 2.0
    with pytest.raises(UnitError, match="wrong dimension"):
        read_quantity("2 1/s^2").to("rad/s^2")


def test_mass_or_weight():
    assert mass_or_weight_to_kg("10000 lbf", G0) == pytest.approx(4535.9237, rel=1e-12)
    assert mass_or_weight_to_kg("10000 lb", G0) == pytest.approx(4535.9237, rel=1e-12)
    with pytest.raises(UnitError, match="neither a mass nor a weight"):
        mass_or_weight_to_kg("5 m", G0)
    with pytest.raises(UnitError, match="missing unit"):
        mass_or_weight_to_kg("5", G0)


@pytest.mark.parametrize("name", list(UNITS))
def test_to_si_and_from_si_round_trip(name):
    value = -1234.5678e-3
    assert from_si(value * UNITS[name][0], name) == pytest.approx(value, rel=1e-15)
    si = read_quantity(f"{value!r} {name}").si()
    assert from_si(si, name) == pytest.approx(value, rel=1e-15)


def test_display_conversions_equal_pint():
    for system, units in DISPLAY.items():
        for kind, unit in units.items():
            base = UREG.Quantity(1.0, unit).to_base_units().units
            expected = UREG.Quantity(2.5, base).to(unit).magnitude
            value, shown = to_display(2.5, kind, system)
            assert shown == unit and _close(value, expected), (system, kind, unit)
            assert parse_unit(unit).fits(parse_unit(SI_UNIT[kind])), (kind, unit)
