"""The data of the paper's Fig. 3: thrust derivatives against trim C_T.

Fig. 3 ("Influence of blade twist on thrust variation with collective pitch as a
function of trim thrust coefficient") plots the normalised collective derivative
(2 / (a sigma)) dC_T/dtheta0 against the trim thrust coefficient for several
hyperbolic twists, computed with annular momentum (the Eq. 11 model), beside the
uniform-inflow result of Eq. 10, which vanishes at zero thrust.
:func:`rotor_curve` computes those curves (and the same for the shaft-velocity
derivative dC_T/dwbar) on a grid of trim C_T, trimming the collective of every
grid point and twist in one vectorised call; :func:`rotor_curve_for_vehicle`
takes the blade from a vehicle, adds the curve of that blade with its own twist
law (:class:`BladeCurve`, e.g. a linear or tabulated twist, which the hyperbolic
family does not contain) and marks the full-payload trim points of the bundled
configurations (:func:`trim_points`: each rotor's C_T, collective and normalised
derivatives as a :class:`TrimPoint`, rotors with equal C_T and blade sharing one;
the bundled configurations' points are computed once per process).
Derivations: ``docs/rotor.md``. The per-rotor table of ``hoverlta rotor`` is
:mod:`hoverlta.analysis.rotor_report`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.rows import finite_or_none
from hoverlta.core.rotor.coefficients import COLLECTIVE_LIMITS
from hoverlta.core.rotor.models import rotor_coefficients, trimmed_coefficients
from hoverlta.core.rotor.trim import TrimError, collective_for_thrust_coefficient
from hoverlta.core.rotor.uniform import eq10_derivatives
from hoverlta.model.catalogue import bundled_names
from hoverlta.model.errors import problem
from hoverlta.model.loader import load_vehicle
from hoverlta.model.vehicle import Rotor, Vehicle

__all__ = [
    "DEFAULT_TWISTS",
    "BladeCurve",
    "CurveTrimError",
    "RotorCurve",
    "TrimPoint",
    "blade_curve",
    "rotor_curve",
    "rotor_curve_for_vehicle",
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
    return _trim_blade(C_T, blade)


def _trim_blade(C_T: ArrayLike, blade: dict) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Trim collective [rad], dC_T/dtheta0 [1/rad] and dC_T/dwbar [-] at ``C_T`` (annular)."""
    theta0 = collective_for_thrust_coefficient(
        C_T, model="annular", collective_limits=COLLECTIVE_LIMITS, **blade
    )
    c = trimmed_coefficients(C_T, theta0, model="annular", **blade)
    return theta0, c.C_T_theta0, c.C_T_wbar


def _blade_arguments(rotor: Rotor) -> dict:
    """The blade keywords of :func:`hoverlta.core.rotor.bemt.annular_rotor` for a vehicle's rotor.

    The same arguments as the hover analysis (``hoverlta.analysis.batch``): the
    file's twist law with its twist or table.
    """
    table = rotor.twist_table
    return {
        "solidity": float(rotor.solidity),
        "lift_slope": float(rotor.lift_slope),
        "twist_law": rotor.twist_law,
        "twist": None if rotor.twist_law == "tabulated" else float(rotor.twist),
        "twist_table_x": None if table is None else np.array([x for x, _ in table]),
        "twist_table": None if table is None else np.array([t for _, t in table]),
    }


def _blade_key(rotor: Rotor) -> tuple:
    """What makes two rotors' blades equal on Fig. 3 (sigma, a and the twist)."""
    return (rotor.solidity, rotor.lift_slope, rotor.twist_law, rotor.twist, rotor.twist_table)


@dataclass(frozen=True)
class BladeCurve:
    """One vehicle blade on the grid of Fig. 3, with its own twist law (annular, hover).

    The hyperbolic-twist family of :class:`RotorCurve` is the paper's reference;
    this is the blade the vehicle file actually has (linear, hyperbolic or
    tabulated twist), trimmed and differentiated the same way, so the file's
    trim points lie on it.

    Attributes
    ----------
    configuration : str
        Vehicle name.
    rotors : tuple of str
        The vehicle's rotors with this blade, the selected rotor first.
    twist_law : str
        ``"linear"``, ``"hyperbolic"`` or ``"tabulated"``.
    twist : float
        theta_tw (linear, wash-out negative) or theta_h (hyperbolic, wash-out
        positive) [rad]; 0 for a tabulated twist.
    twist_table : tuple of (float, float) or None
        ``(x [-], delta_theta [rad])`` pairs of a tabulated twist.
    solidity, lift_slope : float
        sigma [-] and a [1/rad].
    C_T : ndarray, shape (m,)
        Trim thrust coefficients, the grid of the :class:`RotorCurve` [-].
    reachable_C_T : tuple of float
        C_T at the collective limits :data:`COLLECTIVE_LIMITS` (+-0.5 rad) [-]:
        the range this blade can be trimmed to.
    theta0 : ndarray, shape (m,)
        Trim collective [rad]; NaN where ``C_T`` is outside ``reachable_C_T``.
    C_T_theta0 : ndarray, shape (m,)
        dC_T/dtheta0 [1/rad]; NaN outside ``reachable_C_T``.
    C_T_wbar : ndarray, shape (m,)
        dC_T/dwbar, wbar = w_s / (Omega R), w_s positive down [-]; NaN outside
        ``reachable_C_T``.
    trim_points : tuple of TrimPoint
        The vehicle's trim points of these rotors (they lie on this curve).
    """

    configuration: str
    rotors: tuple[str, ...]
    twist_law: str
    twist: float
    twist_table: tuple[tuple[float, float], ...] | None
    solidity: float
    lift_slope: float
    C_T: FloatArray
    reachable_C_T: tuple[float, float]
    theta0: FloatArray
    C_T_theta0: FloatArray
    C_T_wbar: FloatArray
    trim_points: tuple[TrimPoint, ...] = ()

    @property
    def reachable(self) -> NDArray[np.bool_]:
        """Grid points inside ``reachable_C_T``, shape (m,)."""
        lo, hi = self.reachable_C_T
        return (self.C_T >= lo) & (self.C_T <= hi)

    @property
    def normalisation(self) -> float:
        """2 / (a sigma) [rad]."""
        return 2.0 / (self.solidity * self.lift_slope)

    @property
    def normalised_theta0(self) -> FloatArray:
        """(2 / (a sigma)) dC_T/dtheta0, shape (m,) [1/rad]."""
        return self.normalisation * self.C_T_theta0

    @property
    def normalised_wbar(self) -> FloatArray:
        """(2 / (a sigma)) dC_T/dwbar, shape (m,) [-]."""
        return self.normalisation * self.C_T_wbar

    @property
    def twist_description(self) -> str:
        """Plain text of the twist law, e.g. ``"linear twist theta_tw = -10 deg"``."""
        if self.twist_law == "tabulated":
            table = self.twist_table or ()
            nodes = ", ".join(f"{x:g}: {np.rad2deg(t):+.3g}" for x, t in table)
            return f"tabulated twist (x: deg) {nodes}"
        symbol = "theta_tw" if self.twist_law == "linear" else "theta_h"
        return f"{self.twist_law} twist {symbol} = {np.rad2deg(self.twist):g} deg"

    def to_dict(self) -> dict:
        """JSON form: SI and radians, arrays as lists, ``None`` where not reachable."""
        table = self.twist_table
        return {
            "configuration": self.configuration,
            "rotors": list(self.rotors),
            "twist_law": self.twist_law,
            "twist": self.twist,
            "twist_table": None if table is None else [list(p) for p in table],
            "solidity": self.solidity,
            "lift_slope": self.lift_slope,
            "reachable_C_T": list(self.reachable_C_T),
            "theta0": [finite_or_none(v) for v in self.theta0],
            "C_T_theta0": [finite_or_none(v) for v in self.C_T_theta0],
            "C_T_wbar": [finite_or_none(v) for v in self.C_T_wbar],
            "normalised_theta0": [finite_or_none(v) for v in self.normalised_theta0],
            "normalised_wbar": [finite_or_none(v) for v in self.normalised_wbar],
            "trim_points": [p.to_dict() for p in self.trim_points],
        }


def blade_curve(
    rotor: Rotor,
    C_T: ArrayLike | None = None,
    *,
    configuration: str = "given blade",
    rotors: tuple[str, ...] | None = None,
    trim_points: tuple[TrimPoint, ...] = (),
) -> BladeCurve:
    """The curve of one rotor's own blade (its twist law) on a grid of trim C_T.

    Every reachable grid point is trimmed in one vectorised call, with the
    same functions as :func:`rotor_curve`
    (:func:`hoverlta.core.rotor.trim.collective_for_thrust_coefficient`,
    :func:`hoverlta.core.rotor.models.trimmed_coefficients`, annular model, hover).

    Parameters
    ----------
    rotor : Rotor
        Its solidity, lift slope and twist (law, value or table) are used.
    C_T : array_like, shape (m,), optional
        Trim thrust coefficients [-] (default :func:`thrust_coefficient_grid`).
    configuration : str
        Vehicle name.
    rotors : tuple of str, optional
        Rotors sharing the blade (default: ``(rotor.name,)``).
    trim_points : tuple of TrimPoint
        The trim points of those rotors.

    Returns
    -------
    BladeCurve
        NaN at grid points outside the C_T range that a collective within
        :data:`COLLECTIVE_LIMITS` reaches (``reachable_C_T``).
    """
    ct = thrust_coefficient_grid() if C_T is None else np.atleast_1d(np.asarray(C_T, float))
    if ct.ndim != 1 or ct.size == 0 or not np.all(np.isfinite(ct)):
        raise problem("C_T", "must be a non-empty 1-D array of finite values")
    blade = _blade_arguments(rotor)
    limits = rotor_coefficients(np.asarray(COLLECTIVE_LIMITS), model="annular", **blade).C_T
    reach = (float(limits[0]), float(limits[1]))
    ok = (ct >= reach[0]) & (ct <= reach[1])
    theta0, d_theta, d_wbar = (np.full(ct.shape, np.nan) for _ in range(3))
    if np.any(ok):
        theta0[ok], d_theta[ok], d_wbar[ok] = _trim_blade(ct[ok], blade)
    return BladeCurve(
        configuration=configuration,
        rotors=(rotor.name,) if rotors is None else tuple(rotors),
        twist_law=rotor.twist_law,
        twist=0.0 if rotor.twist_law == "tabulated" else float(rotor.twist),
        twist_table=rotor.twist_table,
        solidity=float(rotor.solidity),
        lift_slope=float(rotor.lift_slope),
        C_T=ct,
        reachable_C_T=reach,
        theta0=theta0,
        C_T_theta0=d_theta,
        C_T_wbar=d_wbar,
        trim_points=tuple(trim_points),
    )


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
    blade : BladeCurve or None
        The vehicle's own blade with its twist law (from
        :func:`rotor_curve_for_vehicle`); ``None`` for given blade parameters.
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
    blade: BladeCurve | None = None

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
            "blade_curve": None if self.blade is None else self.blade.to_dict(),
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
    :func:`hoverlta.core.rotor.trim.collective_for_thrust_coefficient` (annular
    model, one vectorised call over the whole grid) and its analytic
    derivatives taken with :func:`hoverlta.core.rotor.models.trimmed_coefficients`;
    the uniform-inflow curve is :func:`hoverlta.core.rotor.uniform.eq10_derivatives`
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

    The hyperbolic-twist family uses the rotor's solidity and lift slope (only
    these enter the non-dimensional derivatives; the twist is varied); its
    radius, speed and the air density give the dimensional derivatives. The
    rotor's own blade, with the file's twist law, is added as
    :attr:`RotorCurve.blade`. The marked trim points are the bundled
    configurations at full payload and, if the vehicle is not one of them, the
    vehicle's own rotors. The default grid is widened when a trim point of the
    vehicle lies outside -0.004 <= C_T <= 0.014.

    Parameters
    ----------
    vehicle : Vehicle, optional
        Default: the bundled birotor (sigma 0.089, a 5.73 / rad).
    rotor : str, optional
        Rotor name (default: the first).
    twists : array_like, shape (k,)
        Hyperbolic twists, wash-out positive [rad].
    C_T : array_like, shape (m,), optional
        Trim thrust coefficients [-].

    Returns
    -------
    RotorCurve
        With ``blade`` set.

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
    own = trim_points(v)
    points = _bundled_trim_points()
    points += tuple(p for p in own if not any(_same_point(p, q) for q in points))
    if C_T is None:
        lo = min([-0.004] + [1.1 * p.C_T for p in own])
        hi = max([0.014] + [1.1 * p.C_T for p in own])
        C_T = thrust_coefficient_grid(lo, hi)
    tip = r.rotor_speed * r.radius
    curve = rotor_curve(
        solidity=r.solidity,
        lift_slope=r.lift_slope,
        twists=twists,
        C_T=C_T,
        trim_points=points,
        rotor=f"{v.name}: rotor {r.name}",
        force_scale=v.rho * np.pi * r.radius**2 * tip**2,
        tip_speed=tip,
    )
    same = [q.name for q in v.rotors if _blade_key(q) == _blade_key(r)]
    on_blade = tuple(
        next(q for q in points if _same_point(p, q)) for p in own if set(p.rotors) <= set(same)
    )
    blade = blade_curve(
        r,
        curve.C_T,
        configuration=v.name,
        rotors=(r.name, *(n for n in same if n != r.name)),
        trim_points=on_blade,
    )
    return replace(curve, blade=blade)


# --- the trim points marked on the curves


@dataclass(frozen=True)
class TrimPoint:
    """A rotor trim point marked on Fig. 3 (rotors of one vehicle with equal C_T share one).

    Attributes
    ----------
    configuration : str
        Vehicle name.
    rotors : tuple of str
        Names of the rotors trimmed at this C_T.
    C_T : float
        Trim thrust coefficient at the vehicle's payload [-].
    theta0 : float
        Trim collective [rad].
    twist_law : str
        The rotor's twist law.
    twist : float
        The rotor's twist [rad] (hyperbolic: wash-out positive).
    solidity, lift_slope : float
        The rotor's sigma [-] and a [1/rad] (the normalisation of this point).
    C_T_theta0 : float
        dC_T/dtheta0 with annular momentum [1/rad].
    C_T_wbar : float
        dC_T/dwbar, wbar = w_s / (Omega R), w_s positive down [-].
    payload_mass : float
        The vehicle's payload [kg].
    """

    configuration: str
    rotors: tuple[str, ...]
    C_T: float
    theta0: float
    twist_law: str
    twist: float
    solidity: float
    lift_slope: float
    C_T_theta0: float
    C_T_wbar: float
    payload_mass: float

    @property
    def normalised_theta0(self) -> float:
        """(2 / (a sigma)) dC_T/dtheta0, the ordinate of Fig. 3 [1/rad]."""
        return 2.0 * self.C_T_theta0 / (self.solidity * self.lift_slope)

    @property
    def normalised_wbar(self) -> float:
        """(2 / (a sigma)) dC_T/dwbar [-]."""
        return 2.0 * self.C_T_wbar / (self.solidity * self.lift_slope)

    def to_dict(self) -> dict:
        """JSON-ready dictionary of the fields and the normalised derivatives (SI, rad)."""
        return {
            "configuration": self.configuration,
            "rotors": list(self.rotors),
            "payload_mass": self.payload_mass,
            "C_T": self.C_T,
            "theta0": self.theta0,
            "twist_law": self.twist_law,
            "twist": self.twist,
            "solidity": self.solidity,
            "lift_slope": self.lift_slope,
            "C_T_theta0": self.C_T_theta0,
            "C_T_wbar": self.C_T_wbar,
            "normalised_theta0": self.normalised_theta0,
            "normalised_wbar": self.normalised_wbar,
        }


def trim_points(vehicle: Vehicle) -> tuple[TrimPoint, ...]:
    """The rotors' trim points of a vehicle at its payload, with annular momentum.

    The vehicle is trimmed by :func:`hoverlta.analysis.hover.analyze` with
    ``rotor_model="annular"`` (whatever its file says, so that the points sit on
    the annular curves), and the coefficients are the dimensional derivatives
    divided by rho pi R^2 (Omega R)^2 (theta0) and rho pi R^2 Omega R (w_s):
    the same numbers as ``hoverlta analyze``. Rotors with equal C_T and blade
    share a point.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    tuple of TrimPoint
        In the order of the vehicle's rotors.
    """
    a = analyze(vehicle, rotor_model="annular")
    points: list[TrimPoint] = []
    for rotor, d in zip(vehicle.rotors, a.rotor_derivatives(), strict=True):
        area = np.pi * rotor.radius**2
        tip = rotor.rotor_speed * rotor.radius
        p = TrimPoint(
            configuration=vehicle.name,
            rotors=(rotor.name,),
            C_T=d["C_T"],
            theta0=d["theta0"],
            twist_law=rotor.twist_law,
            twist=float(rotor.twist),
            solidity=float(rotor.solidity),
            lift_slope=float(rotor.lift_slope),
            C_T_theta0=d["T_theta0"] / (vehicle.rho * area * tip**2),
            C_T_wbar=d["T_w"] / (vehicle.rho * area * tip),
            payload_mass=float(vehicle.payload_mass),
        )
        for i, q in enumerate(points):
            same = (q.twist_law, q.twist, q.solidity, q.lift_slope) == (
                p.twist_law,
                p.twist,
                p.solidity,
                p.lift_slope,
            )
            if same and abs(q.C_T - p.C_T) <= 1e-9 * max(abs(q.C_T), 1e-12):
                points[i] = TrimPoint(**{**q.__dict__, "rotors": q.rotors + p.rotors})
                break
        else:
            points.append(p)
    return tuple(points)


@lru_cache(maxsize=1)
def _bundled_trim_points() -> tuple[TrimPoint, ...]:
    """The bundled vehicles' trim points (immutable inputs, so computed once per process)."""
    return tuple(p for name in bundled_names() for p in trim_points(load_vehicle(name)))


def _same_point(p: TrimPoint, q: TrimPoint) -> bool:
    """The same rotors of the same configuration at the same C_T (to 1e-12)."""
    return (
        p.configuration == q.configuration
        and p.rotors == q.rotors
        and abs(p.C_T - q.C_T) <= 1e-12
        and p.payload_mass == q.payload_mass
    )
