"""Write the hostile vehicle-file corpus, ``tests/hostile/vehicles/*.toml``.

Each case is a mutation of a bundled vehicle or of ``examples/metric-quadrotor.toml``
(or a whole text), written with two header lines that say what it is and what
hoverlta must do with it::

    # hostile: <kind>: <what>
    # expect: refused <field path>      (exit 2, "<field path>:" in the message)
    # expect: refused <path> analyze    (refused by analyze; mass, which does not trim the
                                         rotors, answers)
    # expect: refused-file <words>      (exit 2, a whole-file problem: TOML syntax, encoding)
    # expect: accepted                  (exit 0, finite JSON, every null explained)

``tests/test_hostile_corpus.py`` runs the CLI on every file and checks that the
files are what this script writes. Regenerate after changing a case::

    python tests/hostile/make_corpus.py
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from hoverlta.model.loader import bundled_text

HERE = Path(__file__).resolve().parent
OUT = HERE / "vehicles"
ROOT = HERE.parents[1]

B = bundled_text("birotor")
T = bundled_text("trirotor")
Q = bundled_text("quadrotor")
M = (ROOT / "examples/metric-quadrotor.toml").read_text(encoding="utf-8")
DEEP = "[" * 5000 + "1" + "]" * 5000
BIG = str(10**350)


def sub(text: str, pattern: str, replacement: str) -> str:
    """``text`` with the first line matching ``pattern`` replaced (it must match)."""
    new, n = re.subn(pattern, lambda _: replacement, text, count=1, flags=re.M)
    if not n:
        raise ValueError(f"{pattern!r} not found")
    return new


def field(text: str, name: str, value: str) -> str:
    """``text`` with the first ``name = ...`` line set to ``name = value`` (TOML)."""
    return sub(text, rf"^{re.escape(name)} = .*$", f"{name} = {value}")


def vehicle_name(text: str, name: str) -> str:
    """The ``[vehicle]`` name (a TOML literal string when it has no quote)."""
    quoted = f"'{name}'" if "'" not in name and "\n" not in name else repr(name)
    return sub(text, r'^name = "(birotor|trirotor|quadrotor|metric-quadrotor)"$',
               f"name = {quoted}")  # fmt: skip


def rotors(n: int, diameter_ft: float = 14.0, power_hp: float = 200.0, speed: float = 48.0) -> str:
    """The quadrotor with ``n`` smaller rotors in two rows (n even)."""
    head = Q[: Q.index("[[rotors]]")]
    head = field(head, "diameter", f'"{diameter_ft} ft"')
    head = field(head, "installed_power", f'"{power_hp} hp"')
    head = field(head, "rotor_speed", f'"{speed} rad/s"')
    spin = ("cw", "ccw")
    rows = n // 2
    body = "".join(
        f'[[rotors]]\nname = "r{i}"\nx = "{-120 + (i // 2) * 240 / max(rows - 1, 1):.3f} ft"\n'
        f'y = "{-42.5 if i % 2 == 0 else 42.5} ft"\nz = "8.5 ft"\n'
        f'spin = "{spin[(i // 2 + i) % 2]}"\n\n'
        for i in range(n)
    )
    return head + body


# (kind, case, what, expectation: "accepted" or "refused <path>", text or bytes)
CASES: list[tuple[str, str, str, str, str | bytes]] = []


def case(kind: str, name: str, what: str, expect: str, text: str | bytes) -> None:
    CASES.append((kind, name, what, expect, text))


# --- names: text that reaches file names, the terminal, figures and HTML ------------------
for key, name in [
    ("path-up", "../../escaped"), ("path-slash", "a/b"), ("path-absolute", "/etc/passwd"),
    ("path-windows", "C:\\Windows\\system32"), ("path-dot", "."), ("path-nul-like", "x\\0y"),
    ("markup-close", "[/]"), ("markup-open", "[bold]x"), ("markup-link", "[link=file:///etc]x[/link]"),
    ("mathtext-open", "$x^"), ("mathtext-valid", "$\\frac{1}{0}$"), ("mathtext-pair", "$$"),
    ("html-script", "<script>alert(1)</script>"), ("html-entity", "&amp; <b>bold</b> &#0;"),
    ("unicode", "名前 ✈ \u202egnp.exe"), ("long", "x" * 300), ("format", "%s %n {0} {name}"),
    ("all", "../$x^ [/] <i>&amp;</i> 名"),
]:  # fmt: skip
    case("name", key, f"vehicle name {name!r}", "accepted", vehicle_name(B, name))
case("name", "empty", "vehicle name ''", "refused vehicle.name", vehicle_name(B, ""))
case("name", "description-markup", "description and notes with markup and mathtext", "accepted",
     field(field(M, "description", "'[/] $x^ <b>'"), "name", '"desc"'))  # fmt: skip
case("name", "notes-mathtext", "notes with mathtext, markup and HTML", "accepted",
     field(B, "notes", "['$\\theta$ and $x^', '[/]', '<script>x</script>']"))  # fmt: skip
case("name", "mixing-hostile", "a mixing named with a path, markup, mathtext and HTML",
     "accepted",
     sub(M, r'^name = "pitch"$', "name = '<script>a/b</script> ../x [/] $x^'"))  # fmt: skip
case("name", "rotor-path", "a rotor named '../x'", "refused rotors[0].name",
     sub(B, r'^name = "left"$', 'name = "../x"'))  # fmt: skip
case("name", "rotor-markup", "a rotor named '[/]'", "refused rotors[1].name",
     sub(B, r'^name = "right"$', 'name = "[/]"'))  # fmt: skip

# --- values too large for a float, or at its edge -------------------------------------
for key, name, value, path in [
    ("1e308-inertia", "I_xx", '"1e308 slug*ft^2"', "mass.I_xx"),
    ("1e400-length", "length", '"1e400 m"', "hull.length"),
    ("minus-1e308", "Z_B", '"-1e308 ft"', "buoyancy.Z_B"),
    ("float-solidity", "solidity", "1e308", "rotor_defaults.solidity"),
    ("int-length", "length", BIG, "hull.length"),
    ("int-slope", "lift_slope", BIG, "rotor_defaults.lift_slope"),
    ("int-5000-digits", "volume", "9" * 5000, "hull.volume"),
    ("int-blades", "blades", str(10**30), "rotor_defaults.blades"),
    ("payload", "payload", '"-1e308 lbf"', "mass.payload"),
    ("subnormal", "volume", '"1e-320 ft^3"', "hull.volume"),
]:  # fmt: skip
    case("overflow", key, f"{name} = {value[:40]}", f"refused {path}", field(B, name, value))
GEARING = r"front_left = 1\.0, front_right = 1\.0"
case("overflow", "mixing-gearing", "a mixing gearing of 1e308",
     "refused mixings[0].collective.front_left",
     sub(M, GEARING, "front_left = 1e308, front_right = 1.0"))  # fmt: skip

# --- units: absurd, ambiguous, missing ---------------------------------------------------
for key, name, value, path in [
    ("power-minus-1000", "length", '"ft**-1000"', "hull.length"),
    ("power-1000", "length", '"324 ft**1000"', "hull.length"),
    ("unknown", "length", '"324 furlongz"', "hull.length"),
    ("case", "length", '"324 FT"', "hull.length"),
    ("ton", "empty_weight", '"30 ton"', "mass.empty_weight"),
    ("hertz", "rotor_speed", '"8 Hz"', "rotor_defaults.rotor_speed"),
    ("pound-mass-weight", "empty_weight", '"58700 lb"', "mass.empty_weight"),
    ("wrong-dimension", "I_yy", '"9e6 slug*ft"', "mass.I_yy"),
    ("no-number", "added_inertia", '"slug*ft^2"', "tail.added_inertia"),
    ("no-number-length", "Z_B", '"ft"', "buoyancy.Z_B"),
    ("empty", "arm", '""', "tail.arm"),
    ("blank", "arm", '"   "', "tail.arm"),
    ("no-unit", "length", "324", "hull.length"),
    ("angle-as-length", "twist", '"6.5 ft"', "rotor_defaults.twist"),
]:  # fmt: skip
    case("units", key, f"{name} = {value}", f"refused {path}", field(B, name, value))

# --- expressions: a quantity is a number and a unit, never a program --------------------
for key, value in [
    ("tower", '"10**10**10 ft"'), ("power", '"2**3 ft"'), ("parens", '"(1+1) ft"'),
    ("sum", '"1 ft + 2 m"'), ("call", "\"__import__('os').system('x') ft\""),
    ("division-by-zero", '"1/0 ft"'), ("hex", '"0x10 ft"'), ("double-exponent", '"1e1e1 ft"'),
]:  # fmt: skip
    case("expression", key, f"length = {value}", "refused hull.length", field(B, "length", value))

# --- structure: nesting, types, sections, encodings -------------------------------------
case("nested", "arrays-5000", "hull.length = [[[...1...]]] 5000 deep", "refused hull.length",
     field(B, "length", DEEP))  # fmt: skip
case("nested", "tables-400", "rotors[1].y = {a = {a = ...}} 400 deep", "refused rotors[1].y",
     sub(B, r'^y = "44\.0 ft"$', "y = " + "{a = " * 400 + "1" + "}" * 400))  # fmt: skip
case("nested", "profile-20", "a hull profile nested 20 deep", "refused hull.profile",
     sub(M, r'^shape = "spheroid".*$',
         'shape = "custom"\nprofile = ' + "[" * 20 + "]" * 20))  # fmt: skip
for key, name, value, path in [
    ("bool-quantity", "length", "true", "hull.length"),
    ("list-quantity", "length", '["324 ft"]', "hull.length"),
    ("table-quantity", "length", '{value = 324, unit = "ft"}', "hull.length"),
    ("int-name", "name", "7", "vehicle.name"),
    ("string-notes", "notes", '"a note"', "vehicle.notes"),
    ("float-count", "blades", "2.5", "rotor_defaults.blades"),
    ("string-number", "solidity", '"0.089"', "rotor_defaults.solidity"),
    ("bool-number", "figure_of_merit", "true", "rotor_defaults.figure_of_merit"),
    ("nan-toml", "solidity", "nan", "rotor_defaults.solidity"),
    ("inf-toml", "lift_slope", "inf", "rotor_defaults.lift_slope"),
    ("nan-string", "Z_B", '"nan ft"', "buoyancy.Z_B"),
    ("inf-string", "length", '"inf m"', "hull.length"),
    ("minus-inf-string", "X_B", '"-inf m"', "buoyancy.X_B"),
]:  # fmt: skip
    case("types", key, f"{name} = {value}", f"refused {path}", field(B, name, value))
case("types", "nan-gearing", "a mixing gearing of -inf",
     "refused mixings[0].collective.front_left",
     sub(M, GEARING, "front_left = -inf, front_right = 1.0"))  # fmt: skip
case("structure", "section-string", "[hull] replaced by hull = 'x'", "refused hull",
     'hull = "x"\n' + re.sub(r"\[hull\]\n(?:[^\[\n].*\n|\n)*", "", B, count=1))  # fmt: skip
case("structure", "rotors-table", "[rotors] as one table, not [[rotors]]", "refused rotors",
     B[: B.rindex("[[rotors]]")].replace("[[rotors]]", "[rotors]"))  # fmt: skip
case("structure", "no-rotors", "every [[rotors]] removed", "refused rotors",
     B[: B.index("[[rotors]]")])  # fmt: skip
case("structure", "unknown-section", "an unknown [hul] section", "refused hul",
     B + '\n[hul]\nlength = "3 m"\n')  # fmt: skip
case("structure", "duplicate-key", "length given twice (TOML)", "refused-file TOML syntax error",
     sub(B, r'^length = "324 ft"$', 'length = "324 ft"\nlength = "325 ft"'))  # fmt: skip
case("structure", "empty", "an empty file", "refused-file the vehicle file is empty", "")
case("structure", "comments-only", "only comments", "refused-file the vehicle file is empty",
     "# nothing\n\n# here\n")  # fmt: skip
case("structure", "not-utf8", "a Latin-1 byte in a name", "refused-file not a UTF-8 text file",
     vehicle_name(B, "caf\u00e9").encode("latin-1"))  # fmt: skip
case("structure", "nul-byte", "a NUL character in a string (TOML)",
     "refused-file TOML syntax error",
     vehicle_name(B, "a\x00b"))  # fmt: skip
case("structure", "duplicate-rotors", "two rotors named 'left'", "refused rotors[1].name",
     sub(B, r'^name = "right"$', 'name = "left"'))  # fmt: skip
case("structure", "unknown-mixing-rotor", "a mixing naming a rotor that is not there",
     "refused mixings[0].collective.middle",
     B + '\n[[mixings]]\nname = "m"\ncollective = { middle = 1.0 }\n')  # fmt: skip

# --- physical bounds: values that can only be wrong -------------------------------------
for key, text, path in [
    ("density-1e30", field(B, "density", '"1e30 kg/m^3"'), "atmosphere.density"),
    ("density-vacuum", field(B, "density", '"1e-9 kg/m^3"'), "atmosphere.density"),
    ("altitude-30km", field(M, "altitude", '"30 km"'), "atmosphere.altitude"),
    ("sea-level-lift-at-20km", field(M, "altitude", '"20 km"'), "buoyancy.lift_per_volume"),
    ("rotor-stack-1500ft", field(B, "z", '"1500 ft"'), "rotors[0].z"),
    ("rotor-larger-than-hull", field(B, "diameter", '"400 ft"'), "rotors[0].diameter"),
    ("negative-mass", field(B, "empty_weight", '"-58700 lbf"'), "mass.empty_weight"),
    ("zero-mass", field(M, "empty_mass", '"0 kg"'), "mass.empty_mass"),
    ("zero-volume", field(B, "volume", '"0 ft^3"'), "hull.volume"),
    ("negative-length", field(B, "length", '"-324 ft"'), "hull.length"),
    ("zero-diameter", field(B, "diameter", '"0 ft"'), "rotor_defaults.diameter"),
    ("volume-beyond-cylinder", field(B, "volume", '"2e6 ft^3"'), "hull.volume"),
    ("hull-6km", field(M, "length", '"6 km"'), "hull.length"),
    ("figure-of-merit-1.2", field(B, "figure_of_merit", "1.2"), "rotor_defaults.figure_of_merit"),
    ("efficiency-1.5", field(B, "transmission_efficiency", "1.5"),
     "rotor_defaults.transmission_efficiency"),
    ("supersonic-tips", field(B, "rotor_speed", '"4800 rpm"'), "rotors[0].rotor_speed"),
    ("slope-per-degree", field(B, "lift_slope", '"5.73 1/deg"'), "rotor_defaults.lift_slope"),
    ("blades-100", field(B, "blades", "100"), "rotor_defaults.blades"),
    ("twist-100deg", field(B, "twist", '"100 deg"'), "rotor_defaults.twist"),
    ("drag-2", field(B, "profile_drag_coefficient", "2.0"),
     "rotor_defaults.profile_drag_coefficient"),
    ("power-1TW", field(B, "installed_power", '"1e12 W"'), "rotor_defaults.installed_power"),
    ("cb-far-above", field(B, "Z_B", '"500 ft"'), "buoyancy.Z_B"),
    ("cg-outside-hull", field(B, "X_B", '"200 ft"'), "buoyancy.X_B"),
    ("gyration-radius", field(B, "I_yy", '"9e12 slug*ft^2"'), "mass.I_yy"),
    ("buoyancy-beyond-archimedes", field(B, "buoyant_force", '"150000 lbf"'),
     "buoyancy.buoyant_force"),
    ("gas-beyond-hull", field(M, "gas_volume", '"60000 m^3"'), "buoyancy.gas_volume"),
    ("lift-beyond-vacuum", field(M, "lift_per_volume", '"20 N/m^3"'), "buoyancy.lift_per_volume"),
    ("fins-9", field(M, "vertical", "9"), "tail.fins.vertical"),
    ("factor-3d-1.5", field(M, "factor_3d", "1.5"), "tail.fins.factor_3d"),
    ("fin-span-200m", field(M, "span", '"200 m"'), "tail.fins.span"),
    ("tail-arm-beyond-half-with-fins", field(M, "arm", '"61 m"'), "tail.arm"),
    ("tail-arm-from-the-nose", field(M, "arm", '"110 m"'), "tail.arm"),
    ("tail-arm-beyond-hull-no-fins", field(B, "arm", '"400 ft"'), "tail.arm"),
    ("rotors-65", rotors(66, diameter_ft=2.0, power_hp=5.0), "rotors"),
    ("blade-cannot-trim", rotors(64, diameter_ft=3.0, power_hp=40.0), "rotors[0] analyze"),
]:  # fmt: skip
    case("bound", key, key.replace("-", " "), f"refused {path}", text)
# (blade-cannot-trim: "mass" checks the installed power only; the blade's reach is found by the
# rotor trim of "analyze", which names the rotor)

# --- legitimate but odd vehicles: a whole answer, nulls explained -----------------------
case("odd", "cb-at-cg", "Z_B = 0: the CB at the CG, no attitude springs", "accepted",
     field(B, "Z_B", '"0 ft"'))  # fmt: skip
case("odd", "cb-at-cg-metric", "the metric example with Z_B = 0", "accepted",
     field(M, "Z_B", '"0 m"'))  # fmt: skip
case("odd", "cb-below-cg", "Z_B < 0: statically unstable (warned)", "accepted",
     field(B, "Z_B", '"-5 ft"'))  # fmt: skip
case("odd", "rotors-13", "13 rotors (beyond the 12-rotor vertex enumeration)", "accepted",
     rotors(14).rsplit("[[rotors]]", 1)[0])  # fmt: skip
case("odd", "rotors-16", "16 rotors in two rows", "accepted", rotors(16))
case("odd", "rotors-64", "64 small fast rotors (the most accepted)", "accepted",
     rotors(64, diameter_ft=3.0, power_hp=40.0, speed=400.0))  # fmt: skip
case("odd", "tail-arm-at-half", "a finned tail at exactly the half length", "accepted",
     field(M, "arm", '"60 m"'))  # fmt: skip
case("odd", "tail-on-boom", "a tail added mass on a boom beyond the hull (no fins)", "accepted",
     field(B, "arm", '"200 ft"'))  # fmt: skip
case("odd", "trirotor-unit-mix", "the trirotor with mixed SI and US units", "accepted",
     field(field(T, "length", '"98.7552 m"'), "Z_B", '"288 in"'))  # fmt: skip


def header(kind: str, what: str, expect: str) -> str:
    what = what.replace("\n", " ").encode("ascii", "backslashreplace").decode("ascii")[:150]
    return f"# hostile: {kind}: {what}\n# expect: {expect}\n"


def corpus() -> dict[str, bytes]:
    """File name -> content, for every case."""
    out = {}
    for kind, name, what, expect, text in CASES:
        body = text if isinstance(text, bytes) else text.encode("utf-8")
        out[f"{kind}--{name}.toml"] = header(kind, what, expect).encode("ascii") + body
    if len(out) != len(CASES):
        raise ValueError("two cases with one file name")
    return out


def main() -> int:
    OUT.mkdir(exist_ok=True)
    files = corpus()
    for old in OUT.glob("*.toml"):
        if old.name not in files:
            old.unlink()  # a case removed from this script (files here are all ours)
    for name, data in files.items():
        (OUT / name).write_bytes(data)
    print(f"{len(files)} files in {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
