"""Steady states with hull cross-flow drag (hoverlta.analysis.steady_states, Fig. 4)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from hoverlta.analysis.drag_calibration import calibrate_drag_area, given_drag, total_rotor_thrust
from hoverlta.analysis.hover import analyze
from hoverlta.analysis.steady_states import (
    balanced_gust,
    climb_rate_per_radian,
    figure4_steady_states,
)
from hoverlta.model.loader import load_vehicle
from published import DEG, FT, KNOT, LBF, published

CONFIGS = ("birotor", "trirotor", "quadrotor")
CLAIM_GUST = published("txt_gust_balance") * KNOT  # the claim, passed in as the report would
CLAIM_CYCLIC = 10.0 * DEG


@pytest.fixture(scope="module")
def an():
    return {n: analyze(load_vehicle(n)) for n in CONFIGS}


@pytest.fixture(scope="module")
def fig4(an):
    return figure4_steady_states(
        an["quadrotor"], calibration_gust_speed=CLAIM_GUST, calibration_cyclic=CLAIM_CYCLIC
    )


@pytest.mark.parametrize("name", CONFIGS)
def test_climb_per_degree_without_drag_about_14_ft_s(an, name) -> None:
    # published id txt_climb_rate: "about 14 ft/s" (+-0.5 ft/s for "about")
    climb = climb_rate_per_radian(an[name]) * DEG / FT
    assert abs(climb - published("txt_climb_rate")) <= 0.5


def test_vertical_with_drag_matches_brentq(an, fig4) -> None:
    a = an["quadrotor"]
    s = a.rotors
    t_theta, t_w = float(np.sum(s.T_theta0)), float(np.sum(s.T_w))
    k = 0.5 * a.vehicle.rho * fig4.vertical.drag.drag_area
    for col, climb in zip(fig4.vertical.collective, fig4.vertical.climb_with_drag, strict=True):
        if col == 0.0:
            assert climb == 0.0
            continue
        # z-force balance for the descent rate w (down +): T_w w + k |w| w + T_theta col = 0
        w = brentq(
            lambda w, c=col: t_w * w + k * abs(w) * w + t_theta * c,
            -100.0,
            100.0,
            xtol=1e-14,
            rtol=1e-14,
        )
        assert climb == pytest.approx(-w, rel=1e-10)
    # and the drag-free curve is the linear T_theta / T_w
    np.testing.assert_allclose(
        fig4.vertical.climb_without_drag, t_theta / t_w * fig4.vertical.collective, rtol=1e-12
    )
    i = int(np.argmin(np.abs(fig4.vertical.collective - DEG)))
    assert fig4.vertical.climb_with_drag[i] < 0.6 * fig4.vertical.climb_without_drag[i]


def test_calibration_from_the_gust_claim(an) -> None:
    v = an["quadrotor"].vehicle
    cal = calibrate_drag_area(v, CLAIM_GUST, CLAIM_CYCLIC)
    thrust = 10000.0 * LBF  # full payload: the rotors carry the payload
    assert total_rotor_thrust(v) == pytest.approx(thrust, rel=1e-6)
    expected = 2.0 * thrust * CLAIM_CYCLIC / (v.rho * CLAIM_GUST**2)
    assert cal.drag_area == pytest.approx(expected, rel=1e-6)
    planform = np.pi / 4 * 324.0 * 73.6 * FT**2
    assert cal.reference_area == pytest.approx(planform, rel=1e-9)
    assert cal.drag_coefficient == pytest.approx(0.651, abs=5e-4)
    assert cal.source == "calibrated" and "calibrated from the claim" in cal.calibration_note
    assert "6.5-knot" in cal.calibration_note and "10 deg" in cal.calibration_note
    # the calibration holds the claim exactly: 10 deg balances 6.5 knots at full payload
    assert float(balanced_gust(v, CLAIM_CYCLIC, cal)) == pytest.approx(CLAIM_GUST, rel=1e-12)


def test_calibration_follows_its_inputs(an) -> None:
    v = an["quadrotor"].vehicle
    base = calibrate_drag_area(v, CLAIM_GUST, CLAIM_CYCLIC)
    assert calibrate_drag_area(v, 2 * CLAIM_GUST, CLAIM_CYCLIC).drag_area == pytest.approx(
        base.drag_area / 4.0, rel=1e-12
    )
    assert calibrate_drag_area(v, CLAIM_GUST, 2 * CLAIM_CYCLIC).drag_area == pytest.approx(
        2.0 * base.drag_area, rel=1e-12
    )
    with pytest.raises(ValueError, match="no rotor thrust"):
        calibrate_drag_area(v.with_payload(0.0), CLAIM_GUST, CLAIM_CYCLIC)


def test_gust_vs_cyclic_and_payload(fig4) -> None:
    g = fig4.gust
    full = g.payloads[0]
    # V ~ sqrt(thrust * cyclic): 6.5 kn * sqrt(delta / 10 deg) at full payload
    j = int(np.argmin(np.abs(g.lateral_cyclic - 2.5 * DEG)))
    assert g.gust_vs_cyclic[0, j] == pytest.approx(CLAIM_GUST * 0.5, rel=1e-9)
    half = int(np.argmin(np.abs(g.payloads - 0.5 * full)))
    np.testing.assert_allclose(
        g.gust_vs_cyclic[half], g.gust_vs_cyclic[0] / np.sqrt(2.0), rtol=1e-9
    )
    # smaller payload (larger beta) -> smaller balanced gust (the paper's Fig. 4 remark)
    assert np.all(np.diff(g.gust_vs_payload) > 0.0) and g.gust_vs_payload[0] == 0.0
    assert np.all(np.diff(g.beta_sweep) < 0.0)
    assert g.gust_vs_payload[-1] == pytest.approx(CLAIM_GUST, rel=1e-9)
    assert g.beta[0] == pytest.approx(0.8544, abs=1e-4)


def test_given_drag_coefficient_overrides_the_calibration(an) -> None:
    r = figure4_steady_states(an["quadrotor"], drag_coefficient=0.3)
    assert r.vertical.drag.source == "given" and r.vertical.drag.drag_coefficient == 0.3
    assert "C_D = 0.3 given" in r.calibration_note and "0.651" in r.calibration_note
    # less drag, faster steady climb than with the calibrated 0.65
    cal = figure4_steady_states(an["quadrotor"])
    assert np.all(r.vertical.climb_with_drag[1:] > cal.vertical.climb_with_drag[1:])
    zero = given_drag(an["quadrotor"].vehicle, 0.0)
    with pytest.raises(ValueError, match="zero drag area"):
        balanced_gust(an["quadrotor"].vehicle, CLAIM_CYCLIC, zero)


def test_to_dict_is_json(fig4) -> None:
    import json

    d = json.loads(json.dumps(fig4.to_dict(), allow_nan=False))
    assert d["calibration_note"] == fig4.calibration_note
    assert len(d["gust"]["gust_vs_cyclic"]) == len(fig4.gust.payloads)


# --- hoverlta steady --------------------------------------------------------------------------


def test_cli_steady_json_and_plot(tmp_path) -> None:
    import json

    from typer.testing import CliRunner

    from hoverlta.cli.main import app

    out = tmp_path / "fig4.svg"
    res = CliRunner().invoke(app, ["steady", "quadrotor", "--plot", str(out), "-f", "json"])
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["vertical"]["drag"]["source"] == "calibrated"
    assert d["vertical"]["drag"]["drag_coefficient"] == pytest.approx(0.651, abs=5e-4)
    assert out.stat().st_size > 10_000


def test_cli_steady_payload_keeps_the_full_payload_calibration() -> None:
    import json

    from typer.testing import CliRunner

    from hoverlta.cli.main import app

    res = CliRunner().invoke(app, ["steady", "quadrotor", "--payload", "5000 lbf", "-f", "json"])
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["vertical"]["drag"]["drag_coefficient"] == pytest.approx(0.651, abs=5e-4)
    res = CliRunner().invoke(app, ["steady", "quadrotor", "--calibration-gust", "6.5"])
    assert res.exit_code == 2 and "missing unit" in res.output
