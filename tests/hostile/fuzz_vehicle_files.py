"""Mutation fuzzer for vehicle files (test support; run by hand, not by pytest).

Takes the bundled vehicles and ``examples/metric-quadrotor.toml``, mutates their
values, types, units and structure, and runs ``hoverlta analyze``, ``mass``,
``draw`` (and ``report`` for a share of the accepted cases) in-process on each
mutant. Every case must be refused with a field path and exit code 2, or
answered (exit 0) with finite numbers; no traceback, no "internal error", no
Python warning, no hang. Failures are written to ``--keep DIR`` for the
hostile corpus (``tests/hostile/``).

Usage::

    python tests/hostile/fuzz_vehicle_files.py --cases 300 --seed 1 --keep /tmp/fuzz-failures
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import random
import re
import signal
import sys
import tempfile
import time
import tomllib
from pathlib import Path

from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.model.loader import BUNDLED, bundled_text

ROOT = Path(__file__).resolve().parents[2]
BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")
PATH = r"(?:[A-Za-z_]\w*(?:\[\d+\])*(?:\.[^\s:]+)*|--\w[\w-]*)"
FIELD_PATH = re.compile(rf"(?m)(?:^error: .*?: {PATH}: \S|^error: .*?: \d+ problems\n  {PATH}: \S)")

# values a field can be replaced with: strings, numbers, types, structures
HOSTILE_VALUES: list[object] = [
    "10**10**10 ft", "ft**-1000", "1e308 slug*ft^2", "1e308 ft", "-1e308 ft", "1e-320 ft",
    "ft", "slug*ft^2", "kg", "", " ", "nan ft", "inf m", "-inf m", "0 ft", "-0 ft", "-1 ft",
    "1 ton", "3 furlongz", "1 ft + 2 m", "(1 ft)", "2**3 ft", "1e30 kg/m^3", "1e400 m",
    "1_000 ft", "0x10 ft", "1/0 ft", "ft/0", "1 ft ft", "1 m^0.5", "1 rad", "1 deg", "1 rpm",
    "1 Hz", "5000 lbf", "5000 lb", "1 slug/ft^3", "$x^", "[/]", "<b>x</b>", "../../x",
    10**400, -(10**400), 2**63, 0, -1, 1, 1e308, -1e308, 1e-320, float("nan"), float("inf"),
    -0.0, 0.5, 1.5, True, False, [], [1, 2], {}, {"a": 1}, [[[[1]]]],
]  # fmt: skip
NAMES = ["$x^", "[/]", "[bold]x", "<script>alert(1)</script>", "../../escaped", "a/b", "",
         " ", "x" * 300, "$\\frac{1}{0}$", "%s%n", "名前", "\u202egnp.exe", "C:\\x",
         "\x00"]  # fmt: skip
UNITS = [
    "m",
    "kg",
    "deg",
    "rad",
    "lbf",
    "hp",
    "s",
    "m^3",
    "1/rad",
    "slug*ft^2",
    "kg/m^3",
    "rpm",
    "N/m^3",
    "ton",
    "ft**-1000",
]
SCALES = [0.0, -1.0, 1e-9, 1e-3, 1e3, 1e6, 1e12, 1e30, 1e300]


def toml_value(v: object) -> str:
    """One TOML value (inline)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{toml_key(k)} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def toml_key(k: str) -> str:
    return k if BARE_KEY.match(k) else json.dumps(k)


def to_toml(doc: dict) -> str:
    """A parsed vehicle file back as TOML text (sub-tables inline)."""
    head, body = [], []
    for k, v in doc.items():
        if isinstance(v, dict):
            body.append(f"[{toml_key(k)}]")
            body += [f"{toml_key(a)} = {toml_value(b)}" for a, b in v.items()]
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            for x in v:
                body.append(f"[[{toml_key(k)}]]")
                body += [f"{toml_key(a)} = {toml_value(b)}" for a, b in x.items()]
        else:
            head.append(f"{toml_key(k)} = {toml_value(v)}")
    return "\n".join(head + body) + "\n"


def seeds() -> dict[str, dict]:
    out = {name: tomllib.loads(bundled_text(name)) for name in BUNDLED}
    out["metric-quadrotor"] = tomllib.loads((ROOT / "examples/metric-quadrotor.toml").read_text())
    return out


def leaves(doc: object, path: tuple = ()) -> list[tuple]:
    """Paths of every value in a parsed document."""
    out = []
    if isinstance(doc, dict):
        for k, v in doc.items():
            out.append(path + (k,))
            out += leaves(v, path + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out.append(path + (i,))
            out += leaves(v, path + (i,))
    return out


def get(doc, path):
    for p in path:
        doc = doc[p]
    return doc


def put(doc, path, value):
    get(doc, path[:-1])[path[-1]] = value


def scaled(value: object, rng: random.Random) -> object:
    """A quantity string with its number scaled, or a number scaled."""
    s = rng.choice(SCALES)
    if isinstance(value, str):
        m = re.match(r"^\s*([-+0-9.eE]+)\s*(.*)$", value)
        if m:
            try:
                return f"{float(m.group(1)) * s:g} {m.group(2)}".strip()
            except ValueError:
                return value
    if isinstance(value, int | float) and not isinstance(value, bool):
        return value * s
    return value


def unit_swap(value: object, rng: random.Random) -> object:
    if isinstance(value, str) and " " in value:
        number = value.split(" ", 1)[0]
        return f"{number} {rng.choice(UNITS)}"
    return value


def mutate(doc: dict, rng: random.Random) -> tuple[dict, str]:
    """One mutant of ``doc`` and a short description of what changed."""
    doc = copy.deepcopy(doc)
    kind = rng.choice(["value", "value", "scale", "scale", "unit", "delete", "extra", "name",
                       "rotors", "structure"])  # fmt: skip
    paths = leaves(doc)
    path = rng.choice(paths)
    where = ".".join(str(p) for p in path)
    if kind == "value":
        v = rng.choice(HOSTILE_VALUES)
        put(doc, path, copy.deepcopy(v))
        return doc, f"{where} = {v!r}"[:120]
    if kind == "scale":
        v = scaled(get(doc, path), rng)
        put(doc, path, v)
        return doc, f"{where} scaled: {v!r}"
    if kind == "unit":
        v = unit_swap(get(doc, path), rng)
        put(doc, path, v)
        return doc, f"{where} unit: {v!r}"
    if kind == "delete":
        del get(doc, path[:-1])[path[-1]]
        return doc, f"deleted {where}"
    if kind == "extra":
        parent = get(doc, path[:-1]) if len(path) > 1 else doc
        if isinstance(parent, dict):
            parent["lenght"] = "1 ft"
        return doc, f"extra field beside {where}"
    if kind == "name":
        n = rng.choice(NAMES)
        target = rng.choice(["vehicle", "rotor", "mixing", "description", "notes"])
        if target == "vehicle":
            doc["vehicle"]["name"] = n
        elif target == "description":
            doc["vehicle"]["description"] = n
        elif target == "notes":
            doc["vehicle"]["notes"] = [n]
        elif target == "rotor":
            old = doc["rotors"][0]["name"]
            doc["rotors"][0]["name"] = n
            for m in doc.get("mixings", []):
                for c in ("collective", "longitudinal_cyclic", "lateral_cyclic"):
                    if old in m.get(c, {}):
                        m[c][n] = m[c].pop(old)
        else:
            doc.setdefault("mixings", []).append({"name": n, "collective": {}})
        return doc, f"{target} name {n!r}"
    if kind == "rotors":
        n = rng.choice([0, 13, 16, 30])
        base = doc["rotors"][0]
        diameter = base.get("diameter", doc.get("rotor_defaults", {}).get("diameter", "25 ft"))
        d = float(str(diameter).split()[0])
        unit = str(base.get("x", "0 ft")).split()[-1]
        rotors = []
        for i in range(n):
            r = dict(base)
            r["name"] = f"r{i}"
            r["x"] = f"{(i // 2 - n / 4) * 1.2 * d:g} {unit}"
            r["y"] = f"{(1 if i % 2 else -1) * 1.5 * d:g} {unit}"
            rotors.append(r)
        doc["rotors"] = rotors
        doc.pop("mixings", None)
        return doc, f"{n} rotors"
    # structure: a section becomes a list, a string, nested arrays...
    section = rng.choice(list(doc))
    doc[section] = rng.choice([[doc[section]], "x", 1, [[[[]]]], {}])
    return doc, f"section {section} replaced"


class HangError(Exception):
    pass


def _alarm(signum, frame):
    raise HangError()


def check(result, command: str, want_json: bool) -> str | None:
    """Why a CLI result is unacceptable, or None."""
    text = result.output
    if result.exit_code not in (0, 2):
        return f"exit {result.exit_code}: {text[-400:]}"
    for bad in ("Traceback", "internal error", "Warning", "warning: ", "RuntimeWarning"):
        if bad in text and not (bad == "warning: " and result.exit_code == 0):
            return f"{bad!r} in output: {text[-400:]}"
    if result.exit_code == 2:
        if not FIELD_PATH.search(text) and "TOML syntax error" not in text and "the vehicle file"\
                not in text:  # fmt: skip
            return f"refused without a field path: {text[-400:]}"
        return None
    if want_json:
        try:
            json.loads(result.stdout, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
        except ValueError as exc:
            return f"bad JSON ({exc}): {result.stdout[:200]}"
    return None


def run_case(text: str, workdir: Path, timeout: float, with_report: bool) -> list[str]:
    """Run the commands on one vehicle text; the reasons it fails (empty: fine)."""
    f = workdir / "v.toml"
    f.write_text(text, encoding="utf-8")
    runner = CliRunner()
    commands = [
        (["mass", str(f), "-f", "json"], True),
        (["analyze", str(f), "-f", "json"], True),
        (["analyze", str(f)], False),
        (["draw", str(f), "--out", str(workdir / "v.png"), "--centers",
          str(workdir / "c.png"), "--modes", str(workdir / "m.png"), "-f", "json"], True),
    ]  # fmt: skip
    failures = []
    accepted = False
    for args, want_json in commands:
        if args[0] == "draw" and not accepted:
            continue
        signal.signal(signal.SIGALRM, _alarm)
        signal.setitimer(signal.ITIMER_REAL, timeout)
        try:
            result = runner.invoke(app, args)
        except HangError:
            failures.append(f"{args[0]}: hang (> {timeout} s)")
            continue
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        if isinstance(result.exception, HangError):
            failures.append(f"{args[0]}: hang (> {timeout} s)")
            continue
        why = check(result, args[0], want_json)
        if why and args[0] == "draw" and "--modes" in why and "no oscillatory" in why:
            why = None
        if why:
            failures.append(f"{' '.join(args[:1])}: {why}")
        if args[0] == "analyze" and result.exit_code == 0:
            accepted = True
    if with_report and accepted:
        out = workdir / "rep"
        result = runner.invoke(app, ["report", str(f), "--out", str(out), "-f", "json"])
        why = check(result, "report", True)
        if why:
            failures.append(f"report: {why}")
        elif result.exit_code == 0:
            for j in out.glob("*.json"):
                try:
                    json.loads(j.read_text(), parse_constant=lambda c: 1 / 0)
                except (ValueError, ZeroDivisionError):
                    failures.append(f"report: non-finite number in {j.name}")
    return failures


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cases", type=int, default=200)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--timeout", type=float, default=20.0)
    p.add_argument("--report-every", type=int, default=10,
                   help="also run `report` on every N-th accepted case (0: never)")  # fmt: skip
    p.add_argument("--keep", type=Path, default=None, help="write failing mutants here")
    a = p.parse_args(argv)
    rng = random.Random(a.seed)
    base = seeds()
    counts = {"ok": 0, "failed": 0}
    t0 = time.perf_counter()
    if a.keep:
        a.keep.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.cases):
            seed_name = rng.choice(list(base))
            doc, what = mutate(base[seed_name], rng)
            if rng.random() < 0.3:  # a second mutation
                doc, what2 = mutate(doc, rng)
                what += "; " + what2
            try:
                text = to_toml(doc)
            except TypeError:
                continue
            if rng.random() < 0.03:  # deeply nested inline arrays (TOML parser recursion)
                depth = rng.choice([50, 500, 5000])
                deep = "[" * depth + "1" + "]" * depth
                text = re.sub(r"(?m)^(\w+) = .*$", lambda m, v=deep: f"{m.group(1)} = {v}", text,
                              count=rng.randint(1, 20))  # fmt: skip
                what += f"; nested arrays {depth} deep"
            work = Path(tmp) / f"case{i}"
            work.mkdir()
            report = a.report_every > 0 and i % a.report_every == 0
            fails = run_case(text, work, a.timeout, report)
            if fails:
                counts["failed"] += 1
                print(f"case {i} ({seed_name}: {what}):")
                for f in fails:
                    print("   ", f.replace("\n", " | ")[:300])
                if a.keep:
                    (a.keep / f"case{i}.toml").write_text(f"# {seed_name}: {what}\n" + text)
            else:
                counts["ok"] += 1
    dt = time.perf_counter() - t0
    print(f"{counts['ok']} cases fine, {counts['failed']} failed, {dt:.1f} s")
    return 1 if counts["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
