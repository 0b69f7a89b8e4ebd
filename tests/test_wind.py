"""Wind kernels (hoverlta.core.wind): the Dryden forms, the 1-cosine gust, seeds.

The turbulence is checked against the standard's forms by two independent
routes: the sample autocorrelation against the closed-form autocorrelation, and
the averaged periodogram against the power spectral density (whose integral is
checked to be the variance). The sampling tolerances are several standard
errors of the estimators for the record lengths used.
"""

import numpy as np
import pytest

from hoverlta.core import constants, wind

# a correlation time L / V of 1 s sampled every 0.1 s: 400 correlation times per run
DT, N_T, SEEDS = 0.1, 4000, np.arange(100, 300)
V, L = 20.0, 20.0


@pytest.fixture(scope="module")
def record():
    p = wind.DrydenParameters(*(np.array(x) for x in (2.0, 1.5, 1.0, L, L, L)))
    x = wind.dryden_turbulence(p, V, 0.0, DT, N_T, SEEDS)  # heading 0: u north, v east
    return p, x


def _autocorrelation(x: np.ndarray, lags: np.ndarray) -> np.ndarray:
    return np.array([np.mean(x[:, : x.shape[1] - k] * x[:, k:]) for k in lags])


def test_variances_match_the_intensities(record):
    p, x = record
    for j, sigma in enumerate((p.sigma_u, p.sigma_v, p.sigma_w)):
        assert np.var(x[:, :, j]) == pytest.approx(float(sigma) ** 2, rel=0.03)
    assert np.abs(x.mean(axis=(0, 1))).max() < 0.03 * 2.0


def test_autocorrelations_match_the_dryden_forms(record):
    p, x = record
    lags = np.arange(0, 31, 3)  # 0 to 3 correlation times
    for j, (c, sigma) in enumerate(zip("uvw", (p.sigma_u, p.sigma_v, p.sigma_w), strict=True)):
        sample = _autocorrelation(x[:, :, j], lags)
        exact = wind.dryden_autocorrelation(c, sigma, L, V * DT * lags)
        assert np.abs(sample - exact).max() < 0.03 * float(sigma) ** 2, c
    # the lateral form dips below zero beyond two scales (1 - xi/2L): the second-order filter
    v = _autocorrelation(x[:, :, 1], np.array([30]))[0]
    assert v < -0.02 * float(p.sigma_v) ** 2


def test_spectra_match_the_dryden_psd(record):
    p, x = record
    n = x.shape[1]
    omega = 2 * np.pi * np.fft.rfftfreq(n, DT)
    # one-sided periodogram [(m/s)^2 / (rad/s)], averaged over the runs
    spec = np.abs(np.fft.rfft(x - x.mean(axis=1, keepdims=True), axis=1)) ** 2
    spec = spec.mean(axis=0) * 2 * DT / (2 * np.pi * n)
    bands = [(0.05, 0.2), (0.2, 0.5), (0.5, 1.0), (1.0, 2.0), (2.0, 4.0)]  # [rad/s], T = 1 s
    for j, (c, sigma) in enumerate(zip("uvw", (p.sigma_u, p.sigma_v, p.sigma_w), strict=True)):
        exact = wind.dryden_psd(c, sigma, L, V, omega)
        for lo, hi in bands:
            sel = (omega >= lo) & (omega < hi)
            assert spec[sel, j].mean() == pytest.approx(exact[sel].mean(), rel=0.08), (c, lo)


def test_psd_integrates_to_the_variance():
    omega = np.linspace(0.0, 2e4, 2_000_001)
    for c in "uvw":
        psd = wind.dryden_psd(c, 1.7, 50.0, 5.0, omega)
        integral = np.sum((psd[1:] + psd[:-1]) / 2 * np.diff(omega))
        assert integral == pytest.approx(1.7**2, rel=2e-3), c


def test_axes_follow_the_mean_wind():
    """u is along the wind's heading, v 90 deg clockwise of it, w down."""
    p = wind.DrydenParameters(*(np.array(x) for x in (1.0, 0.0, 0.0, 50.0, 50.0, 50.0)))
    x = wind.dryden_turbulence(p, 5.0, np.radians(90.0), 0.2, 500, [1])  # toward the east
    assert np.abs(x[0, :, 0]).max() < 1e-12 and np.abs(x[0, :, 1]).max() > 0.5
    p = wind.DrydenParameters(*(np.array(x) for x in (0.0, 1.0, 0.0, 50.0, 50.0, 50.0)))
    x = wind.dryden_turbulence(p, 5.0, np.radians(90.0), 0.2, 500, [1])
    assert np.abs(x[0, :, 1]).max() < 1e-12 and np.abs(x[0, :, 0]).max() > 0.5  # v: south/north


def test_seeds_reproducible_and_independent():
    p = wind.dryden_low_altitude(50.0, wind.TURBULENCE_LEVELS["moderate"])
    batch = wind.dryden_turbulence(p, 8.0, 0.4, 0.05, 3000, [5, 6, 7])
    alone = wind.dryden_turbulence(p, 8.0, 0.4, 0.05, 3000, [6])
    np.testing.assert_array_equal(alone[0], batch[1])  # a run depends on its own seed only
    # drawn in pieces of 7 samples: the same numbers
    pieces = list(wind.dryden_chunks(p, 8.0, 0.4, 0.05, 3000, [5, 6, 7], rows=7))
    assert {x.shape[1] for x in pieces[:-1]} == {7}
    np.testing.assert_array_equal(np.concatenate(pieces, axis=1), batch)
    # different seeds: uncorrelated (|r| well below the ~0.1 of 3000 correlated samples)
    a, b = batch[0, :, 2], batch[2, :, 2]
    assert abs(np.corrcoef(a, b)[0, 1]) < 0.25
    assert not np.array_equal(batch[0], batch[2])


def test_low_altitude_scales_and_intensities():
    ft, kt = constants.FT, constants.KNOT
    p = wind.dryden_low_altitude(1000 * ft, 30 * kt)
    # at 1000 ft the forms meet: L_u = L_v = L_w = 1000 ft, sigma_u = sigma_v = sigma_w
    assert float(p.L_u) == pytest.approx(1000 * ft, rel=1e-12)
    assert float(p.L_w) == pytest.approx(1000 * ft, rel=1e-12)
    assert float(p.sigma_u) == pytest.approx(float(p.sigma_w), rel=1e-12)
    p = wind.dryden_low_altitude(100 * ft, 30 * kt)
    f = 0.177 + 0.000823 * 100
    assert float(p.sigma_w) == pytest.approx(3 * kt, rel=1e-12)
    assert float(p.sigma_u) == pytest.approx(3 * kt / f**0.4, rel=1e-12)
    assert float(p.L_u) == pytest.approx(100 / f**1.2 * ft, rel=1e-12)
    # below 10 ft the 10-ft scales
    assert float(wind.dryden_low_altitude(0.5, 1.0).L_w) == pytest.approx(10 * ft)
    with pytest.raises(ValueError, match="1000 ft"):
        wind.dryden_low_altitude(400.0, 1.0)
    # log profile: W_20 at 20 ft
    assert float(wind.log_profile_speed(7.0, 20 * ft)) == pytest.approx(7.0, rel=1e-12)


def test_one_minus_cosine_gust_peak_and_duration():
    t = np.arange(0.0, 60.0 + 1e-9, 0.25)
    peak = wind.steady_wind_vector(3.0, np.radians(90.0))  # from the east: blows west
    assert peak == pytest.approx([0.0, -3.0, 0.0], abs=1e-12)
    g = wind.gust_history(t, 10.0, 20.0, peak)[0]
    assert g.shape == (t.size, 3)
    k = np.flatnonzero(np.abs(g[:, 1]) > 0)
    assert t[k[0]] == 10.25 and t[k[-1]] == 29.75  # zero at its start and end (10 s, 30 s)
    assert g[t == 20.0, 1][0] == pytest.approx(-3.0, abs=1e-15)  # the peak, at the middle
    assert np.abs(g[:, 1]).max() == pytest.approx(3.0, abs=1e-15)
    assert g[t == 15.0, 1][0] == pytest.approx(-1.5, abs=1e-12)  # half way up: half
    # held: flat at the peak for 'hold' seconds, then the mirror image
    h = wind.gust_history(t, 10.0, 20.0, peak, hold=15.0)[0, :, 1]
    assert np.all(h[(t >= 20.0) & (t <= 35.0)] == -3.0)
    np.testing.assert_allclose(h[(t >= 35.0) & (t <= 45.0)][::-1], h[(t >= 10.0) & (t <= 20.0)],
                               atol=1e-12)  # fmt: skip
    assert np.all(h[t >= 45.0] == 0.0)
    with pytest.raises(ValueError, match="positive duration"):
        wind.gust_history(t, 0.0, 0.0, peak)
