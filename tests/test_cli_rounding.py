"""No rounding noise in the trim tables: a torque-trim cyclic that is zero is printed as 0.

The noise (``-1e-16 deg`` on the trirotor's tail, ``+-6e-18 rad`` on the birotor) came
from computations whose exact result is zero: the torques of a counter-rotating pair
cancel, and a rotor on the centre line of a trirotor gives no yaw moment. The core
returns that zero (:func:`hoverlta.core.trim.torque_trim_cyclic`), so the JSON, the
``analyze`` table and the report agree.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.cli.main import app
from hoverlta.core.trim import torque_trim_cyclic
from hoverlta.model.loader import load_vehicle
from hoverlta.report.vehicle_sections import trim as report_trim

runner = CliRunner()
EXPONENT = re.compile(r"\de-\d")


def _constraints(x, y, z, t, q, b1):
    """Net X force, pitching moment and yaw moment left over [N, N m, N m]."""
    f = t * b1
    return np.array([f.sum(), (z * f).sum(), -(y * f).sum() + q.sum()])


def test_symmetric_pair_gets_exactly_zero_cyclic(rng):
    for _ in range(20):
        y0, z0 = rng.uniform(3, 20), rng.uniform(-5, 5)
        x = np.array([0.0, 0.0])
        y = np.array([-y0, y0])
        z = np.array([z0, z0])
        t = np.full(2, rng.uniform(1e3, 5e4)) * (1 + np.array([0.0, 4e-16]))  # a few ulp apart
        q = rng.uniform(1e3, 2e4) * np.array([1.0, -(1 + 2e-16)])  # cancel to rounding
        b1 = torque_trim_cyclic(x, y, z, t, q)
        assert np.all(b1 == 0.0) and not np.any(np.signbit(b1))


def test_centre_line_rotor_of_a_trirotor_gets_exactly_zero(rng):
    for _ in range(20):
        yf = rng.uniform(5, 20)
        x = np.array([rng.uniform(5, 30)] * 2 + [rng.uniform(-80, -20)])
        y = np.array([-yf, yf, 0.0])
        z = np.array([2.6, 2.6, rng.uniform(-9, -1)])
        t = np.array([1.0, 1.0 + 7e-16, rng.uniform(0.3, 0.9)]) * rng.uniform(1e4, 2e4)
        q = np.array([1.0, -1.0, 1.0]) * rng.uniform(1e3, 5e3, 3)
        b1 = torque_trim_cyclic(x, y, z, t, q)
        assert b1[2] == 0.0
        np.testing.assert_allclose(b1[0], -b1[1], rtol=1e-12)
        assert np.all(np.abs(_constraints(x, y, z, t, q, b1)) <= 1e-9 * np.abs(q).sum())


def test_general_layout_equals_the_least_norm_solution(rng):
    """Any other layout: lstsq's minimum-norm solution, and a small real torque is kept."""
    for n in (3, 4, 6):
        x, y, z = rng.uniform(-50, 50, n), rng.uniform(-20, 20, n), rng.uniform(-8, 8, n)
        t = rng.uniform(1e3, 3e4, n)
        for imbalance in (1.0, 1e-6):
            q = rng.uniform(1e3, 2e4, n) * np.where(np.arange(n) % 2, -1.0, 1.0)
            q[0] -= q.sum() - imbalance * np.abs(q).sum()  # the net torque: that fraction
            a = np.stack([t, z * t, -y * t])
            ref, *_ = np.linalg.lstsq(a, np.array([0.0, 0.0, -q.sum()]), rcond=None)
            b1 = torque_trim_cyclic(x, y, z, t, q)
            np.testing.assert_allclose(b1, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
            assert np.any(b1 != 0.0)


@pytest.mark.parametrize("name", ["birotor", "trirotor", "quadrotor"])
def test_analyze_and_report_print_zero_cyclic_without_noise(name):
    r = runner.invoke(app, ["analyze", name], env={"COLUMNS": "200"})
    assert r.exit_code == 0, r.output
    trim_rows = r.output.split("Trim", 1)[1].split("Stability derivatives", 1)[0]
    assert not EXPONENT.search(trim_rows), trim_rows
    j = runner.invoke(app, ["analyze", name, "--format", "json"])
    cyclic = [row["longitudinal_cyclic"] for row in json.loads(j.output)["trim"]]
    html = report_trim(analyze(load_vehicle(name)), "us")
    assert not EXPONENT.search(html), html
    if name == "trirotor":  # equal and opposite on the front rotors, none on the tail
        assert cyclic[2] == 0.0 and cyclic[0] == pytest.approx(-cyclic[1], rel=1e-12)
        assert cyclic[0] != 0.0
        assert re.search(r"tail\s*│[^\n]*│\s+0 deg\s*│", trim_rows), trim_rows
    else:  # the torques of each counter-rotating pair cancel
        assert cyclic == [0.0] * len(cyclic)
        assert html.count(">0 deg<") == len(cyclic), html
