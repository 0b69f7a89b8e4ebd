"""The sweep engine against ``hoverlta analyze`` (the rotor tables: tests/test_rotor_hover.py).

"To rounding" here is a stated tolerance: the annular rotor is trimmed in the
sweep through a table whose verified error (below) is at most 1e-10 of each
quantity (plus 1e-12 of its range), everything else is the same arithmetic in
another order. Every figure of a variant must agree with ``analyze`` of that
variant's vehicle to RTOL relative, with an absolute floor of RTOL times the
scale of the figure's group (e.g. the largest acceleration of a Table 2 row).
"""

import numpy as np
import pytest

from hoverlta.analysis.batch import vehicle_arrays
from hoverlta.analysis.hover import analyze
from hoverlta.core.hover import REASONS
from hoverlta.core.rotor import table as rt
from hoverlta.core.rotor.table import BladeKey, rotor_table
from hoverlta.model.loader import load_vehicle
from hoverlta.sweeps import engine
from hoverlta.sweeps.engine import evaluate_sweep
from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.variants import chunk_table, variant_vehicle

RTOL = 1e-9
DEG = np.pi / 180.0


def _close(a, b, scale, what):
    assert b is not None, what
    assert abs(a - b) <= RTOL * (abs(b) + scale), (what, a, b)


def check_against_analyze(row: dict, vehicle) -> None:
    """Every figure of one engine row against ``analyze(vehicle)``."""
    d = analyze(vehicle).to_dict()
    for name, value in d["derivatives"].items():
        _close(row[name], value, max(map(abs, d["derivatives"].values())), name)
    modes = {(m["axis"], m["name"]): m for m in d["modes"]}
    lon, lat = (
        [m["name"] for m in d["modes"] if m["axis"] == "longitudinal"],
        [m["name"] for m in d["modes"] if m["axis"] == "lateral"],
    )
    assert row["lon_modes"] == ", ".join(lon)
    assert row["lat_modes"] == ", ".join(lat)
    for axis, osc, real, osc_name, real_name in (
        ("longitudinal", "pitch", "heave", "pitch oscillation", "heave"),
        ("lateral", "roll", "yaw", "roll-sway oscillation", "yaw"),
    ):
        m = modes[(axis, osc_name)]
        re, im = m["eigenvalue"]
        scale = abs(complex(re, im))
        _close(row[f"{osc}_eigenvalue_real"], re, scale, f"{osc} re")
        _close(row[f"{osc}_eigenvalue_imag"], im, scale, f"{osc} im")
        _close(row[f"{osc}_natural_frequency"], m["natural_frequency"], 0, f"{osc} wn")
        _close(row[f"{osc}_damping_ratio"], m["damping_ratio"], 1e-6, f"{osc} zeta")
        _close(row[f"{osc}_period"], m["period"], 0, f"{osc} period")
        r = modes[(axis, real_name)]
        _close(row[f"{real}_eigenvalue"], r["eigenvalue"][0], scale, f"{real} eig")
        if r["time_constant"] is not None:
            # relative to |lambda|: the yaw root (~1e-5 1/s) is small against the pair
            tau = r["time_constant"]
            assert abs(row[f"{real}_time_constant"] - tau) <= RTOL * abs(tau) * (
                1 + scale * abs(tau)
            ), real
    for mixing, resp in d["control_sensitivity"].items():
        if mixing not in row_mixings():
            continue  # the vehicle file's own mixings are not swept
        if resp is None:
            assert all(row[f"{mixing}_{k}"] is None for k in row_mixings()[mixing]), mixing
            continue
        scale = max(abs(v) for v in resp.values())
        for k, v in resp.items():
            if k in row_mixings()[mixing]:
                _close(row[f"{mixing}_{k}"], v, scale, f"{mixing} {k}")
            else:
                assert v == 0.0, (mixing, k, v)  # structurally zero in the paper's model
    for i, t in enumerate(d["trim"], start=1):
        _close(row[f"rotor{i}_thrust"], t["thrust"], abs(t["thrust"]) + 1.0, f"T{i}")
        assert abs(row[f"rotor{i}_collective"] - t["collective"]) <= 1e-10, f"theta0 {i}"
        _close(row[f"rotor{i}_shaft_power"], t["shaft_power"], 1.0, f"P{i}")
    lon_dc, lat_dc = d["dynamic_center"]["longitudinal"], d["dynamic_center"]["lateral"]
    _close(row["X_DC"], -lon_dc[0], 1e-3, "X_DC")
    _close(row["Z_DC"], -lon_dc[2], 1e-3, "Z_DC")
    _close(row["X_DC_lateral"], -lat_dc[0], 1e-3, "X*_DC")
    _close(row["Z_DC_lateral"], -lat_dc[2], 1e-3, "Z*_DC")
    _close(row["omega_theta"], d["omega_theta"], 0, "omega_theta")
    _close(row["omega_phi"], d["omega_phi"], 0, "omega_phi")
    _close(row["beta"], d["beta"], 0, "beta")
    mt = d["max_thrust"]
    _close(row["max_thrust_untrimmed"], mt["untrimmed"], 0, "T max")
    _close(row["max_thrust_trimmed"], mt["trimmed"], 0, "T max trimmed")
    _close(row["max_thrust_trimmed_independent"], mt["trimmed_independent"], 0, "T max ind")


def row_mixings():
    from hoverlta.sweeps.columns import SENSITIVITY_RESPONSES

    return SENSITIVITY_RESPONSES


def _row(table, i):
    return {k: v[i] for k, v in table.to_pydict().items()}


SPEC = """
[sweep]
name = "check"
seed = 11
samples = 3
{extra}

[[parameters]]
name = "vehicle"
values = ["birotor", "trirotor", "quadrotor"]

[[parameters]]
name = "payload"
values = ["2000 lbf", "9000 lbf"]

[[parameters]]
name = "Z_B"
distribution = "normal"
mean = "24 ft"
std = "2 ft"

[[parameters]]
name = "rotor.z"
distribution = "uniform"
low = "4 ft"
high = "12 ft"

[[parameters]]
name = "rotor.twist"
values = ["6.5 deg", "3 deg"]

[[parameters]]
name = "I_yy"
distribution = "uniform"
low = "8e6 slug*ft^2"
high = "11e6 slug*ft^2"
"""


@pytest.mark.parametrize(
    "extra",
    ["", 'rotor_model = "uniform"\ndc_convention = "paper"'],
    ids=["annular-consistent", "uniform-paper"],
)
def test_every_variant_equals_analyze_of_its_vehicle(extra, monkeypatch):
    spec = read_sweep_text(SPEC.format(extra=extra), "check.toml")
    assert spec.size == 3 * 2 * 2 * 3
    if not extra:  # trim the annular rotors through the tables, as a large sweep does
        twists = next(p.values for p in spec.parameters if p.name == "rotor.twist")
        for tw in twists:
            rotor_table(BladeKey(0.089, 5.73, "hyperbolic", tw))

        def no_direct(*args, **kwargs):
            raise AssertionError("the direct trim was used instead of the table")

        monkeypatch.setattr(engine, "_direct_annular", no_direct)
    table = chunk_table(spec, 0)
    assert table.num_rows == spec.size
    feasible = table.column("feasible").to_pylist()
    assert sum(feasible) >= 30
    for i in range(spec.size):
        row = _row(table, i)
        if not row["feasible"]:
            continue
        check_against_analyze(row, variant_vehicle(spec, i))


def test_x_b_offset_and_mixed_rotor_counts_against_batch_and_analyze():
    # a CB aft of the CG needs a fore-aft thrust split: the birotor (rotors abeam) cannot
    vehicles = [load_vehicle(n) for n in ("trirotor", "quadrotor")]
    vehicles = [v.with_options(X_B=1.5) for v in vehicles] + [
        load_vehicle("birotor").with_options(X_B=1.5)
    ]
    for v in vehicles:
        res = evaluate_sweep(vehicle_arrays([v]))
        if v.name == "birotor":
            assert REASONS[res.status[0]].startswith("the rotors cannot balance")
            with pytest.raises(ValueError, match="cannot trim"):
                analyze(v)
            continue
        assert res.status[0] == 0
        row = {k: (res.columns[k][0] if res.valid[k][0] else None) for k in res.columns}
        check_against_analyze(row, v)


def test_infeasible_variants_are_kept_with_a_reason_and_nulls():
    text = """
[sweep]
name = "failures"
base = "quadrotor"
seed = 2
samples = 40

[[parameters]]
name = "payload"
values = ["0 lbf", "40000 lbf"]

[[parameters]]
name = "I_yy"
distribution = "normal"
mean = "1e6 slug*ft^2"
std = "2e6 slug*ft^2"
"""
    spec = read_sweep_text(text, "f.toml")
    t = chunk_table(spec, 0).to_pydict()
    reasons = set(t["reason"])
    assert "parameter I_yy outside its range (> 0)" in reasons
    assert REASONS[6] in reasons  # 40000 lbf: more than the installed power
    assert None in reasons
    for i, ok in enumerate(t["feasible"]):
        if ok:
            assert t["reason"][i] is None and t["pitch_damping_ratio"][i] is not None
            assert t["I_yy"][i] > 0
        else:
            assert t["reason"][i] is not None
            for col in ("pitch_damping_ratio", "M_q", "collective_w_dot", "rotor1_collective"):
                assert t[col][i] is None
            if t["I_yy"][i] <= 0:
                assert t["mass"][i] is None
            else:  # trim failure: the vehicle's own figures stay defined
                assert t["mass"][i] is not None and t["max_thrust_untrimmed"][i] > 0
    # never NaN presented as a number
    for name, values in t.items():
        assert not any(isinstance(v, float) and np.isnan(v) for v in values), name


def test_results_do_not_depend_on_the_chunking():
    spec = read_sweep_text(SPEC.format(extra=""), "check.toml")
    whole = chunk_table(spec, 0)
    from dataclasses import replace

    small = replace(spec, chunk_size=5)
    import pyarrow as pa

    parts = pa.concat_tables([chunk_table(small, i) for i in range(small.n_chunks)])
    assert parts.equals(whole)


@pytest.mark.parametrize(
    "Z_B,payload", [(0.05, 4500.0), (-0.5, 2000.0)], ids=["roll-overdamped", "CB-below-CG"]
)
def test_overdamped_and_unstable_modes_as_analyze_names_them(Z_B, payload):
    v = load_vehicle("quadrotor").with_options(Z_B=Z_B, payload_mass=payload)
    res = evaluate_sweep(vehicle_arrays([v]))
    row = {k: (res.columns[k][0] if res.valid[k][0] else None) for k in res.columns}
    modes = analyze(v).modes
    for axis, key, osc, real, group in (
        ("longitudinal", "lon_modes", "pitch", "heave", "pitch"),
        ("lateral", "lat_modes", "roll", "yaw", "roll"),
    ):
        names = [m.mode.name for m in modes if m.axis == axis]
        assert row[key] == ", ".join(names)
        if f"{group} oscillation" in names or "roll-sway oscillation" in names:
            continue
        # no oscillation: the two real roots of the group form the quadratic factor
        lams = [m.mode.eigenvalue.real for m in modes if m.axis == axis and m.mode.name == group]
        assert len(lams) == 2
        prod, total = lams[0] * lams[1], lams[0] + lams[1]
        if prod > 0:  # overdamped: zeta > 1
            assert row[f"{osc}_natural_frequency"] == pytest.approx(np.sqrt(prod), rel=1e-9)
            assert row[f"{osc}_damping_ratio"] == pytest.approx(-total / (2 * np.sqrt(prod)))
            assert row[f"{osc}_damping_ratio"] > 1.0
        else:  # a divergence: no frequency, no damping ratio
            assert row[f"{osc}_natural_frequency"] is None
            assert row[f"{osc}_damping_ratio"] is None
        assert row[f"{osc}_period"] is None
        other = [m.mode for m in modes if m.axis == axis and m.mode.name == real][0]
        assert row[f"{real}_eigenvalue"] == pytest.approx(other.eigenvalue.real, rel=1e-9)


EVERY_PARAMETER = """
[sweep]
name = "every parameter"
base = "trirotor"
seed = 21
samples = 6

[[parameters]]
name = "hull_scale"
values = [0.8, 1.25]

[[parameters]]
name = "density"
distribution = "uniform"
low = "1.0 kg/m^3"
high = "1.25 kg/m^3"

[[parameters]]
name = "X_B"
distribution = "uniform"
low = "-1 ft"
high = "1 ft"

[[parameters]]
name = "tail_arm"
distribution = "uniform"
low = "120 ft"
high = "150 ft"

[[parameters]]
name = "M_Ay"
distribution = "uniform"
low = "1700 slug"
high = "2100 slug"

[[parameters]]
name = "tail_added_mass"
distribution = "uniform"
low = "150 slug"
high = "210 slug"

[[parameters]]
name = "empty_mass"
distribution = "uniform"
low = "56000 lbf"
high = "60000 lbf"

[[parameters]]
name = "buoyant_force"
distribution = "uniform"
low = "57000 lbf"
high = "60000 lbf"

[[parameters]]
name = "I_xx"
distribution = "uniform"
low = "0.4e6 slug*ft^2"
high = "0.5e6 slug*ft^2"

[[parameters]]
name = "rotor.x_shift"
distribution = "uniform"
low = "-3 ft"
high = "3 ft"

[[parameters]]
name = "rotor.y_scale"
distribution = "uniform"
low = 0.9
high = 1.2

[[parameters]]
name = "rotor.tail.x"
distribution = "uniform"
low = "-90 ft"
high = "-70 ft"

[[parameters]]
name = "rotor.diameter"
distribution = "uniform"
low = "23 ft"
high = "27 ft"

[[parameters]]
name = "rotor.solidity"
values = [0.08, 0.1]

[[parameters]]
name = "rotor.rotor_speed"
distribution = "uniform"
low = "44 rad/s"
high = "52 rad/s"

[[parameters]]
name = "rotor.front_left.installed_power"
distribution = "uniform"
low = "800 hp"
high = "1200 hp"
"""


def test_every_kind_of_parameter_equals_analyze():
    spec = read_sweep_text(EVERY_PARAMETER, "every.toml")
    table = chunk_table(spec, 0)
    assert table.num_rows == 24
    feasible = table.column("feasible").to_pylist()
    assert sum(feasible) >= 12, table.column("reason").to_pylist()
    for i in range(spec.size):
        row = _row(table, i)
        if row["feasible"]:
            check_against_analyze(row, variant_vehicle(spec, i))


def test_random_blade_parameters_are_trimmed_directly_and_equal_analyze(monkeypatch):
    text = """
[sweep]
name = "random twist"
base = "birotor"
seed = 8
samples = 6

[[parameters]]
name = "rotor.twist"
distribution = "uniform"
low = "2 deg"
high = "10 deg"
"""
    spec = read_sweep_text(text, "rt.toml")

    def no_table(key):
        raise AssertionError("a table was built for a random blade")

    monkeypatch.setattr(engine, "rotor_table", no_table)
    table = chunk_table(spec, 0)
    assert rt is not None and table.num_rows == 6
    for i in range(6):
        check_against_analyze(_row(table, i), variant_vehicle(spec, i))


def test_overlapping_rotors_are_invalid_variants():
    text = """
[sweep]
name = "spacing"
base = "birotor"

[[parameters]]
name = "rotor.y_scale"
values = [1.0, 0.5, 0.2]
"""
    t = chunk_table(read_sweep_text(text, "s.toml"), 0).to_pydict()
    # hubs 88, 44 and 17.6 ft apart; 25 ft disks overlap below 25 ft
    assert t["feasible"] == [True, True, False]
    assert t["reason"][2] == "rotors overlap" and t["mass"][2] is None
