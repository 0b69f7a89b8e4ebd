"""The least-norm thrust trim (core.trim.thrust_distribution) against the pseudo-inverse."""

import numpy as np
import pytest

from hoverlta.core.trim import thrust_distribution


def _pinv_trim(x, y, load, moment, active):
    """Reference: least-norm solution by numpy's SVD pseudo-inverse, per vehicle."""
    n, m = x.shape
    out, ok = np.zeros((n, m)), np.zeros(m, dtype=bool)
    for k in range(m):
        act = active[:, k].astype(float)
        span = max(np.abs(x[:, k]).max(), np.abs(y[:, k]).max(), 1e-12)
        a = np.stack([act, x[:, k] / span, y[:, k] / span])
        b = np.array([load[k], moment[k] / span, 0.0])
        t = np.linalg.pinv(a, rcond=1e-10) @ b
        out[:, k] = t
        ok[k] = np.max(np.abs(a @ t - b)) / max(abs(b[0]), abs(b[1]), 1e-300) < 1e-9
    return out, ok


@pytest.mark.parametrize("n", [2, 3, 4, 6])
def test_equals_the_pseudo_inverse(n):
    """Two methods: Gram-Schmidt on the rows against the SVD pseudo-inverse, on random
    layouts (some collinear, some padded with inactive rotors, some untrimmable)."""
    rng = np.random.default_rng(n)
    m = 400
    x = rng.uniform(-60, 60, (n, m))
    y = rng.uniform(-40, 40, (n, m))
    y[:, : m // 4] = 0.0  # all on the centre line: the y row vanishes
    x[:, m // 4 : m // 2] = 0.0  # all abeam the CG: the x row vanishes
    active = np.ones((n, m), dtype=bool)
    active[-1, m // 2 : 3 * m // 4] = n > 2  # padding
    x, y = np.where(active, x, 0.0), np.where(active, y, 0.0)
    load = rng.uniform(-1e4, 5e4, m)
    moment = np.where(rng.uniform(size=m) < 0.7, 0.0, rng.uniform(-1e5, 1e5, m))
    got = thrust_distribution(x, y, load, moment, active=active)
    want, ok = _pinv_trim(x, y, load, moment, active)
    np.testing.assert_array_equal(got.feasible, ok)
    assert np.count_nonzero(ok) > m // 10 and np.count_nonzero(~ok) > 0  # both cases occur
    scale = np.maximum(np.abs(load), 1.0)
    np.testing.assert_allclose(got.thrust[:, ok], want[:, ok], rtol=1e-10, atol=1e-10 * scale.max())
    assert np.all(got.thrust[~active] == 0.0)


def test_one_vehicle_without_batch():
    """1-D rotor arrays (one vehicle): the quadrotor's least-norm split."""
    x = np.array([51.5, 51.5, -32.5, -32.5])
    y = np.array([-30.0, 30.0, -30.0, 30.0])
    t = thrust_distribution(x, y, 10000.0)
    assert t.thrust.shape == (4,) and bool(t.feasible)
    assert t.thrust.sum() == pytest.approx(10000.0, rel=1e-14)
    assert (x * t.thrust).sum() == pytest.approx(0.0, abs=1e-9)
    np.testing.assert_allclose(t.thrust, [1934.5, 1934.5, 3065.5, 3065.5], atol=0.1)
