"""The data of the paper's Fig. 3: thrust derivatives against trim C_T.

Fig. 3 ("Influence of blade twist on thrust variation with collective pitch as a
function of trim thrust coefficient") plots the normalised collective derivative
(2 / (a sigma)) dC_T/dtheta0 against the trim thrust coefficient for several
hyperbolic twists, computed with annular momentum (the Eq. 11 model), beside the
uniform-inflow result of Eq. 10, which vanishes at zero thrust.
:func:`rotor_curve` computes those curves (and the same for the shaft-velocity
derivative dC_T/dwbar) on a grid of trim C_T, trimming the collective of every
grid point and twist in one vectorised call; :func:`rotor_curve_for_vehicle`
takes the blade from a vehicle and marks the full-payload trim points of the
bundled configurations (:mod:`hoverlta.analysis.rotor_trim_points`).
Derivations: ``docs/rotor.md``. The per-rotor table of ``hoverlta rotor`` is
:mod:`hoverlta.analysis.rotor_report` (re-exported here).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.analysis.rotor_report import RotorReport, rotor_report
from hoverlta.analysis.rotor_trim_points import (
    TrimPoint,
    _bundled_trim_points,
    _same_point,
    trim_points,
)
from hoverlta.analysis.rows import finite_or_none
from hoverlta.core.rotor import (
    TrimError,
    collective_for_thrust_coefficient,
    eq10_derivatives,
    trimmed_coefficients,
)
from hoverlta.model.errors import problem
from hoverlta.model.loader import load_vehicle
from hoverlta.model.vehicle import Vehicle

__all__ = [
    "DEFAULT_TWISTS",
    "CurveTrimError",
    "RotorCurve",
    "RotorReport",
    "TrimPoint",
    "rotor_curve",
    "rotor_curve_for_vehicle",
    "rotor_report",
    "thrust_coefficient_grid",
    "trim_points",
]

FloatArray = NDArray[np.float64]

#: Hyperbolic twists of the default curves [rad] (0, 3, 6.5 and 10 deg wash-out).
DEFAULT_TWISTS = tuple(float(np.deg2rad(d)) for d in (0.0, 3.0, 6.5, 10.0))

#: The Appendix rotor (XV-15) of the bundled birotor: solidity [-], lift slope [1/rad].
APPENDIX_SOLIDITY = 0.089
APPENDIX_LIFT_SLOPE = 5.73


def thrust_coefficient_grid(
    C_T_min: float = -0.004, C_T_max: float = 0.014, points: int = 181
) -> FloatArray:
    """The trim-C_T grid of Fig. 3: uniform, with exact 0 and points clustered at 0.

    Eq. 10 and the untwisted annular rotor have a vertical tangent at C_T = 0
    (the derivative grows like sqrt(|C_T|)), so a few geometrically spaced points
    on either side of zero are added to draw it.

    Parameters
    ----------
    C_T_min, C_T_max : float
        Range of trim thrust coefficient [-]; ``C_T_min < C_T_max``.
    points : int
        Number of uniformly spaced points (>= 2) before the additions.

    Returns
    -------
    ndarray
        Sorted, unique trim thrust coefficients [-]; contains 0 when the range does.
    """
    if not C_T_min < C_T_max:
        raise ValueError(f"C_T range must be increasing, got [{C_T_min}, {C_T_max}]")
    if int(points) < 2:
        raise ValueError(f"points must be >= 2, got {points}")
    grid = np.linspace(C_T_min, C_T_max, int(points))
    step = (C_T_max - C_T_min) / (int(points) - 1)
    grid[np.abs(grid) < 1e-9 * step] = 0.0  # linspace leaves ~1e-19 where 0 is meant
    near = np.geomspace(1e-4 * step, 0.5 * step, 8)
    extra = np.concatenate([[0.0], near, -near])
    extra = extra[(extra >= C_T_min) & (extra <= C_T_max)]
    return np.unique(np.concatenate([grid, extra]))


class CurveTrimError(ValueError):
    """A (twist, C_T) pair of the curve that no collective within +-0.5 rad can trim.

    Attributes
    ----------
    twist : float
        The hyperbolic twist [rad].
    C_T : float
        The thrust coefficient [-].
    """

    def __init__(self, message: str, twist: float, C_T: float) -> None:
        super().__init__(message)
        self.twist = twist
        self.C_T = C_T


def _trimmed_derivatives(
    C_T: ArrayLike, *, solidity: float, lift_slope: float, twist: ArrayLike
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Trim collective and derivatives, annular model, hyperbolic twist, hover (broadcast)."""
    blade = dict(solidity=solidity, lift_slope=lift_slope, twist_law="hyperbolic", twist=twist)
    theta0 = collective_for_thrust_coefficient(C_T, model="annular", **blade)
    c = trimmed_coefficients(C_T, theta0, model="annular", **blade)
    return theta0, c.C_T_theta0, c.C_T_wbar


@dataclass(frozen=True)
class RotorCurve:
    """Fig. 3: thrust derivatives against trim C_T for several hyperbolic twists.

    Arrays of the twisted curves have shape ``(n_twists, n_C_T)``; the Eq. 10
    arrays ``(n_C_T,)``. Everything is hover, no root cut-out, SI and radians.

    Attributes
    ----------
    C_T : ndarray, shape (m,)
        Trim thrust coefficients [-].
    twists : ndarray, shape (k,)
        Hyperbolic twists theta_h, theta = theta0 + theta_h / x, wash-out
        positive (the paper's theta_I = -theta_h) [rad].
    theta0 : ndarray, shape (k, m)
        Trim collective of the annular model [rad].
    C_T_theta0 : ndarray, shape (k, m)
        dC_T/dtheta0, annular momentum (Eq. 11 model) [1/rad].
    C_T_wbar : ndarray, shape (k, m)
        dC_T/dwbar, wbar = w_s / (Omega R), w_s positive down [-].
    eq10_C_T_theta0 : ndarray, shape (m,)
        dC_T/dtheta0 from Eq. 10 (uniform inflow; independent of twist) [1/rad].
    eq10_C_T_wbar : ndarray, shape (m,)
        dC_T/dwbar from Eq. 10, (3/4) dC_T/dtheta0 [-].
    solidity, lift_slope : float
        sigma [-] and a [1/rad] of the blade.
    rotor : str
        Where the blade comes from (e.g. ``"birotor: rotor left"``).
    trim_points : tuple of TrimPoint
        Rotor trim points to mark (each with its own blade).
    reference_C_T : float or None
        The C_T of :attr:`zero_thrust_ratio` (default: the largest trim-point
        C_T, the birotor's full payload 0.0119) [-].
    reference_C_T_theta0, zero_C_T_theta0 : ndarray, shape (k,)
        dC_T/dtheta0 at ``reference_C_T`` and at C_T = 0, computed there (not
        interpolated) [1/rad].
    force_scale : float or None
        rho pi R^2 (Omega R)^2 of the vehicle's rotor [N], to turn dC_T/dtheta0
        into dT/dtheta0 [N/rad]; ``None`` for given blade parameters.
    tip_speed : float or None
        Omega R [m/s] (dT/dw_s = force_scale dC_T/dwbar / (Omega R)).
    """

    C_T: FloatArray
    twists: FloatArray
    theta0: FloatArray
    C_T_theta0: FloatArray
    C_T_wbar: FloatArray
    eq10_C_T_theta0: FloatArray
    eq10_C_T_wbar: FloatArray
    solidity: float
    lift_slope: float
    rotor: str
    trim_points: tuple[TrimPoint, ...]
    reference_C_T: float | None
    reference_C_T_theta0: FloatArray
    zero_C_T_theta0: FloatArray
    force_scale: float | None = None
    tip_speed: float | None = None

    @property
    def normalisation(self) -> float:
        """2 / (a sigma), the factor of the paper's ordinate [rad]."""
        return 2.0 / (self.solidity * self.lift_slope)

    @property
    def normalised_theta0(self) -> FloatArray:
        """(2 / (a sigma)) dC_T/dtheta0, Fig. 3's ordinate, shape (k, m) [1/rad]."""
        return self.normalisation * self.C_T_theta0

    @property
    def normalised_wbar(self) -> FloatArray:
        """(2 / (a sigma)) dC_T/dwbar, shape (k, m) [-]."""
        return self.normalisation * self.C_T_wbar

    @property
    def eq10_normalised_theta0(self) -> FloatArray:
        """(2 / (a sigma)) dC_T/dtheta0 of Eq. 10, shape (m,) [1/rad]."""
        return self.normalisation * self.eq10_C_T_theta0

    @property
    def eq10_normalised_wbar(self) -> FloatArray:
        """(2 / (a sigma)) dC_T/dwbar of Eq. 10, shape (m,) [-]."""
        return self.normalisation * self.eq10_C_T_wbar

    @property
    def zero_thrust_ratio(self) -> FloatArray:
        """dC_T/dtheta0 at C_T = 0 over its value at ``reference_C_T``, per twist [-] (NaN: none).

        The paper: "the control derivatives decrease by about a factor of 2 as
        the thrust is reduced from the full payload value to zero thrust".
        """
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.zero_C_T_theta0 / self.reference_C_T_theta0

    def index(self, C_T: float) -> int:
        """Index of the grid point nearest to ``C_T`` [-]."""
        return int(np.argmin(np.abs(self.C_T - C_T)))

    def to_dict(self) -> dict:
        """JSON form: SI and radians, arrays as lists."""
        scale, tip = self.force_scale, self.tip_speed
        curves = []
        for j, tw in enumerate(self.twists):
            c = {
                "twist": float(tw),
                "twist_deg": float(np.rad2deg(tw)),
                "theta0": self.theta0[j].tolist(),
                "C_T_theta0": self.C_T_theta0[j].tolist(),
                "C_T_wbar": self.C_T_wbar[j].tolist(),
                "normalised_theta0": self.normalised_theta0[j].tolist(),
                "normalised_wbar": self.normalised_wbar[j].tolist(),
                "zero_thrust_C_T_theta0": float(self.zero_C_T_theta0[j]),
                "reference_C_T_theta0": finite_or_none(self.reference_C_T_theta0[j]),
                "zero_to_reference_ratio": finite_or_none(self.zero_thrust_ratio[j]),
            }
            if scale is not None and tip is not None:
                c["T_theta0"] = (scale * self.C_T_theta0[j]).tolist()
                c["T_w"] = (scale / tip * self.C_T_wbar[j]).tolist()
            curves.append(c)
        eq10 = {
            "C_T_theta0": self.eq10_C_T_theta0.tolist(),
            "C_T_wbar": self.eq10_C_T_wbar.tolist(),
            "normalised_theta0": self.eq10_normalised_theta0.tolist(),
            "normalised_wbar": self.eq10_normalised_wbar.tolist(),
        }
        if scale is not None and tip is not None:
            eq10["T_theta0"] = (scale * self.eq10_C_T_theta0).tolist()
            eq10["T_w"] = (scale / tip * self.eq10_C_T_wbar).tolist()
        return {
            "figure": "paper Fig. 3: thrust derivatives vs trim thrust coefficient",
            "units": "SI; angles in radians; derivatives per radian",
            "model": "annular momentum (Eq. 11 model), hyperbolic twist, hover",
            "rotor": self.rotor,
            "solidity": self.solidity,
            "lift_slope": self.lift_slope,
            "normalisation": self.normalisation,
            "force_scale": self.force_scale,
            "tip_speed": self.tip_speed,
            "C_T": self.C_T.tolist(),
            "curves": curves,
            "eq10": eq10,
            "reference_C_T": self.reference_C_T,
            "trim_points": [p.to_dict() for p in self.trim_points],
        }


def rotor_curve(
    *,
    solidity: float = APPENDIX_SOLIDITY,
    lift_slope: float = APPENDIX_LIFT_SLOPE,
    twists: ArrayLike = DEFAULT_TWISTS,
    C_T: ArrayLike | None = None,
    trim_points: tuple[TrimPoint, ...] | None = None,
    reference_C_T: float | None = None,
    rotor: str = "given blade",
    force_scale: float | None = None,
    tip_speed: float | None = None,
) -> RotorCurve:
    """Compute the curves of Fig. 3 for a blade of given solidity and lift slope.

    Every (twist, C_T) pair is trimmed with
    :func:`hoverlta.core.rotor.collective_for_thrust_coefficient` (annular
    model, one vectorised call over the whole grid) and its analytic
    derivatives taken with :func:`hoverlta.core.rotor.trimmed_coefficients`;
    the uniform-inflow curve is :func:`hoverlta.core.rotor.eq10_derivatives`
    (Eq. 10).

    Parameters
    ----------
    solidity : float
        sigma [-] (default: the Appendix rotor's 0.089).
    lift_slope : float
        a [1/rad] (default 5.73).
    twists : array_like, shape (k,)
        Hyperbolic twists theta_h, wash-out positive [rad] (default 0, 3, 6.5, 10 deg).
    C_T : array_like, shape (m,), optional
        Trim thrust coefficients [-] (default :func:`thrust_coefficient_grid`).
    trim_points : tuple of TrimPoint, optional
        Points to mark (default: the bundled configurations at full payload).
    reference_C_T : float, optional
        C_T of the zero-thrust ratio [-] (default: the largest trim-point C_T).
    rotor : str
        Description of the blade's origin.
    force_scale : float, optional
        rho pi R^2 (Omega R)^2 [N], for dimensional derivatives in the JSON.
    tip_speed : float, optional
        Omega R [m/s].

    Returns
    -------
    RotorCurve

    Raises
    ------
    VehicleError
        Non-positive blade parameters, an empty twist list, non-finite values.
    CurveTrimError
        (a ``ValueError``) a twist and C_T that the collective limits
        (+-0.5 rad) cannot trim.
    """
    sigma, a = float(solidity), float(lift_slope)
    if not (np.isfinite(sigma) and sigma > 0.0):
        raise problem("solidity", f"must be positive, got {solidity}")
    if not (np.isfinite(a) and a > 0.0):
        raise problem("lift_slope", f"must be positive, got {lift_slope}")
    tw = np.atleast_1d(np.asarray(twists, dtype=float))
    if tw.ndim != 1 or tw.size == 0:
        raise problem("twist", "give at least one twist")
    if not np.all(np.isfinite(tw)):
        raise problem("twist", "must be finite")
    ct = thrust_coefficient_grid() if C_T is None else np.atleast_1d(np.asarray(C_T, float))
    if ct.ndim != 1 or ct.size == 0 or not np.all(np.isfinite(ct)):
        raise problem("C_T", "must be a non-empty 1-D array of finite values")
    if trim_points is None:
        trim_points = _bundled_trim_points()
    if reference_C_T is None and trim_points:
        reference_C_T = max(p.C_T for p in trim_points)
    ref = 0.0 if reference_C_T is None else float(reference_C_T)
    # the grid and the two reference points (C_T = 0, reference_C_T) in one call
    full = np.concatenate([ct, [0.0, ref]])
    try:
        theta0, d_theta, d_wbar = _trimmed_derivatives(
            full[None, :], solidity=sigma, lift_slope=a, twist=tw[:, None]
        )
    except TrimError as err:
        j, i = err.index
        reach = str(err).rsplit("the reachable range there is ", 1)[-1]
        raise CurveTrimError(
            f"twist {np.rad2deg(tw[j]):g} deg: no collective within +-0.5 rad (+-28.6 deg) "
            f"gives C_T = {full[i]:.6g} (reachable: {reach}); use a smaller twist or C_T range",
            float(tw[j]),
            float(full[i]),
        ) from None
    eq_theta, eq_wbar = eq10_derivatives(ct, solidity=sigma, lift_slope=a)
    m = ct.size
    return RotorCurve(
        C_T=ct,
        twists=tw,
        theta0=theta0[:, :m],
        C_T_theta0=d_theta[:, :m],
        C_T_wbar=d_wbar[:, :m],
        eq10_C_T_theta0=eq_theta,
        eq10_C_T_wbar=eq_wbar,
        solidity=sigma,
        lift_slope=a,
        rotor=rotor,
        trim_points=tuple(trim_points),
        reference_C_T=reference_C_T,
        reference_C_T_theta0=d_theta[:, m + 1]
        if reference_C_T is not None
        else np.full(tw.shape, np.nan),
        zero_C_T_theta0=d_theta[:, m],
        force_scale=force_scale,
        tip_speed=tip_speed,
    )


def rotor_curve_for_vehicle(
    vehicle: Vehicle | None = None,
    *,
    rotor: str | None = None,
    twists: ArrayLike = DEFAULT_TWISTS,
    C_T: ArrayLike | None = None,
) -> RotorCurve:
    """Fig. 3 for the blade of one of a vehicle's rotors.

    The curves use the rotor's solidity and lift slope (only these enter the
    non-dimensional derivatives; the twist is varied); its radius, speed and
    the air density give the dimensional derivatives. The marked trim points
    are the bundled configurations at full payload and, if the vehicle is not
    one of them, the vehicle's own rotors.

    Parameters
    ----------
    vehicle : Vehicle, optional
        Default: the bundled birotor (sigma 0.089, a 5.73 / rad).
    rotor : str, optional
        Rotor name (default: the first rotor).
    twists : array_like, shape (k,)
        Hyperbolic twists, wash-out positive [rad].
    C_T : array_like, shape (m,), optional
        Trim thrust coefficients [-].

    Returns
    -------
    RotorCurve

    Raises
    ------
    VehicleError
        Unknown rotor name.
    """
    v = load_vehicle("birotor") if vehicle is None else vehicle
    names = v.rotor_names
    if rotor is None:
        r = v.rotors[0]
    elif rotor in names:
        r = v.rotors[names.index(rotor)]
    else:
        raise problem("--rotor", f"no rotor {rotor!r} in {v.name} (rotors: {', '.join(names)})")
    points = _bundled_trim_points()
    points += tuple(p for p in trim_points(v) if not any(_same_point(p, q) for q in points))
    tip = r.rotor_speed * r.radius
    return rotor_curve(
        solidity=r.solidity,
        lift_slope=r.lift_slope,
        twists=twists,
        C_T=C_T,
        trim_points=points,
        rotor=f"{v.name}: rotor {r.name}",
        force_scale=v.rho * np.pi * r.radius**2 * tip**2,
        tip_speed=tip,
    )
