"""Annular blade-element/momentum rotor in hover, by Gauss-Legendre quadrature.

Per annulus (``docs/rotor.md``, section 1)

    dC_T = (sigma a / 2) (theta x^2 - lambda x) dx = 4 |lambda| (lambda - lambda_c) x dx,
    dC_Q = lambda dC_T + (sigma Cd0 / 2) x^3 dx,

with lambda from :func:`.inflow.solve_inflow`. The derivatives with respect to
theta0 and wbar differentiate these relations annulus by annulus (implicit
differentiation), so they are exact for the model and valid at zero thrust. The
integral is split wherever the local loading changes sign (and at the nodes of
a tabulated twist), so each piece is smooth and the quadrature converges
spectrally. The nodes are clustered at both ends of each piece (see
:func:`_unit_rule`): 32 nodes per piece give about 1e-15 in hover and with
|wbar| up to half of sigma a / 8 (1e-10 at 0.8 sigma a / 8; raise ``nodes`` there).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import as_float, check_positive, check_root_cutout
from .inflow import RotorCoefficients, check_climb_inflow, solve_inflow
from .twist import make_twist

__all__ = ["DEFAULT_NODES", "AnnularBlade", "annular_rotor"]

DEFAULT_NODES = 32
FloatArray = NDArray[np.float64]


@lru_cache(maxsize=8)
def _unit_rule(n: int) -> tuple[FloatArray, FloatArray]:
    """Gauss-Legendre rule on [0, 1] after the map x = 3 s^2 - 2 s^3.

    The map has zero slope at both ends, so the square-root behaviour of the
    inflow next to a zero of the local loading (x ~ s^2 there) becomes smooth in s.
    """
    t, w = np.polynomial.legendre.leggauss(n)
    s = 0.5 * (t + 1.0)
    return s * s * (3.0 - 2.0 * s), 0.5 * w * 6.0 * s * (1.0 - s)


def annular_rotor(
    theta0: ArrayLike,
    *,
    solidity: ArrayLike,
    lift_slope: ArrayLike,
    twist_law: str = "linear",
    twist: ArrayLike | None = 0.0,
    twist_table_x: ArrayLike | None = None,
    twist_table: ArrayLike | None = None,
    wbar: ArrayLike = 0.0,
    root_cutout: ArrayLike = 0.0,
    profile_drag_coefficient: ArrayLike = 0.01,
    nodes: int = DEFAULT_NODES,
) -> RotorCoefficients:
    """Thrust, torque and analytic derivatives with annular momentum (Eq. 11 model).

    Parameters
    ----------
    theta0 : float or array_like
        Collective pitch [rad].
    solidity : float or array_like
        Solidity sigma [-].
    lift_slope : float or array_like
        Lift-curve slope a [1/rad].
    twist_law : str
        ``"linear"``, ``"hyperbolic"`` or ``"tabulated"`` (see :mod:`.twist`).
    twist : float or array_like or None
        theta_tw (linear) or theta_h (hyperbolic, wash-out positive) [rad].
    twist_table_x, twist_table : array_like, optional
        Tabulated twist: stations x [-], shape (m,), and twist [rad], shape (..., m).
    wbar : float or array_like
        Shaft inflow w_s / (Omega R), positive down (descent) [-]; |wbar| < sigma a / 8.
    root_cutout : float or array_like
        x0 = r0 / R [-] (default 0).
    profile_drag_coefficient : float or array_like
        Blade profile drag coefficient Cd0 [-].
    nodes : int
        Gauss-Legendre nodes per smooth piece of the span.

    Returns
    -------
    RotorCoefficients
        C_T, C_Q and their theta0 and wbar derivatives; ``lambda_mean`` is the
        thrust-weighted mean inflow ratio.
    """
    blade = AnnularBlade(
        solidity=solidity, lift_slope=lift_slope, twist_law=twist_law, twist=twist,
        twist_table_x=twist_table_x, twist_table=twist_table, wbar=wbar,
        root_cutout=root_cutout, profile_drag_coefficient=profile_drag_coefficient,
        nodes=nodes, theta0=theta0,
    )  # fmt: skip
    return blade.coefficients(theta0)


class AnnularBlade:
    """A batch of annular-momentum rotor blades, checked and broadcast once.

    :func:`annular_rotor` evaluates one at a collective. (The hover trim of many
    rotors evaluates the same quadrature rotor by rotor in a loop kernel,
    :mod:`.annular_trim`.)

    Parameters
    ----------
    solidity, lift_slope, twist_law, twist, twist_table_x, twist_table, wbar, root_cutout,
    profile_drag_coefficient, nodes
        As :func:`annular_rotor`.
    theta0 : array_like, optional
        A collective whose shape joins the batch shape [rad].
    """

    def __init__(
        self,
        *,
        solidity: ArrayLike,
        lift_slope: ArrayLike,
        twist_law: str = "linear",
        twist: ArrayLike | None = 0.0,
        twist_table_x: ArrayLike | None = None,
        twist_table: ArrayLike | None = None,
        wbar: ArrayLike = 0.0,
        root_cutout: ArrayLike = 0.0,
        profile_drag_coefficient: ArrayLike = 0.01,
        nodes: int = DEFAULT_NODES,
        theta0: ArrayLike = 0.0,
    ) -> None:
        if int(nodes) < 2:
            raise ValueError(f"nodes must be >= 2, got {nodes}")
        tw = make_twist(twist_law, twist, twist_table_x, twist_table)
        sigma = check_positive("solidity", solidity)
        a = check_positive("lift_slope", lift_slope)
        x0 = check_root_cutout(root_cutout)
        sigma, a, lambda_c, x0, cd0 = (
            as_float(v) for v in (sigma, a, -as_float(wbar), x0, profile_drag_coefficient)
        )
        shape = np.broadcast_shapes(
            *(np.shape(v) for v in (theta0, sigma, a, lambda_c, x0, cd0)), tw.batch_shape
        )
        self.shape = shape
        self.sigma, self.a, self.lambda_c, self.x0, self.cd0 = (
            np.broadcast_to(v, shape) for v in (sigma, a, lambda_c, x0, cd0)
        )
        self.tw = tw.broadcast_to(shape)
        self.k = self.sigma * self.a / 8.0
        check_climb_inflow(self.lambda_c, self.k)
        self.rule = _unit_rule(int(nodes))
        e = (..., None, None)
        self._lc, self._half_sa, self._k = (
            self.lambda_c[e],
            0.5 * (self.sigma * self.a)[e],
            self.k[e],
        )

    def _annuli(self, theta0: FloatArray):
        theta0 = np.broadcast_to(as_float(theta0), self.shape)
        edges = self.tw.breakpoints(theta0, self.x0)
        start = edges[..., :-1, None]
        length = (edges[..., 1:] - edges[..., :-1])[..., None]
        s, w = self.rule
        x = start + length * s
        lam, lam_phi, lam_lc = solve_inflow(self.tw.phi(theta0, x), self._lc, self._k)
        return x, length * w, lam, lam_phi, lam_lc

    def coefficients(self, theta0: ArrayLike) -> RotorCoefficients:
        """:class:`~.inflow.RotorCoefficients` at the collective ``theta0`` [rad]."""
        x, wx, lam, lam_phi, lam_lc = self._annuli(theta0)
        lc, half_sa = self._lc, self._half_sa
        g = 4.0 * x * np.abs(lam) * (lam - lc)  # dC_T/dx
        g_theta = half_sa * x * x * (1.0 - lam_phi)  # d/dtheta0 (dphi/dtheta0 = x)
        g_lc = -half_sa * x * lam_lc  # d/dlambda_c
        q_theta = lam_phi * x * g + lam * g_theta
        q_lc = lam_lc * g + lam * g_lc

        def integral(f: FloatArray) -> FloatArray:
            return np.sum(wx * f, axis=(-2, -1))

        C_T = integral(g)
        C_Qi = integral(lam * g)
        with np.errstate(divide="ignore", invalid="ignore"):
            lam_mean = np.where(C_T != 0.0, C_Qi / C_T, 0.0)
        return RotorCoefficients(
            C_T=C_T,
            C_Q=C_Qi + self.sigma * self.cd0 * (1.0 - self.x0**4) / 8.0,
            C_T_theta0=integral(g_theta),
            C_T_wbar=-integral(g_lc),
            C_Q_theta0=integral(q_theta),
            C_Q_wbar=-integral(q_lc),
            lambda_mean=lam_mean,
        )
