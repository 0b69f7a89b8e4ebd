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

import numpy as np

from hoverlta.analysis.sweep.engine_fields import Put, VariantBlock
from hoverlta.core.mass_properties import MassProperties, mass_properties

__all__ = ["dynamic_centers", "put_mass_columns"]


def dynamic_centers(f: VariantBlock) -> MassProperties:
    """Mass properties and dynamic centers of a block (Eqs. 3-6), by
    :func:`hoverlta.core.mass_properties.mass_properties`.

    Parameters
    ----------
    f : VariantBlock
        The block's variants (masses [kg], inertias [kg m^2], buoyancy [N],
        CB and tail positions ``r_B``, ``r_T`` [m] in the plane of symmetry,
        added masses [kg] and inertias [kg m^2]); its ``dc_convention`` picks
        the masses that place the DCs (``"paper"``: empty mass plus added mass).

    Returns
    -------
    MassProperties
        Arrays ``(B,)`` or ``(1,)``.
    """
    a = f.a
    return mass_properties(
        mass=f.s("mass"), empty_mass=f.s("empty_mass"), buoyancy=f.s("buoyancy"),
        I_xx=f.s("I_xx"), I_yy=f.s("I_yy"), I_zz=f.s("I_zz"), I_xz=f.s("I_xz"),
        r_B=f.v3("r_B").T, hull_added_mass=f.v3("hull_added_mass").T,
        hull_added_inertia=f.v3("hull_added_inertia").T, r_T=f.v3("r_T").T,
        tail_added_mass=f.v3("tail_added_mass").T,
        tail_added_inertia=f.v3("tail_added_inertia").T, g=a.g, dc_convention=a.dc_convention,
    )  # fmt: skip


def put_mass_columns(put: Put, d: MassProperties, valid_in: np.ndarray) -> None:
    """Write the mass and dynamic-center columns of a block.

    Parameters
    ----------
    put : Put
        Column writer of the block.
    d : MassProperties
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
    put("mass", d.mass, valid_in)
    put("rotor_load", -Z_A, valid_in)
    put("beta", d.beta, valid_in)
    put("X_DC", d.X_DC, valid_in)
    put("Z_DC", d.Z_DC, valid_in)
    put("X_DC_lateral", d.X_DC_lateral, valid_in)
    put("Z_DC_lateral", d.Z_DC_lateral, valid_in)
    w2t, w2p = d.pitch_stiffness / d.I_yy_DC, d.roll_stiffness / d.I_xx_DC
    put("omega_theta", np.sqrt(w2t), valid_in & (w2t >= 0))
    put("omega_phi", np.sqrt(w2p), valid_in & (w2p >= 0))
    wt, wp = np.sqrt(w2t), np.sqrt(w2p)
    put("Z_IC", -Z_A / (d.M_x * wt * wt), valid_in & (w2t > 0))
    put("Z_IC_lateral", -Z_A / (d.M_y * wp * wp), valid_in & (w2p > 0))
