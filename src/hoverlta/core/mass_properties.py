"""Mass properties of a hovering airship: totals, primed masses, DC, springs.

Assembles the 6x6 mass matrix from the rigid body, the hull's added mass at the
centre of buoyancy and the tail's added mass at its centre (paper Eq. 3), places
the dynamic centers (Eqs. 4-6), and derives the attitude spring constants, the
undamped pitch and roll frequencies and the instant centers of the two
oscillatory modes (text after Eq. 9; model-notes "Attitude springs").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.constants import G0
from hoverlta.core.dynamic_center import DynamicCenter, dynamic_center
from hoverlta.core.mass_matrix import added_mass_at, rigid_body_matrix
from hoverlta.core.restoring import moments_about_dc, restoring_stiffness

DC_CONVENTIONS = ("consistent", "paper")


@dataclass(frozen=True)
class MassProperties:
    """Mass properties about the CG and the dynamic centers (SI).

    Attributes
    ----------
    mass : numpy.ndarray
        Total mass ``M`` with payload [kg].
    buoyancy : numpy.ndarray
        Buoyant force ``F_B`` [N].
    g : float
        Gravity [m/s^2].
    mass_matrix : numpy.ndarray, shape (..., 6, 6)
        Rigid plus added mass about the CG [kg, kg m, kg m^2].
    dc : DynamicCenter
        Dynamic-center transformation.
    stiffness_dc : numpy.ndarray, shape (..., 6, 3)
        ``d[X, Y, Z, L_DC, M_DC, N_DC]/d[phi, theta, psi]`` [N/rad, N m/rad].
    """

    mass: NDArray[np.float64]
    buoyancy: NDArray[np.float64]
    g: float
    mass_matrix: NDArray[np.float64]
    dc: DynamicCenter
    stiffness_dc: NDArray[np.float64]

    @property
    def weight(self) -> NDArray[np.float64]:
        """``M g`` [N]."""
        return self.mass * self.g

    @property
    def beta(self) -> NDArray[np.float64]:
        """Buoyancy ratio ``F_B / (M g)`` [-]."""
        return self.buoyancy / self.weight

    @property
    def Z_A(self) -> NDArray[np.float64]:
        """Resultant aerodynamic force in trim, ``F_B - M g`` [N]."""
        return self.buoyancy - self.weight

    @property
    def M_x(self) -> NDArray[np.float64]:
        """``M'_x = M + M_Ax`` [kg]."""
        return self.mass_matrix[..., 0, 0]

    @property
    def M_y(self) -> NDArray[np.float64]:
        """``M'_y = M + M_Ay + M_AT`` [kg]."""
        return self.mass_matrix[..., 1, 1]

    @property
    def M_z(self) -> NDArray[np.float64]:
        """``M'_z = M + M_Az + M_AT`` [kg]."""
        return self.mass_matrix[..., 2, 2]

    @property
    def I_xx(self) -> NDArray[np.float64]:
        """``I'_xx`` about the CG, with added inertia [kg m^2]."""
        return self.mass_matrix[..., 3, 3]

    @property
    def I_yy(self) -> NDArray[np.float64]:
        """``I'_yy`` about the CG, with added inertia [kg m^2]."""
        return self.mass_matrix[..., 4, 4]

    @property
    def I_zz(self) -> NDArray[np.float64]:
        """``I'_zz`` about the CG, with added inertia [kg m^2]."""
        return self.mass_matrix[..., 5, 5]

    @property
    def I_xz(self) -> NDArray[np.float64]:
        """``I'_xz`` about the CG [kg m^2]."""
        return -self.mass_matrix[..., 3, 5]

    @property
    def I_xx_DC(self) -> NDArray[np.float64]:
        """``I'_xxDC`` [kg m^2]."""
        return self.dc.inertia[..., 0, 0]

    @property
    def I_yy_DC(self) -> NDArray[np.float64]:
        """``I'_yyDC`` [kg m^2]."""
        return self.dc.inertia[..., 1, 1]

    @property
    def I_zz_DC(self) -> NDArray[np.float64]:
        """``I'_zzDC`` [kg m^2]."""
        return self.dc.inertia[..., 2, 2]

    @property
    def I_xz_DC(self) -> NDArray[np.float64]:
        """``I'_xzDC`` [kg m^2]."""
        return -self.dc.inertia[..., 0, 2]

    @property
    def pitch_stiffness(self) -> NDArray[np.float64]:
        """``-dM/dtheta|DC = F_B Z_B - Z_A Z_DC`` [N m/rad]."""
        return -self.stiffness_dc[..., 4, 1]

    @property
    def roll_stiffness(self) -> NDArray[np.float64]:
        """``-dL/dphi|DC = F_B (Z_B - Z*_DC) + M g Z*_DC`` [N m/rad]."""
        return -self.stiffness_dc[..., 3, 0]

    @property
    def omega_theta(self) -> NDArray[np.float64]:
        """Undamped pitch frequency, ``sqrt(-dM/dtheta|DC / I'_yyDC)`` [rad/s]."""
        return _sqrt_or_nan(self.pitch_stiffness / self.I_yy_DC)

    @property
    def omega_phi(self) -> NDArray[np.float64]:
        """Undamped roll frequency, ``sqrt(-dL/dphi|DC / I'_xxDC)`` [rad/s]."""
        return _sqrt_or_nan(self.roll_stiffness / self.I_xx_DC)

    @property
    def statically_stable(self) -> NDArray[np.bool_]:
        """Positive pitch and roll springs about the DCs (CB high enough above the DC)."""
        return (self.pitch_stiffness > 0) & (self.roll_stiffness > 0)

    @property
    def Z_IC(self) -> NDArray[np.float64]:
        """Longitudinal instant center above the longitudinal DC,
        ``-Z_A / (M'_x omega_theta^2)`` [m]; NaN (undefined) without a pitch
        frequency, e.g. the CB at the CG."""
        return _instant_center(self.Z_A, self.M_x, self.omega_theta)

    @property
    def Z_IC_lateral(self) -> NDArray[np.float64]:
        """Lateral instant center above the lateral DC, ``-Z_A / (M'_y omega_phi^2)`` [m];
        NaN (undefined) without a roll frequency."""
        return _instant_center(self.Z_A, self.M_y, self.omega_phi)


def _instant_center(Z_A: NDArray, mass: NDArray, omega: NDArray) -> NDArray[np.float64]:
    """``-Z_A / (M' omega^2)`` [m], NaN where ``omega`` is zero or undefined (no warning).

    With no resultant force (``Z_A = 0``) and a frequency the IC is at the DC (0).
    """
    denominator = np.asarray(mass * omega**2, dtype=float)
    defined = np.isfinite(denominator) & (denominator > 0)
    safe = np.where(defined, denominator, 1.0)
    return np.where(defined, -np.asarray(Z_A, dtype=float) / safe, np.nan)


def _sqrt_or_nan(x: NDArray) -> NDArray[np.float64]:
    """Square root of a spring over an inertia; NaN (no frequency) when the spring is
    negative (statically unstable), without a floating-point warning."""
    x = np.asarray(x, dtype=float)
    return np.sqrt(np.where(x >= 0, x, np.nan))


def _added_matrix(hull_mass, hull_inertia, r_B, tail_mass, tail_inertia, r_T) -> NDArray:
    return added_mass_at(r_B, hull_mass, hull_inertia) + added_mass_at(r_T, tail_mass, tail_inertia)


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
) -> MassProperties:
    """Mass properties about the CG and the dynamic centers.

    Parameters
    ----------
    mass : array_like
        Total mass with payload ``M`` [kg]; the payload sits at the CG.
    empty_mass : array_like
        Mass without payload [kg]; used only by ``dc_convention="paper"``.
    buoyancy : array_like
        Buoyant force ``F_B`` [N].
    I_xx, I_yy, I_zz, I_xz : array_like
        Rigid-body inertias about the CG [kg m^2].
    r_B : array_like, shape (..., 3)
        Centre of buoyancy (hull centre) from the CG, body axes [m].
    hull_added_mass : array_like, shape (..., 3)
        ``M_Ax, M_Ay, M_Az`` [kg], acting at ``r_B``.
    hull_added_inertia : array_like, shape (..., 3)
        Hull added inertia about its centre in roll, pitch, yaw [kg m^2].
    r_T : array_like, shape (..., 3)
        Centre of the tail's added mass, body axes [m].
    tail_added_mass : array_like, shape (..., 3)
        Tail added mass along x, y, z (paper: ``0, M_AT, M_AT``) [kg].
    tail_added_inertia : array_like, shape (..., 3)
        Tail added inertia about its centre in roll, pitch, yaw [kg m^2].
    g : float, optional
        Gravity [m/s^2].
    dc_convention : {"consistent", "paper"}
        ``"consistent"`` places the DC with the loaded vehicle (default);
        ``"paper"`` with the empty vehicle (the paper's apparent convention).

    Returns
    -------
    MassProperties
    """
    if dc_convention not in DC_CONVENTIONS:
        raise ValueError(f"dc_convention must be one of {DC_CONVENTIONS}, not {dc_convention!r}")
    added = _added_matrix(
        hull_added_mass, hull_added_inertia, r_B, tail_added_mass, tail_added_inertia, r_T
    )
    m6 = rigid_body_matrix(mass, I_xx, I_yy, I_zz, I_xz) + added
    position_matrix = None
    if dc_convention == "paper":
        position_matrix = rigid_body_matrix(empty_mass, I_xx, I_yy, I_zz, I_xz) + added
    dc = dynamic_center(m6, position_matrix)
    m = np.asarray(mass, dtype=float)
    fb = np.asarray(buoyancy, dtype=float)
    k_cg = restoring_stiffness(fb - m * g, fb, r_B)
    k_dc = moments_about_dc(k_cg, dc.transform)
    return MassProperties(mass=m, buoyancy=fb, g=g, mass_matrix=m6, dc=dc, stiffness_dc=k_dc)
