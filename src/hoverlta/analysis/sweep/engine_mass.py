"""Mass properties and dynamic centers of a block of variants (paper Eqs. 3-6).

One reason: the mass matrix of rigid body plus hull and tail added masses, and
the dynamic-center (DC) transform, in the closed form the paper's model
allows. With the added masses at points in the plane of symmetry the mass
matrix has a diagonal translational block and four coupling entries, so the
DC transform ``T`` has four entries (``T_uq``, ``T_vp``, ``T_vr``, ``T_wq``)
and the DC-frame inertias are scalars (the paper's model keeps only the
diagonal of ``M_DC``). Also the static stiffnesses about the DCs and the
columns they give (mass, rotor load, DC positions, pendulum frequencies,
instantaneous centers).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hoverlta.analysis.sweep.engine_fields import FloatArray, Put, VariantBlock

__all__ = ["DynamicCenters", "dynamic_centers", "put_mass_columns"]


@dataclass(frozen=True)
class DynamicCenters:
    """Mass properties of a block about the CG and the DCs; arrays ``(B,)`` or ``(1,)``.

    Attributes
    ----------
    g : float
        Gravity [m/s^2].
    M, FB : numpy.ndarray
        Total mass [kg] and buoyancy [N].
    Mx, My, Mz : numpy.ndarray
        Mass with added mass along x, y, z [kg].
    T_uq, T_vp, T_vr, T_wq : numpy.ndarray
        Entries of the DC transform [m].
    Jdp, Jdq, Jdr : numpy.ndarray
        Roll, pitch and yaw inertias about the DCs [kg m^2].
    Z_A : numpy.ndarray
        Net aerostatic force along z, ``FB - M g`` [N] (minus the rotor load).
    k_theta, k_phi, k_phi_n : numpy.ndarray
        ``dM/dtheta``, ``dL/dphi``, ``dN/dphi`` about the DCs [N m/rad].
    """

    g: float
    M: FloatArray
    FB: FloatArray
    Mx: FloatArray
    My: FloatArray
    Mz: FloatArray
    T_uq: FloatArray
    T_vp: FloatArray
    T_vr: FloatArray
    T_wq: FloatArray
    Jdp: FloatArray
    Jdq: FloatArray
    Jdr: FloatArray
    Z_A: FloatArray
    k_theta: FloatArray
    k_phi: FloatArray
    k_phi_n: FloatArray


def dynamic_centers(f: VariantBlock) -> DynamicCenters:
    """Mass properties and dynamic centers of a block (Eqs. 3-6).

    Parameters
    ----------
    f : VariantBlock
        The block's variants (masses [kg], inertias [kg m^2], buoyancy [N],
        CB and tail positions ``r_B``, ``r_T`` [m] in the plane of symmetry,
        added masses [kg] and inertias [kg m^2]); its ``dc_convention`` picks
        the masses that place the DCs (``"paper"``: empty mass plus added mass).

    Returns
    -------
    DynamicCenters
    """
    a = f.a
    g = a.g
    M, Me, FB = f.s("mass"), f.s("empty_mass"), f.s("buoyancy")
    rB, rT = f.v3("r_B"), f.v3("r_T")
    hm, hj = f.v3("hull_added_mass"), f.v3("hull_added_inertia")
    tm, tj = f.v3("tail_added_mass"), f.v3("tail_added_inertia")
    xb, zb, xt, zt = rB[0], rB[2], rT[0], rT[2]
    add = hm + tm
    Mx, My, Mz = M + add[0], M + add[1], M + add[2]
    C_uq = hm[0] * zb + tm[0] * zt
    C_vp = -(hm[1] * zb + tm[1] * zt)
    C_vr = hm[1] * xb + tm[1] * xt
    C_wq = -(hm[2] * xb + tm[2] * xt)
    Jp = f.s("I_xx") + hj[0] + hm[1] * zb * zb + tj[0] + tm[1] * zt * zt
    Jq = (
        f.s("I_yy")
        + hj[1]
        + hm[0] * zb * zb
        + hm[2] * xb * xb
        + tj[1]
        + tm[0] * zt * zt
        + tm[2] * xt * xt
    )
    Jr = f.s("I_zz") + hj[2] + hm[1] * xb * xb + tj[2] + tm[1] * xt * xt
    if a.dc_convention == "paper":
        Px, Py, Pz = Me + add[0], Me + add[1], Me + add[2]
    else:
        Px, Py, Pz = Mx, My, Mz
    T_uq, T_vp, T_vr, T_wq = C_uq / Px, C_vp / Py, C_vr / Py, C_wq / Pz
    Jdp = Jp - 2.0 * T_vp * C_vp + T_vp * T_vp * My
    Jdq = Jq - 2.0 * (T_uq * C_uq + T_wq * C_wq) + T_uq * T_uq * Mx + T_wq * T_wq * Mz
    Jdr = Jr - 2.0 * T_vr * C_vr + T_vr * T_vr * My
    Z_A = FB - M * g
    return DynamicCenters(
        g=g,
        M=M,
        FB=FB,
        Mx=Mx,
        My=My,
        Mz=Mz,
        T_uq=T_uq,
        T_vp=T_vp,
        T_vr=T_vr,
        T_wq=T_wq,
        Jdp=Jdp,
        Jdq=Jdq,
        Jdr=Jdr,
        Z_A=Z_A,
        k_theta=FB * zb - Z_A * T_uq,  # dM/dtheta about the DC
        k_phi=FB * zb + Z_A * T_vp,  # dL/dphi
        k_phi_n=-FB * xb + Z_A * T_vr,  # dN/dphi
    )


def put_mass_columns(put: Put, d: DynamicCenters, valid_in: np.ndarray) -> None:
    """Write the mass and dynamic-center columns of a block.

    Parameters
    ----------
    put : Put
        Column writer of the block.
    d : DynamicCenters
        The block's mass properties.
    valid_in : numpy.ndarray of bool, shape (B,)
        Variants with valid inputs.

    Notes
    -----
    Columns: ``mass`` [kg], ``rotor_load`` [N], ``beta`` [-], ``X_DC``,
    ``Z_DC``, ``X_DC_lateral``, ``Z_DC_lateral`` [m], ``omega_theta``,
    ``omega_phi`` [rad/s] (where the pendulum is stable), ``Z_IC``,
    ``Z_IC_lateral`` [m].
    """
    Z_A = d.Z_A
    put("mass", d.M, valid_in)
    put("rotor_load", -Z_A, valid_in)
    put("beta", d.FB / (d.M * d.g), valid_in)
    put("X_DC", d.T_wq, valid_in)
    put("Z_DC", -d.T_uq, valid_in)
    put("X_DC_lateral", -d.T_vr, valid_in)
    put("Z_DC_lateral", d.T_vp, valid_in)
    w2t, w2p = -d.k_theta / d.Jdq, -d.k_phi / d.Jdp
    put("omega_theta", np.sqrt(w2t), valid_in & (w2t >= 0))
    put("omega_phi", np.sqrt(w2p), valid_in & (w2p >= 0))
    wt, wp = np.sqrt(w2t), np.sqrt(w2p)
    put("Z_IC", -Z_A / (d.Mx * wt * wt), valid_in & (w2t > 0))
    put("Z_IC_lateral", -Z_A / (d.My * wp * wp), valid_in & (w2p > 0))
