"""Rotor numbers published in the paper (ids from tests/data/published_rotor.csv).

Table 1 (maximum thrust for 2500 hp), Table 2 footnote b and the text (zero-thrust
derivatives about half the full-payload ones), and the text's steady climb of about
14 ft/s per degree of collective.
"""

import csv
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import linprog, minimize

from hoverlta.core.rotor.power import max_thrust_from_power, untrimmed_max_thrust
from hoverlta.core.rotor.state import rotor_hover_state
from hoverlta.core.rotor.trimmed_thrust import max_thrust_trimmed
from published import DEG, FT, LBF

SLUG = 14.59390294  # kg
HP = 745.69987158227  # W
RHO = 0.0023769 * SLUG / FT**3  # sea level, the paper's value [kg/m^3]

with open(Path(__file__).parent / "data" / "published_rotor.csv", newline="") as fh:
    PUBLISHED = {row["id"]: float(row["value"]) for row in csv.DictReader(fh)}

RADIUS = 0.5 * PUBLISHED["app_rotor_diameter"] * FT
AREA = np.pi * RADIUS**2
POWER = PUBLISHED["txt_power"] * HP
EFF = dict(
    figure_of_merit=PUBLISHED["app_figure_of_merit"],
    transmission_efficiency=PUBLISHED["app_transmission"],
)
ROTOR = dict(
    rho=RHO,
    radius=RADIUS,
    rotor_speed=PUBLISHED["app_rotor_speed"],
    solidity=PUBLISHED["app_solidity"],
    lift_slope=PUBLISHED["app_lift_slope"],
    twist_law="hyperbolic",
    twist=abs(PUBLISHED["app_twist"]) * DEG,  # wash-out positive (model-notes)
)
# Rotor hub positions [ft] inferred in model-notes (Fig. 1 is missing), lateral spacings
# from the Fig. 1 caption (fig1_spacing_*).
GEOMETRY = {
    "bi": ([0.0, 0.0], [-44.0, 44.0]),
    "tri": ([63.5, 63.5, -195.5], [-35.0, 35.0, 0.0]),
    "quad": ([51.5, 51.5, -32.5, -32.5], [-42.5, 42.5, -42.5, 42.5]),
}
SPACING = {"bi": "fig1_spacing_bi", "tri": "fig1_spacing_tri", "quad": "fig1_spacing_quad"}


def configuration(name):
    x, y = (np.array(v) * FT for v in GEOMETRY[name])
    assert np.ptp(y) / FT == PUBLISHED[SPACING[name]]
    return x, y, np.full(x.size, POWER / x.size)  # installed power shared equally


@pytest.mark.parametrize("name", ["bi", "tri", "quad"])
def test_table1_untrimmed_within_one_percent(name):
    """ids t1_untrimmed_bi, t1_untrimmed_tri, t1_untrimmed_quad."""
    *_, power = configuration(name)
    t_max = max_thrust_from_power(power, rho=RHO, disk_area=AREA, **EFF)
    total_lb = untrimmed_max_thrust(t_max) / LBF
    assert total_lb == pytest.approx(PUBLISHED[f"t1_untrimmed_{name}"], rel=0.01)


def _trimmed_lb(name, power_model):
    x, y, power = configuration(name)
    res = max_thrust_trimmed(
        x, y, power_model=power_model, installed_power=power, rho=RHO, disk_area=AREA, **EFF
    )
    return res.total / LBF, res.thrust / LBF


@pytest.mark.parametrize("power_model", ["independent", "shared"])
def test_table1_trimmed_birotor(power_model):
    """id t1_trimmed_bi: rotors abeam the CG, so trimmed = untrimmed."""
    assert _trimmed_lb("bi", power_model)[0] == pytest.approx(PUBLISHED["t1_trimmed_bi"], rel=0.01)


@pytest.mark.parametrize("name", ["tri", "quad"])
def test_trimmed_independent_model_against_linprog(name):
    """Our computed value (14,829 lb tri, 15,071 lb quad) against scipy's LP solver."""
    x, y, power = configuration(name)
    t_max = max_thrust_from_power(power, rho=RHO, disk_area=AREA, **EFF)
    lp = linprog(-np.ones(x.size), A_eq=[x, y], b_eq=[0, 0], bounds=[(0, t) for t in t_max])
    assert _trimmed_lb(name, "independent")[0] == pytest.approx(-lp.fun / LBF, rel=1e-10)


@pytest.mark.parametrize("name", ["tri", "quad"])
def test_trimmed_shared_model_against_slsqp(name):
    """Our computed value (16,641 lb tri, 18,246 lb quad) against a general NLP solver."""
    x, y, power = configuration(name)
    c = 1.0 / (np.sqrt(2 * RHO * AREA) * EFF["figure_of_merit"] * EFF["transmission_efficiency"])
    opt = minimize(
        lambda t: -t.sum() / 1e4,
        np.full(x.size, 1e4),
        method="SLSQP",
        bounds=[(0, None)] * x.size,
        constraints=[
            {"type": "ineq", "fun": lambda t: 1.0 - c * np.sum(t**1.5) / POWER},
            {"type": "eq", "fun": lambda t: np.array([x @ t, y @ t]) / 1e5},
        ],
        options={"ftol": 1e-14, "maxiter": 500},
    )
    assert opt.success
    assert _trimmed_lb(name, "shared")[0] == pytest.approx(-opt.fun * 1e4 / LBF, rel=1e-6)


@pytest.mark.parametrize("power_model", ["independent", "shared"])
@pytest.mark.parametrize("name", ["tri", "quad"])
@pytest.mark.xfail(
    strict=True,
    reason="ids t1_trimmed_tri, t1_trimmed_quad: Table 1's trimmed 16,200 / 17,700 lb are not "
    "reproduced by either simple power model with the inferred geometry (model-notes): "
    "independent gives ~14,830 / 15,070 lb, shared ~16,640 / 18,250 lb",
)
def test_table1_trimmed_tri_quad_as_published(name, power_model):
    total = _trimmed_lb(name, power_model)[0]
    assert total == pytest.approx(PUBLISHED[f"t1_trimmed_{name}"], rel=0.01)


def _derivative_ratio(twist_deg):
    """dT/dtheta0 at zero thrust over full payload (birotor: payload / 2 per rotor)."""
    full = PUBLISHED["txt_payload"] * LBF / 2.0
    kw = dict(ROTOR, twist=twist_deg * DEG)
    s = rotor_hover_state(np.array([0.0, full]), model="annular", **kw)
    assert s.C_T[1] == pytest.approx(0.0119, abs=5e-5)  # the brief's full-payload C_T
    return s.T_theta0[0] / s.T_theta0[1], s.T_w[0] / s.T_w[1]


def test_zero_thrust_sensitivity_about_half_of_full_payload():
    """id t2_zero_thrust_factor ("reduced approximately 50 %"), 6.5 deg hyperbolic twist.

    The paper reads "approximately" off Fig. 3 with one significant figure, so any
    ratio within 0.5 +- 0.15 counts; we compute 0.544 (collective) and 0.556 (w_s)."""
    r_theta, r_w = _derivative_ratio(abs(PUBLISHED["app_twist"]))
    expected = PUBLISHED["t2_zero_thrust_factor"]
    assert r_theta == pytest.approx(expected, abs=0.15)
    assert r_w == pytest.approx(expected, abs=0.15)


@pytest.mark.parametrize("twist_deg", [6.5, 10.0])
def test_derivatives_drop_by_about_two_for_typical_twist(twist_deg):
    """id txt_twist_factor ("decrease by about a factor of 2" for typical twist, Fig. 3).

    "About a factor of 2" is taken as 2 +- 0.5; we compute 1.84 (6.5 deg) and 1.54
    (10 deg). With zero twist the factor is infinite (see test_rotor_bemt)."""
    r_theta, _ = _derivative_ratio(twist_deg)
    assert 1.0 / r_theta == pytest.approx(PUBLISHED["txt_twist_factor"], abs=0.5)


def test_steady_climb_per_degree_of_collective():
    """id txt_climb_rate: dT/dtheta0 / dT/dw_s at the birotor full-payload point, uniform
    inflow, is (4/3) Omega R per radian, about 14 ft/s per degree ("about 14": +- 0.5)."""
    full = PUBLISHED["txt_payload"] * LBF / 2.0
    s = rotor_hover_state(full, model="uniform", **ROTOR)
    climb_ft_s_per_deg = float(s.T_theta0 / s.T_w) * DEG / FT
    assert climb_ft_s_per_deg == pytest.approx(PUBLISHED["txt_climb_rate"], abs=0.5)
    tip_speed_ft = PUBLISHED["app_rotor_speed"] * RADIUS / FT
    assert climb_ft_s_per_deg == pytest.approx(4.0 / 3.0 * tip_speed_ft * DEG, rel=1e-12)
