"""The linear hover models, their modes and Table 2 (paper Eqs. 7-9).

Table 2 is checked in the paper's own setting, named REPRODUCTION below:
uniform-inflow rotor derivatives (Eq. 10, the paper's method at full payload)
and the dynamic center placed with the empty vehicle (model-notes: the paper's
apparent convention). hoverlta's default (annular inflow, consistent DC) is
checked separately against the same numbers with a stated agreement.
"""

import numpy as np
import pytest

from hoverlta.analysis.batch import vehicle_arrays
from hoverlta.analysis.hover import analyze
from hoverlta.core.eig4 import eigvals_batched
from hoverlta.core.hover import evaluate
from hoverlta.core.mixing import accelerations, clean_accelerations
from hoverlta.core.vehicle_arrays import VariantBlock
from hoverlta.model.loader import load_vehicle
from json_nulls import unexplained_nulls
from published import DEG, FT, G0, LBF, printed_tolerance, published

CONFIGS = {"bi": "birotor", "tri": "trirotor", "quad": "quadrotor"}
REPRODUCTION = dict(rotor_model="uniform", dc_convention="paper")
MIX = {"lc": "longitudinal_cyclic", "col": "collective", "geared": "geared_collective",
       "dlc": "differential_longitudinal_collective", "latc": "lateral_cyclic",
       "dlatc": "differential_lateral_collective", "dcyc": "differential_cyclic"}  # fmt: skip
TRANSLATIONAL = ("u_dot", "v_dot", "w_dot")


@pytest.fixture(scope="module")
def repro():
    return {c: analyze(load_vehicle(n).with_options(**REPRODUCTION)) for c, n in CONFIGS.items()}


@pytest.fixture(scope="module")
def default():
    return {c: analyze(load_vehicle(n)) for c, n in CONFIGS.items()}


def _table2(result, id_):
    """hoverlta's value for a Table 2 id, in the table's units (ft/s^2/deg, deg/s^2/deg)."""
    _, mix, resp, _cfg = id_.split("_")
    row = result.control_sensitivity()[MIX[mix]]
    if row is None:
        return None
    key = resp[:-3] + "_dot"
    value = row[key]
    return value / FT * DEG if key in TRANSLATIONAL else value


NOT_REPRODUCED = {
    "t2_col_qdot_tri": "collective q_dot of the trirotor: -0.0430 (Eq. 10, empty-vehicle DC) and "
    "-0.0430/-0.0413 with annular inflow vs the printed -0.042; the inferred tail-rotor "
    "position (model-notes) does not give all trirotor entries at once",
    "t2_dlatc_pdot_bi": "1.752 with Eq. 10 derivatives vs 1.76: the paper's entry matches the "
    "annular derivatives (1.763) rather than Eq. 10 (1.752) here",
    "t2_dlatc_pdot_tri": "1.335 with Eq. 10 derivatives vs 1.34; annular derivatives give 1.340: "
    "the paper's differential-collective entries follow the annular model",
    "t2_latc_pdot_tri": "model-notes: the printed -0.07 conflicts with the trirotor's own "
    "longitudinal-cyclic q_dot 0.001 (same rotor height); hoverlta gives -0.107",
    "t2_latc_pdot_quad": "model-notes: -0.017 is probably a misprint of -0.17; hoverlta gives "
    "-0.167, like the birotor",
}
TABLE2 = [
    "t2_lc_udot_bi", "t2_lc_udot_tri", "t2_lc_udot_quad", "t2_lc_qdot_bi", "t2_lc_qdot_tri",
    "t2_lc_qdot_quad", "t2_col_wdot_bi", "t2_col_wdot_tri", "t2_col_wdot_quad",
    "t2_col_qdot_bi", "t2_col_qdot_tri", "t2_col_qdot_quad", "t2_geared_wdot_tri",
    "t2_geared_wdot_quad", "t2_dlc_qdot_tri", "t2_dlc_qdot_quad", "t2_latc_vdot_bi",
    "t2_latc_vdot_tri", "t2_latc_vdot_quad", "t2_latc_pdot_bi", "t2_latc_pdot_tri",
    "t2_latc_pdot_quad", "t2_latc_rdot_bi", "t2_latc_rdot_tri", "t2_latc_rdot_quad",
    "t2_dlatc_pdot_bi", "t2_dlatc_pdot_tri", "t2_dlatc_pdot_quad", "t2_dcyc_rdot_bi",
    "t2_dcyc_rdot_tri", "t2_dcyc_rdot_quad", "t2_dcyc_vdot_tri",
]  # fmt: skip


def _param(id_):
    if id_ in NOT_REPRODUCED:
        return pytest.param(id_, marks=pytest.mark.xfail(strict=True, reason=NOT_REPRODUCED[id_]))
    return id_


@pytest.mark.parametrize("id_", [_param(i) for i in TABLE2])
def test_table2_reproduction(repro, id_):
    cfg = id_.rsplit("_", 1)[1]
    value = _table2(repro[cfg], id_)
    if id_ == "t2_dcyc_vdot_tri":  # printed as a magnitude
        value = abs(value)
    assert value == pytest.approx(published(id_), abs=printed_tolerance(id_))


@pytest.mark.parametrize(
    "id_", [i for i in TABLE2 if i not in ("t2_latc_pdot_tri", "t2_latc_pdot_quad")]
)
def test_table2_default_model_within_ten_percent(default, id_):
    """The default model (annular inflow, loaded-vehicle DC) differs from the paper's
    setting mainly through the DC position (up to 9 %: collective q_dot of the birotor)."""
    cfg = id_.rsplit("_", 1)[1]
    value = _table2(default[cfg], id_)
    if id_ == "t2_dcyc_vdot_tri":
        value = abs(value)
    tol = max(0.10 * abs(published(id_)), printed_tolerance(id_))
    assert value == pytest.approx(published(id_), abs=tol)


@pytest.mark.parametrize("id_", ["t2_dcyc_vdot_bi", "t2_dcyc_vdot_quad"])
def test_yaw_control_without_side_force(repro, id_):
    assert published(id_) == 0.0
    assert _table2(repro[id_.rsplit("_", 1)[1]], id_) == 0.0


def test_birotor_has_no_pitch_control(repro):
    # t2_dlc_qdot_bi = 0 and the empty geared-collective cell: the birotor cannot form them
    assert published("t2_dlc_qdot_bi") == 0.0
    sens = repro["bi"].control_sensitivity()
    assert sens["differential_longitudinal_collective"] is None
    assert sens["geared_collective"] is None


def test_quadrotor_gearing(repro):
    weights = repro["quad"].mixing_weights()["geared_collective"][:, 0]
    front = weights[0]  # front pair first (t2_gearing_quad)
    assert weights[2] == weights[3] == 1.0
    assert front == pytest.approx(
        published("t2_gearing_quad"), abs=printed_tolerance("t2_gearing_quad")
    )


@pytest.mark.xfail(
    strict=True,
    reason=(
        "t2_gearing_tri: 0.73 is the geometric arm ratio 138.6/189.7 (model-notes); it ignores "
        "that the tail rotor, at lower trim thrust, has a smaller dT/dtheta0; the computed ratio "
        "for zero q_dot is 0.79 (0.74 at zero payload)"
    ),
)
def test_trirotor_gearing(repro):
    tail = repro["tri"].mixing_weights()["geared_collective"][2, 0]
    assert tail == pytest.approx(
        published("t2_gearing_tri"), abs=printed_tolerance("t2_gearing_tri")
    )


def test_geared_collective_gives_zero_pitch(default):
    for cfg in ("tri", "quad"):
        row = default[cfg].control_sensitivity()["geared_collective"]
        assert row["q_dot"] == 0.0 or abs(row["q_dot"]) < 1e-12 * abs(row["w_dot"])


def _modes(result, axis):
    return {m.mode.name: m.mode for m in result.modes if m.axis == axis}


def test_pitch_oscillation(default):
    for cfg, r in default.items():
        m = _modes(r, "longitudinal")["pitch oscillation"]
        assert m.period == pytest.approx(published("txt_long_period"), abs=0.5)
        if cfg != "tri":
            assert m.damping_ratio <= published("txt_long_damping")
    tri = _modes(default["tri"], "longitudinal")["pitch oscillation"]
    assert tri.damping_ratio == pytest.approx(
        published("txt_long_damping_tri"), abs=printed_tolerance("txt_long_damping_tri")
    )
    assert tri.damping_ratio == max(
        _modes(r, "longitudinal")["pitch oscillation"].damping_ratio for r in default.values()
    )


def test_roll_sway_oscillation(default):
    for r in default.values():
        m = _modes(r, "lateral")["roll-sway oscillation"]
        assert m.period == pytest.approx(published("txt_lat_period"), abs=0.5)
        assert m.damping_ratio < 0.1  # "lightly damped"


def test_poles_at_origin(default):
    # txt_surge_pole, txt_yaw_pole: surge and sway are pure integrators; yaw damping
    # "essentially negligible" (|lambda| below 1e-3 1/s, a time constant of hours)
    for r in default.values():
        lon, lat = _modes(r, "longitudinal"), _modes(r, "lateral")
        assert lon["surge"].at_origin and lat["sway"].at_origin
        assert lon["surge"].eigenvalue == published("txt_surge_pole")
        assert abs(lat["yaw"].eigenvalue) < 1e-3
        assert abs(lat["yaw"].eigenvalue.real) > 0  # damped, if barely


def test_heave_time_constant_matches_table2_and_climb(default):
    """model-notes: Table 2 w_dot and the 14 ft/s climb imply ~38 s (quad) and ~67 s (bi)."""
    for cfg, expected in (("quad", 38.0), ("bi", 67.0)):
        r = default[cfg]
        tau = _modes(r, "longitudinal")["heave"].time_constant
        a, b = r.state_space("longitudinal")
        col = r.mixing_weights()["collective"].reshape(-1)
        w_dot0 = (b @ col)[1]
        climb = abs(w_dot0 / a[1, 1])  # steady |w| per rad from the heave equation alone
        assert tau == pytest.approx(climb / abs(w_dot0), rel=1e-3)  # -1/Z_w, pitch-coupled
        assert tau == pytest.approx(expected, rel=0.03)


@pytest.mark.parametrize("cfg, id_", [("quad", "txt_heave_tau_quad"), ("bi", "txt_heave_tau_bi")])
@pytest.mark.xfail(
    strict=True,
    reason=(
        "model-notes: '30 s (quad) to 60 s (birotor)' contradicts the paper's own Table 2 "
        "w_dot and its 14 ft/s climb, which give about 38 s and 67 s"
    ),
)
def test_heave_time_constant_printed(default, cfg, id_):
    tau = _modes(default[cfg], "longitudinal")["heave"].time_constant
    assert tau == pytest.approx(published(id_), abs=printed_tolerance(id_))


@pytest.mark.parametrize("cfg", list(CONFIGS))
def test_steady_climb_per_degree(default, cfg):
    # txt_climb_rate: "about 14 ft/s" for 1 deg of collective on all rotors
    r = default[cfg]
    a, b = r.state_space("longitudinal")
    col = r.mixing_weights()["collective"].reshape(-1)
    sub = np.ix_([1, 2, 3], [1, 2, 3])  # w, q, theta settle; u ramps
    x = np.linalg.solve(a[sub], -(b @ col)[[1, 2, 3]])
    climb_ft_s_per_deg = -x[0] * DEG / FT
    assert climb_ft_s_per_deg == pytest.approx(published("txt_climb_rate"), abs=0.5)


def test_instant_centers_from_eigenvectors(default):
    for r in default.values():
        d = r.to_dict()["instant_center"]
        for axis in ("longitudinal", "lateral"):
            closed, eig = d[axis][2], d["from_eigenvectors"][axis][2]
            # damping shifts it: 3 % for the trirotor's pitch mode (zeta = 0.12)
            assert eig == pytest.approx(closed, rel=0.04)


def test_instant_center_undamped_equals_closed_form():
    """Without rotor damping the eigenvector's instant center is the closed form exactly."""
    r = analyze(load_vehicle("birotor", payload="2000 lbf"))
    a, _ = r.state_space("longitudinal")
    a = a.copy()
    a[1:3, 1:3] = 0.0  # remove the rotor terms Z_w, Z_q, M_w, M_q
    lam, vec = np.linalg.eig(a)
    k = int(np.argmax(lam.imag))
    height = (vec[0, k] / vec[2, k]).real
    assert height == pytest.approx(float(r.batch.props.Z_IC[0]), rel=1e-9)
    # and zero payload (Z_A = 0) puts the instant center at the DC
    empty = analyze(load_vehicle("birotor", payload="0 lbf")).to_dict()
    assert empty["instant_center"]["longitudinal"][2] == pytest.approx(
        empty["dynamic_center"]["longitudinal"][2], abs=1e-9
    )


def test_eigenvalues_equal_python_control(default):
    control = pytest.importorskip("control")
    for r in default.values():
        for axis, model in (
            ("longitudinal", "paper"),
            ("lateral", "paper"),
            ("coupled", "coupled"),
        ):
            a, b = r.state_space(axis, model)
            n = a.shape[0]
            sys = control.ss(a, b, np.eye(n), np.zeros((n, b.shape[1])))
            ours = np.array(
                [
                    m.mode.eigenvalue
                    for m in (
                        r.coupled_modes
                        if axis == "coupled"
                        else [x for x in r.modes if x.axis == axis]
                    )
                ]
            )
            ours = np.concatenate([ours, np.conj(ours[ours.imag > 0])])
            theirs = sys.poles()
            assert len(ours) == len(theirs) == n
            for lam in theirs:
                assert np.min(np.abs(ours - lam)) < 1e-10
        # the batched closed-form kernel agrees too
        lam_batch = _split_roots(r)
        lam_pc = np.concatenate(
            [
                control.ss(*r.state_space(ax), np.eye(4), np.zeros((4, 3 * r.n))).poles()
                for ax in ("longitudinal", "lateral")
            ]
        )
        for lam in lam_pc:
            assert np.min(np.abs(lam_batch - lam)) < 1e-9


def test_trim_equations(default):
    for r in default.values():
        v = r.vehicle
        t = np.array([row["thrust"] for row in r.trim()])
        x = np.array([rot.x for rot in v.rotors])
        y = np.array([rot.y for rot in v.rotors])
        assert t.sum() == pytest.approx(v.mass * G0 - v.buoyancy, rel=1e-12)
        assert abs(t @ x) < 1e-9 * t.sum() * 10 and abs(t @ y) < 1e-9 * t.sum() * 10
    # trirotor: torque trim leaves no yaw moment; its thrusts are those of the geometry
    tri = default["tri"]
    trim = tri.trim()
    torques = sum(s.spin * row["torque"] for s, row in zip(tri.vehicle.rotors, trim, strict=True))
    cyclic_yaw = sum(
        -rot.y * row["thrust"] * row["longitudinal_cyclic"]
        for rot, row in zip(tri.vehicle.rotors, trim, strict=True)
    )
    assert torques + cyclic_yaw == pytest.approx(0.0, abs=1e-9 * abs(torques))
    assert trim[0]["longitudinal_cyclic"] == pytest.approx(-trim[1]["longitudinal_cyclic"])
    assert abs(trim[0]["longitudinal_cyclic"]) > 0
    # three rotors, three equations: front pair 195.5/(2*63.5+195.5) of the load each half
    assert trim[2]["thrust"] / LBF == pytest.approx(10000 * 63.5 / (63.5 + 195.5), rel=1e-9)


def test_zero_payload_gives_no_cyclic_force():
    for name in ("birotor", "trirotor"):
        r = analyze(load_vehicle(name, payload="0 lbf"))
        s = r.control_sensitivity()
        assert s["longitudinal_cyclic"]["u_dot"] == 0.0
        assert s["lateral_cyclic"]["v_dot"] == 0.0
        # collective still works at zero thrust with the annular model (Table 2 note b)
        assert s["collective"]["w_dot"] < 0


def test_zero_thrust_sensitivity_about_half(default):
    # t2_zero_thrust_factor: "control sensitivity at zero thrust reduced approximately 50 %"
    for cfg, name in CONFIGS.items():
        empty = analyze(load_vehicle(name, payload="0 lbf"))
        full = default[cfg]
        ratio = (
            empty.control_sensitivity()["collective"]["w_dot"]
            / full.control_sensitivity()["collective"]["w_dot"]
        )
        # "approximately 50 %": 0.59 (birotor) to 0.67 (quadrotor, whose front rotors
        # already run at a low C_T with payload)
        assert 0.45 < ratio < 0.70
        if cfg == "bi":
            assert ratio == pytest.approx(published("t2_zero_thrust_factor"), abs=0.1)


def _mirror(vehicle):
    rotors = tuple(
        r.__class__(**{**r.__dict__, "y": -r.y, "spin": -r.spin}) for r in vehicle.rotors
    )
    return vehicle.with_options(rotors=rotors, I_xz=vehicle.I_xz)


def test_mirror_symmetry(default):
    for r in default.values():
        m = analyze(_mirror(r.vehicle))
        a_lon, _ = r.state_space("longitudinal")
        a_lon_m, _ = m.state_space("longitudinal")
        np.testing.assert_allclose(a_lon_m, a_lon, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(
            np.sort_complex(eigvals_batched(m.state_space("lateral")[0])),
            np.sort_complex(eigvals_batched(r.state_space("lateral")[0])),
            rtol=1e-9,
            atol=1e-15,
        )
        # the mirrored vehicle's lateral cyclic gives the same side force
        s, sm = r.control_sensitivity(), m.control_sensitivity()
        assert sm["lateral_cyclic"]["v_dot"] == pytest.approx(s["lateral_cyclic"]["v_dot"])


def test_coupled_equals_decoupled_where_coupling_vanishes():
    v = load_vehicle("birotor").with_options(I_xz=0.0)
    tail = v.tail.__class__(arm=v.tail.arm, added_mass=0.0, added_inertia=(0.0, 0.0, 0.0))
    r = analyze(v.with_options(tail=tail))
    coupled = np.linalg.eigvals(r.state_space("coupled", "coupled")[0])
    split = _split_roots(r)
    for lam in coupled:  # every coupled eigenvalue is one of the split models'
        assert np.min(np.abs(split - lam)) < 1e-10
    for lam in split:
        assert np.min(np.abs(coupled - lam)) < 1e-10


def test_trirotor_coupling_is_small_but_present(default):
    r = default["tri"]
    a8, _ = r.state_space("coupled", "coupled")
    lon = [0, 2, 4, 7]
    lat = [1, 3, 5, 6]
    assert np.max(np.abs(a8[np.ix_(lon, lat)])) > 0
    coupled = {m.mode.name: m.mode for m in r.coupled_modes}
    paper = {m.mode.name: m.mode for m in r.modes}
    for name in ("pitch oscillation", "roll-sway oscillation", "heave"):
        assert coupled[name].eigenvalue == pytest.approx(paper[name].eigenvalue, rel=0.01)


def test_batch_equals_single_vehicle(default):
    """The three vehicles as one batch (padded rotors) give each vehicle's models and
    control sensitivities, as a batch of one does."""
    vs = [r.vehicle for r in default.values()]
    batch = evaluate(VariantBlock(vehicle_arrays(vs), slice(0, len(vs))))
    for i, r in enumerate(default.values()):
        n = r.n
        for axis in ("longitudinal", "lateral"):
            a, b = getattr(batch.model, axis)
            a1, b1 = r.state_space(axis)
            np.testing.assert_allclose(a[i], a1, rtol=1e-12, atol=1e-16)
            np.testing.assert_allclose(b[i, :, : 3 * n], b1, rtol=1e-12, atol=1e-16)
        for name, m in batch.mixings.items():
            if not m.available[i]:
                assert r.control_sensitivity()[name] is None
                continue
            acc = clean_accelerations(accelerations(batch.model.controls, m))
            for k, v in r.control_sensitivity()[name].items():
                got = float(acc[k][i]) if k in acc else 0.0
                assert got == pytest.approx(v, rel=1e-12, abs=1e-15), (name, k)


def _split_roots(r):
    """Eigenvalues of the paper's longitudinal and lateral models by the closed-form kernel."""
    return np.concatenate(
        [eigvals_batched(r.state_space(axis)[0]) for axis in ("longitudinal", "lateral")]
    )


def test_json_contract(default):
    d = default["tri"].to_dict()
    for key in (
        "modes",
        "control_sensitivity",
        "dynamic_center",
        "instant_center",
        "state_space",
        "trim",
        "max_thrust",
    ):
        assert key in d
    names = {m["name"] for m in d["modes"]}
    assert {"pitch oscillation", "heave", "surge", "roll-sway oscillation", "yaw"} <= names
    for m in d["modes"]:
        assert m["axis"] in ("longitudinal", "lateral")
        if m["at_origin"]:
            assert m["time_constant"] is None and m["damping_ratio"] is None
        if m["period"] is not None:
            assert m["time_constant"] is None
    assert set(d["control_sensitivity"]) >= set(MIX.values())
    for mixing in d["control_sensitivity"].values():
        if mixing is not None:
            assert set(mixing) == {"u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot"}
    lon = d["state_space"]["longitudinal"]
    assert lon["states"] == ["u_DC", "w_DC", "q", "theta"]
    assert np.array(lon["A"]).shape == (4, 4) and np.array(lon["B"]).shape == (4, 9)
    assert set(d["max_thrust"]) >= {"untrimmed", "trimmed"}


def test_export_to_python_control(default):
    pytest.importorskip("control")
    for r in default.values():
        for axis in ("longitudinal", "lateral", "coupled"):
            sys = r.to_control(axis, "coupled" if axis == "coupled" else "paper")
            a, b = r.state_space(axis, "coupled" if axis == "coupled" else "paper")
            np.testing.assert_array_equal(sys.A, a)
            np.testing.assert_array_equal(sys.B, b)
            assert len(sys.input_labels) == 3 * r.n
        lon = r.to_control("longitudinal")
        assert lon.state_labels == ["u_DC", "w_DC", "q", "theta"]
        assert lon.input_labels[0] == f"{r.vehicle.rotors[0].name}_collective"
        ours = eigvals_batched(r.state_space("longitudinal")[0])
        for lam in lon.poles():
            assert np.min(np.abs(ours - lam)) < 1e-9


def test_in_plane_terms_change_only_the_coupled_model():
    v = load_vehicle("birotor")
    plain, in_plane = analyze(v), analyze(v, in_plane=True)
    for axis in ("longitudinal", "lateral", "coupled"):
        np.testing.assert_array_equal(plain.state_space(axis)[0], in_plane.state_space(axis)[0])
    a0 = plain.state_space("coupled", "coupled")[0]
    a1 = in_plane.state_space("coupled", "coupled")[0]
    assert a1[0, 0] < 0 and a0[0, 0] == 0  # X_u from flapping: speed damping
    surge = next(m.mode for m in in_plane.coupled_modes if m.mode.name == "surge")
    assert not surge.at_origin and surge.eigenvalue.real < 0


def _odd_vehicles():
    """Legitimate but odd vehicles: the CB at the CG, the CB below it (unstable), 16 rotors."""
    import re

    from hoverlta.model.loader import bundled_text, read_vehicle_text

    bi = bundled_text("birotor")
    quad = bundled_text("quadrotor")
    head = quad[: quad.index("[[rotors]]")].replace('"25.0 ft"', '"14 ft"')
    head = head.replace('"625 hp"', '"200 hp"')
    spin = ("cw", "ccw")
    rotors = "".join(f'[[rotors]]\nname = "r{i}"\nx = "{-120 + (i // 2) * 240 / 7:.3f} ft"\n'
                     f'y = "{-42.5 if i % 2 == 0 else 42.5} ft"\nz = "8.5 ft"\n'
                     f'spin = "{spin[(i // 2 + i) % 2]}"\n' for i in range(16))  # fmt: skip
    return {
        "cb_at_cg": read_vehicle_text(re.sub(r"^Z_B = .*$", 'Z_B = "0 ft"', bi, flags=re.M)),
        "cb_below": read_vehicle_text(re.sub(r"^Z_B = .*$", 'Z_B = "-5 ft"', bi, flags=re.M)),
        "sixteen_rotors": read_vehicle_text(head + rotors),
    }


@pytest.mark.parametrize("name", ["birotor", "trirotor", "quadrotor", "cb_at_cg", "cb_below",
                                  "sixteen_rotors"])  # fmt: skip
def test_every_null_of_the_json_has_a_reason(name, recwarn):
    """analyze and mass JSON: each null (outside the modes' period, damping ratio and time
    constant, null by definition) is explained under "undefined", no reason is given for
    a value that is there, and no floating-point warning is raised."""
    from hoverlta.analysis.mass import analyze_mass
    from hoverlta.analysis.rows import json_ready

    v = load_vehicle(name) if name in CONFIGS.values() else _odd_vehicles()[name]
    for d in (json_ready(analyze(v).to_dict()), json_ready(analyze_mass(v).to_dict())):
        assert not unexplained_nulls(d)
        assert all(isinstance(r, str) and r for r in d["undefined"].values())
    assert not [w for w in recwarn if issubclass(w.category, RuntimeWarning)]


def test_cb_at_the_cg_has_undefined_instant_centers_and_a_finite_answer():
    v = _odd_vehicles()["cb_at_cg"]
    d = analyze(v).to_dict()
    assert d["instant_center"]["longitudinal"] is None
    assert "the CB is at the CG" in d["undefined"]["instant_center.longitudinal"]
    assert d["omega_theta"] == 0.0  # a zero spring: no restoring moment, frequency zero
    more = analyze(_odd_vehicles()["sixteen_rotors"]).to_dict()["max_thrust"]
    assert more["trimmed_independent"] == pytest.approx(more["untrimmed"], rel=1e-9)
