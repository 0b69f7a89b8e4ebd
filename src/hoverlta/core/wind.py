"""Wind for the nonlinear simulation: steady wind, 1-cosine gusts and Dryden turbulence.

Every function returns earth-axis (north, east, down: NED) wind velocities [m/s]
with a leading batch dimension, ``(B, n_t, 3)`` at the sample times ``t_k = k
dt``; the wind is uniform over the vehicle (no gust gradients). SI throughout,
angles in radians. The equations and their sources are in docs/simulation.md.

Steady wind
    ``speed`` horizontally, blowing *from* the compass direction
    ``direction_from`` (0 from the north, pi/2 from the east), and ``vertical``
    upward (an updraft): ``V = (-speed cos(chi), -speed sin(chi), -vertical)``.

Discrete gust (MIL-F-8785C 3.7.4, the 1-cosine shape)
    ``V(t) = V_m (1 - cos(pi (t - t_0) / T_r)) / 2`` while it rises
    (``t_0 <= t <= t_0 + T_r``, ``T_r`` half the gust duration), held at ``V_m``
    for ``hold`` seconds, then falling by the mirror image; zero elsewhere. The
    standard's gust is ``hold = 0``: ``2 T_r`` long, peak ``V_m`` at its middle.

Dryden turbulence, low altitude (MIL-F-8785C 3.7.2.1 and 3.7.3; MIL-HDBK-1797
Appendix A, 4.9.2 "low altitude", below 1000 ft)
    With the altitude ``h`` and the wind speed ``W_20`` at 20 ft, both in feet
    and ft/s in the standard's formulas (converted here)::

        L_w = h,   L_u = L_v = h / (0.177 + 0.000823 h)^1.2          [ft]
        sigma_w = 0.1 W_20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4

    ``W_20`` is 15, 30 and 45 knots for light, moderate and severe turbulence;
    ``h`` is held at 10 ft or more (the standard's lower limit). The components
    are along the mean wind (u), across it to the right (v) and down (w). Their
    spectra in the spatial frequency ``Omega`` [rad/m] are::

        Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (L_u Omega)^2)
        Phi_v = sigma_v^2 (L_v / pi) (1 + 3 (L_v Omega)^2) / (1 + (L_v Omega)^2)^2

    (``Phi_w`` as ``Phi_v`` with ``L_w``, ``sigma_w``), so that the
    autocorrelations are ``R_u(xi) = sigma_u^2 exp(-xi/L_u)`` and ``R_v(xi) =
    sigma_v^2 (1 - xi / (2 L_v)) exp(-xi / L_v)`` at a separation ``xi`` [m].

Frozen turbulence in hover
    The standard turns space into time with the airspeed, ``xi = V tau``. A
    hovering vehicle has almost none; the turbulence is carried past it by the
    mean wind, so the convection speed is the mean wind speed at the vehicle
    (Taylor's frozen-turbulence hypothesis), at least
    :data:`MIN_CONVECTION_SPEED`: below it the correlation times ``L / V``
    would grow without bound in a calm that the turbulence level contradicts.

Exact discretisation
    Each component is a stationary Gauss-Markov process sampled every ``dt``.
    ``u`` is first order: ``u_(k+1) = a u_k + sigma_u sqrt(1 - a^2) n_k`` with
    ``a = exp(-dt V / L_u)``. ``v`` and ``w`` are the second-order shaping
    filter ``(1 + sqrt(3) T s) / (1 + T s)^2`` (``T = L / V``) in the states
    ``x_1 = n / (1 + T s)``, ``x_2 = x_1 / (1 + T s)``, output ``y = sigma
    (sqrt(3) x_1 + (1 - sqrt(3)) x_2)``. Scaled to a unit output variance, their
    stationary covariance is ``P = [[1/2, 1/4], [1/4, 1/4]]`` and their
    transition over a step ``Phi = exp(-b) [[1, 0], [b, 1]]`` (``b = dt / T``),
    so the step's noise has the covariance ``Q = P - Phi P Phi^T`` exactly, and
    the first sample is drawn from ``P``: the sampled sequence has the Dryden
    autocorrelation at every lag ``k dt``, from the first sample on, for any
    step (no white-noise bandwidth or Euler step enters).

Seeds
    Run ``b`` draws its normals from ``numpy.random.default_rng(seeds[b])``
    (``(n_t, 5)``: row 0 the initial states, then one row per step), so a run's
    turbulence depends on its seed alone, not on the other runs of the batch.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.constants import FT, KNOT

__all__ = [
    "FT",
    "KNOT",
    "MAX_ALTITUDE_LOW",
    "MIN_ALTITUDE",
    "MIN_CONVECTION_SPEED",
    "TURBULENCE_LEVELS",
    "DrydenParameters",
    "dryden_autocorrelation",
    "dryden_chunks",
    "dryden_low_altitude",
    "dryden_psd",
    "dryden_turbulence",
    "gust_history",
    "log_profile_speed",
    "steady_wind_vector",
]

FloatArray = NDArray[np.float64]


#: Wind speed at 20 ft of the standard's turbulence levels [m/s] (MIL-F-8785C Fig. 10:
#: light 15 knots, moderate 30, severe 45).
TURBULENCE_LEVELS: dict[str, float] = {
    "light": 15.0 * KNOT,
    "moderate": 30.0 * KNOT,
    "severe": 45.0 * KNOT,
}

#: Lowest altitude of the low-altitude forms [m] (10 ft); below it the scales of 10 ft are used.
MIN_ALTITUDE = 10.0 * FT
#: Highest altitude of the low-altitude forms [m] (1000 ft).
MAX_ALTITUDE_LOW = 1000.0 * FT
#: Least convection speed of frozen turbulence past a hovering vehicle [m/s].
MIN_CONVECTION_SPEED = 1.0
#: Surface roughness length of the standard's wind profile (Category C, 0.15 ft) [m].
ROUGHNESS_LENGTH = 0.15 * FT

_SQRT3 = np.sqrt(3.0)
_C2 = np.array([_SQRT3, 1.0 - _SQRT3])  # output of the second-order filter's states
_P2 = np.array([[0.5, 0.25], [0.25, 0.25]])  # its stationary covariance (unit output variance)
_CHUNK = 2**21  # normals drawn at once [-] (bounds the memory of long batched runs)


def steady_wind_vector(speed: ArrayLike, direction_from: ArrayLike,
                       vertical: ArrayLike = 0.0) -> FloatArray:  # fmt: skip
    """Earth-axis (NED) velocity of a steady wind [m/s].

    Parameters
    ----------
    speed : array_like
        Horizontal wind speed [m/s].
    direction_from : array_like
        Compass direction the wind blows from [rad] (0: from the north, pi/2: from the east).
    vertical : array_like
        Upward wind speed (an updraft) [m/s].

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        North, east and down components [m/s].
    """
    speed, chi, up = np.broadcast_arrays(*(np.asarray(a, dtype=float)
                                           for a in (speed, direction_from, vertical)))  # fmt: skip
    return np.stack([-speed * np.cos(chi), -speed * np.sin(chi), -up], axis=-1)


def gust_history(t: ArrayLike, start: ArrayLike, duration: ArrayLike, peak: ArrayLike,
                 hold: ArrayLike = 0.0) -> FloatArray:  # fmt: skip
    """A 1-cosine gust (MIL-F-8785C 3.7.4) sampled at ``t``, optionally held at its peak.

    Parameters
    ----------
    t : array_like, shape (n_t,)
        Sample times [s].
    start : array_like, shape (B,) or ()
        Time the gust begins [s].
    duration : array_like, shape (B,) or ()
        Rise plus fall time, ``2 T_r`` [s] (positive).
    peak : array_like, shape (B, 3) or (3,)
        Earth-axis (NED) wind velocity at the gust's peak [m/s].
    hold : array_like, shape (B,) or ()
        Time held at the peak between the rise and the fall [s] (0: the standard's gust).

    Returns
    -------
    numpy.ndarray, shape (B, n_t, 3)
        Gust velocity [m/s]; B is 1 when every argument is a scalar or (3,).

    Raises
    ------
    ValueError
        A duration that is not positive, a negative hold, or values that are not finite.
    """
    t = np.asarray(t, dtype=float)
    start, duration, hold = (np.atleast_1d(np.asarray(a, dtype=float))
                             for a in (start, duration, hold))  # fmt: skip
    peak = np.atleast_2d(np.asarray(peak, dtype=float))
    if not (np.all(duration > 0) and np.all(hold >= 0)):
        raise ValueError("a gust needs a positive duration and a hold of at least 0")
    if not all(np.all(np.isfinite(a)) for a in (t, start, duration, hold, peak)):
        raise ValueError("gust times and velocities must be finite")
    rise = 0.5 * duration[:, None]
    s = t[None, :] - start[:, None]  # time since the gust began (B, n_t)
    fall_start = rise + hold[:, None]
    # shape: the rise, a plateau, the mirror image of the rise; 0 before and after
    up = 0.5 * (1.0 - np.cos(np.pi * np.clip(s, 0.0, rise) / rise))
    down = 0.5 * (1.0 - np.cos(np.pi * np.clip(fall_start + rise - s, 0.0, rise) / rise))
    shape = np.where(s <= fall_start, up, down)
    shape = np.where((s < 0.0) | (s > fall_start + rise), 0.0, shape)
    return shape[..., None] * peak[:, None, :]


@dataclass(frozen=True)
class DrydenParameters:
    """Intensities and length scales of Dryden turbulence (arrays of one shape).

    Attributes
    ----------
    sigma_u, sigma_v, sigma_w : numpy.ndarray
        Root-mean-square turbulence along the mean wind, across it and vertically [m/s].
    L_u, L_v, L_w : numpy.ndarray
        Length scales [m].
    """

    sigma_u: FloatArray
    sigma_v: FloatArray
    sigma_w: FloatArray
    L_u: FloatArray
    L_v: FloatArray
    L_w: FloatArray


def dryden_low_altitude(altitude: ArrayLike, wind_speed_20ft: ArrayLike) -> DrydenParameters:
    """Low-altitude Dryden intensities and scales (MIL-F-8785C 3.7.2.1, 3.7.3).

    Parameters
    ----------
    altitude : array_like
        Height above the ground [m], at most :data:`MAX_ALTITUDE_LOW`; below
        :data:`MIN_ALTITUDE` the scales of that altitude are used.
    wind_speed_20ft : array_like
        Mean wind speed at 20 ft [m/s] (:data:`TURBULENCE_LEVELS`: 7.7, 15.4 and 23.2 m/s).

    Returns
    -------
    DrydenParameters

    Raises
    ------
    ValueError
        An altitude above 1000 ft, a negative wind speed, or values that are not finite.
    """
    h_m = np.asarray(altitude, dtype=float)
    w20 = np.asarray(wind_speed_20ft, dtype=float)
    if not (np.all(np.isfinite(h_m)) and np.all(np.isfinite(w20))):
        raise ValueError("altitude and wind speed must be finite")
    if np.any(h_m > MAX_ALTITUDE_LOW * (1 + 1e-12)):
        raise ValueError(f"the low-altitude Dryden forms hold up to {MAX_ALTITUDE_LOW:g} m "
                         "(1000 ft)")  # fmt: skip
    if np.any(w20 < 0):
        raise ValueError("the wind speed at 20 ft must not be negative")
    h = np.maximum(h_m, MIN_ALTITUDE) / FT  # the standard's formulas are in feet
    f = 0.177 + 0.000823 * h
    L_w = h * FT
    L_uv = h / f**1.2 * FT
    sigma_w = 0.1 * w20
    sigma_uv = sigma_w / f**0.4
    sigma_w, sigma_uv, L_w, L_uv = np.broadcast_arrays(sigma_w, sigma_uv, L_w, L_uv)
    return DrydenParameters(sigma_u=sigma_uv, sigma_v=sigma_uv.copy(), sigma_w=sigma_w,
                            L_u=L_uv, L_v=L_uv.copy(), L_w=L_w)  # fmt: skip


def log_profile_speed(wind_speed_20ft: ArrayLike, altitude: ArrayLike) -> FloatArray:
    """Mean wind speed at ``altitude`` from the one at 20 ft (MIL-F-8785C 3.7.2.1, Category C).

    ``W(h) = W_20 ln(h / z_0) / ln(20 ft / z_0)`` with ``z_0 = 0.15 ft``.

    Parameters
    ----------
    wind_speed_20ft : array_like
        Mean wind speed at 20 ft [m/s].
    altitude : array_like
        Height above the ground [m] (held at :data:`MIN_ALTITUDE` or more).

    Returns
    -------
    numpy.ndarray
        Mean wind speed [m/s].
    """
    h = np.maximum(np.asarray(altitude, dtype=float), MIN_ALTITUDE)
    return np.asarray(wind_speed_20ft, dtype=float) * (
        np.log(h / ROUGHNESS_LENGTH) / np.log(20.0 * FT / ROUGHNESS_LENGTH))


def dryden_autocorrelation(component: str, sigma: ArrayLike, L: ArrayLike,
                           separation: ArrayLike) -> FloatArray:  # fmt: skip
    """Dryden autocorrelation of one component at a separation [m^2/s^2].

    Parameters
    ----------
    component : {"u", "v", "w"}
    sigma : array_like
        Intensity [m/s].
    L : array_like
        Length scale [m].
    separation : array_like
        Distance ``V tau`` [m].
    """
    x = np.abs(np.asarray(separation, dtype=float)) / np.asarray(L, dtype=float)
    s2 = np.asarray(sigma, dtype=float) ** 2
    if component == "u":
        return s2 * np.exp(-x)
    if component in ("v", "w"):
        return s2 * (1.0 - 0.5 * x) * np.exp(-x)
    raise ValueError(f"component must be 'u', 'v' or 'w', got {component!r}")


def dryden_psd(component: str, sigma: ArrayLike, L: ArrayLike, speed: ArrayLike,
               omega: ArrayLike) -> FloatArray:  # fmt: skip
    """One-sided Dryden power spectral density in time frequency [(m/s)^2 / (rad/s)].

    ``Phi(omega) = Phi(Omega) / V`` with ``Omega = omega / V``, so that the
    integral over ``omega`` from 0 to infinity is ``sigma^2``.

    Parameters
    ----------
    component : {"u", "v", "w"}
    sigma : array_like
        Intensity [m/s].
    L : array_like
        Length scale [m].
    speed : array_like
        Convection speed [m/s].
    omega : array_like
        Angular frequency [rad/s].
    """
    V = np.asarray(speed, dtype=float)
    T = np.asarray(L, dtype=float) / V
    s2 = np.asarray(sigma, dtype=float) ** 2
    x2 = (T * np.asarray(omega, dtype=float)) ** 2
    if component == "u":
        return s2 * 2.0 * T / np.pi / (1.0 + x2)
    if component in ("v", "w"):
        return s2 * T / np.pi * (1.0 + 3.0 * x2) / (1.0 + x2) ** 2
    raise ValueError(f"component must be 'u', 'v' or 'w', got {component!r}")


def _batch(a: ArrayLike, n: int, what: str) -> FloatArray:
    x = np.asarray(a, dtype=float)
    if x.ndim == 0:
        return np.full(n, float(x))
    if x.shape != (n,):
        raise ValueError(f"{what}: one value for all runs or one per run ({n}), got {x.shape}")
    return x


def dryden_turbulence(params: DrydenParameters, convection_speed: ArrayLike,
                      wind_heading: ArrayLike, dt: float, n_t: int,
                      seeds: ArrayLike) -> FloatArray:  # fmt: skip
    """Dryden turbulence time histories for several seeds at once, exactly discretised.

    Parameters
    ----------
    params : DrydenParameters
        Intensities and scales, scalars or one per run (B,).
    convection_speed : array_like, shape (B,) or ()
        Mean wind speed carrying the frozen turbulence past the vehicle [m/s];
        :data:`MIN_CONVECTION_SPEED` is used where it is less.
    wind_heading : array_like, shape (B,) or ()
        Compass direction the mean wind blows *toward* [rad]: the ``u``
        component's axis (``v`` is 90 deg clockwise from it, ``w`` down).
    dt : float
        Sample interval [s].
    n_t : int
        Number of samples, at ``0, dt, ..., (n_t - 1) dt``.
    seeds : array_like of int, shape (B,)
        One seed per run.

    Returns
    -------
    numpy.ndarray, shape (B, n_t, 3)
        Earth-axis (NED) turbulence velocity [m/s].

    Raises
    ------
    ValueError
        Bad shapes, a step or count that is not positive, or negative intensities.
    """
    return np.concatenate(list(dryden_chunks(params, convection_speed, wind_heading, dt, n_t,
                                             seeds)), axis=1)  # fmt: skip


def dryden_chunks(params: DrydenParameters, convection_speed: ArrayLike, wind_heading: ArrayLike,
                  dt: float, n_t: int, seeds: ArrayLike,
                  rows: int | None = None) -> Iterator[FloatArray]:  # fmt: skip
    """:func:`dryden_turbulence` in consecutive pieces of ``rows`` samples (bounded memory).

    Parameters
    ----------
    params, convection_speed, wind_heading, dt, n_t, seeds
        As :func:`dryden_turbulence` (checked here, before the first piece).
    rows : int, optional
        Samples per piece (default: about 2 million normals per piece).

    Returns
    -------
    iterator of numpy.ndarray, shape (B, rows, 3)
        The pieces in time order, the last one shorter; concatenated along axis 1
        they are :func:`dryden_turbulence`'s result, to the bit.
    """
    seeds = np.atleast_1d(np.asarray(seeds))
    if seeds.ndim != 1 or not np.issubdtype(seeds.dtype, np.integer):
        raise ValueError("seeds must be a 1-D array of integers")
    B = seeds.size
    if not (np.isfinite(dt) and dt > 0) or int(n_t) < 1:
        raise ValueError("dt must be positive and n_t at least 1")
    n_t = int(n_t)
    sig = [_batch(getattr(params, f"sigma_{c}"), B, f"sigma_{c}") for c in "uvw"]
    ell = [_batch(getattr(params, f"L_{c}"), B, f"L_{c}") for c in "uvw"]
    if any(np.any(~(s >= 0)) for s in sig) or any(np.any(~(x > 0)) for x in ell):
        raise ValueError("turbulence intensities must be >= 0 and length scales > 0")
    V = np.maximum(_batch(convection_speed, B, "convection_speed"), MIN_CONVECTION_SPEED)
    heading = _batch(wind_heading, B, "wind_heading")

    gens = [np.random.default_rng(int(s)) for s in seeds]
    # the 5 states: u, then x_1, x_2 of v and of w (each scaled to unit output variance);
    # one step is s' = diag * s + sub * (s shifted by one state) + G n (G lower triangular)
    a_u = np.exp(-dt * V / ell[0])
    e_v, e_w = np.exp(-dt * V / ell[1]), np.exp(-dt * V / ell[2])
    b_v, b_w = dt * V / ell[1] * e_v, dt * V / ell[2] * e_w
    zero = np.zeros(B)
    diag = np.stack([a_u, e_v, e_v, e_w, e_w], axis=1)
    sub = np.stack([zero, zero, b_v, zero, b_w], axis=1)
    step_g = np.zeros((B, 5, 5))
    step_g[:, 0, 0] = np.sqrt(1.0 - a_u**2)
    for i, (e, b) in ((1, (e_v, b_v)), (3, (e_w, b_w))):
        phi = np.zeros((B, 2, 2))
        phi[:, 0, 0] = phi[:, 1, 1] = e
        phi[:, 1, 0] = b
        step_g[:, i : i + 2, i : i + 2] = _chol2(_P2 - phi @ _P2 @ np.swapaxes(phi, 1, 2))
    first_g = np.zeros((B, 5, 5))  # the stationary distribution of the first sample
    first_g[:, 0, 0] = 1.0
    first_g[:, 1:3, 1:3] = first_g[:, 3:5, 3:5] = np.linalg.cholesky(_P2)

    if rows is None:
        rows = max(16, _CHUNK // (5 * B))
    if int(rows) < 1:
        raise ValueError("rows must be at least 1")
    c_h, s_h = np.cos(heading)[:, None], np.sin(heading)[:, None]
    scale = np.stack(sig, axis=1)[:, None, :]

    def pieces() -> Iterator[FloatArray]:
        s = np.zeros((B, 5))
        for k0 in range(0, n_t, int(rows)):
            m = min(int(rows), n_t - k0)
            noise = np.stack([g.standard_normal((m, 5)) for g in gens])  # (B, m, 5)
            drive = _lower_times(step_g, noise)
            if k0 == 0:
                drive[:, :1] = _lower_times(first_g, noise[:, :1])
            states = np.empty((B, m, 5))
            for k in range(m):
                if k0 + k == 0:
                    s = drive[:, 0]
                else:
                    s = diag * s + sub * np.roll(s, 1, axis=1) + drive[:, k]
                states[:, k] = s
            # elementwise (no matrix products): a run's numbers do not depend on the batch;
            # scaled to the intensities, then from the mean-wind axes to NED
            u = scale[..., 0] * states[..., 0]
            v = scale[..., 1] * (_C2[0] * states[..., 1] + _C2[1] * states[..., 2])
            w = scale[..., 2] * (_C2[0] * states[..., 3] + _C2[1] * states[..., 4])
            yield np.stack([u * c_h - v * s_h, u * s_h + v * c_h, w], axis=-1)

    return pieces()


def _lower_times(g: FloatArray, n: FloatArray) -> FloatArray:
    """``g @ n`` per run and step for the block lower-triangular ``g`` (B, 5, 5) of this
    module, ``n`` (B, m, 5), written out elementwise so that it is exact per run."""
    out = np.empty_like(n)
    out[..., 0] = g[:, None, 0, 0] * n[..., 0]
    for i in (1, 3):
        out[..., i] = g[:, None, i, i] * n[..., i]
        out[..., i + 1] = (g[:, None, i + 1, i] * n[..., i]
                           + g[:, None, i + 1, i + 1] * n[..., i + 1])
    return out


def _chol2(q: FloatArray) -> FloatArray:
    """Lower Cholesky factors of symmetric positive semi-definite 2x2 matrices (B, 2, 2)."""
    a = np.sqrt(np.maximum(q[:, 0, 0], 0.0))
    safe = np.where(a > 0, a, 1.0)
    l21 = np.where(a > 0, q[:, 1, 0] / safe, 0.0)
    l22 = np.sqrt(np.maximum(q[:, 1, 1] - l21**2, 0.0))
    out = np.zeros_like(q)
    out[:, 0, 0], out[:, 1, 0], out[:, 1, 1] = a, l21, l22
    return out
