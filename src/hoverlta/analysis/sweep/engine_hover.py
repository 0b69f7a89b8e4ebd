"""Rotors in hover for a block of variants: power check and dimensional hover state.

One reason: the rotor disks at their trim thrusts. The thrust a rotor's
installed power gives in hover (momentum theory with figure of merit and
transmission efficiency, the boundary check of ``hoverlta analyze``), and,
from the non-dimensional hover coefficients of :mod:`.engine_rotors`, each
rotor's torque, shaft power and the derivatives of thrust and torque with
inflow, collective and rotor speed, with the per-rotor and total columns they
give. Arrays are rotor-major ``(n, B)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hoverlta.analysis.sweep.engine_fields import FloatArray, Put, VariantBlock

__all__ = [
    "RotorDisks",
    "RotorHover",
    "hover_thrust_limit",
    "put_rotor_columns",
    "rotor_disks",
    "rotor_hover",
]


@dataclass(frozen=True)
class RotorDisks:
    """The rotor disks of a block; arrays ``(n, B)`` or ``(n, 1)`` (``rho``: ``(B,)``/``(1,)``).

    Attributes
    ----------
    rho : numpy.ndarray
        Air density [kg/m^3].
    R, area : numpy.ndarray
        Radius [m] and disk area [m^2].
    fm, eta : numpy.ndarray
        Figure of merit and transmission efficiency [-].
    omega, tip : numpy.ndarray
        Rotor speed [rad/s] and tip speed [m/s].
    force : numpy.ndarray
        ``rho A (Omega R)^2`` [N], the thrust per unit ``C_T``.
    """

    rho: FloatArray
    R: FloatArray
    area: FloatArray
    fm: FloatArray
    eta: FloatArray
    omega: FloatArray
    tip: FloatArray
    force: FloatArray


@dataclass(frozen=True)
class RotorHover:
    """The dimensional hover state of a block's rotors; arrays ``(n, B)``, 0 where not trimmed.

    Attributes
    ----------
    T : numpy.ndarray
        Thrust [N].
    torque : numpy.ndarray
        Torque [N m].
    T_w, Q_w : numpy.ndarray
        ``dT/dw`` [N s/m], ``dQ/dw`` [N s] (inflow velocity).
    T_th, Q_th : numpy.ndarray
        ``dT/dtheta0`` [N/rad], ``dQ/dtheta0`` [N m/rad].
    T_Om, Q_Om : numpy.ndarray
        ``dT/dOmega`` [N s/rad], ``dQ/dOmega`` [N m s/rad].
    p_shaft : numpy.ndarray
        Shaft power [W] (signed as the thrust).
    """

    T: FloatArray
    torque: FloatArray
    T_w: FloatArray
    Q_w: FloatArray
    T_th: FloatArray
    Q_th: FloatArray
    T_Om: FloatArray
    Q_Om: FloatArray
    p_shaft: FloatArray


def rotor_disks(f: VariantBlock) -> RotorDisks:
    """The rotor disks of a block.

    Parameters
    ----------
    f : VariantBlock
        The block (``rho`` [kg/m^3], ``radius`` [m], ``rotor_speed`` [rad/s],
        ``figure_of_merit``, ``transmission_efficiency`` [-]).

    Returns
    -------
    RotorDisks
    """
    rho = f.s("rho")
    R = f.r("radius")
    area = np.pi * R * R
    omega = f.r("rotor_speed")
    tip = omega * R
    return RotorDisks(
        rho=rho,
        R=R,
        area=area,
        fm=f.r("figure_of_merit"),
        eta=f.r("transmission_efficiency"),
        omega=omega,
        tip=tip,
        force=rho * area * tip * tip,
    )


def hover_thrust_limit(d: RotorDisks, installed_power: FloatArray, act: np.ndarray) -> FloatArray:
    """The largest thrust each rotor's installed power gives in hover.

    ``T_max = (P sqrt(2 rho A) FM eta)^(2/3)``.

    Parameters
    ----------
    d : RotorDisks
        The block's disks.
    installed_power : numpy.ndarray, shape (n, B) or (n, 1)
        Installed power per rotor [W].
    act : numpy.ndarray of bool, shape (n, B) or (n, 1)
        Which rotors are active.

    Returns
    -------
    numpy.ndarray, shape (n, B) or (n, 1)
        Maximum hover thrust [N], 0 for inactive rotors.
    """
    installed = np.where(act, installed_power, 0.0)
    return np.where(
        act, (installed * np.sqrt(2.0 * d.rho * d.area) * d.fm * d.eta) ** (2.0 / 3.0), 0.0
    )


def rotor_hover(
    d: RotorDisks,
    T: FloatArray,
    coef: dict[str, FloatArray],
    solidity: FloatArray,
    profile_drag_coefficient: FloatArray,
    actf: FloatArray,
) -> RotorHover:
    """The dimensional hover state of a block's rotors from their hover coefficients.

    Parameters
    ----------
    d : RotorDisks
        The block's disks.
    T : numpy.ndarray, shape (n, B)
        Trim thrusts [N].
    coef : dict of str to numpy.ndarray, shape (n, B)
        Hover coefficients, as :func:`.engine_rotors.blade_coefficients` (0 where
        not trimmed).
    solidity, profile_drag_coefficient : numpy.ndarray, shape (n, B) or (n, 1)
        Blade solidity and profile drag coefficient [-].
    actf : numpy.ndarray, shape (n, B) or (n, 1)
        1.0 for active rotors, else 0.0.

    Returns
    -------
    RotorHover
    """
    R, rho, area, tip, force, omega = d.R, d.rho, d.area, d.tip, d.force, d.omega
    C_Q = coef["C_Qi"] + solidity * profile_drag_coefficient / 8.0
    # the coefficients are 0 for rotors not trimmed here (inactive or failed earlier)
    torque = force * R * C_Q * actf
    rat = rho * area * tip
    return RotorHover(
        T=T,
        torque=torque,
        T_w=rat * coef["C_T_wbar"],
        Q_w=rat * R * coef["C_Q_wbar"],
        T_th=force * coef["C_T_theta0"],
        Q_th=force * R * coef["C_Q_theta0"],
        T_Om=2.0 * T / omega,
        Q_Om=2.0 * torque / omega,
        p_shaft=T * np.sign(T) * np.sqrt(np.abs(T) / (2.0 * rho * area)) / (d.fm * d.eta),
    )


def put_rotor_columns(
    put: Put,
    h: RotorHover,
    C_T: FloatArray,
    theta0: FloatArray,
    spin: FloatArray,
    ok: np.ndarray,
    act: np.ndarray,
) -> None:
    """Write the per-rotor and total rotor columns of a block.

    Parameters
    ----------
    put : Put
        Column writer of the block.
    h : RotorHover
        The rotors' hover state.
    C_T : numpy.ndarray, shape (n, B)
        Thrust coefficients [-].
    theta0 : numpy.ndarray, shape (n, B)
        Collectives [rad].
    spin : numpy.ndarray, shape (n, B) or (n, 1)
        Spin directions (+1 or -1) [-].
    ok : numpy.ndarray of bool, shape (B,)
        Feasible variants.
    act : numpy.ndarray of bool, shape (n, B) or (n, 1)
        Which rotors are active.

    Notes
    -----
    Columns: ``rotor<i>_thrust`` [N], ``rotor<i>_collective`` [rad],
    ``rotor<i>_C_T`` [-], ``rotor<i>_shaft_power`` [W], ``shaft_power`` [W],
    ``yaw_torque`` [N m].
    """
    okr = ok & act
    for i in range(C_T.shape[0]):
        m_i = okr[i]
        put(f"rotor{i + 1}_thrust", h.T[i], m_i)
        put(f"rotor{i + 1}_collective", theta0[i], m_i)
        put(f"rotor{i + 1}_C_T", C_T[i], m_i)
        put(f"rotor{i + 1}_shaft_power", h.p_shaft[i], m_i)
    put("shaft_power", h.p_shaft.sum(axis=0), ok)
    put("yaw_torque", (spin * h.torque).sum(axis=0), ok)
