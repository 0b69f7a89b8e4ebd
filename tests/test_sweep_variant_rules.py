"""One set of variant rules: every sweep parameter equals ``analyze`` of the variant's file.

For every parameter of the registry, on the bundled vehicles and on vehicles
whose tail added masses are computed from fins by strip theory (the metric
example, and the quadrotor with ``[tail.fins]`` instead of given tail values),
a small sweep is evaluated as ``hoverlta sweep`` evaluates its chunks; then, per
variant, ``hoverlta sweep SPEC --variant I --vehicle-file v.toml`` writes the
variant (in-process, through the CLI) and ``analyze`` of the file read back must
give every figure the sweep row has and ``analyze`` reports, to RTOL relative
(with a floor of RTOL times the scale of the figure's group, e.g. the largest
derivative or the largest acceleration of a Table 2 row, for figures that are
differences of larger terms).

Two independent paths meet here: the sweep builds its variants as arrays and
evaluates them with the sweep engine; the file is written from one variant,
read back by the vehicle-file loader and analysed by ``analyze``. Variants
beyond the vehicle file's bounds are invalid variants whose reason is the bound
the loader gives for their file.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hoverlta.analysis.added_mass import added_masses
from hoverlta.analysis.hover import analyze
from hoverlta.analysis.mass import analyze_mass
from hoverlta.cli.main import app
from hoverlta.core.hover import REASONS, TRIM_FAILURES
from hoverlta.core.linear_model import ACCELERATIONS
from hoverlta.model.errors import VehicleError
from hoverlta.model.feasibility import check_trimmable
from hoverlta.model.loader import bundled_text, load_vehicle, read_vehicle_text
from hoverlta.model.parameters import PARAMETERS, ROTOR_FIELDS, parameter_info
from hoverlta.model.writer import vehicle_to_toml
from hoverlta.sweeps.columns import SENSITIVITY_RESPONSES
from hoverlta.sweeps.parse import load_sweep
from hoverlta.sweeps.variants import chunk_table, variant_vehicle
from test_sweep_engine import RTOL  # the sweep-equals-analyze criterion, defined once

ROOT = Path(__file__).resolve().parents[1]
METRIC = ROOT / "examples" / "metric-quadrotor.toml"

FINS = """[tail]
arm = "136.0 ft"                  # the bundled quadrotor's arm, within L/2 = 162 ft
# no added_mass, no added_inertia: from the fins by strip theory

[tail.fins]
root_chord = "40 ft"
tip_chord = "18 ft"
span = "22 ft"
"""


def _finned_quadrotor() -> str:
    """The bundled quadrotor with fins instead of its given tail added mass and inertia."""
    text = bundled_text("quadrotor")
    start = text.index("[tail]")
    end = text.index("[rotor_defaults]")
    return text[:start] + FINS + "\n" + text[end:]


@pytest.fixture(scope="module")
def vehicles(tmp_path_factory) -> dict[str, str]:
    """Name -> what a sweep file's ``base`` says (bundled name or path)."""
    d = tmp_path_factory.mktemp("vehicles")
    finned = d / "finned-quadrotor.toml"
    finned.write_text(_finned_quadrotor())
    return {"birotor": "birotor", "trirotor": "trirotor", "quadrotor": "quadrotor",
            "metric-quadrotor": str(METRIC), "finned-quadrotor": str(finned)}  # fmt: skip


def test_the_finned_vehicles_compute_their_tail_added_masses(vehicles):
    for name in ("metric-quadrotor", "finned-quadrotor"):
        am = added_masses(load_vehicle(vehicles[name]))
        assert am.M_AT.given is None and am.M_AT.computed > 0, name
        assert am.I_T[0].given is None and am.I_T[0].computed > 0, name


# --------------------------------------------------------------------------- parameters

BLADE = ("solidity", "lift_slope", "twist")  # random: trimmed directly, no table build per value

NAMES = (
    [k for k in PARAMETERS if k != "vehicle"]
    + [f"rotor.{f}" for f in ROTOR_FIELDS if f not in ("x", "y")]
    + [f"rotor.NAME.{f}" for f in ROTOR_FIELDS]
)


def _base_value(name: str, v) -> float:
    field = name.split(".")[-1]
    am = added_masses(v)
    given = {"M_Ax": am.M_Ax.used, "M_Ay": am.M_Ay.used, "M_Az": am.M_Az.used,
             "I_A": am.I_A.used, "tail_added_mass": am.M_AT.used}  # fmt: skip
    plain = {"payload": v.payload_mass, "empty_mass": v.empty_mass,
             "buoyant_force": v.buoyancy, "density": v.rho, "tail_arm": v.tail.arm,
             "hull_scale": 1.0, "rotor.x_scale": 1.0, "rotor.y_scale": 1.0,
             "rotor.x_shift": 0.0}  # fmt: skip
    if name in given:
        return given[name]
    if name in plain:
        return plain[name]
    if name.startswith("rotor."):
        return getattr(v.rotors[0], field)
    return getattr(v, name)


def _values(name: str, v) -> tuple[float, float]:
    """Two values of a parameter near the base's, within the vehicle file's bounds and the
    rotors' power (the metric example's front rotors are within 12 % of theirs) [SI]."""
    field = name.split(".")[-1]
    b = _base_value(name, v)
    if name == "payload":
        return b + 0.005 * v.mass, max(b - 0.005 * v.mass, 0.0)
    if name in ("empty_mass", "buoyant_force"):
        return 0.99 * b, 1.01 * b
    if name == "I_xz":
        return b - 0.05 * v.I_xx, b + 0.05 * v.I_xx
    if name == "rotor.x_shift" or field in ("x", "y", "z", "X_B"):
        return b - 0.4, b + 0.5
    if field == "twist":
        return b - 0.02, b + 0.03
    if field in ("figure_of_merit", "transmission_efficiency", "solidity"):
        return 0.95 * b, b + 0.5 * (1.0 - b)
    if field == "installed_power":
        return 1.1 * b, 1.3 * b
    if field in ("hull_scale", "x_scale", "y_scale", "diameter", "tail_arm"):
        return 0.98 * b, 1.03 * b
    return 0.9 * b, 1.1 * b


_SI = {"mass_or_weight": "kg", "mass": "kg", "force": "N", "length": "m", "inertia": "kg*m^2",
       "density": "kg/m^3", "angular_velocity": "rad/s", "per_angle": "1/rad", "angle": "rad",
       "power": "W"}  # fmt: skip


def _sweep_text(name: str, base: str, v) -> str:
    """A sweep of the parameter over two values near the base's (random for blade fields)."""
    pname = name.replace("NAME", v.rotor_names[0])
    unit = _SI.get(parameter_info(pname).kind)
    lo, hi = (repr(x) if unit is None else f'"{x!r} {unit}"' for x in sorted(_values(name, v)))
    head = f'[sweep]\nname = "rules {pname} on {v.name}"\nbase = "{base}"\ncoupled = true\n'
    if name.split(".")[-1] in BLADE and name.startswith("rotor."):
        return head + (f'seed = 5\nsamples = 2\n\n[[parameters]]\nname = "{pname}"\n'
                       f'distribution = "uniform"\nlow = {lo}\nhigh = {hi}\n')  # fmt: skip
    return head + f'\n[[parameters]]\nname = "{pname}"\nvalues = [{lo}, {hi}]\n'


# --------------------------------------------------------------------------- analyze -> columns


def _expected(d: dict, vehicle) -> dict[str, tuple[object, float]]:
    """Sweep column -> (analyze's value, the scale of its group) for every column analyze has."""
    out: dict[str, tuple[object, float]] = {}

    def group(values: dict[str, object]) -> None:
        nums = [abs(x) for x in values.values() if isinstance(x, float)]
        scale = max(nums, default=0.0)
        for k, x in values.items():
            out[k] = (x, scale)

    group(d["derivatives"])
    load = -d["Z_A"]
    group({"rotor_load": load})
    group({"beta": d["beta"]})
    lon, lat = d["dynamic_center"]["longitudinal"], d["dynamic_center"]["lateral"]
    ic_lon, ic_lat = d["instant_center"]["longitudinal"], d["instant_center"]["lateral"]
    group({"X_DC": -lon[0], "Z_DC": -lon[2], "X_DC_lateral": -lat[0], "Z_DC_lateral": -lat[2]})
    group({"Z_IC": lon[2] - ic_lon[2], "Z_IC_lateral": lat[2] - ic_lat[2]})
    group({"omega_theta": d["omega_theta"]})
    group({"omega_phi": d["omega_phi"]})
    for axis, osc, real, osc_name, real_name, key in (
        ("longitudinal", "pitch", "heave", "pitch oscillation", "heave", "lon"),
        ("lateral", "roll", "yaw", "roll-sway oscillation", "yaw", "lat"),
    ):
        modes = [m for m in d["modes"] if m["axis"] == axis]
        out[f"{key}_modes"] = (", ".join(m["name"] for m in modes), 0.0)
        byname = {m["name"]: m for m in modes}
        m = byname[osc_name]
        re, im = m["eigenvalue"]
        s = abs(complex(re, im))  # the scale of the axis' roots
        out[f"{osc}_eigenvalue_real"] = (re, s)
        out[f"{osc}_eigenvalue_imag"] = (im, s)
        out[f"{osc}_natural_frequency"] = (m["natural_frequency"], s)
        out[f"{osc}_damping_ratio"] = (m["damping_ratio"], 1.0)  # d zeta = d lambda / |lambda|
        out[f"{osc}_period"] = (m["period"], m["period"] * s / im)  # d T = T d im / im
        moving = [x["eigenvalue"][0] for x in modes if not x["at_origin"]]  # no integrator
        out[f"{key}_max_real"] = (max(moving), s)
        r = byname[real_name]
        out[f"{real}_eigenvalue"] = (r["eigenvalue"][0], s)
        tau = r["time_constant"]
        if tau is not None:  # d tau = tau^2 d lambda
            out[f"{real}_time_constant"] = (tau, s * tau**2)
    for mixing, resp in d["control_sensitivity"].items():
        if mixing in SENSITIVITY_RESPONSES:
            names = SENSITIVITY_RESPONSES[mixing]
            row = {f"{mixing}_{k}": None if resp is None else resp[k] for k in names}
        else:  # the vehicle file's own mixing
            row = {f"mixing.{mixing}.{k}": resp[k] for k in ACCELERATIONS}
        group(row)
    trim = d["trim"]
    group({f"rotor{i}_thrust": t["thrust"] for i, t in enumerate(trim, 1)})
    group({f"rotor{i}_C_T": t["C_T"] for i, t in enumerate(trim, 1)})
    for i, t in enumerate(trim, 1):
        out[f"rotor{i}_collective"] = (t["collective"], 1.0)  # [rad]: 1e-9 rad at least
    power = {f"rotor{i}_shaft_power": t["shaft_power"] for i, t in enumerate(trim, 1)}
    power["shaft_power"] = sum(power.values())
    group(power)
    spins = [r.spin for r in vehicle.rotors]
    torque = [s * t["torque"] for s, t in zip(spins, trim, strict=True)]
    out["yaw_torque"] = (sum(torque), max(map(abs, torque)))
    mt = d["max_thrust"]
    group({"max_thrust_untrimmed": mt["untrimmed"], "max_thrust_trimmed": mt["trimmed"],
           "max_thrust_trimmed_independent": mt["trimmed_independent"],
           "thrust_margin": mt["trimmed"] - load})  # fmt: skip
    coupled = {m["name"]: m for m in d["coupled_modes"]}
    s = max(abs(complex(*m["eigenvalue"])) for m in d["coupled_modes"])
    for slot, name in (("pitch", "pitch oscillation"), ("roll", "roll-sway oscillation")):
        m = coupled[name]
        out[f"coupled_{slot}_damping_ratio"] = (m["damping_ratio"], 1.0)
        out[f"coupled_{slot}_period"] = (m["period"], m["period"] * s / m["eigenvalue"][1])
    reals = [m["eigenvalue"][0] for m in d["coupled_modes"] if not m["at_origin"]]
    out["coupled_max_real"] = (max(reals), s)
    return out


def _compare(row: dict, expected: dict[str, tuple[object, float]], where: str) -> int:
    """Every expected column against the row; returns how many were compared."""
    for col, (value, scale) in expected.items():
        assert col in row, (where, col)
        got = row[col]
        if value is None or isinstance(value, str):
            assert got == value, (where, col, got, value)
            continue
        assert got is not None, (where, col, value)
        assert abs(got - value) <= RTOL * (abs(value) + scale), (where, col, got, value)
    return len(expected)


def _write_variant(spec_path: Path, index: int, out: Path):
    r = CliRunner().invoke(app, ["sweep", str(spec_path), "--variant", str(index),
                                 "--vehicle-file", str(out)])  # fmt: skip
    assert r.exit_code == 0, r.output
    return load_vehicle(out)


TRIM_FAILED = {REASONS[k] for k in TRIM_FAILURES}


def _mass_figures(vehicle) -> dict[str, tuple[object, float]]:
    """What ``hoverlta mass`` gives of the columns a sweep keeps when only the trim fails."""
    d = analyze_mass(vehicle).to_dict()
    dc, ic, t, k = d["dynamic_center"], d["instant_centers"], d["totals"], d["springs"]
    out: dict[str, tuple[object, float]] = {}
    scale = max(abs(dc[c]) for c in ("X_DC", "Z_DC", "X_DC_lateral", "Z_DC_lateral"))
    for c in ("X_DC", "Z_DC", "X_DC_lateral", "Z_DC_lateral"):
        out[c] = (dc[c], scale)
    out.update(Z_IC=(ic["Z_IC"], 0.0), Z_IC_lateral=(ic["Z_IC_lateral"], 0.0),
               mass=(t["mass"], 0.0), beta=(t["beta"], 0.0), rotor_load=(-t["Z_A"], 0.0),
               omega_theta=(k["omega_theta"], 0.0), omega_phi=(k["omega_phi"], 0.0))  # fmt: skip
    return out


def _check_sweep(spec_path: Path, tmp_path: Path) -> list[dict]:
    """Every variant of the sweep against analyze (or, if it cannot be trimmed, against
    ``hoverlta mass``) of its written vehicle file; the rows."""
    spec = load_sweep(spec_path)
    table = chunk_table(spec, 0).to_pydict()
    rows = [{k: v[i] for k, v in table.items()} for i in range(spec.size)]
    for i, row in enumerate(rows):
        where = f"{spec.name}[{i}]"
        vehicle = _write_variant(spec_path, i, tmp_path / f"v{i}.toml")
        assert vehicle == variant_vehicle(spec, i)  # the file reads back to the variant
        if not row["feasible"]:  # only where the rotors cannot trim it, as analyze says
            assert row["reason"] in TRIM_FAILED, (where, row["reason"])
            with pytest.raises(VehicleError):
                check_trimmable(vehicle)
            _compare(row, _mass_figures(vehicle), where)
            continue
        n = _compare(row, _expected(analyze(vehicle).to_dict(), vehicle), where)
        assert n > 80  # every figure group is there
    return rows


@pytest.mark.parametrize("name", NAMES)
def test_every_parameter_equals_analyze_of_the_written_file(name, vehicles, tmp_path):
    for key, base in vehicles.items():
        v = load_vehicle(base)
        spec_path = tmp_path / f"{key}.toml"
        spec_path.write_text(_sweep_text(name, base, v))
        rows = _check_sweep(spec_path, tmp_path)
        pname = name.replace("NAME", v.rotor_names[0])
        # the parameter took two different values, and they reached the vehicle
        assert rows[0][pname] != rows[1][pname], (key, pname)


def test_the_vehicle_parameter(vehicles, tmp_path):
    groups = (["birotor", "trirotor", "quadrotor", "finned-quadrotor"], ["metric-quadrotor"])
    for names in groups:
        values = ", ".join(f'"{vehicles[k]}"' for k in names)
        spec_path = tmp_path / "vehicles.toml"
        spec_path.write_text(f'[sweep]\nname = "bases"\ncoupled = true\n\n[[parameters]]\n'
                             f'name = "vehicle"\nvalues = [{values}]\n')  # fmt: skip
        rows = _check_sweep(spec_path, tmp_path)
        assert [r["vehicle"] for r in rows] == [vehicles[k] for k in names]


def test_tail_arm_with_fins_recomputes_the_fins_per_variant(vehicles, tmp_path):
    """The bug of issue 13: the sweep kept the base vehicle's fin added mass and inertia."""
    spec_path = tmp_path / "arm.toml"
    spec_path.write_text(f'[sweep]\nname = "arm"\nbase = "{METRIC}"\ncoupled = true\n\n'
                         '[[parameters]]\nname = "tail_arm"\n'
                         'values = ["50 m", "55 m", "60 m"]\n')  # fmt: skip
    rows = _check_sweep(spec_path, tmp_path)
    l_p = [r["L_p"] for r in rows]
    assert l_p[0] > l_p[1] > l_p[2]  # the fins' root radius, and their inertia, grow aft
    assert abs(l_p[0] - -0.168824) < 1e-6 and abs(l_p[1] - -0.172982) < 1e-6


# --------------------------------------------------------------------------- bounds

BEYOND = [
    ("metric-quadrotor", "tail_arm", '"70 m"', "tail.arm"),
    ("quadrotor", "tail_arm", '"330 ft"', "tail.arm"),
    ("quadrotor", "density", '"200 kg/m^3"', "atmosphere.density"),
    ("birotor", "rotor.z", '"400 ft"', "rotors[0].z"),
    ("metric-quadrotor", "rotor.x_shift", '"110 m"', "rotors[0].x"),
    ("trirotor", "X_B", '"200 ft"', "buoyancy.X_B"),
    ("quadrotor", "hull_scale", "0.6", "buoyancy.buoyant_force"),
    ("metric-quadrotor", "rotor.installed_power", '"0 W"', "rotors[0].installed_power"),
    ("birotor", "rotor.rotor_speed", '"1100 rpm"', "rotors[0].rotor_speed"),
    ("quadrotor", "I_xx", '"1e12 kg*m^2"', "mass.I_xx"),
]


def _in_order(words: list[str], text: str) -> bool:
    at = 0
    for w in words:
        at = text.find(w, at)
        if at < 0:
            return False
        at += len(w)
    return True


@pytest.mark.parametrize(("key", "name", "value", "path"), BEYOND,
                         ids=[f"{b[0]}-{b[1]}" for b in BEYOND])  # fmt: skip
def test_a_variant_beyond_the_file_bounds_is_invalid_with_the_files_reason(
    key, name, value, path, vehicles, tmp_path
):
    base = vehicles[key]
    spec_path = tmp_path / "beyond.toml"
    spec_path.write_text(f'[sweep]\nname = "beyond"\nbase = "{base}"\n\n[[parameters]]\n'
                         f'name = "{name}"\nvalues = [{value}]\n')  # fmt: skip
    spec = load_sweep(spec_path)
    t = chunk_table(spec, 0).to_pydict()
    assert t["feasible"] == [False]
    reason = t["reason"][0]
    for col in ("mass", "L_p", "pitch_damping_ratio", "max_thrust_untrimmed", "rotor1_thrust"):
        assert t[col] == [None], col
    # the variant's vehicle file is refused by the loader, first at this path
    text = vehicle_to_toml(variant_vehicle(spec, 0))
    with pytest.raises(VehicleError) as refused:
        read_vehicle_text(text, "v.toml")
    problems = {p.path: p.reason for p in refused.value.problems}
    assert path in problems, problems
    assert reason.startswith(f"{path}: ")
    rule = reason.removeprefix(f"{path}: ")
    message = problems[path]
    assert rule != message and _in_order(rule.split(), message), (rule, message)
    # --variant refuses it with the file's message, and writes nothing
    out = tmp_path / "v.toml"
    r = CliRunner().invoke(app, ["sweep", str(spec_path), "--variant", "0",
                                 "--vehicle-file", str(out)])  # fmt: skip
    assert r.exit_code == 2 and not out.exists()
    assert f"variant 0: {path}: {message}" in " ".join(r.output.split()), r.output


def test_at_the_bound_the_variant_is_computed_and_its_file_reads_back(vehicles, tmp_path):
    """A finned tail arm of exactly L/2 (60 m on the 120 m metric hull) is within the bounds."""
    spec_path = tmp_path / "edge.toml"
    spec_path.write_text(f'[sweep]\nname = "edge"\nbase = "{METRIC}"\n\n[[parameters]]\n'
                         'name = "tail_arm"\nvalues = ["60 m", "60.001 m"]\n')  # fmt: skip
    spec = load_sweep(spec_path)
    t = chunk_table(spec, 0).to_pydict()
    assert t["feasible"] == [True, False]
    assert t["reason"][1].startswith("tail.arm: with [tail.fins]")
    _write_variant(spec_path, 0, tmp_path / "v.toml")


def test_a_batch_is_checked_variant_by_variant(vehicles, tmp_path):
    """Bounds of several kinds in one chunk: each variant gets its own first reason."""
    spec_path = tmp_path / "mixed.toml"
    spec_path.write_text(f'[sweep]\nname = "mixed"\nbase = "{METRIC}"\n\n[[parameters]]\n'
                         'name = "tail_arm"\nvalues = ["50 m", "61 m"]\n\n[[parameters]]\n'
                         'name = "density"\nvalues = ["1.1 kg/m^3", "1e-4 kg/m^3"]\n')  # fmt: skip
    t = chunk_table(load_sweep(spec_path), 0).to_pydict()
    assert t["feasible"] == [True, False, False, False]
    assert t["reason"][1].startswith("atmosphere.density: must be at least 0.001 kg/m^3")
    assert t["reason"][2].startswith("tail.arm: ")
    assert t["reason"][3].startswith("atmosphere.density: ")
    assert np.isfinite(t["L_p"][0])
