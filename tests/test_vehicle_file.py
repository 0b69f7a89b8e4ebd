"""Vehicle files: units at the boundary and a corpus of malformed files.

Each malformed file must be refused before any computation with a message that
names the field path and the reason, and the CLI must exit with code 2 and no
traceback.
"""

import re

import pytest
from typer.testing import CliRunner

from hoverlta.analysis.mass import analyze_mass
from hoverlta.cli.main import app
from hoverlta.model.errors import VehicleError
from hoverlta.model.loader import bundled_text, load_vehicle, read_vehicle_text

BIROTOR = bundled_text("birotor")


def _sub(text: str, pattern: str, replacement: str, count: int = 1) -> str:
    new, n = re.subn(pattern, replacement, text, count=count, flags=re.M)
    assert n, f"pattern {pattern!r} not in the file"
    return new


# (case id, mutation, expected field path, expected words in the reason)
CORPUS = [
    (
        "wrong-dimension",
        lambda t: _sub(t, r'^length = "324 ft"', 'length = "324 kg"'),
        "hull.length",
        "wrong dimension",
    ),
    (
        "missing-unit-string",
        lambda t: _sub(t, r'^length = "324 ft"', 'length = "324"'),
        "hull.length",
        "missing unit",
    ),
    (
        "missing-unit-number",
        lambda t: _sub(t, r'^length = "324 ft"', "length = 324"),
        "hull.length",
        "missing unit",
    ),
    (
        "unknown-unit",
        lambda t: _sub(t, r'^length = "324 ft"', 'length = "324 furlongz"'),
        "hull.length",
        "unknown unit",
    ),
    ("missing-field", lambda t: _sub(t, r"^volume = .*$", ""), "hull.volume", "missing field"),
    (
        "unknown-field-typo",
        lambda t: _sub(t, r"^length = ", "lenght = "),
        "hull.lenght",
        "unknown field",
    ),
    ("unknown-section", lambda t: t + '\n[hul]\nlength = "3 m"\n', "hul", "unknown field"),
    (
        "negative-mass",
        lambda t: _sub(t, r"^empty_weight = .*$", 'empty_weight = "-58700 lbf"'),
        "mass.empty_weight",
        "greater than zero",
    ),
    (
        "zero-length",
        lambda t: _sub(t, r"^max_diameter = .*$", 'max_diameter = "0 ft"'),
        "hull.max_diameter",
        "greater than zero",
    ),
    (
        "zero-diameter",
        lambda t: _sub(t, r"^diameter = .*$", 'diameter = "0 ft"'),
        "rotor_defaults.diameter",
        "greater than zero",
    ),
    (
        "negative-rotor-speed",
        lambda t: t.replace('spin = "cw"', 'spin = "cw"\nrotor_speed = "-48 rad/s"'),
        "rotors[1].rotor_speed",
        "greater than zero",
    ),
    (
        "nan-string",
        lambda t: _sub(t, r"^volume = .*$", 'volume = "nan ft^3"'),
        "hull.volume",
        "finite",
    ),
    (
        "nan-number",
        lambda t: _sub(t, r"^solidity = .*$", "solidity = nan"),
        "rotor_defaults.solidity",
        "finite",
    ),
    ("inf-string", lambda t: _sub(t, r"^Z_B = .*$", 'Z_B = "inf ft"'), "buoyancy.Z_B", "finite"),
    (
        "overlapping-rotors",
        lambda t: _sub(t, r'^y = "44.0 ft"', 'y = "-30.0 ft"'),
        "rotors[1]",
        "overlaps",
    ),
    (
        "duplicate-rotor-name",
        lambda t: _sub(t, r'^name = "right"', 'name = "left"'),
        "rotors[1].name",
        "duplicate",
    ),
    (
        "bad-spin",
        lambda t: _sub(t, r'^spin = "cw"', 'spin = "sideways"'),
        "rotors[1].spin",
        "must be",
    ),
    (
        "fractional-blades",
        lambda t: _sub(t, r"^blades = 3", "blades = 2.5"),
        "rotor_defaults.blades",
        "whole number",
    ),
    (
        "solidity-above-one",
        lambda t: _sub(t, r"^solidity = .*$", "solidity = 1.5"),
        "rotor_defaults.solidity",
        "exceed",
    ),
    (
        "twist-not-an-angle",
        lambda t: _sub(t, r"^twist = .*$", 'twist = "6.5 ft"'),
        "rotor_defaults.twist",
        "not an angle",
    ),
    (
        "two-atmospheres",
        lambda t: _sub(t, r"^density = .*$", 'density = "1.225 kg/m^3"\naltitude = "0 m"'),
        "atmosphere",
        "exactly one",
    ),
    (
        "mixing-unknown-rotor",
        lambda t: t + '\n[[mixings]]\nname = "m"\ncollective = { middle = "1 deg" }\n',
        "mixings[0].collective.middle",
        "no rotor named",
    ),
    ("no-rotors", lambda t: t.split("[[rotors]]")[0], "rotors", "missing field"),
    (
        "payload-not-mass",
        lambda t: _sub(t, r"^payload = .*$", 'payload = "10 m"'),
        "mass.payload",
        "neither a mass nor a weight",
    ),
    (
        "string-for-count",
        lambda t: _sub(t, r"^blades = 3", 'blades = "3"'),
        "rotor_defaults.blades",
        "whole number",
    ),
    (
        "altitude-out-of-range",
        lambda t: _sub(t, r"^density = .*$", 'altitude = "30 km"'),
        "atmosphere.altitude",
        "standard atmosphere",
    ),
    (
        "rotor-speed-in-hertz",
        lambda t: _sub(t, r"^rotor_speed = .*$", 'rotor_speed = "8 Hz"'),
        "rotor_defaults.rotor_speed",
        "ambiguous unit",
    ),
    (
        "twist-table-with-hyperbolic-law",
        lambda t: _sub(
            t, r"^twist = .*$", 'twist = "6.5 deg"\ntwist_table = [[0.0, "1 deg"], [1.0, "0 deg"]]'
        ),
        "rotors[0]",
        "only used with",
    ),
    (
        "duplicate-mixing-name",
        lambda t: t + '\n[[mixings]]\nname = "m"\n\n[[mixings]]\nname = "m"\n',
        "mixings[1].name",
        "duplicate mixing",
    ),
    (
        "markup-in-value",
        lambda t: _sub(t, r"^Z_B = .*$", 'Z_B = "[/] ft"'),
        "buoyancy.Z_B",
        "cannot read",
    ),
    # input that once made the reader fail inside Python (RecursionError, OverflowError)
    (
        "nested-arrays",
        lambda t: _sub(t, r'^length = "324 ft"', "length = " + "[" * 5000 + "]" * 5000),
        "hull.length",
        "nested more than 16 deep",
    ),
    (
        "nested-inline-tables-in-a-rotor",
        lambda t: _sub(t, r'^y = "44.0 ft"', "y = " + "{a = " * 400 + "1" + "}" * 400),
        "rotors[1].y",
        "nested more than 16 deep",
    ),
    (
        "integer-beyond-float",
        lambda t: _sub(t, r"^lift_slope = .*$", f"lift_slope = {10**350}"),
        "rotor_defaults.lift_slope",
        "number too large",
    ),
    (
        "integer-beyond-float-dimensionless",
        lambda t: _sub(t, r"^solidity = .*$", f"solidity = -{10**350}"),
        "rotor_defaults.solidity",
        "number too large",
    ),
    (
        "integer-of-5000-digits",
        lambda t: _sub(t, r'^length = "324 ft"', "length = " + "9" * 5000),
        "hull.length",
        "a number of 5000 digits",
    ),
    (
        "integer-beyond-float-in-a-mixing",
        lambda t: t + f'\n[[mixings]]\nname = "m"\ncollective = {{ left = {10**350} }}\n',
        "mixings[0].collective.left",
        "number too large",
    ),
]


@pytest.mark.parametrize("case, mutate, path, words", CORPUS, ids=[c[0] for c in CORPUS])
def test_malformed_file_refused_with_field_path(case, mutate, path, words, tmp_path):
    text = mutate(BIROTOR)
    with pytest.raises(VehicleError) as info:
        read_vehicle_text(text, "bad.toml")
    paths = [p.path for p in info.value.problems]
    assert path in paths, f"{case}: got {info.value.message}"
    reason = next(p.reason for p in info.value.problems if p.path == path)
    assert words in reason, f"{case}: reason was {reason!r}"
    # and through the CLI: exit code 2, the path in the message, no traceback
    f = tmp_path / "bad.toml"
    f.write_text(text)
    result = CliRunner().invoke(app, ["mass", str(f)])
    assert result.exit_code == 2, result.output
    assert path in result.output
    assert "Traceback" not in result.output


def test_brackets_and_digits_in_strings_and_comments_are_text():
    """The nesting and digit scanner ignores strings and comments: such a file loads."""
    deep = "[" * 40 + "]" * 40
    text = _sub(BIROTOR, r'^name = "birotor"', f'name = "{deep}{"9" * 500}"  # {deep}')
    text = _sub(text, r"^description = .*$", f"description = '''{deep}\n{deep}'''")
    v = read_vehicle_text(text, "strings.toml")
    assert v.name == deep + "9" * 500 and v.description == deep + "\n" + deep


def test_toml_syntax_error(tmp_path):
    f = tmp_path / "broken.toml"
    f.write_text('[hull\nlength = "3 m"\n')
    result = CliRunner().invoke(app, ["mass", str(f)])
    assert result.exit_code == 2
    assert "TOML syntax error" in result.output


@pytest.mark.parametrize("content", ["", "   \n# only a comment\n"])
def test_empty_file(tmp_path, content):
    f = tmp_path / "empty.toml"
    f.write_text(content)
    result = CliRunner().invoke(app, ["mass", str(f)])
    assert result.exit_code == 2
    assert "empty" in result.output


def test_unreadable_inputs(tmp_path):
    for target, words in [(tmp_path / "missing.toml", "no such file"), (tmp_path, "directory")]:
        result = CliRunner().invoke(app, ["mass", str(target)])
        assert result.exit_code == 2
        assert words in result.output
    f = tmp_path / "binary.toml"
    f.write_bytes(b"\xff\xfe\x00bad")
    result = CliRunner().invoke(app, ["mass", str(f)])
    assert result.exit_code == 2 and "UTF-8" in result.output


@pytest.mark.parametrize(
    "payload, words", [("-5 lbf", "negative"), ("5 m", "neither"), ("5", "missing unit")]
)
def test_bad_payload_option(payload, words):
    result = CliRunner().invoke(app, ["mass", "birotor", "--payload", payload])
    assert result.exit_code == 2
    assert "--payload" in result.output and words in result.output


def test_many_problems_reported_at_once():
    text = _sub(BIROTOR, r'^length = "324 ft"', 'length = "324 kg"')
    text = _sub(text, r"^volume = .*$", "volumen = 3")
    with pytest.raises(VehicleError) as info:
        read_vehicle_text(text)
    paths = {p.path for p in info.value.problems}
    assert {"hull.length", "hull.volume", "hull.volumen"} <= paths


def _to_si(text: str) -> str:
    """The birotor file with every US value rewritten in SI units."""
    ft, slug, lbf, hp = 0.3048, 14.593902937206364, 4.4482216152605, 745.6998715822702
    conv = {
        "ft^3": (ft**3, "m^3"),
        "slug*ft^2": (slug * ft**2, "kg*m^2"),
        "slug/ft^3": (slug / ft**3, "kg/m^3"),
        "ft": (ft, "m"),
        "slug": (slug, "kg"),
        "lbf": (lbf, "N"),
        "hp": (hp, "W"),
    }

    def repl(m):
        value, unit = float(m.group(1)), m.group(2)
        factor, si = conv[unit]
        return f'"{value * factor!r} {si}"'

    return re.sub(r'"([-+0-9.e]+) (ft\^3|slug\*ft\^2|slug/ft\^3|ft|slug|lbf|hp)"', repl, text)


def test_si_and_us_files_give_the_same_results():
    si_text = _to_si(BIROTOR)
    values = re.findall(r'^\w+ = "([^"]*)"', si_text, flags=re.M)
    assert not [v for v in values if v.endswith((" ft", " slug", " lbf", " hp", "ft^3"))]
    assert any(v.endswith(" m") for v in values)
    us = analyze_mass(read_vehicle_text(BIROTOR)).to_dict()
    si = analyze_mass(read_vehicle_text(si_text)).to_dict()
    for section in (
        "totals",
        "added_mass",
        "primed",
        "dynamic_center",
        "springs",
        "instant_centers",
    ):
        for key, value in us[section].items():
            if key == "residual_coupling":
                continue
            if isinstance(value, str):  # added_mass.method
                assert si[section][key] == value, key
                continue
            assert si[section][key] == pytest.approx(value, rel=1e-12, abs=1e-12), key


def test_payload_override_mass_and_weight_agree():
    a = load_vehicle("birotor", payload="10000 lbf")
    b = load_vehicle("birotor", payload=f"{10000 * 4.4482216152605 / 9.80665} kg")
    assert a.payload_mass == pytest.approx(b.payload_mass, rel=1e-12)


def test_rotor_defaults_merge_and_override():
    v = load_vehicle("trirotor")
    assert all(r.diameter == pytest.approx(25 * 0.3048) for r in v.rotors)
    text = BIROTOR.replace('spin = "cw"', 'spin = "cw"\ndiameter = "20 ft"')
    v2 = read_vehicle_text(text)
    assert v2.rotors[1].diameter == pytest.approx(20 * 0.3048)
    assert v2.rotors[0].diameter == pytest.approx(25 * 0.3048)


@pytest.mark.parametrize(
    "subs, path, words",
    [
        ([(r"^buoyant_force = .*$", 'buoyant_force = "10000 lbf"')], "buoyancy",
         "cannot be trimmed"),
        # more buoyancy than the rotors can push down (in air dense enough for it: Archimedes)
        ([(r"^buoyant_force = .*$", 'buoyant_force = "150000 lbf"'),
          (r"^density = .*$", 'density = "0.006 slug/ft^3"')], "buoyancy", "cannot be trimmed"),
        ([(r"^X_B = .*$", 'X_B = "2 ft"')], "buoyancy.X_B", "pitching moment"),
    ],
)  # fmt: skip
def test_vehicle_the_rotors_cannot_trim(tmp_path, subs, path, words):
    f = tmp_path / "heavy.toml"
    text = BIROTOR
    for pattern, replacement in subs:
        text = _sub(text, pattern, replacement)
    f.write_text(text)
    for command in ("mass", "analyze"):
        result = CliRunner().invoke(app, [command, str(f)])
        assert result.exit_code == 2, result.output
        assert f"{path}:" in result.output and words in result.output
        assert "Traceback" not in result.output


def test_payload_the_rotors_cannot_carry():
    result = CliRunner().invoke(app, ["analyze", "birotor", "--payload", "20000 lbf"])
    assert result.exit_code == 2
    assert "--payload" in result.output and "cannot be trimmed" in result.output


@pytest.mark.parametrize("bad", ["le.ft", "1st", "a b", "x/y", "[/]", "a" * 65])
def test_rotor_names_are_identifiers(bad):
    """A rotor's name becomes input names (python-control allows no dots) and sweep paths."""
    text = re.sub(r'name = "left"', f'name = "{bad}"', bundled_text("birotor"), count=1)
    with pytest.raises(VehicleError, match=r"rotors\[0\]\.name: .*starts with a letter"):
        read_vehicle_text(text, "x.toml")
