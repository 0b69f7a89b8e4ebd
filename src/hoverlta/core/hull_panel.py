"""Added mass of a body of revolution by an axisymmetric panel (boundary-element) method.

Potential flow about a body of revolution moving in an unbounded ideal fluid at
rest at infinity. The velocity potential of each rigid-body mode is found from
Green's third identity on the body surface (the "direct" formulation, unknown
potential), reduced to the meridian by a Fourier mode in the azimuth:

    1/2 phi(p) - int_S phi(q) dG/dn_q dS_q = - int_S G(p, q) dphi/dn(q) dS_q,
    G = 1 / (4 pi |p - q|),

with ``n`` the body's outward normal. Axial translation (surge) is the
azimuthal mode 0 (``dphi/dn = n_x``); lateral translation (sway, heave) and
rotation about a transverse axis (yaw, pitch) are mode 1 (``dphi/dn = n_r
cos(theta)`` and ``((x - x_ref) n_r - r n_x) cos(theta)``). The azimuthal
integrals of the kernel are complete elliptic integrals (``scipy.special``
``ellipkm1``, ``ellipe``), written so that no term cancels near the singular
point, and by their power series where the modulus is small. The meridian is
cut into straight panels (frustums of cones) with a constant potential each and
collocation at the panel midpoints; the panel integrals use Gauss-Legendre
points, more of them on near panels, and a graded rule on the panel itself
(its kernel is log-singular). The added masses are the surface integrals
``m_ij = -rho int_S phi_i dphi_j/dn dS``.

Derivation and convergence: docs/mass-properties.md, "Added mass of a custom
hull". Everything here is per unit fluid density: added masses in m^3, added
inertias in m^5 (multiply by ``rho``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "DEFAULT_PANELS",
    "PanelAddedMass",
    "ProfileAddedMass",
    "meridian_panels",
    "panel_added_mass",
    "profile_added_mass",
    "polyline_volume_centroid",
    "profile_radius_at",
    "profile_volume_centroid",
    "unit_profile_added_mass",
]

DEFAULT_PANELS = 200
"""Panels on the meridian of a vehicle's custom hull [-] (docs/mass-properties.md)."""

_SERIES_BELOW = 0.02  # parameter m = k^2 below which the kernels are their power series
_N_SERIES = 11  # terms: 0.02^11, below rounding (the closed forms lose at most 1e-12 above)
# Gauss points on a source panel by the collocation point's distance in panel lengths:
# (from, points); the panel itself has the graded rule of _SELF_POINTS per half
_TIERS = ((0.0, 20), (3.0, 4), (12.0, 2))
_SELF_POINTS = 12


def _series_coefficients() -> NDArray[np.float64]:
    """Coefficients of the five mode kernels' series in ``m`` (rows), from term-wise integration.

    With ``s = sin(psi)``, ``Delta = sqrt(1 - m s^2)``, ``w_j = int_0^(pi/2) s^(2j) dpsi``:
    row 0 ``int (2 s^2 - 1) / Delta``, rows 1-4 ``int f(s^2) / Delta^3`` for
    ``f = 1, 1 - s^2, 2 s^2 - 1, (2 s^2 - 1)(1 - s^2)``.
    """
    n = np.arange(_N_SERIES + 3)
    w = np.pi / 2 * np.cumprod(np.r_[1.0, (2 * n[1:] - 1) / (2 * n[1:])])  # w_j
    a = np.cumprod(np.r_[1.0, (n[1:] - 0.5) / n[1:]])  # (1/2)_n / n!
    b = np.cumprod(np.r_[1.0, (n[1:] + 0.5) / n[1:]])  # (3/2)_n / n!
    k = np.arange(_N_SERIES)
    return np.array([
        a[k] * (2 * w[k + 1] - w[k]),
        b[k] * w[k],
        b[k] * (w[k] - w[k + 1]),
        b[k] * (2 * w[k + 1] - w[k]),
        b[k] * (-2 * w[k + 2] + 3 * w[k + 1] - w[k]),
    ])  # fmt: skip


_SERIES = _series_coefficients()


def _ring_kernels(x, r, xq, rq, nxq, nrq):
    """Azimuth-integrated single- and double-layer kernels of modes 0 and 1.

    Field point ``(x, r)`` at azimuth 0, source ring ``(xq, rq)`` with meridian
    normal ``(nxq, nrq)``; arrays broadcast. Returns ``S0, D0, S1, D1``:
    ``S_m = int cos(m t) G dt``, ``D_m = int cos(m t) dG/dn_q dt`` (``G = 1/(4 pi R)``,
    ``t`` the source's azimuth) [1/m and 1/m^2].
    """
    from scipy.special import ellipe, ellipkm1  # here: a spheroid vehicle never loads scipy

    dx = x - xq
    rho2 = dx * dx + (r + rq) ** 2
    m1 = (dx * dx + (r - rq) ** 2) / rho2  # 1 - k^2, without cancellation near p = q
    m = np.minimum(4.0 * r * rq / rho2, 1.0)  # k^2 (rounding may pass 1)
    big = m >= _SERIES_BELOW
    # closed forms (the series where they would cancel); safe denominators off their range
    mb = np.where(big, m, 1.0)
    K = ellipkm1(m1)
    E = ellipe(m)
    g1 = ((2.0 - mb) * K - 2.0 * E) / mb
    qa0 = E / m1
    qb0 = (K - E) / mb
    qa1 = (E * (2.0 - mb) / m1 - 2.0 * K) / mb
    qb1 = (K * (4.0 - 3.0 * mb) - E * (4.0 - mb)) / (mb * mb)
    if not np.all(big):
        small = ~big
        ms = m[small]
        for arr, c in zip((g1, qa0, qb0, qa1, qb1), _SERIES, strict=True):
            acc = np.full_like(ms, c[-1])
            for coef in c[-2::-1]:  # Horner
                acc = acc * ms + coef
            arr[small] = acc
    rho = np.sqrt(rho2)
    dn = dx * nxq + (r - rq) * nrq  # meridian part of (p - q) . n_q
    arc = 2.0 * r * nrq  # (p - q) . n_q = dn - 2 r n_rq cos^2(psi)
    s0 = K / (np.pi * rho)
    s1 = g1 / (np.pi * rho)
    d0 = (dn * qa0 - arc * qb0) / (np.pi * rho * rho2)
    d1 = (dn * qa1 - arc * qb1) / (np.pi * rho * rho2)
    return s0, d0, s1, d1


def polyline_volume_centroid(x: ArrayLike, r: ArrayLike) -> tuple[float, float]:
    """Volume of revolution of a polyline ``r(x)`` and the ``x`` of its centroid [m^3, m].

    Exact for straight segments: ``pi int r^2 dx`` and ``pi int x r^2 dx``, with ``dx``
    signed (a meridian run tail to nose gives the same); vertical segments add nothing.

    Parameters
    ----------
    x, r : array_like, shape (k,)
        Stations along the axis and radii there [m], ``r >= 0`` and not all zero.
    """
    x, r = np.asarray(x, dtype=float), np.asarray(r, dtype=float)
    x0, dx, r0, r1 = x[:-1], np.diff(x), r[:-1], r[1:]
    area = dx * (r0**2 + r0 * r1 + r1**2) / 3.0
    mom = dx * (x0 * (r0**2 + r0 * r1 + r1**2) / 3.0
                + dx * (r0**2 / 12.0 + r0 * r1 / 6.0 + r1**2 / 4.0))  # fmt: skip
    return float(np.pi * abs(area.sum())), float(mom.sum() / area.sum())


@dataclass(frozen=True)
class _Rule:
    t: NDArray[np.float64]
    w: NDArray[np.float64]


def _gauss(n: int) -> _Rule:
    t, w = np.polynomial.legendre.leggauss(n)
    return _Rule(0.5 * (t + 1.0), 0.5 * w)


def _graded_self(n: int) -> _Rule:
    """Points on [0, 1] graded toward the midpoint, a log singularity: ``t = 1/2 +- u^3 / 2``."""
    u = _gauss(n)
    half_t = 0.5 * u.t**3
    half_w = 1.5 * u.t**2 * u.w
    return _Rule(np.r_[0.5 - half_t, 0.5 + half_t], np.r_[half_w, half_w])


_RULES = tuple((start, _gauss(points)) for start, points in _TIERS)
_SELF = _graded_self(_SELF_POINTS)


@dataclass(frozen=True)
class PanelAddedMass:
    """Added-mass matrix entries of a body of revolution per unit fluid density.

    The body's axis is the ``x`` axis of the meridian's coordinates (``x`` along
    the axis as given, ``r`` the radius); the lateral entries are for a
    translation along one transverse axis and the rotation about the other
    (sway and yaw; heave and pitch are the same by symmetry).

    Attributes
    ----------
    volume : float
        Volume of the panelled body [m^3].
    centroid : float
        ``x`` of its volume centroid [m] (the reference point of ``coupling`` and
        ``rotation_centroid``).
    axial : float
        ``m_11 / rho``, axial translation (surge) [m^3].
    lateral : float
        ``m_22 / rho = m_33 / rho``, transverse translation [m^3].
    coupling : float
        ``m_26 / rho``, transverse translation - rotation about the centroid: the
        transverse added momentum per unit rotation rate that moves the body's
        points at ``x`` with ``(x - centroid)`` times the rate [m^4].
    rotation_centroid : float
        ``m_66 / rho = m_55 / rho``, rotation about a transverse axis through the
        centroid [m^5].
    coupling_transpose : float
        ``m_62 / rho`` from the rotation's potential [m^4]; equals ``coupling``
        (the matrix is symmetric) to the discretisation error.
    panels : int
        Number of panels.
    """

    volume: float
    centroid: float
    axial: float
    lateral: float
    coupling: float
    rotation_centroid: float
    coupling_transpose: float
    panels: int

    @property
    def centre(self) -> float:
        """``x`` of the lateral added-mass centre, where the coupling vanishes [m]."""
        return self.centroid + self.coupling / self.lateral

    @property
    def rotation(self) -> float:
        """Rotation added inertia about the lateral added-mass centre per density [m^5]."""
        return self.rotation_centroid - self.coupling**2 / self.lateral


def _panel_integrals(xc, rc, xa, ra, dxp, drp, lp, nx, nr, rule: _Rule, i, j):
    """Integrals over panels ``j`` seen from collocation points ``i`` (index arrays).

    Returns ``(S0, D0, S1, Sx1, Sr1, D1)``, each of shape ``i.shape``: the kernels
    times ``r_q ds_q``, and mode 1's single layer also times ``x_q`` and ``r_q``.
    """
    t = rule.t
    xq = xa[j][..., None] + dxp[j][..., None] * t
    rq = ra[j][..., None] + drp[j][..., None] * t
    s0, d0, s1, d1 = _ring_kernels(xc[i][..., None], rc[i][..., None], xq, rq,
                                   nx[j][..., None], nr[j][..., None])  # fmt: skip
    wr = rule.w * rq * lp[j][..., None]
    sw = s1 * wr
    return [(s0 * wr).sum(-1), (d0 * wr).sum(-1), sw.sum(-1), (sw * xq).sum(-1),
            (sw * rq).sum(-1), (d1 * wr).sum(-1)]  # fmt: skip


def panel_added_mass(x_nodes: ArrayLike, r_nodes: ArrayLike) -> PanelAddedMass:
    """Added masses of the body of revolution whose meridian is a polyline.

    Parameters
    ----------
    x_nodes, r_nodes : array_like, shape (n + 1,)
        Panel end points along the meridian from one pole to the other [m]: the
        first and last radius zero (on the axis), the others positive. Between
        them the body is the surface of revolution of the straight panels.

    Returns
    -------
    PanelAddedMass
        Per unit fluid density.

    Raises
    ------
    ValueError
        A meridian that does not start and end on the axis, a zero-length panel or
        a node off the positive half-plane.
    """
    xn = np.asarray(x_nodes, dtype=float)
    rn = np.asarray(r_nodes, dtype=float)
    if xn.shape != rn.shape or xn.ndim != 1 or xn.size < 3:
        raise ValueError("x_nodes and r_nodes: the same 1-d shape, at least 3 nodes")
    if rn[0] != 0.0 or rn[-1] != 0.0 or np.any(rn[1:-1] <= 0.0):
        raise ValueError("the meridian must start and end on the axis (r = 0), r > 0 between")
    xa, ra = xn[:-1], rn[:-1]
    dxp, drp = np.diff(xn), np.diff(rn)
    lp = np.hypot(dxp, drp)
    if np.any(lp <= 0.0):
        raise ValueError("zero-length panel in the meridian")
    n = lp.size
    # outward normal of a meridian running nose (small x) to tail: (-dr, dx) / l ... oriented
    # so that it points away from the axis where the panel runs along x
    sign = 1.0 if np.sum(dxp * (ra + 0.5 * drp)) > 0 else -1.0
    nx, nr = -sign * drp / lp, sign * dxp / lp
    xc, rc = xa + 0.5 * dxp, ra + 0.5 * drp
    # distance of collocation point i from panel j's midpoint, in panel j's lengths
    dist = np.hypot(xc[:, None] - xc[None, :], rc[:, None] - rc[None, :]) / lp[None, :]
    np.fill_diagonal(dist, -1.0)  # the panel itself: its own rule
    mats = [np.empty((n, n)) for _ in range(6)]
    args = (xc, rc, xa, ra, dxp, drp, lp, nx, nr)
    bounds = [start for start, _ in _RULES[1:]] + [np.inf]
    for (start, rule), stop in zip(_RULES, bounds, strict=True):
        ii, jj = np.nonzero((dist >= start) & (dist < stop))
        for mat, part in zip(mats, _panel_integrals(*args, rule, ii, jj), strict=True):
            mat[ii, jj] = part
    diag = np.arange(n)
    for mat, part in zip(mats, _panel_integrals(*args, _SELF, diag, diag), strict=True):
        mat[diag, diag] = part
    S0, D0, S1, Sx1, Sr1, D1 = mats
    # volume and centroid of the panelled body (exact for straight panels)
    volume, centroid = polyline_volume_centroid(xn, rn)
    # panel integrals of r, x r and r^2 over ds (exact)
    int_r = lp * rc
    int_xr = lp * (xa * ra + 0.5 * (xa * drp + dxp * ra) + dxp * drp / 3.0)
    int_rr = lp * (ra**2 + ra * (ra + drp) + (ra + drp) ** 2) / 3.0
    eye = 0.5 * np.eye(n)
    # mode 0: surge
    phi_x = np.linalg.solve(eye - D0, -(S0 @ nx))
    axial = -2.0 * np.pi * float(phi_x @ (nx * int_r))
    # mode 1: sway and yaw about the centroid, one factorisation for both
    rhs_v = -(S1 @ nr)
    rhs_r = -((Sx1 - centroid * S1) @ nr - Sr1 @ nx)
    phi = np.linalg.solve(eye - D1, np.stack([rhs_v, rhs_r], axis=1))
    b_rot = nr * (int_xr - centroid * int_r) - nx * int_rr  # int of dphi_6/dn r ds
    lateral = -np.pi * float(phi[:, 0] @ (nr * int_r))
    coupling = -np.pi * float(phi[:, 0] @ b_rot)
    rotation_c = -np.pi * float(phi[:, 1] @ b_rot)
    coupling_t = -np.pi * float(phi[:, 1] @ (nr * int_r))
    return PanelAddedMass(volume=volume, centroid=centroid, axial=axial,
                          lateral=lateral, coupling=coupling, rotation_centroid=rotation_c,
                          coupling_transpose=coupling_t, panels=n)  # fmt: skip


Profile = tuple[tuple[float, float], ...]
"""A hull profile: ``(x / L from the nose, r / R)`` pairs, nose to tail, ``R = D_m / 2`` [-]."""


def _closed_meridian(xs: NDArray, rs: NDArray) -> tuple[NDArray, NDArray]:
    """The profile's polyline closed on the axis: flat end discs where an end radius is > 0."""
    if rs[0] > 0.0:
        xs, rs = np.r_[xs[0], xs], np.r_[0.0, rs]
    if rs[-1] > 0.0:
        xs, rs = np.r_[xs, xs[-1]], np.r_[rs, 0.0]
    return xs, rs


def meridian_panels(
    x: ArrayLike, r: ArrayLike, panels: int = DEFAULT_PANELS
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Panel end points on a piecewise-linear meridian, closed on the axis.

    Every vertex of the polyline is a panel end; each segment gets panels in
    proportion to its length (at least one), spaced by a cosine law so that they
    are finer at the segment's ends (the corners of the outline).

    Parameters
    ----------
    x, r : array_like, shape (k,)
        The outline from the nose to the tail: ``x`` increasing [m], ``r >= 0``
        [m]. An end with a radius above zero is closed by a flat disc.
    panels : int
        Approximate number of panels (at least the number of segments).

    Returns
    -------
    x_nodes, r_nodes : numpy.ndarray
        Panel end points, first and last on the axis [m].
    """
    xs, rs = _closed_meridian(np.asarray(x, dtype=float), np.asarray(r, dtype=float))
    seg = np.hypot(np.diff(xs), np.diff(rs))
    keep = np.r_[True, seg > 0.0]  # drop repeated points
    xs, rs = xs[keep], rs[keep]
    seg = seg[seg > 0.0]
    counts = np.maximum(1, np.rint(panels * seg / seg.sum()).astype(int))
    px, pr = [xs[:1]], [rs[:1]]
    for i, c in enumerate(counts):
        t = 0.5 * (1.0 - np.cos(np.pi * np.arange(1, c + 1) / c))
        px.append(xs[i] + (xs[i + 1] - xs[i]) * t)
        pr.append(rs[i] + (rs[i + 1] - rs[i]) * t)
    xn, rn = np.concatenate(px), np.concatenate(pr)
    rn[0] = rn[-1] = 0.0
    return xn, rn


def profile_volume_centroid(profile: Sequence[Sequence[float]]) -> tuple[float, float]:
    """Volume and centroid of the body of revolution of a unit-length, unit-radius profile.

    Parameters
    ----------
    profile : sequence of (x / L, r / R)
        The outline, piecewise linear [-].

    Returns
    -------
    volume : float
        Volume over ``L R^2`` [-] (a cylinder: pi).
    centroid : float
        Volume centroid from the nose over ``L`` [-].
    """
    p = np.asarray(profile, dtype=float)
    return polyline_volume_centroid(p[:, 0], p[:, 1])


def profile_radius_at(profile: Sequence[Sequence[float]], x_over_length: ArrayLike) -> NDArray:
    """Radius of the outline at stations along the hull, over ``R`` [-] (0 off the hull).

    Parameters
    ----------
    profile : sequence of (x / L, r / R)
    x_over_length : array_like
        Stations from the nose over ``L`` [-].
    """
    p = np.asarray(profile, dtype=float)
    return np.interp(np.asarray(x_over_length, dtype=float), p[:, 0], p[:, 1], left=0.0,
                     right=0.0)  # fmt: skip


@dataclass(frozen=True)
class ProfileAddedMass:
    """Added masses of a hull from its profile, per unit air density (SI), batch shape ``S``.

    Attributes
    ----------
    volume : numpy.ndarray
        Volume of the profile's body of revolution [m^3].
    centroid : numpy.ndarray
        Its volume centroid aft of the nose [m].
    axial : numpy.ndarray
        ``M_Ax / rho`` [m^3].
    lateral : numpy.ndarray
        ``M_Ay / rho = M_Az / rho`` [m^3].
    centre_aft : numpy.ndarray
        Lateral added-mass centre aft of the volume centroid [m]; the
        transverse translation-rotation coupling vanishes about it.
    rotation : numpy.ndarray
        ``I_A / rho``, pitch and yaw added inertia about the lateral added-mass
        centre [m^5].
    rotation_centroid : numpy.ndarray
        The same about the volume centroid, ``rotation + lateral centre_aft^2`` [m^5].
    transverse_inertia : numpy.ndarray
        The displaced volume's moment of inertia about a transverse axis through
        its centroid per unit density [m^5] (Lamb's ``k'`` is ``rotation_centroid``
        over it).
    panels : int
        Panels used on the meridian.
    """

    volume: NDArray[np.float64]
    centroid: NDArray[np.float64]
    axial: NDArray[np.float64]
    lateral: NDArray[np.float64]
    centre_aft: NDArray[np.float64]
    rotation: NDArray[np.float64]
    rotation_centroid: NDArray[np.float64]
    transverse_inertia: NDArray[np.float64]
    panels: int

    @property
    def k1(self) -> NDArray[np.float64]:
        """Axial coefficient, ``M_Ax / (rho V)`` [-]."""
        return self.axial / self.volume

    @property
    def k2(self) -> NDArray[np.float64]:
        """Transverse coefficient, ``M_Ay / (rho V)`` [-]."""
        return self.lateral / self.volume

    @property
    def k_prime(self) -> NDArray[np.float64]:
        """Rotational coefficient about the centroid over the displaced air's inertia [-]."""
        return self.rotation_centroid / self.transverse_inertia


def _transverse_inertia(x: NDArray, r: NDArray, centroid: float) -> float:
    """``int ((x - xc)^2 + r^2 / 4) pi r^2 dx`` of a piecewise-linear outline (3-point Gauss,
    exact: degree 4 per segment)."""
    t, w = np.polynomial.legendre.leggauss(3)
    t, w = 0.5 * (t + 1.0), 0.5 * w
    dx = np.diff(x)
    xq = x[:-1, None] + dx[:, None] * t
    rq = r[:-1, None] + np.diff(r)[:, None] * t
    return float(np.pi * np.sum(dx[:, None] * w * rq**2 * ((xq - centroid) ** 2 + rq**2 / 4)))


@lru_cache(maxsize=256)
def unit_profile_added_mass(profile: Profile, fineness_ratio: float,
                            panels: int = DEFAULT_PANELS) -> ProfileAddedMass:  # fmt: skip
    """Added masses of a profile's hull of unit length (cached per geometry).

    Parameters
    ----------
    profile : tuple of (x / L, r / R)
        The outline, nose to tail (hashable: the cache key).
    fineness_ratio : float
        ``L / D_m`` [-]: the hull is ``L = 1``, ``R = 1 / (2 f)``.
    panels : int
        Panels on the meridian.

    Returns
    -------
    ProfileAddedMass
        Of the unit hull (floats): volumes [L^3], inertias [L^5], lengths [L].
    """
    p = np.asarray(profile, dtype=float)
    x, r = p[:, 0], p[:, 1] / (2.0 * fineness_ratio)
    sol = panel_added_mass(*meridian_panels(x, r, panels))
    volume, centroid = profile_volume_centroid(p)
    volume /= (2.0 * fineness_ratio) ** 2
    return ProfileAddedMass(
        volume=np.float64(volume), centroid=np.float64(centroid), axial=np.float64(sol.axial),
        lateral=np.float64(sol.lateral), centre_aft=np.float64(sol.centre - sol.centroid),
        rotation=np.float64(sol.rotation), rotation_centroid=np.float64(sol.rotation_centroid),
        transverse_inertia=np.float64(_transverse_inertia(x, r, centroid)), panels=sol.panels,
    )  # fmt: skip


def profile_added_mass(profile: Profile, length: ArrayLike, max_diameter: ArrayLike,
                       panels: int = DEFAULT_PANELS) -> ProfileAddedMass:  # fmt: skip
    """Added masses per unit density of hulls of one profile, any length and diameter.

    The panel solution depends on the profile and the fineness ratio only; it is
    computed once per distinct ratio (and cached across calls) and scaled:
    volumes with ``L^3``, inertias with ``L^5``, lengths with ``L``. A batch of
    geometrically similar hulls (a sweep's ``hull_scale``) costs one solution.

    Parameters
    ----------
    profile : tuple of (x / L, r / R)
        The outline, nose to tail [-].
    length, max_diameter : array_like
        ``L`` and ``D_m`` [m], broadcast together (batch shape ``S``).
    panels : int
        Panels on the meridian.

    Returns
    -------
    ProfileAddedMass
        Arrays of shape ``S``; NaN where a length or diameter is not positive and finite.
    """
    length, diameter = np.broadcast_arrays(np.asarray(length, dtype=float),
                                           np.asarray(max_diameter, dtype=float))  # fmt: skip
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = length / diameter
    good = np.isfinite(ratio) & (ratio > 0) & (length > 0)
    # a batch's invalid variants (a length or diameter out of bounds) get NaN, not a solution
    unique, inverse = np.unique(np.where(good, ratio, 1.0), return_inverse=True)
    units = [unit_profile_added_mass(profile, float(f), panels) for f in unique]
    inverse = inverse.reshape(ratio.shape)

    def gather(name: str, power: int) -> NDArray[np.float64]:
        value = np.array([getattr(u, name) for u in units])[inverse] * length**power
        return np.where(good, value, np.nan)

    return ProfileAddedMass(
        volume=gather("volume", 3), centroid=gather("centroid", 1), axial=gather("axial", 3),
        lateral=gather("lateral", 3), centre_aft=gather("centre_aft", 1),
        rotation=gather("rotation", 5), rotation_centroid=gather("rotation_centroid", 5),
        transverse_inertia=gather("transverse_inertia", 5), panels=units[0].panels,
    )  # fmt: skip
