"""The paper's decoupled 4-state hover models of a block of variants (Eqs. 8-9).

One reason: the state and input matrices of the longitudinal ``[u, w, q,
theta]`` and lateral ``[v, p, r, phi]`` models about the dynamic centers, from
the mass properties (:mod:`.engine_mass`) and the rotors' hover state
(:mod:`.engine_hover`) as per-rotor sums with the hub positions measured from
the longitudinal DC, ``xi = x + X_DC``. The state matrices give the stability
derivative columns; the input matrix ``B = M_diag^-1 G_DC`` gives the per-rotor
control columns, from which :mod:`.control_power` forms the Table 2 and the
vehicle-file mixings' sensitivities.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from hoverlta.analysis.sweep.columns import SENSITIVITY_RESPONSES, user_mixing_column
from hoverlta.analysis.sweep.control_power import (
    ACCELERATIONS,
    ControlColumns,
    clean_rows,
    table2_rows,
    user_mixing_rows,
)
from hoverlta.analysis.sweep.engine_fields import FloatArray, Put
from hoverlta.core.mass_properties import MassProperties
from hoverlta.core.rotor.state import RotorHoverState

__all__ = ["CENTRE_TOL", "put_control_sensitivities", "put_stability_derivatives"]

CENTRE_TOL = 1e-6
"""As :func:`hoverlta.core.mixing.standard_mixings`: rotors with ``|y|`` below are central [m]."""


def put_stability_derivatives(
    put: Put,
    d: MassProperties,
    h: RotorHoverState,
    xi: FloatArray,
    y: FloatArray,
    spin: FloatArray,
    ok: np.ndarray,
) -> None:
    """Write the stability derivatives of the paper's models (Eqs. 8-9) for a block.

    Parameters
    ----------
    put : Put
        Column writer of the block.
    d : MassProperties
        The block's mass properties.
    h : RotorHoverState
        The rotors' hover state.
    xi : numpy.ndarray, shape (n, B)
        Hub x from the longitudinal DC, ``x + X_DC`` [m].
    y : numpy.ndarray, shape (n, B) or (n, 1)
        Hub y [m], 0 for inactive rotors.
    spin : numpy.ndarray, shape (n, B) or (n, 1)
        Spin directions (+1 or -1) [-].
    ok : numpy.ndarray of bool, shape (B,)
        Feasible variants.

    Notes
    -----
    Columns: ``X_theta``, ``Y_phi`` [m/s^2/rad], ``Z_w`` [1/s], ``Z_q`` [m/s],
    ``M_w`` [1/(m s)], ``M_q``, ``L_p``, ``L_r``, ``N_p``, ``N_r`` [1/s],
    ``M_theta``, ``L_phi``, ``N_phi`` [1/s^2].
    """
    nb = ok.size
    T_w, Mz, Jdq, Jdp, Jdr = h.T_w, d.M_z, d.I_yy_DC, d.I_xx_DC, d.I_zz_DC
    Twx = T_w * xi
    a_ww = -T_w.sum(axis=0) / Mz
    a_wq = Twx.sum(axis=0) / Mz
    a_qw = Twx.sum(axis=0) / Jdq
    a_qq = -(Twx * xi).sum(axis=0) / Jdq
    a_qt = np.broadcast_to(-d.pitch_stiffness / Jdq, (nb,))
    a_pp = -(T_w * y * y).sum(axis=0) / Jdp
    a_pr = (h.T_Omega * spin * y).sum(axis=0) / Jdp
    a_pf = np.broadcast_to(-d.roll_stiffness / Jdp, (nb,))
    a_rp = (spin * h.Q_w * y).sum(axis=0) / Jdr
    a_rr = -(spin * spin * h.Q_Omega).sum(axis=0) / Jdr
    a_rf = -d.yaw_roll_stiffness / Jdr
    for name, val in (
        ("X_theta", d.Z_A / d.M_x),
        ("Z_w", a_ww),
        ("Z_q", a_wq),
        ("M_w", a_qw),
        ("M_q", a_qq),
        ("M_theta", a_qt),
        ("Y_phi", -d.Z_A / d.M_y),
        ("L_p", a_pp),
        ("L_r", a_pr),
        ("L_phi", a_pf),
        ("N_p", a_rp),
        ("N_r", a_rr),
        ("N_phi", a_rf),
    ):
        put(name, val, ok)


def put_control_sensitivities(
    put: Put,
    d: MassProperties,
    h: RotorHoverState,
    x: FloatArray,
    xi: FloatArray,
    y: FloatArray,
    z: FloatArray,
    spin: FloatArray,
    act: np.ndarray,
    ok: np.ndarray,
    mixings: Mapping[str, FloatArray],
) -> None:
    """Write the Table 2 and vehicle-file mixings' control sensitivities of a block.

    Parameters
    ----------
    put : Put
        Column writer of the block.
    d : MassProperties
        The block's mass properties.
    h : RotorHoverState
        The rotors' hover state.
    x, y, z : numpy.ndarray, shape (n, B) or (n, 1)
        Hub positions from the CG [m] (``x``, ``y``: 0 for inactive rotors).
    xi : numpy.ndarray, shape (n, B)
        Hub x from the longitudinal DC [m].
    spin : numpy.ndarray, shape (n, B) or (n, 1)
        Spin directions (+1 or -1) [-].
    act : numpy.ndarray of bool, shape (n, B) or (n, 1)
        Which rotors are active.
    ok : numpy.ndarray of bool, shape (B,)
        Feasible variants.
    mixings : mapping of str to numpy.ndarray
        Vehicle-file mixings, per-rotor weights ``(n, 3)`` [rad per unit].

    Notes
    -----
    Columns: ``<mixing>_<response>`` of
    :data:`~hoverlta.analysis.sweep.columns.SENSITIVITY_RESPONSES` and
    :func:`~hoverlta.analysis.sweep.columns.user_mixing_column`
    [m/s^2 or rad/s^2 per unit].
    """
    nb = ok.size
    T, T_th = h.thrust, h.T_theta0
    inv_p, inv_q, inv_r = 1.0 / d.I_xx_DC, 1.0 / d.I_yy_DC, 1.0 / d.I_zz_DC
    cc = ControlColumns(
        collective=np.stack(np.broadcast_arrays(
            -T_th / d.M_z, -T_th * y * inv_p, T_th * xi * inv_q, spin * h.Q_theta0 * inv_r)),
        thrust=T,
        lon_q=T * (z + d.Z_DC) * inv_q,
        lon_r=-T * y * inv_r,
        lat_p=-T * (z + d.Z_DC_lateral) * inv_p,
        lat_r=T * (x + d.X_DC_lateral) * inv_r,
        inv_mx=1.0 / d.M_x,
        inv_my=1.0 / d.M_y,
    )  # fmt: skip
    rows = table2_rows(cc, y, xi, act, CENTRE_TOL)
    for mixing, responses in SENSITIVITY_RESPONSES.items():
        vals, avail = rows[mixing]
        stacked = clean_rows(np.stack([np.broadcast_to(vals[k], (nb,)) for k in responses]))
        mask = ok & avail
        for k, v in zip(responses, stacked, strict=True):
            put(f"{mixing}_{k}", v, mask)
    for name, vals in user_mixing_rows(cc, mixings).items():
        stacked = clean_rows(np.stack([np.broadcast_to(vals[k], (nb,)) for k in ACCELERATIONS]))
        for k, v in zip(ACCELERATIONS, stacked, strict=True):
            put(user_mixing_column(name, k), v, ok)
