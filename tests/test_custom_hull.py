"""A custom hull's added masses from its profile, through the vehicle, the analyses and the CLI."""

import json
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hoverlta.analysis.added_mass import added_masses, fin_root_radius
from hoverlta.analysis.batch import vehicle_arrays
from hoverlta.analysis.hover import analyze
from hoverlta.analysis.mass import analyze_mass
from hoverlta.cli.main import app
from hoverlta.core.hull import lamb_coefficients
from hoverlta.core.hull_panel import unit_profile_added_mass
from hoverlta.core.tail import fin_added_mass
from hoverlta.model.errors import VehicleError
from hoverlta.model.loader import load_vehicle, read_vehicle_text
from hoverlta.model.vehicle import AddedMassOverrides, Hull

EXAMPLE = Path(__file__).parents[1] / "examples" / "custom-hull.toml"
TEXT = EXAMPLE.read_text()


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle(str(EXAMPLE))


def test_example_added_masses_computed_from_the_profile(vehicle):
    r = analyze_mass(vehicle)
    d = r.to_dict()["added_mass"]
    assert d["method"] == "panel" and r.added.M_Ax.given is None
    assert d["M_Ay"] == d["M_Az"] > d["M_Ax"] > 0
    # the file's volume is the profile's; the added masses are k rho V with the file's V
    assert d["profile_volume"] == pytest.approx(vehicle.hull.volume, rel=1e-4)
    rho_v = vehicle.rho * vehicle.hull.volume
    assert d["M_Ax"] == pytest.approx(d["k1"] * rho_v, rel=1e-12)
    assert d["M_Ay"] == pytest.approx(d["k2"] * rho_v, rel=1e-12)
    # not the spheroid of the same fineness ratio: 9 % more axial, 1 % less lateral
    k = lamb_coefficients(vehicle.hull.fineness_ratio)
    assert d["k1"] / float(k.k1) == pytest.approx(1.093, abs=0.005)
    assert d["k2"] / float(k.k2) == pytest.approx(0.992, abs=0.002)
    assert 0.7 < d["X_A"] < 0.85  # aft of the CB (the volume centroid)


def test_added_mass_centre_moves_the_lateral_dynamic_centre(vehicle):
    r = analyze_mass(vehicle)
    a, p = r.added, r.props
    # the same four added masses given, without a profile: they act at the CB
    at_cb = replace(vehicle, hull=replace(vehicle.hull, profile=None),
                    added_mass=AddedMassOverrides(a.M_Ax.used, a.M_Ay.used, a.M_Az.used,
                                                  a.I_A.used))  # fmt: skip
    q = analyze_mass(at_cb).props
    shift = a.M_Ay.used * a.X_A / float(p.M_y)
    assert float(p.X_DC_lateral - q.X_DC_lateral) == pytest.approx(shift, rel=1e-9)
    assert float(p.X_DC - q.X_DC) == pytest.approx(a.M_Az.used * a.X_A / float(p.M_z), rel=1e-9)
    assert float(p.Z_DC) == pytest.approx(float(q.Z_DC), rel=1e-12)  # axial: on the axis
    # the parallel-axis term: I'_zz about the CG gains M_Ay (x_A^2 - x_B^2)
    x_a, x_b = -vehicle.X_B - a.X_A, -vehicle.X_B
    assert float(p.I_zz - q.I_zz) == pytest.approx(a.M_Ay.used * (x_a**2 - x_b**2), rel=1e-9)
    # the 6x6 with the hull's mass at r_A is diagonalised by the closed-form DCs
    assert r.max_residual_coupling < 1e-6


def test_analyze_uses_the_same_centre(vehicle):
    h = analyze(vehicle)
    m = analyze_mass(vehicle).props
    for name in ("X_DC", "Z_DC", "X_DC_lateral", "Z_DC_lateral", "I_zz_DC", "I_yy_DC"):
        assert float(np.ravel(getattr(h.props, name))[0]) == pytest.approx(
            float(getattr(m, name)), rel=1e-12), name  # fmt: skip


def test_given_values_still_override(vehicle):
    text = TEXT.replace(
        "[tail]\n", '[added_mass]\nM_Ax = "1000 kg"\nI_A = "2e7 kg*m^2"\n\n[tail]\n'
    )
    v = read_vehicle_text(text, "override.toml")
    a = added_masses(v)
    assert a.M_Ax.used == 1000.0 and a.I_A.used == 2e7
    assert a.M_Ax.computed == pytest.approx(added_masses(vehicle).M_Ax.used, rel=1e-12)
    assert a.M_Ay.given is None and a.method == "panel"


def test_fins_root_radius_from_the_profile(vehicle):
    # the centroid of the example's profile is 0.44766 L from the nose: the tail station
    # 50 m aft of it lies on the segment (0.7, 0.8)-(0.95, 0.2)
    s = 0.4476619987986184 + 50.0 / 120.0
    expected = 15.0 * (0.8 + (0.2 - 0.8) * (s - 0.7) / 0.25)
    assert fin_root_radius(vehicle) == pytest.approx(expected, rel=1e-12)
    spheroid = 15.0 * np.sqrt(1 - (50.0 / 60.0) ** 2)
    assert abs(expected - spheroid) > 1.0  # the spheroid formula would be 2 m off
    f = vehicle.tail.fins
    one = fin_added_mass(f.root_chord, f.tip_chord, f.span, expected, vehicle.rho, f.factor_3d)
    assert added_masses(vehicle).I_T[0].used == pytest.approx(4 * float(one.roll_inertia))


def test_hull_scale_sweep_scales_one_solution(vehicle):
    from hoverlta.model.parameters import apply_parameters

    unit_profile_added_mass.cache_clear()
    s = np.array([1.0, 1.5, 0.8])
    batch = apply_parameters(vehicle, {"hull_scale": s})
    a = vehicle_arrays([batch])
    assert unit_profile_added_mass.cache_info().misses == 1  # similar hulls: one solution
    one = added_masses(vehicle)
    np.testing.assert_allclose(a.hull_added_mass[:, 0], one.M_Ax.used * s**3, rtol=1e-12)
    np.testing.assert_allclose(a.hull_added_inertia[:, 1], one.I_A.used * s**5, rtol=1e-12)
    np.testing.assert_allclose(a.r_B[:, 0] - a.r_A[:, 0], one.X_A * s, rtol=1e-12)


def test_lengths_of_one_profile_share_the_cache(vehicle):
    unit_profile_added_mass.cache_clear()
    for length in (120.0, 150.0, 120.0):
        hull = Hull(length, 30.0, 47070.0 * length / 120.0, "custom", vehicle.hull.profile)
        added_masses(replace(vehicle, hull=hull))
    assert unit_profile_added_mass.cache_info().misses == 2


@pytest.mark.parametrize(("profile", "reason"), [
    ("[[0, 0], [0.5, 1.0], [0.4, 0.5], [1, 0]]", "increase strictly"),
    ("[[0, 0], [0.5, 1.0], [0.7, -0.2], [1, 0]]", "in [0, 1]"),
    ("[[0, 0], [1, 1]]", "at least 3"),
    ("[[0, 0], [0.3, 1.0], [0.5, 0.0], [0.8, 0.6], [1, 0]]", "touch the axis"),
])  # fmt: skip
def test_bad_profiles_are_refused_with_the_field_path(tmp_path, profile, reason):
    bad = re.sub(r"^profile = .*$", f"profile = {profile}", TEXT, flags=re.M)
    f = tmp_path / "bad.toml"
    f.write_text(bad)
    result = CliRunner().invoke(app, ["mass", str(f)])
    assert result.exit_code == 2, result.output
    assert "hull.profile" in result.output and reason in result.output, result.output
    assert "Traceback" not in result.output


def test_custom_hull_without_profile_needs_its_added_masses():
    text = re.sub(r"^profile = .*$", "", TEXT, flags=re.M)
    with pytest.raises(VehicleError, match="without a 'profile' needs M_Ax"):
        read_vehicle_text(text, "noprofile.toml")


def test_cli_json_names_the_method():
    result = CliRunner().invoke(app, ["mass", str(EXAMPLE), "--format", "json"])
    assert result.exit_code == 0, result.output
    d = json.loads(result.output)
    assert d["added_mass"]["method"] == "panel"
    assert {"M_Ax", "M_Ay", "M_Az", "I_A", "X_A"} <= d["added_mass"].keys()
