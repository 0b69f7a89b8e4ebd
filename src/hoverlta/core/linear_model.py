"""Linear hover dynamics about the dynamic centers (paper Eqs. 7-9).

About the CG, with generalised velocities ``nu = [u, v, w, p, q, r]`` and the
attitudes ``(phi, theta)``:

    M nu' = D nu + K [phi, theta] + G delta,      phi' = p,  theta' = q

``M``: rigid plus added mass (:mod:`mass_matrix`); ``K``: buoyancy and gravity
(:mod:`restoring`); ``D``: rotor damping from thrust and torque changes with
shaft velocity and rotor speed; ``G``: per-rotor controls. Rotor ``i`` at hub
``r_i`` sees the shaft velocity ``w_i = w + p y_i - q x_i`` and the rotor speed
change ``-spin_i r`` (rotor speed governed relative to the body), so

    dT_i = T_w w_i - T_Omega spin_i r + T_theta0 theta0_i
    dQ_i = Q_w w_i - Q_Omega spin_i r + Q_theta0 theta0_i

and acts as the force ``(0, 0, -dT_i)`` at ``r_i`` and the yaw moment
``spin_i dQ_i``. Cyclic tilts the trim thrust (Table 2 footnote a): in-plane
forces ``T_i B1_i`` (x) and ``T_i A1_i`` (y) at the hub. Optionally the flapping
of the rotor with in-plane hub velocity tilts the thrust back (speed stability,
dihedral), ``dX_i = -T_i a1_mu_i u_i / (Omega R)_i``.

In DC coordinates ``nu_DC = P nu`` with ``P = [[I, T], [0, I]]``; premultiplying
by ``P^-T`` gives ``M_DC nu_DC' = D_DC nu_DC + K_DC att + G_DC delta`` with
``M_DC = P^-T M P^-1`` block-diagonal (no acceleration coupling), ``D_DC = P^-T
D P^-1`` and moments about the DC. The *coupled* model keeps every term; the
*paper's* model (Eqs. 8-9) drops the product of inertia, in-plane derivatives and
all longitudinal/lateral cross terms, leaving the 4-state systems
``[u_DC, w_DC, q, theta]`` and ``[v_DC, p, r, phi]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.dynamic_center import dc_coordinates
from hoverlta.core.restoring import moments_about_dc

#: 8-state coupled model (DC coordinates)
STATES = ("u_DC", "v_DC", "w_DC", "p", "q", "r", "phi", "theta")
LONGITUDINAL = ("u_DC", "w_DC", "q", "theta")
LATERAL = ("v_DC", "p", "r", "phi")
CONTROLS = ("collective", "longitudinal_cyclic", "lateral_cyclic")
LON_IDX = [STATES.index(s) for s in LONGITUDINAL]
LAT_IDX = [STATES.index(s) for s in LATERAL]
#: acceleration rows of the control sensitivity table, in the 8-state model
ACCELERATIONS = {"u_dot": 0, "v_dot": 1, "w_dot": 2, "p_dot": 3, "q_dot": 4, "r_dot": 5}


@dataclass(frozen=True)
class RotorTerms:
    """Per-rotor quantities the linear model needs; arrays of shape (..., n).

    Attributes
    ----------
    x, y, z : numpy.ndarray
        Hub positions from the CG, body axes [m].
    spin : numpy.ndarray
        +1 counter-clockwise seen from above, -1 clockwise [-].
    thrust : numpy.ndarray
        Trim thrust [N].
    T_w, T_theta0, T_Omega : numpy.ndarray
        dT/dw_s [N s/m], dT/dtheta0 [N/rad], dT/dOmega [N s/rad].
    Q_w, Q_theta0, Q_Omega : numpy.ndarray
        dQ/dw_s [N s], dQ/dtheta0 [N m/rad], dQ/dOmega [N m s/rad].
    a1_mu : numpy.ndarray or None
        Flapping per advance ratio, ``d a1 / d mu`` [rad], for the optional
        in-plane terms; ``None`` leaves them out.
    tip_speed : numpy.ndarray or None
        ``Omega R`` [m/s], needed with ``a1_mu``.
    """

    x: NDArray
    y: NDArray
    z: NDArray
    spin: NDArray
    thrust: NDArray
    T_w: NDArray
    T_theta0: NDArray
    T_Omega: NDArray
    Q_w: NDArray
    Q_theta0: NDArray
    Q_Omega: NDArray
    a1_mu: NDArray | None = None
    tip_speed: NDArray | None = None


def _thrust_vector(t: RotorTerms) -> NDArray:
    """Generalised force per unit thrust increase at each hub: (..., n, 6)."""
    zero = np.zeros_like(t.x)
    one = np.ones_like(t.x)
    return np.stack([zero, zero, -one, -t.y, t.x, zero], axis=-1)


def rotor_damping(t: RotorTerms, in_plane: bool = False) -> NDArray[np.float64]:
    """Rotor contribution ``D`` to the CG equations, shape (..., 6, 6).

    Parameters
    ----------
    t : RotorTerms
    in_plane : bool
        Include thrust tilt by flapping with in-plane hub velocity (needs
        ``t.a1_mu`` and ``t.tip_speed``).
    """
    e_t = _thrust_vector(t)  # (..., n, 6)
    zero = np.zeros_like(t.x)
    one = np.ones_like(t.x)
    # shaft velocity of each hub per unit nu: w_i = w + p y - q x
    h = np.stack([zero, zero, one, t.y, -t.x, zero], axis=-1)
    e_r = np.stack([zero] * 5 + [one], axis=-1)
    dT = t.T_w[..., None] * h - (t.T_Omega * t.spin)[..., None] * e_r  # (..., n, 6)
    dQ = t.Q_w[..., None] * h - (t.Q_Omega * t.spin)[..., None] * e_r
    d = np.einsum("...ni,...nj->...ij", e_t, dT)
    d[..., 5, :] += np.sum(t.spin[..., None] * dQ, axis=-2)
    if in_plane:
        if t.a1_mu is None or t.tip_speed is None:
            raise ValueError("in-plane rotor terms need a1_mu and tip_speed")
        k = t.thrust * t.a1_mu / t.tip_speed  # (..., n): N per m/s
        # hub in-plane velocities: u_i = u + q z - r y ; v_i = v + r x - p z
        hu = np.stack([one, zero, zero, zero, t.z, -t.y], axis=-1)
        hv = np.stack([zero, one, zero, -t.z, zero, t.x], axis=-1)
        fx = np.stack([one, zero, zero, zero, t.z, -t.y], axis=-1)  # unit X force at hub
        fy = np.stack([zero, one, zero, -t.z, zero, t.x], axis=-1)  # unit Y force at hub
        d = d - np.einsum("...n,...ni,...nj->...ij", k, fx, hu)
        d = d - np.einsum("...n,...ni,...nj->...ij", k, fy, hv)
    return d


def rotor_controls(t: RotorTerms) -> NDArray[np.float64]:
    """Control matrix ``G`` about the CG, shape (..., 6, 3 n).

    Columns are ordered rotor by rotor: ``[theta0_1, B1_1, A1_1, theta0_2, ...]``
    [N/rad, N m/rad].
    """
    zero = np.zeros_like(t.x)
    one = np.ones_like(t.x)
    e_t = _thrust_vector(t)
    e_n = np.stack([zero] * 5 + [one], axis=-1)
    col = t.T_theta0[..., None] * e_t + (t.spin * t.Q_theta0)[..., None] * e_n
    fx = np.stack([one, zero, zero, zero, t.z, -t.y], axis=-1)
    fy = np.stack([zero, one, zero, -t.z, zero, t.x], axis=-1)
    lon = t.thrust[..., None] * fx
    lat = t.thrust[..., None] * fy
    g = np.stack([col, lon, lat], axis=-2)  # (..., n, 3, 6)
    batch = g.shape[:-3]
    return np.swapaxes(g.reshape(batch + (-1, 6)), -1, -2)


@dataclass(frozen=True)
class HoverModel:
    """Linear hover model in DC coordinates.

    Attributes
    ----------
    A : numpy.ndarray, shape (..., 8, 8)
        States :data:`STATES` [SI, rad].
    B : numpy.ndarray, shape (..., 8, 3 n)
        Inputs per rotor: collective, longitudinal cyclic, lateral cyclic [rad].
    """

    A: NDArray[np.float64]
    B: NDArray[np.float64]

    @property
    def longitudinal(self) -> tuple[NDArray, NDArray]:
        """``(A, B)`` of the states :data:`LONGITUDINAL` (Eq. 8)."""
        return (self.A[..., LON_IDX, :][..., :, LON_IDX], self.B[..., LON_IDX, :])

    @property
    def lateral(self) -> tuple[NDArray, NDArray]:
        """``(A, B)`` of the states :data:`LATERAL` (Eq. 9)."""
        return (self.A[..., LAT_IDX, :][..., :, LAT_IDX], self.B[..., LAT_IDX, :])


def hover_model(
    mass_matrix: NDArray,
    transform: NDArray,
    stiffness_cg: NDArray,
    damping_cg: NDArray,
    controls_cg: NDArray,
    paper: bool = False,
    inertia_dc: NDArray | None = None,
) -> HoverModel:
    """Assemble the 8-state hover model about the dynamic centers.

    Parameters
    ----------
    mass_matrix : numpy.ndarray, shape (..., 6, 6)
        Mass matrix about the CG.
    transform : numpy.ndarray, shape (..., 3, 3)
        DC transform ``T`` (:attr:`hoverlta.core.mass_properties.MassProperties.dc_transform`).
    stiffness_cg : numpy.ndarray, shape (..., 6, 3)
        ``d[F; G]/d[phi, theta, psi]`` about the CG.
    damping_cg : numpy.ndarray, shape (..., 6, 6)
        Rotor damping ``D`` about the CG.
    controls_cg : numpy.ndarray, shape (..., 6, m)
        Control matrix ``G`` about the CG.
    paper : bool
        ``True``: the paper's simplifications (diagonal mass matrix in DC
        coordinates, i.e. no product of inertia and no residual coupling, and no
        longitudinal/lateral cross terms: use :attr:`HoverModel.longitudinal`
        and :attr:`HoverModel.lateral`, whose cross terms are then zeroed).
    inertia_dc : numpy.ndarray, shape (..., 3, 3), optional
        Inertia about the DCs to use in the paper's model (for a DC placed
        with the empty vehicle the paper's ``I' - M' Z_DC^2 - ...``); default:
        from the transformed mass matrix.

    Returns
    -------
    HoverModel
    """
    p_inv = dc_coordinates(transform)
    p_inv_t = np.swapaxes(p_inv, -1, -2)
    m_dc = p_inv_t @ mass_matrix @ p_inv
    if paper:
        diag = np.diagonal(m_dc, axis1=-2, axis2=-1).copy()
        if inertia_dc is not None:
            diag[..., 3:] = np.diagonal(inertia_dc, axis1=-2, axis2=-1)
        m_dc = diag[..., :, None] * np.eye(6)
    d_dc = p_inv_t @ damping_cg @ p_inv
    k_dc = moments_about_dc(stiffness_cg[..., :, :2], transform)
    g_dc = moments_about_dc(controls_cg, transform)
    batch = np.broadcast_shapes(m_dc.shape[:-2], d_dc.shape[:-2], g_dc.shape[:-2])
    n_in = g_dc.shape[-1]
    rhs = np.zeros(batch + (6, 8 + n_in))
    rhs[..., :, :6] = d_dc
    rhs[..., :, 6:8] = k_dc
    rhs[..., :, 8:] = g_dc
    sol = np.linalg.solve(m_dc, rhs)
    a = np.zeros(batch + (8, 8))
    a[..., :6, :] = sol[..., :, :8]
    a[..., 6, 3] = 1.0  # phi' = p
    a[..., 7, 4] = 1.0  # theta' = q
    b = np.zeros(batch + (8, n_in))
    b[..., :6, :] = sol[..., :, 8:]
    if paper:
        lat = np.zeros(8, dtype=bool)
        lat[LAT_IDX] = True
        cross = lat[:, None] != lat[None, :]
        a = np.where(cross, 0.0, a)
    return HoverModel(A=a, B=b)
