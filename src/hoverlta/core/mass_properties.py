"""Mass properties of a hovering airship: primed masses, dynamic centers, springs.

The one implementation of paper Eqs. 3-6 for any number of vehicles at once
(``docs/mass-properties.md``). The rigid body carries the mass ``M`` and the
inertias about the CG; the hull's added masses act at the CB ``r_B`` and the
tail's at its centre ``r_T``, both in the plane of symmetry (``y = 0``). The
6x6 mass matrix about the CG (:func:`hoverlta.core.mass_matrix.mass_matrix`)
then has a diagonal translational block ``M'_x, M'_y, M'_z``, four
translation-rotation couplings and one product of inertia, so the
dynamic-center (DC) transform ``T = M_t^-1 C`` has four entries and the
inertias about the DCs are closed forms:

    M'_x = M + M_Ax (+ tail),   C_uq = sum m_x z,   C_vp = -sum m_y z,
    C_vr = sum m_y x,           C_wq = -sum m_z x   (sums over hull and tail),
    X_DC = C_wq / P_z,  Z_DC = -C_uq / P_x,  X*_DC = -C_vr / P_y,  Z*_DC = C_vp / P_y,
    J_DC = J - T^T C - C^T T + T^T M_t T   (the parallel-axis transfer),

with ``P = M'`` for the consistent convention and ``P = M_empty + M_A`` for the
``"paper"`` one (the DC placed with the empty vehicle). The attitude springs
about the DCs include the pendulum term of the resultant aerodynamic force
``Z_A = F_B - M g`` (model-notes "Attitude springs"); the undamped pitch and
roll frequencies and the closed-form instant centers follow.

Arrays broadcast: per-vehicle inputs of any batch shape ``S``, 3-vectors
``S + (3,)``; every result has shape ``S``. The general 6x6 formulation
(:mod:`hoverlta.core.dynamic_center`) is what the coupled model uses and what
the tests compare these closed forms with.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.constants import G0
from hoverlta.core.jit import batch_empty, python_seconds, run_kernel

__all__ = ["DC_CONVENTIONS", "MassProperties", "mass_properties"]

DC_CONVENTIONS = ("consistent", "paper")

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class MassProperties:
    """Mass properties about the CG and the dynamic centers (SI), batch shape ``S``.

    Attributes
    ----------
    g : float
        Gravity [m/s^2].
    mass, buoyancy : numpy.ndarray
        Total mass ``M`` with payload [kg] and buoyant force ``F_B`` [N].
    M_x, M_y, M_z : numpy.ndarray
        ``M'_x = M + M_Ax``, ``M'_y = M + M_Ay + M_AT``, ``M'_z = M + M_Az + M_AT`` [kg].
    I_xx, I_yy, I_zz, I_xz : numpy.ndarray
        Inertias about the CG with the added inertias and the added masses'
        transfer terms (``I'_yy = I_yy + I_A + M_Ax Z_B^2 + M_AT l_T^2 ...``) [kg m^2].
    X_DC, Z_DC : numpy.ndarray
        Longitudinal DC aft of and above the CG [m] (paper Eq. 4).
    X_DC_lateral, Z_DC_lateral : numpy.ndarray
        Lateral-directional DC aft of and above the CG, the paper's
        ``X*_DC``, ``Z*_DC`` [m] (Eq. 5).
    I_xx_DC, I_zz_DC, I_xz_DC : numpy.ndarray
        Roll, yaw and product of inertia about the lateral DC [kg m^2].
    I_yy_DC : numpy.ndarray
        Pitch inertia about the longitudinal DC [kg m^2].
    pitch_stiffness : numpy.ndarray
        ``-dM/dtheta`` about the DC, ``F_B Z_B - Z_A Z_DC`` [N m/rad].
    roll_stiffness : numpy.ndarray
        ``-dL/dphi`` about the DC, ``F_B (Z_B - Z*_DC) + M g Z*_DC`` [N m/rad].
    yaw_roll_stiffness : numpy.ndarray
        ``-dN/dphi`` about the lateral DC, ``Z_A X*_DC - F_B X_B`` [N m/rad]: the
        side force of the tilted resultant at the CG's station yaws a vehicle
        whose DC is aft of the CG (the paper's Eq. 9 omits it).
    """

    g: float
    mass: FloatArray
    buoyancy: FloatArray
    M_x: FloatArray
    M_y: FloatArray
    M_z: FloatArray
    I_xx: FloatArray
    I_yy: FloatArray
    I_zz: FloatArray
    I_xz: FloatArray
    X_DC: FloatArray
    Z_DC: FloatArray
    X_DC_lateral: FloatArray
    Z_DC_lateral: FloatArray
    I_xx_DC: FloatArray
    I_yy_DC: FloatArray
    I_zz_DC: FloatArray
    I_xz_DC: FloatArray
    pitch_stiffness: FloatArray
    roll_stiffness: FloatArray
    yaw_roll_stiffness: FloatArray

    @property
    def weight(self) -> FloatArray:
        """``M g`` [N]."""
        return self.mass * self.g

    @property
    def beta(self) -> FloatArray:
        """Buoyancy ratio ``F_B / (M g)`` [-]."""
        return self.buoyancy / self.weight

    @property
    def Z_A(self) -> FloatArray:
        """Resultant aerodynamic force in trim, ``F_B - M g`` [N] (minus the rotor load)."""
        return self.buoyancy - self.weight

    @property
    def omega_theta(self) -> FloatArray:
        """Undamped pitch frequency, ``sqrt(-dM/dtheta|DC / I'_yyDC)`` [rad/s]; NaN when
        the spring is negative (statically unstable)."""
        return _sqrt_or_nan(self.pitch_stiffness / self.I_yy_DC)

    @property
    def omega_phi(self) -> FloatArray:
        """Undamped roll frequency, ``sqrt(-dL/dphi|DC / I'_xxDC)`` [rad/s]; NaN when
        the spring is negative."""
        return _sqrt_or_nan(self.roll_stiffness / self.I_xx_DC)

    @property
    def statically_stable(self) -> NDArray[np.bool_]:
        """Positive pitch and roll springs about the DCs (CB high enough above the DC)."""
        return (self.pitch_stiffness > 0) & (self.roll_stiffness > 0)

    @property
    def Z_IC(self) -> FloatArray:
        """Longitudinal instant center above the longitudinal DC,
        ``-Z_A / (M'_x omega_theta^2)`` [m]; NaN (undefined) without a pitch
        frequency, e.g. the CB at the CG."""
        return _instant_center(self.Z_A, self.M_x, self.omega_theta)

    @property
    def Z_IC_lateral(self) -> FloatArray:
        """Lateral instant center above the lateral DC, ``-Z_A / (M'_y omega_phi^2)`` [m];
        NaN (undefined) without a roll frequency."""
        return _instant_center(self.Z_A, self.M_y, self.omega_phi)

    @property
    def longitudinal_position(self) -> FloatArray:
        """Body-axis position of the longitudinal DC from the CG [m], shape ``S + (3,)``."""
        return np.stack(np.broadcast_arrays(-self.X_DC, 0.0, -self.Z_DC), axis=-1)

    @property
    def lateral_position(self) -> FloatArray:
        """Body-axis position of the lateral DC from the CG [m], shape ``S + (3,)``."""
        return np.stack(np.broadcast_arrays(-self.X_DC_lateral, 0.0, -self.Z_DC_lateral), axis=-1)

    @property
    def dc_transform(self) -> FloatArray:
        """The DC transform ``T`` of ``v_DC = v + T omega`` [m], shape ``S + (3, 3)``.

        Rows u, v, w; columns p, q, r: ``T_uq = -Z_DC``, ``T_vp = Z*_DC``,
        ``T_vr = -X*_DC``, ``T_wq = X_DC``, the others zero.
        """
        shape = np.broadcast_shapes(self.X_DC.shape, self.Z_DC_lateral.shape)
        t = np.zeros(shape + (3, 3))
        t[..., 0, 1] = -self.Z_DC
        t[..., 1, 0] = self.Z_DC_lateral
        t[..., 1, 2] = -self.X_DC_lateral
        t[..., 2, 1] = self.X_DC
        return t


def _instant_center(Z_A: NDArray, mass: NDArray, omega: NDArray) -> FloatArray:
    """``-Z_A / (M' omega^2)`` [m], NaN where ``omega`` is zero or undefined (no warning).

    With no resultant force (``Z_A = 0``) and a frequency the IC is at the DC (0).
    """
    denominator = np.asarray(mass * omega**2, dtype=float)
    defined = np.isfinite(denominator) & (denominator > 0)
    safe = np.where(defined, denominator, 1.0)
    return np.where(defined, -np.asarray(Z_A, dtype=float) / safe, np.nan)


def _sqrt_or_nan(x: NDArray) -> FloatArray:
    """Square root of a spring over an inertia; NaN (no frequency) when the spring is
    negative (statically unstable), without a floating-point warning."""
    x = np.asarray(x, dtype=float)
    return np.sqrt(np.where(x >= 0, x, np.nan))


def _vector(name: str, v: ArrayLike) -> FloatArray:
    v = np.asarray(v, dtype=float)
    if v.shape[-1:] != (3,):
        raise ValueError(f"{name} must have shape (..., 3), got {v.shape}")
    return v


def mass_properties(
    *,
    mass: ArrayLike,
    empty_mass: ArrayLike,
    buoyancy: ArrayLike,
    I_xx: ArrayLike,
    I_yy: ArrayLike,
    I_zz: ArrayLike,
    I_xz: ArrayLike,
    r_B: ArrayLike,
    hull_added_mass: ArrayLike,
    hull_added_inertia: ArrayLike,
    r_T: ArrayLike,
    tail_added_mass: ArrayLike,
    tail_added_inertia: ArrayLike,
    g: float = G0,
    dc_convention: str = "consistent",
    r_A: ArrayLike | None = None,
) -> MassProperties:
    """Mass properties about the CG and the dynamic centers (paper Eqs. 3-6).

    Parameters
    ----------
    mass : array_like
        Total mass with payload ``M`` [kg]; the payload sits at the CG.
    empty_mass : array_like
        Mass without payload [kg]; used only by ``dc_convention="paper"``.
    buoyancy : array_like
        Buoyant force ``F_B`` [N].
    I_xx, I_yy, I_zz, I_xz : array_like
        Rigid-body inertias about the CG [kg m^2] (``I_xz = int x z dm``).
    r_B : array_like, shape (..., 3)
        Centre of buoyancy (hull centre) from the CG, body axes, ``y = 0`` [m].
    hull_added_mass : array_like, shape (..., 3)
        ``M_Ax, M_Ay, M_Az`` [kg], acting at ``r_A``.
    hull_added_inertia : array_like, shape (..., 3)
        Hull added inertia about ``r_A`` in roll, pitch, yaw [kg m^2].
    r_T : array_like, shape (..., 3)
        Centre of the tail's added mass, body axes, ``y = 0`` [m].
    tail_added_mass : array_like, shape (..., 3)
        Tail added mass along x, y, z (paper: ``0, M_AT, M_AT``) [kg].
    tail_added_inertia : array_like, shape (..., 3)
        Tail added inertia about its centre in roll, pitch, yaw [kg m^2].
    g : float, optional
        Gravity [m/s^2].
    dc_convention : {"consistent", "paper"}
        ``"consistent"`` places the DC with the loaded vehicle (default);
        ``"paper"`` with the empty vehicle (the paper's apparent convention).
    r_A : array_like, shape (..., 3), optional
        Centre of the hull's added mass from the CG, on the hull axis, ``y = 0`` [m]:
        the lateral added-mass centre of a hull that is not fore-aft symmetric
        (:mod:`hoverlta.core.hull_panel`); default ``r_B`` (a spheroid's centre).

    Returns
    -------
    MassProperties

    Raises
    ------
    ValueError
        An unknown convention, or a CB, hull or tail centre off the plane of symmetry.
    """
    if dc_convention not in DC_CONVENTIONS:
        raise ValueError(f"dc_convention must be one of {DC_CONVENTIONS}, not {dc_convention!r}")
    M = np.asarray(mass, dtype=float)
    FB = np.asarray(buoyancy, dtype=float)
    Me = np.asarray(empty_mass, dtype=float) if dc_convention == "paper" else M
    rb = _vector("r_B", r_B)
    vectors = (rb, _vector("r_T", r_T), rb if r_A is None else _vector("r_A", r_A),
               _vector("hull_added_mass", hull_added_mass),
               _vector("hull_added_inertia", hull_added_inertia),
               _vector("tail_added_mass", tail_added_mass),
               _vector("tail_added_inertia", tail_added_inertia))  # fmt: skip
    scalars = (M, FB, Me, I_xx, I_yy, I_zz, I_xz)
    shapes = [np.shape(v) for v in scalars] + [v.shape[:-1] for v in vectors]
    if all(s == shapes[0] for s in shapes):  # (one vehicle, or a batch of all varying)
        shape = shapes[0]
    else:
        shape = np.broadcast(*scalars, *(v[..., 0] for v in vectors)).shape
    size = math.prod(shape)
    # one row per field (a 1-D batch: rows an odd number of cache lines apart, jit.batch_empty)
    flat = len(shape) == 1
    sca = batch_empty((7,), size) if flat else np.empty((7,) + shape)
    for i, v in enumerate(scalars):
        sca[i] = v
    vec = batch_empty((7, 3), size) if flat else np.empty((7, 3) + shape)
    for i, v in enumerate(vectors):
        vec[i] = v.T if v.ndim <= 2 else np.moveaxis(v, -1, 0)
    out = batch_empty((18,), size) if flat else np.empty((18,) + shape)
    off_plane = run_kernel(_mass_properties_kernel, size,
                           sca if flat else sca.reshape(7, size),
                           vec if flat else vec.reshape(7, 3, size), float(g),
                           out if flat else out.reshape(18, size))  # fmt: skip
    if off_plane:
        raise ValueError("r_B, r_A and r_T must lie in the plane of symmetry (y = 0)")
    return MassProperties(
        g=g, mass=M, buoyancy=FB, M_x=out[0], M_y=out[1], M_z=out[2], I_xx=out[3],
        I_yy=out[4], I_zz=out[5], I_xz=out[6], X_DC=out[7], Z_DC=out[8],
        X_DC_lateral=out[9], Z_DC_lateral=out[10], I_xx_DC=out[11], I_yy_DC=out[12],
        I_zz_DC=out[13], I_xz_DC=out[14], pitch_stiffness=out[15], roll_stiffness=out[16],
        yaw_roll_stiffness=out[17],
    )  # fmt: skip


@python_seconds(7e-6)  # measured per vehicle in Python
def _mass_properties_kernel(scalars, vectors, g, out):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`) of :func:`mass_properties`.

    Inputs per vehicle ``k``: ``scalars[:, k]`` ``(M, F_B, P, I_xx, I_yy, I_zz, I_xz)``
    (``P`` the empty mass for the ``"paper"`` convention, else ``M``) and
    ``vectors[:, :, k]`` ``(r_B, r_T, r_A, hull added mass, hull added inertia, tail
    added mass, tail added inertia)``, ``(7, 3)``; ``g`` [m/s^2]. Writes ``out[:, k]``:
    ``M'_x, M'_y, M'_z``, ``I'_xx, I'_yy, I'_zz, I'_xz``, ``X_DC, Z_DC, X*_DC, Z*_DC``,
    the four inertias about the DCs, the pitch, roll and yaw-roll stiffnesses.
    Returns whether a centre lies off the plane of symmetry (``y != 0``).
    The operations are those of the module docstring's closed forms, in the order of
    the numpy expressions this kernel replaced.
    """
    off_plane = False
    for k in range(scalars.shape[1]):
        m, fb, p, i_xx, i_yy, i_zz, i_xz = (scalars[0, k], scalars[1, k], scalars[2, k],
                                            scalars[3, k], scalars[4, k], scalars[5, k],
                                            scalars[6, k])  # fmt: skip
        xb, zb = vectors[0, 0, k], vectors[0, 2, k]
        xt, zt = vectors[1, 0, k], vectors[1, 2, k]
        xa, za = vectors[2, 0, k], vectors[2, 2, k]
        if vectors[0, 1, k] != 0.0 or vectors[1, 1, k] != 0.0 or vectors[2, 1, k] != 0.0:
            off_plane = True
        hm0, hm1, hm2 = vectors[3, 0, k], vectors[3, 1, k], vectors[3, 2, k]
        hj0, hj1, hj2 = vectors[4, 0, k], vectors[4, 1, k], vectors[4, 2, k]
        tm0, tm1, tm2 = vectors[5, 0, k], vectors[5, 1, k], vectors[5, 2, k]
        tj0, tj1, tj2 = vectors[6, 0, k], vectors[6, 1, k], vectors[6, 2, k]
        add0, add1, add2 = hm0 + tm0, hm1 + tm1, hm2 + tm2
        m_x, m_y, m_z = m + add0, m + add1, m + add2
        # translation-rotation couplings of the mass matrix about the CG
        c_uq = hm0 * za + tm0 * zt
        c_vp = -(hm1 * za + tm1 * zt)
        c_vr = hm1 * xa + tm1 * xt
        c_wq = -(hm2 * xa + tm2 * xt)
        jp = i_xx + hj0 + hm1 * za * za + tj0 + tm1 * zt * zt
        jq = (i_yy + hj1 + hm0 * za * za + hm2 * xa * xa + tj1 + tm0 * zt * zt
              + tm2 * xt * xt)  # fmt: skip
        jr = i_zz + hj2 + hm1 * xa * xa + tj2 + tm1 * xt * xt
        jpr = i_xz + hm1 * xa * za + tm1 * xt * zt  # I'_xz
        t_uq, t_vp, t_vr, t_wq = (
            c_uq / (p + add0),
            c_vp / (p + add1),
            c_vr / (p + add1),
            c_wq / (p + add2),
        )
        z_a = fb - m * g
        out[0, k], out[1, k], out[2, k] = m_x, m_y, m_z
        out[3, k], out[4, k], out[5, k], out[6, k] = jp, jq, jr, jpr
        out[7, k], out[8, k], out[9, k], out[10, k] = t_wq, -t_uq, -t_vr, t_vp
        out[11, k] = jp - 2.0 * t_vp * c_vp + t_vp * t_vp * m_y
        out[12, k] = (jq - 2.0 * (t_uq * c_uq + t_wq * c_wq) + t_uq * t_uq * m_x
                      + t_wq * t_wq * m_z)  # fmt: skip
        out[13, k] = jr - 2.0 * t_vr * c_vr + t_vr * t_vr * m_y
        out[14, k] = jpr + t_vp * c_vr + c_vp * t_vr - t_vp * t_vr * m_y
        out[15, k] = -(fb * zb - z_a * t_uq)
        out[16, k] = -(fb * zb + z_a * t_vp)
        out[17, k] = -(-fb * xb + z_a * t_vr)
    return off_plane
