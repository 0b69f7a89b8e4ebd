"""Issue 15's check: every bundled vehicle at 0-10,000 lbf payload in the paper's gust.

- Stabilised: the closed loop of the states designed on is stable; at 0 lbf (no rotor
  thrust) the horizontal states are left out, their poles at 0.
- In the discrete 6.5-knot gust (1-cosine up and back down over 40 s), the gust-limited
  design keeps every actuator within its deflection and power limits along each axis,
  also checked at a 5x finer step, and the bisection is tight (5 % more bandwidth leaves
  them). Payloads every 2,500 lbf.
- The *steady* 6.5-knot lateral gust is held within the limits at full payload only:
  below it the paper says it is not ("At lower payloads ... reduced", Fig. 4), a strict
  xfail with the computed hold; the hold grows with the payload.
- One case on the nonlinear model (trirotor 5000 lbf): the lateral drift, sway, roll and
  share of a limit of the nonlinear closed loop agree with the linear one (and the
  heading too in a small gust).
"""

from dataclasses import replace

import numpy as np
import pytest

from hoverlta.analysis.control import (
    HORIZONTAL_STATES,
    NO_THRUST_REASON,
    STATES,
    design_station_keeping,
)
from hoverlta.analysis.hover import analyze
from hoverlta.core.wind import gust_history
from hoverlta.model.control_spec import DEFAULTS, ControlSpecError, parse_control_spec
from hoverlta.model.loader import load_vehicle
from published import KNOT, published

VEHICLES = ("birotor", "trirotor", "quadrotor")
PAYLOADS = (0, 2500, 5000, 7500, 10000)
GUST = published("txt_gust_balance") * KNOT  # the paper's 6.5 knots
GUST_LIMITED = replace(DEFAULTS, bandwidth="gust_limited")
PAPER = (
    '"At full payload, 10 deg of lateral cyclic approximately balances a 6.5-knot steady '
    "lateral gust as shown in Fig. 4. At lower payloads (larger buoyancy ratios), the steady "
    'lateral velocity that can be balanced is reduced as shown in Fig. 4."'
)


@pytest.fixture(scope="module")
def designs():
    """Gust-limited design per (vehicle, payload [lbf]), the drag calibrated at full payload."""
    out = {}
    for name in VEHICLES:
        full = load_vehicle(name)
        for lbf in PAYLOADS:
            a = analyze(load_vehicle(name, f"{lbf} lbf"))
            out[name, lbf] = design_station_keeping(a, GUST_LIMITED, full)
    return out


CASES = [(name, lbf) for name in VEHICLES for lbf in PAYLOADS]


@pytest.mark.parametrize(("name", "lbf"), CASES)
def test_stabilised(designs, name, lbf):
    d = designs[name, lbf]
    data = d.to_dict(responses=False)
    a, b, k = (np.array(data[key]) for key in ("A", "B", "K"))
    kept = [i for i, s in enumerate(STATES) if s not in {e["state"] for e in
                                                          data["uncontrollable"]}]  # fmt: skip
    cl = a - b @ k
    # the kept part's poles, from the exported matrices, are stable and are the design's
    lam = np.linalg.eigvals(cl[np.ix_(kept, kept)])
    assert np.all(lam.real < 0.0)
    ours = np.array([complex(*p) for p in data["controlled_poles"]])
    assert all(np.min(np.abs(ours - p)) <= 1e-8 * max(1.0, abs(p)) for p in lam)
    if lbf == 0:
        assert {e["state"] for e in data["uncontrollable"]} == set(HORIZONTAL_STATES)
        assert {e["reason"] for e in data["uncontrollable"]} == {NO_THRUST_REASON}
        dropped = [i for i in range(len(STATES)) if i not in kept]
        assert not np.any(k[:, dropped])  # zero gains
        assert not np.any(a[np.ix_(kept, dropped)])  # nothing kept is driven by them
        # their poles stay at 0 (a chain of integrators: velocity -> position -> integral)
        assert np.all(np.linalg.eigvals(cl[np.ix_(dropped, dropped)]) == 0.0)
        rest = np.array([complex(*p) for p in data["closed_loop_poles"]])
        assert np.sum(np.abs(rest) < 1e-4) == len(dropped)
    else:
        assert data["uncontrollable"] == [] and len(kept) == len(STATES)


@pytest.mark.parametrize(("name", "lbf"), CASES)
def test_discrete_gust_within_every_actuator_limit(designs, name, lbf):
    """The gust-limited design in the 6.5-knot discrete gust along x, y and z: every rotor
    control within its deflection limit and every rotor within its installed power; the
    lateral gust recomputed at a 0.1-s step (5x finer) from the gains, the same."""
    d = designs[name, lbf]
    for axis in range(3):
        g = d.discrete_gust(axis)
        assert g["speed"] == pytest.approx(GUST) and g["duration"] == 40.0
        assert g["within_limits"] and g["peak_limit_fraction"] <= 1.0, (axis, g)
    dt = 0.1
    t = np.arange(0.0, 400.0 + dt / 2, dt)
    wind = gust_history(t, 0.0, 40.0, np.array([0.0, GUST, 0.0]))[0]
    z = d.wind_response(wind, dt)
    deflection = -(z @ d.K.T) @ d.inputs.weights.T  # per rotor control [rad]
    assert np.max(np.abs(deflection) / d.inputs.rotor_limits) <= 1.0
    info = d.gust_limited
    assert info["within_limits"] and info["peak_limit_fraction"] <= 1.0
    assert (info["bandwidth_scale"] < 1.0) == (lbf > 0)  # Bryson's design is beyond them
    if lbf == 0:  # position not held: carried with the air, V T / 2, and at rest after it
        drift = d.discrete_gust(1)["drift"]
        assert drift["at_rest"]
        assert drift["final"][1] == pytest.approx(GUST * 40.0 / 2.0, rel=1e-3)


@pytest.mark.parametrize("lbf", [2500, 10000])
def test_the_bandwidth_found_is_the_largest(designs, lbf):
    """5 % more bandwidth than the gust-limited design's and the lateral gust leaves the
    limits (the bisection stops at a bracket of 2 %)."""
    d = designs["trirotor", lbf]
    k = d.gust_limited["bandwidth_scale"]
    wider = design_station_keeping(d.analysis, DEFAULTS, load_vehicle("trirotor"), 1.05 * k)
    assert wider.bandwidth == 1.05 * k and wider.gust_limited is None
    assert wider.discrete_gust(1)["peak_limit_fraction"] > 1.0


@pytest.mark.parametrize(("name", "lbf"), CASES)
def test_steady_lateral_gust_held_within_the_limits(designs, name, lbf, request):
    d = designs[name, lbf]
    hold = d.gust_hold["y"]["speed"]
    if lbf < 10000:
        request.node.add_marker(pytest.mark.xfail(strict=True, reason=(
            f"the paper: {PAPER} Computed: {name} at {lbf} lbf holds {hold / KNOT:.2f} knots "
            f"steady (at 10,000 lbf {designs[name, 10000].gust_hold['y']['speed'] / KNOT:.2f})"
        )))  # fmt: skip
    steady = d.steady_gust(1, GUST)
    assert hold >= GUST
    assert steady["held"] and steady["largest_limit_fraction"] <= 1.0


@pytest.mark.parametrize("name", VEHICLES)
def test_steady_hold_grows_with_payload_as_fig4(name):
    """Fig. 4: the steady lateral velocity balanced falls with the buoyancy ratio (default
    Bryson design): none at 0 lbf, then roughly as the square root of the rotor thrust."""
    full = load_vehicle(name)
    holds = []
    for lbf in (0, 2500, 5000, 7500, 10000):
        a = analyze(load_vehicle(name, f"{lbf} lbf"))
        holds.append(design_station_keeping(a, DEFAULTS, full).gust_hold["y"]["speed"])
    assert holds[0] == 0.0
    assert np.all(np.diff(holds) > 0.0)
    assert holds[2] / holds[4] == pytest.approx(np.sqrt(0.5), rel=0.1)


def test_nonlinear_closed_loop_in_the_discrete_gust_agrees_with_the_linear(designs):
    """Trirotor at 5000 lbf, gust-limited design, the lateral discrete gust flown 120 s on
    the nonlinear 6-DOF model, at the paper's 6.5 knots and at 0.1 knot (one batch).

    Measured at 6.5 knots: lateral drift 46.1 m nonlinear vs 46.2 m linear (largest
    difference 0.14 m, 0.3 % of the peak), sway velocity 0.25 %, roll 1.3 %, peak share
    of a limit 0.983 both; the heading differs (peak 0.80 deg nonlinear vs 1.85 deg
    linear), a finite-amplitude effect: its largest difference is 8.6 % of the peak at
    1 knot, 1.4 % at 0.1 knot, 0.7 % at 0.01 knot (lateral drift, sway and roll 0.1-0.2 %
    at each). The nonlinear model also moves north by 1.2-1.5 % of the lateral drift at
    every amplitude (0.01 m at 0.1 knot), which the linear model does not (2e-7 m)."""
    from hoverlta.analysis.control_simulation import nonlinear_closed_loop

    d = designs["trirotor", 5000]
    dt = float(min(0.1, 0.5 / np.max(np.abs(d.poles))))
    n_t = int(round(120.0 / dt)) + 1
    t = np.arange(n_t) * dt
    wind = np.concatenate([gust_history(t, 0.0, 40.0, np.array([0.0, v, 0.0]))
                           for v in (GUST, 0.1 * KNOT)])  # fmt: skip
    run = nonlinear_closed_loop(d, wind, dt, n_t, calibration_vehicle=load_vehicle("trirotor"),
                                rotor_nodes=8)  # fmt: skip
    checks = [  # (run, state, largest difference over the linear peak)
        (0, "y", 0.01), (0, "v_DC", 0.01), (0, "phi", 0.03),
        (1, "y", 0.01), (1, "v_DC", 0.01), (1, "phi", 0.01), (1, "psi", 0.02),
    ]  # fmt: skip
    for b, s, share in checks:
        linear = d.wind_response(wind[b], dt)
        i = STATES.index(s)
        peak = np.max(np.abs(linear[:, i]))
        assert np.max(np.abs(run.design_states[b, :, i] - linear[:, i])) <= share * peak, (b, s)
    linear = d.wind_response(wind[0], dt)
    assert np.max(np.abs(linear[:, STATES.index("y")])) > 40.0  # it was moved [m]
    deflection = -(linear @ d.K.T) @ d.inputs.weights.T
    share_linear = np.max(np.abs(deflection) / d.inputs.rotor_limits)
    assert run.limit_fraction[0].max() == pytest.approx(share_linear, abs=0.01)
    assert run.limit_fraction.max() <= 1.0 and not run.saturated.any()


def test_spec_fields_are_validated_with_their_paths():
    spec = parse_control_spec({"design": {"bandwidth": "gust_limited"},
                               "gust": {"discrete_duration": "1 min"}})  # fmt: skip
    assert spec.bandwidth == "gust_limited" and spec.discrete_duration == 60.0
    assert DEFAULTS.bandwidth == "bryson" and DEFAULTS.discrete_duration == 40.0
    with pytest.raises(ControlSpecError) as err:
        parse_control_spec({"design": {"bandwidth": "fast"},
                            "gust": {"discrete_duration": "40 m"}})  # fmt: skip
    paths = {p.path for p in err.value.problems}
    assert paths == {"design.bandwidth", "gust.discrete_duration"}


@pytest.mark.parametrize("lbf", [0, 5000])
def test_modes_list_every_pole_once_and_name_the_left_out_states(designs, lbf):
    d = designs["trirotor", lbf]
    modes = d.modes()
    count = sum(m["multiplicity"] * (2 if m["eigenvalue"][1] > 0 else 1) for m in modes)
    assert count == d.A.shape[0]
    listed = [complex(*m["eigenvalue"]) for m in modes for _ in range(m["multiplicity"])]
    poles = [p for p in d.poles if p.imag >= -1e-12]  # real poles and upper half-plane
    key = lambda z: (round(z.real, 9), round(z.imag, 9))  # noqa: E731
    np.testing.assert_allclose(sorted(listed, key=key), sorted(poles, key=key), atol=1e-9)
    left = [m for m in modes if not m["controlled"]]
    if lbf == 0:  # one entry: the six horizontal states' pole at 0, all of them named
        assert len(left) == 1 and left[0]["multiplicity"] == len(d.dropped_index)
        assert left[0]["dominant_state"] == ", ".join(STATES[j] for j in d.dropped_index)
        assert set(left[0]["dominant_state"].split(", ")) == set(HORIZONTAL_STATES)
    else:
        assert left == [] and {m["dominant_state"] for m in modes} >= {"x", "y", "psi", "h"}


@pytest.mark.parametrize("lbf", [0, 5000])
def test_gains_of_the_partial_and_gust_limited_designs_equal_python_control_lqr(designs, lbf):
    """The exported K: python-control's lqr on the exported A, B, Q, R restricted to the
    states designed on (all of them above 0 lbf), zero gains on the states left out."""
    import control

    d = designs["trirotor", lbf]
    data = d.to_dict(responses=False)
    a, b, q, r, k = (np.array(data[key]) for key in ("A", "B", "Q", "R", "K"))
    q, r = (np.diag(m) if m.ndim == 1 else m for m in (q, r))  # diagonal weights as vectors
    kept, left = d.kept_index, d.dropped_index
    assert (left.size > 0) == (lbf == 0)
    ref, _, _ = control.lqr(a[np.ix_(kept, kept)], b[kept], q[np.ix_(kept, kept)], r)
    np.testing.assert_allclose(k[:, kept], ref, rtol=1e-6, atol=1e-9 * np.abs(ref).max())
    assert np.all(k[:, left] == 0.0)
    assert d.bandwidth < 1.0 or lbf == 0  # the gust-limited search did scale the weights
