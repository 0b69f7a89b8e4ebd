"""Control mixing design (hoverlta.analysis.mixing_design): the paper's conclusion 5 as a tool.

Exact mixes must have zero residual; least-squares mixes must match an
independent solution; the paper's mixing statements are compared with the
published values at their printed precision, with strict xfails where
hoverlta's model does not reproduce them (model-notes lists the paper's
inconsistencies).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import lsq_linear

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.mixing_design.accelerations import mix_accelerations, rotation_point
from hoverlta.analysis.mixing_design.design import design_mix
from hoverlta.core.linear_model import ACCELERATIONS
from hoverlta.model.loader import load_vehicle
from hoverlta.paper.mixing_statements import paper_mixing_statements
from published import FT, printed_tolerance, published

CONFIGS = ("birotor", "trirotor", "quadrotor")
ANGULAR = np.array([0, 0, 0, 1, 1, 1], dtype=bool)


@pytest.fixture(scope="module")
def an():
    return {n: analyze(load_vehicle(n)) for n in CONFIGS}


@pytest.fixture(scope="module")
def statements(an):
    return {s.key: s for s in paper_mixing_statements(an)}


@pytest.fixture(scope="module")
def statements_paper_setting():
    opts = dict(rotor_model="uniform", dc_convention="paper")
    an = {n: analyze(load_vehicle(n).with_options(**opts)) for n in CONFIGS}
    return {s.key: s for s in paper_mixing_statements(an)}


def _b6(a):
    return a.state_space("coupled", "paper")[1][:6]


@pytest.mark.parametrize(
    ("name", "direction"),
    [
        ("trirotor", "yaw"),
        ("quadrotor", "yaw"),
        ("birotor", "yaw"),
        ("quadrotor", "side"),
        ("trirotor", "roll"),
        ("quadrotor", "pitch"),
        ("trirotor", "vertical"),
        ("quadrotor", "longitudinal"),
        ("quadrotor", "-roll"),
    ],
)
def test_pure_directions_are_exact_with_zero_residual(an, name, direction) -> None:
    a = an[name]
    d = design_mix(a, direction)
    assert d.exact and d.method == "pseudo-inverse"
    achieved = _b6(a) @ d.mix.reshape(-1)  # independent of the result's own numbers
    i = {"longitudinal": 0, "side": 1, "vertical": 2, "roll": 3, "pitch": 4, "yaw": 5}[
        direction.lstrip("-")
    ]
    sign = -1.0 if (direction == "vertical") != direction.startswith("-") else 1.0
    others = np.delete(np.abs(achieved) * np.where(ANGULAR, 50.0, 1.0), i)
    assert np.max(others) <= 1e-12 * abs(achieved[i] * (50.0 if ANGULAR[i] else 1.0))
    assert sign * achieved[i] > 0.0
    assert np.max(np.abs(d.mix)) == pytest.approx(1.0)  # normalised to a largest variable of 1
    np.testing.assert_allclose(d.achieved, achieved, rtol=0, atol=1e-12 * np.max(np.abs(achieved)))


def test_exact_target_is_met_and_minimum_norm(an) -> None:
    a = an["quadrotor"]
    want = {"r_dot": np.radians(0.1), "v_dot": 0.001}
    d = design_mix(a, want)
    assert d.exact
    target = np.array([0.0, 0.001, 0.0, 0.0, 0.0, np.radians(0.1)])
    np.testing.assert_allclose(_b6(a) @ d.mix.reshape(-1), target, atol=1e-13)
    # minimum norm: orthogonal to the null space of B6 (equal to pinv of the unweighted B6,
    # since with every row constrained the weighting does not change the solution set)
    ref = np.linalg.pinv(_b6(a)) @ target
    np.testing.assert_allclose(d.mix.reshape(-1), ref, rtol=1e-9, atol=1e-15)


def test_birotor_pure_pitch_is_not_exact_and_is_the_least_squares_mix(an) -> None:
    a = an["birotor"]  # Table 2: the birotor has no pitch control without u or w
    d = design_mix(a, {"q_dot": 0.001}, length_scale=10.0)
    assert not d.exact and d.method == "pseudo-inverse"
    w = np.where(ANGULAR, 10.0, 1.0)
    target = np.array([0, 0, 0, 0, 0.001, 0])
    ref, *_ = np.linalg.lstsq(_b6(a) * w[:, None], target * w, rcond=None)
    np.testing.assert_allclose(_b6(a) @ d.mix.reshape(-1), _b6(a) @ ref, atol=1e-14)
    np.testing.assert_allclose(d.residual, _b6(a) @ ref - target, atol=1e-14)
    assert abs(d.residual[0]) > 1e-4  # a real residual: the cyclic pushes the DC forward


@pytest.mark.parametrize("direction", ["longitudinal", "pitch"])
def test_birotor_has_no_pure_pitch_or_surge(an, direction) -> None:
    # the paper: "the birotor configuration does not have a pitching moment control"; cyclic
    # surge comes with a pitch acceleration (rotors below the DC) that nothing cancels purely
    d = design_mix(an["birotor"], direction)
    assert not d.exact
    assert np.max(np.abs(np.nan_to_num(d.residual))) > 1e-6


def test_one_tied_column_residual_by_hand(an) -> None:
    # collective on both birotor rotors as one variable c: achieved = c g; least squares
    # c = (W g . W t) / |W g|^2 with W = diag(1, 1, 1, L, L, L); residual = c g - t
    a = an["birotor"]
    L = 20.0
    g = _b6(a) @ a.mixing_weights()["collective"].reshape(-1)
    t = np.array([0.0, 0.0, -0.01, 0.0, 0.0, 0.0])  # climb with no pitch: impossible here
    d = design_mix(a, {"w_dot": -0.01}, controls=["collective"], length_scale=L)
    W = np.where(ANGULAR, L, 1.0)
    c = float((W * g) @ (W * t) / ((W * g) @ (W * g)))
    assert d.coefficients[0] == pytest.approx(c, rel=1e-12)
    np.testing.assert_allclose(d.residual, c * g - t, atol=1e-15)
    assert not d.exact and abs(d.residual[4]) > 0  # the q_dot the birotor cannot cancel


def test_limits_use_bounded_least_squares(an) -> None:
    a = an["trirotor"]
    lim = np.radians(10.0)
    L = 49.4
    want = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.01])  # far more yaw than 10 deg can give
    d = design_mix(a, want, limit=lim, length_scale=L)
    assert d.method == "lsq_linear" and d.limited and not d.exact
    assert np.max(np.abs(d.coefficients)) <= lim * (1 + 1e-12)
    W = np.where(ANGULAR, L, 1.0)
    ref = lsq_linear(_b6(a) * W[:, None], want * W, bounds=(-lim, lim), method="trf", tol=1e-14)
    cost = np.linalg.norm(W * (_b6(a) @ d.mix.reshape(-1) - want))
    assert cost == pytest.approx(np.linalg.norm(ref.fun), rel=1e-7)
    # the exact minimum-norm mix exceeds the limits (which is why lsq_linear is used)
    assert np.max(np.abs(design_mix(a, want, length_scale=L).mix)) > lim


def test_limits_inactive_keep_the_exact_mix(an) -> None:
    a = an["quadrotor"]
    want = {"r_dot": np.radians(0.05)}
    free = design_mix(a, want)
    bounded = design_mix(a, want, limit=np.radians(10.0))
    assert bounded.exact and bounded.method == "pseudo-inverse"
    np.testing.assert_allclose(bounded.mix, free.mix, atol=1e-15)


def test_base_plus_design_cancels_the_trirotor_side_force(an) -> None:
    a = an["trirotor"]
    front = np.zeros((3, 3))
    front[:2, 2] = 1.0
    d = design_mix(
        a,
        {"v_dot": 0.0},
        free=("u_dot", "w_dot", "p_dot", "q_dot", "r_dot"),
        controls=[front],
        base="differential_cyclic",
    )
    assert d.exact and abs(d.achieved[1]) < 1e-15
    # by hand: k = -v_dot(base) / v_dot(front lateral cyclic)
    k = -mix_accelerations(a, "differential_cyclic")["v_dot"] / mix_accelerations(a, front)["v_dot"]
    assert d.coefficients[0] == pytest.approx(k, rel=1e-12)


def test_rotation_point() -> None:
    assert rotation_point(-0.003, 0.001) == pytest.approx(3.0)
    assert rotation_point(0.002, 0.001) == pytest.approx(-2.0)
    assert rotation_point(0.002, 0.0) is None


def test_design_errors(an) -> None:
    a = an["birotor"]
    with pytest.raises(ValueError, match="unknown direction"):
        design_mix(a, "spin")
    with pytest.raises(ValueError, match="unknown acceleration"):
        design_mix(a, {"x_dot": 1.0})
    with pytest.raises(ValueError, match="both requested and free"):
        design_mix(a, {"r_dot": 1.0}, free=("r_dot",))
    with pytest.raises(ValueError, match="produce no"):
        design_mix(a, "pitch", controls=["*_lateral_cyclic"])
    with pytest.raises(ValueError, match="limit"):
        design_mix(a, "yaw", limit=-1.0)
    with pytest.raises(ValueError, match="unknown control"):
        design_mix(a, "yaw", controls=["tail_collective"])


def test_to_dict(an) -> None:
    d = design_mix(an["trirotor"], "yaw", limit=np.radians(10.0)).to_dict()
    assert set(d["achieved"]) == set(ACCELERATIONS)
    assert d["mix"]["tail"]["lateral_cyclic"] == pytest.approx(-np.radians(10.0))
    assert d["rotation_point"] == 0.0 and d["exact"] is True


# --- the paper's statements ---------------------------------------------------------------


def test_design_gearing_equals_table2_mixing_rule(an, statements) -> None:
    tri = an["trirotor"].mixing_weights()["geared_collective"][:, 0]
    quad = an["quadrotor"].mixing_weights()["geared_collective"][:, 0]
    assert statements["t2_gearing_tri"].value == pytest.approx(tri[2] / tri[0], rel=1e-9)
    assert statements["t2_gearing_quad"].value == pytest.approx(quad[0] / quad[2], rel=1e-9)


def _value_in_paper_units(s) -> float:
    return s.value / FT if s.unit == "m" else s.value


NOT_REPRODUCED = {
    "t2_gearing_tri": "hoverlta gears the tail rotor 0.795 (from its own collective q_dot with "
    "the inferred geometry and per-rotor trim derivatives); the paper's 0.73 is the geometric "
    "arm ratio, which ignores the unequal trim thrusts and derivatives",
    "txt_tri_yaw_gain": "0.233: the front-rotor lateral cyclic that cancels the tail's side "
    "force adds 23 % to the yaw moment about the DC with the inferred geometry, not 25 %",
    "txt_quad_yaw_eff": "0.843 with hoverlta's consistent DC (0.846 with the paper's empty-"
    "vehicle DC): 'reduced to about 85 %' holds only to about 1 %",
    "txt_quad_yaw_point": "28.2 ft: model-notes, the 16-ft rotation point does not follow from "
    "Table 2's own entries (the quadrotor's equal lateral cyclic gives v_dot/r_dot of 28 ft)",
    "txt_tri_yaw_point": "16.1 ft from Table 2's own differential-cyclic entries (v_dot 0.0102 "
    "ft/s^2, r_dot 0.036 deg/s^2 per deg): model-notes, the paper's 10 ft does not follow",
}
PUBLISHED = [
    "t2_gearing_quad",
    "t2_gearing_tri",
    "txt_tri_yaw_gain",
    "txt_tri_roll_yaw",
    "txt_quad_yaw_eff",
    "txt_quad_yaw_point",
    "txt_tri_yaw_point",
]


@pytest.mark.parametrize(
    "pid",
    [
        pytest.param(p, marks=pytest.mark.xfail(strict=True, reason=NOT_REPRODUCED[p]))
        if p in NOT_REPRODUCED
        else p
        for p in PUBLISHED
    ],
)
def test_mixing_statements_vs_published(statements, pid) -> None:
    s = statements[pid]
    assert s.published_id == pid
    assert abs(_value_in_paper_units(s) - published(pid)) <= printed_tolerance(pid)


def test_quad_yaw_effectiveness_in_the_paper_setting(statements_paper_setting) -> None:
    # uniform inflow and the empty-vehicle DC (the paper's apparent convention): 0.846 -> 0.85
    s = statements_paper_setting["txt_quad_yaw_eff"]
    assert abs(s.value - published("txt_quad_yaw_eff")) <= printed_tolerance("txt_quad_yaw_eff")


def test_statement_values_hoverlta(an, statements) -> None:
    # hoverlta's own numbers (regression at the 3rd digit; derivations in docs/mixing-design.md)
    expect = {
        "t2_gearing_tri": 0.795,
        "t2_gearing_quad": 0.515,
        "txt_tri_yaw_gain": 0.233,
        "txt_tri_roll_yaw": 1.370,
        "txt_quad_yaw_eff": 0.843,
        "quad_equal_roll_yaw": 1.902,
    }
    for key, value in expect.items():
        assert statements[key].value == pytest.approx(value, abs=1.5e-3), key
    assert statements["txt_tri_yaw_point"].value / FT == pytest.approx(16.14, abs=0.01)
    assert statements["txt_quad_yaw_point"].value / FT == pytest.approx(28.18, abs=0.01)
    # rotation about the DC where there is no side force
    assert statements["quad_prop_rotation_point"].value == 0.0
    assert statements["birotor_dcyc_rotation_point"].value == 0.0
    # the designed geared collectives' heave equals that of the Table 2 mixing rule
    for cfg in ("trirotor", "quadrotor"):
        rule = an[cfg].control_sensitivity()["geared_collective"]["w_dot"]
        assert statements[f"geared_wdot_{cfg}"].value == pytest.approx(rule, rel=1e-9)


# --- hoverlta mix ---------------------------------------------------------------------------


def test_cli_mix_yaw_json() -> None:
    import json

    from typer.testing import CliRunner

    from hoverlta.cli.main import app

    res = CliRunner().invoke(
        app, ["mix", "trirotor", "--want", "yaw", "--limit", "10 deg", "-f", "json"]
    )
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["exact"] and d["rotation_point"] == 0.0
    assert d["mix"]["tail"]["lateral_cyclic"] == pytest.approx(-np.radians(10.0))
    assert np.degrees(d["achieved"]["r_dot"]) == pytest.approx(0.349, abs=5e-4)


def test_cli_mix_targets_with_units_and_table() -> None:
    from typer.testing import CliRunner

    from hoverlta.cli.main import app

    res = CliRunner().invoke(
        app,
        [
            "mix",
            "quadrotor",
            "--want",
            "r_dot=0.1 deg/s^2",
            "--want",
            "v_dot=0 ft/s^2",
            "--limit",
            "10 deg",
        ],
    )
    assert res.exit_code == 0, res.output
    assert "exact: yes" in res.output and "rotation point" in res.output


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--want", "spin"], "unknown direction"),
        (["--want", "x_dot=1"], "unknown acceleration"),
        (["--want", "r_dot=1 ft"], "not an angular acceleration"),
        (["--want", "yaw", "--limit", "-3 deg"], "must be positive"),
        (["--want", "yaw", "--controls", "tail_collective"], "unknown control"),
    ],
)
def test_cli_mix_errors_exit_2(args, message) -> None:
    from typer.testing import CliRunner

    from hoverlta.cli.main import app

    res = CliRunner().invoke(app, ["mix", "birotor", *args])
    assert res.exit_code == 2
    assert message in res.output and "Traceback" not in res.output


def test_trirotor_yaw_statements_qualitative(statements) -> None:
    # "a small roll acceleration to the left is induced due to the location of the tail rotor"
    assert -1.0 < statements["tri_dcyc_roll_yaw"].value < 0.0
    # "an increased yaw acceleration capability about twice the level" of the birotor's
    assert statements["tri_pure_yaw_vs_birotor"].value == pytest.approx(2.05, abs=5e-3)


def test_maximize_finds_the_largest_pure_yaw(an, statements) -> None:
    lim = np.radians(10.0)
    a = an["trirotor"]
    best = design_mix(a, "yaw", limit=lim, maximize=True)
    scaled = design_mix(a, "yaw", limit=lim)  # minimum-norm direction, scaled to the limit
    assert best.exact and best.method == "linprog"
    assert np.max(np.abs(best.coefficients)) <= lim * (1 + 1e-9)
    assert best.achieved[5] >= scaled.achieved[5]
    others = np.delete(_b6(a) @ best.mix.reshape(-1), 5) * np.array([1, 1, 1, 49.4, 49.4])
    assert np.max(np.abs(others)) <= 1e-9 * 49.4 * best.achieved[5]
    # the paper's route to pure yaw (differential cyclic + zero-side-force lateral cyclic +
    # differential lateral collective, largest control 1) reaches the same optimum
    assert best.achieved[5] == pytest.approx(statements["tri_pure_yaw_rdot"].value * lim, rel=1e-6)
    with pytest.raises(ValueError, match="maximize needs"):
        design_mix(a, "yaw", maximize=True)
    with pytest.raises(ValueError, match="no pure vertical"):
        design_mix(an["birotor"], "vertical", limit=lim, maximize=True)


def test_input_names_use_one_naming_everywhere(an) -> None:
    """One naming: JSON, input_names, python-control export and mixing design all use
    ``<rotor>_<control>``; the old dotted form gets the new spelling in the error."""
    a = an["trirotor"]
    assert "tail_lateral_cyclic" in a.input_names
    assert a.to_dict()["state_space"]["longitudinal"]["inputs"] == a.input_names
    assert list(a.to_control("lateral").input_labels) == a.input_names
    d = design_mix(a, "yaw", controls=["tail_lateral_cyclic"])
    assert d.variables == ("tail_lateral_cyclic",)
    with pytest.raises(ValueError, match="write 'tail_lateral_cyclic'"):
        design_mix(a, "yaw", controls=["tail.lateral_cyclic"])
