"""Linear hover dynamics about the dynamic centers (paper Eqs. 7-9).

Two formulations, each the one implementation of its model:

* :func:`paper_model` -- the paper's decoupled 4-state models (Eqs. 8-9), written
  out: the stability derivatives as per-rotor sums about the DCs and the
  per-rotor control columns of ``B`` (:class:`ControlColumns`), for many
  vehicles at once (per-vehicle arrays ``(B,)``, per-rotor arrays rotor-major
  ``(n, B)``); :class:`PaperModel` assembles the ``A`` and ``B`` matrices.
* :func:`hover_model` -- the coupled 8-state model in the general 6x6 form
  below (product of inertia, residual coupling of a DC placed with the empty
  vehicle, longitudinal-lateral cross terms, optional in-plane rotor terms). With
  ``paper=True`` it reduces to the paper's model: the tests compare the two.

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
from hoverlta.core.jit import python_seconds, run_kernel
from hoverlta.core.mass_properties import MassProperties
from hoverlta.core.restoring import moments_about_dc
from hoverlta.core.rotor.state import RotorHoverState

#: 8-state coupled model (DC coordinates)
STATES = ("u_DC", "v_DC", "w_DC", "p", "q", "r", "phi", "theta")
LONGITUDINAL = ("u_DC", "w_DC", "q", "theta")
LATERAL = ("v_DC", "p", "r", "phi")
CONTROLS = ("collective", "longitudinal_cyclic", "lateral_cyclic")
LON_IDX = [STATES.index(s) for s in LONGITUDINAL]
LAT_IDX = [STATES.index(s) for s in LATERAL]
ACCELERATIONS = ("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot")
"""The accelerations of a control sensitivity (the first six rows of the 8-state model)."""
LONGITUDINAL_DERIVATIVES = ("X_theta", "Z_w", "Z_q", "M_w", "M_q", "M_theta")
LATERAL_DERIVATIVES = ("Y_phi", "L_p", "L_r", "L_phi", "N_p", "N_r", "N_phi")
_LON_ENTRIES = {"X_theta": (0, 3), "Z_w": (1, 1), "Z_q": (1, 2), "M_w": (2, 1), "M_q": (2, 2),
                "M_theta": (2, 3)}  # fmt: skip
_LAT_ENTRIES = {"Y_phi": (0, 3), "L_p": (1, 1), "L_r": (1, 2), "L_phi": (1, 3), "N_p": (2, 1),
                "N_r": (2, 2), "N_phi": (2, 3)}  # fmt: skip


@dataclass(frozen=True)
class ControlColumns:
    """Per-rotor control columns of the paper's ``B`` (about the DCs), rotor-major.

    Per unit control of rotor ``i`` (``xi = x + X_DC`` its arm ahead of the DC):
    collective ``(w_dot, p_dot, q_dot, r_dot) = (-T_theta0 / M'_z, -T_theta0 y /
    I'_xx,DC, T_theta0 xi / I'_yy,DC, spin Q_theta0 / I'_zz,DC)``; longitudinal
    cyclic ``u_dot = T / M'_x``, ``q_dot = T (z + Z_DC) / I'_yy,DC``, ``r_dot =
    -T y / I'_zz,DC``; lateral cyclic ``v_dot = T / M'_y``, ``p_dot = -T (z +
    Z*_DC) / I'_xx,DC``, ``r_dot = T (x + X*_DC) / I'_zz,DC`` (Table 2 footnote a:
    the tilted trim thrust).

    Attributes
    ----------
    collective : numpy.ndarray, shape (4, n, B)
        ``(w_dot, p_dot, q_dot, r_dot)`` per unit collective [m/s^2/rad, 1/s^2].
    thrust : numpy.ndarray, shape (n, B)
        Trim thrust ``T`` [N] (0 for inactive rotors).
    lon_q, lon_r : numpy.ndarray, shape (n, B)
        ``q_dot``, ``r_dot`` per unit longitudinal cyclic [1/s^2].
    lat_p, lat_r : numpy.ndarray, shape (n, B)
        ``p_dot``, ``r_dot`` per unit lateral cyclic [1/s^2].
    inv_mx, inv_my : numpy.ndarray, shape (B,)
        ``1 / M'_x``, ``1 / M'_y`` [1/kg].
    """

    collective: NDArray
    thrust: NDArray
    lon_q: NDArray
    lon_r: NDArray
    lat_p: NDArray
    lat_r: NDArray
    inv_mx: NDArray
    inv_my: NDArray


@dataclass(frozen=True)
class PaperModel:
    """The paper's decoupled hover models (Eqs. 8-9) of a batch.

    Attributes
    ----------
    X_theta, Y_phi : numpy.ndarray, shape (B,)
        ``Z_A / M'_x``, ``-Z_A / M'_y`` [m/s^2/rad].
    Z_w : numpy.ndarray
        ``-sum T_w / M'_z`` [1/s].
    Z_q : numpy.ndarray
        ``sum T_w xi / M'_z`` [m/s/rad].
    M_w : numpy.ndarray
        ``sum T_w xi / I'_yy,DC`` [rad/(s m)].
    M_q : numpy.ndarray
        ``-sum T_w xi^2 / I'_yy,DC`` [1/s].
    M_theta : numpy.ndarray
        ``-(F_B Z_B - Z_A Z_DC) / I'_yy,DC = -omega_theta^2`` [1/s^2].
    L_p, L_r : numpy.ndarray
        ``-sum T_w y^2 / I'_xx,DC``, ``sum spin y T_Omega / I'_xx,DC`` [1/s].
    L_phi : numpy.ndarray
        ``-omega_phi^2`` [1/s^2].
    N_p, N_r : numpy.ndarray
        ``sum spin y Q_w / I'_zz,DC``, ``-sum Q_Omega / I'_zz,DC`` [1/s].
    N_phi : numpy.ndarray
        ``dN/dphi / I'_zz,DC`` about the lateral DC [1/s^2] (the paper's Eq. 9 omits it).
    controls : ControlColumns
        The per-rotor columns of ``B``.
    xi : numpy.ndarray, shape (n, B)
        Hub positions ahead of the longitudinal DC, ``x + X_DC`` [m].
    """

    X_theta: NDArray
    Z_w: NDArray
    Z_q: NDArray
    M_w: NDArray
    M_q: NDArray
    M_theta: NDArray
    Y_phi: NDArray
    L_p: NDArray
    L_r: NDArray
    L_phi: NDArray
    N_p: NDArray
    N_r: NDArray
    N_phi: NDArray
    controls: ControlColumns
    xi: NDArray

    def derivatives(self) -> dict[str, NDArray]:
        """The stability derivatives by name, longitudinal then lateral."""
        return {k: getattr(self, k) for k in LONGITUDINAL_DERIVATIVES + LATERAL_DERIVATIVES}

    def _state_matrix(self, entries: dict, kinematic: tuple[int, int]) -> NDArray:
        shapes = {np.shape(getattr(self, k)) for k in entries}
        shapes.add(self.controls.thrust.shape[1:])
        shape = shapes.pop() if len(shapes) == 1 else np.broadcast_shapes(*shapes)
        a = np.zeros(shape + (4, 4))
        for k, (i, j) in entries.items():
            a[..., i, j] = getattr(self, k)
        a[..., kinematic[0], kinematic[1]] = 1.0
        return a

    def state_matrix(self, axis: str) -> NDArray:
        """``A`` of ``"longitudinal"`` (Eq. 8) or ``"lateral"`` (Eq. 9) alone, as in
        :attr:`longitudinal` and :attr:`lateral` (without building ``B``) [SI]."""
        if axis == "longitudinal":
            return self._state_matrix(_LON_ENTRIES, (3, 2))
        if axis == "lateral":
            return self._state_matrix(_LAT_ENTRIES, (3, 1))
        raise ValueError(f"axis must be longitudinal or lateral, got {axis!r}")

    def _matrices(self, entries: dict, kinematic: tuple[int, int], rows) -> tuple[NDArray, NDArray]:
        a = self._state_matrix(entries, kinematic)
        shape = a.shape[:-2]
        c = self.controls
        n = c.thrust.shape[0]
        b = np.zeros(shape + (4, n, 3))
        for row, col, value in rows(c):
            b[..., row, :, col] = np.broadcast_to(value, (n,) + shape).T
        return a, b.reshape(shape + (4, 3 * n))

    @property
    def longitudinal(self) -> tuple[NDArray, NDArray]:
        """``(A, B)`` of the states :data:`LONGITUDINAL` (Eq. 8): shapes ``(B, 4, 4)``,
        ``(B, 4, 3 n)`` (inputs rotor by rotor: collective, B1, A1) [SI, rad]."""

        def rows(c):
            return ((0, 1, c.thrust * c.inv_mx), (1, 0, c.collective[0]),
                    (2, 0, c.collective[2]), (2, 1, c.lon_q))  # fmt: skip

        return self._matrices(_LON_ENTRIES, (3, 2), rows)

    @property
    def lateral(self) -> tuple[NDArray, NDArray]:
        """``(A, B)`` of the states :data:`LATERAL` (Eq. 9), as :attr:`longitudinal`."""

        def rows(c):
            return ((0, 2, c.thrust * c.inv_my), (1, 0, c.collective[1]), (1, 2, c.lat_p),
                    (2, 0, c.collective[3]), (2, 1, c.lon_r), (2, 2, c.lat_r))  # fmt: skip

        return self._matrices(_LAT_ENTRIES, (3, 1), rows)

    @property
    def full(self) -> tuple[NDArray, NDArray]:
        """``(A, B)`` of both models as one 8-state system (states :data:`STATES`, no
        cross terms): shapes ``(B, 8, 8)``, ``(B, 8, 3 n)``."""
        (al, bl), (at, bt) = self.longitudinal, self.lateral
        shape = al.shape[:-2]
        a = np.zeros(shape + (8, 8))
        b = np.zeros(shape + (8, bl.shape[-1]))
        for idx, am, bm in ((LON_IDX, al, bl), (LAT_IDX, at, bt)):
            a[..., np.ix_(idx, idx)[0], np.ix_(idx, idx)[1]] = am
            b[..., idx, :] = bm
        return a, b


def paper_model(
    props: MassProperties,
    rotor: RotorHoverState,
    x: NDArray,
    y: NDArray,
    z: NDArray,
    spin: NDArray,
) -> PaperModel:
    """The paper's decoupled models (Eqs. 8-9) about the dynamic centers.

    The entries of ``M_DC^-1 D_DC`` with the diagonal of ``M_DC`` and the cross
    terms dropped, as sums over the rotors with the hub positions measured from
    the longitudinal DC, ``xi = x + X_DC`` (``docs/linear-model.md`` section 3).
    Computed by the loop kernel :func:`_paper_model_kernel`.

    Parameters
    ----------
    props : MassProperties
        Mass properties, arrays ``(B,)`` or ``(1,)``.
    rotor : RotorHoverState
        Trim thrusts and derivatives, rotor-major ``(n, B)`` (0 for inactive rotors).
    x, y, z : numpy.ndarray, shape (n, B) or (n, 1)
        Hub positions from the CG [m] (``x``, ``y`` 0 for inactive rotors).
    spin : numpy.ndarray, shape (n, B) or (n, 1)
        +1 counter-clockwise seen from above [-].

    Returns
    -------
    PaperModel
    """
    d, h = props, rotor
    xi = x + d.X_DC
    vehicle = (d.M_z, d.I_xx_DC, d.I_yy_DC, d.I_zz_DC, d.Z_DC, d.Z_DC_lateral, d.X_DC_lateral,
               d.buoyancy, d.mass, d.M_x, d.M_y, d.pitch_stiffness, d.roll_stiffness,
               d.yaw_roll_stiffness)  # fmt: skip
    state = (h.thrust, h.T_w, h.T_theta0, h.T_Omega, h.Q_theta0, h.Q_w, h.Q_Omega)
    geometry = (x, y, z, spin, xi)
    n = h.thrust.shape[0]
    # each batch length is 1 or B (np.broadcast_shapes costs ~0.7 us a shape at one vehicle)
    nv = max(v.shape[0] for v in vehicle)
    ns = max(v.shape[1] for v in state)
    ng = max(v.shape[1] for v in geometry)
    nb = max(nv, ns, ng)
    if not {nv, ns, ng} <= {1, nb}:
        raise ValueError(f"batch lengths {nv}, {ns}, {ng} do not broadcast")
    per_rotor = np.empty((8, n, nb))  # C-contiguous: the columns' users need it
    sums = np.empty((8, nb))
    per_vehicle = np.empty((7, nv))
    run_kernel(_paper_model_kernel, nb, _inputs(vehicle, (nv,)), _inputs(state, (n, ns)),
               _inputs(geometry, (n, ng)), float(d.g), per_rotor, sums, per_vehicle)  # fmt: skip
    controls = ControlColumns(
        collective=per_rotor[:4], thrust=h.thrust, lon_q=per_rotor[4], lon_r=per_rotor[5],
        lat_p=per_rotor[6], lat_r=per_rotor[7], inv_mx=per_vehicle[5], inv_my=per_vehicle[6],
    )  # fmt: skip
    return PaperModel(
        X_theta=per_vehicle[0], Z_w=sums[0], Z_q=sums[1], M_w=sums[2], M_q=sums[3],
        M_theta=per_vehicle[2], Y_phi=per_vehicle[1], L_p=sums[4], L_r=sums[5],
        L_phi=per_vehicle[3], N_p=sums[6], N_r=sums[7], N_phi=per_vehicle[4],
        controls=controls, xi=xi,
    )  # fmt: skip


_FLOAT = np.dtype(np.float64)


def _inputs(arrays: tuple, shape: tuple[int, ...]) -> tuple:
    """The ``arrays`` as the kernel reads them, in place: each of ``shape`` already (the
    common case) as it is, others as float views broadcast to ``shape`` (no copies);
    raises ``ValueError`` on shapes that do not broadcast."""
    if all(a.shape == shape and a.dtype is _FLOAT for a in arrays):
        return arrays
    return tuple(np.broadcast_to(np.asarray(a, dtype=np.float64), shape) for a in arrays)


@python_seconds(12e-6)  # measured per vehicle in Python, three rotors
def _paper_model_kernel(vehicle, state, geometry, g, per_rotor, sums, per_vehicle):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`) of :func:`paper_model`.

    Inputs, tuples of arrays read where they are: ``vehicle`` 14 arrays ``(P,)``:
    ``M'_z``, ``I'_xx,DC``, ``I'_yy,DC``, ``I'_zz,DC``, ``Z_DC``, ``Z*_DC``, ``X*_DC``,
    ``F_B``, ``M``, ``M'_x``, ``M'_y``, the pitch, roll and yaw-roll stiffnesses;
    ``state`` 7 arrays ``(n, S)``: ``T``, ``T_w``, ``T_theta0``, ``T_Omega``,
    ``Q_theta0``, ``Q_w``, ``Q_Omega``; ``geometry`` 5 arrays ``(n, G)``: ``x``, ``y``,
    ``z``, spin, ``xi``; ``g`` [m/s^2]
    (``P``, ``S``, ``G`` each 1 or the batch size ``B``). Writes ``per_rotor``
    ``(8, n, B)``: the four collective columns, ``lon_q``, ``lon_r``, ``lat_p``,
    ``lat_r``; ``sums`` ``(8, B)``: ``Z_w``, ``Z_q``, ``M_w``, ``M_q``, ``L_p``,
    ``L_r``, ``N_p``, ``N_r``; ``per_vehicle`` ``(7, P)``: ``X_theta``, ``Y_phi``,
    ``M_theta``, ``L_phi``, ``N_phi``, ``1/M'_x``, ``1/M'_y``. The operations are
    those of the numpy expressions they replace, in the same order; the rotor sums
    add the rotors in order to ``0.0`` (as ``numpy.sum`` over the rotor axis of fewer
    than 8 rotors; from 8 on numpy adds pairwise in some layouts).
    """
    (m_z_a, i_xx_a, i_yy_a, i_zz_a, z_dc_a, z_dc_lat_a, x_dc_lat_a,
     f_b_a, mass_a, m_x_a, m_y_a, k_theta_a, k_phi_a, k_yaw_phi_a) = vehicle  # fmt: skip
    t_a, t_w_a, t_th_a, t_om_a, q_th_a, q_w_a, q_om_a = state
    x_a, y_a, z_a, spin_a, xi_a = geometry
    nv = m_z_a.shape[0]
    n, ns = t_a.shape[0], t_a.shape[1]
    ng = x_a.shape[1]
    nb = sums.shape[1]
    for k in range(nv):
        z_a_k = f_b_a[k] - mass_a[k] * g
        m_x, m_y = m_x_a[k], m_y_a[k]
        per_vehicle[0, k] = z_a_k / m_x
        per_vehicle[1, k] = -z_a_k / m_y
        per_vehicle[2, k] = -k_theta_a[k] / i_yy_a[k]
        per_vehicle[3, k] = -k_phi_a[k] / i_xx_a[k]
        per_vehicle[4, k] = -k_yaw_phi_a[k] / i_zz_a[k]
        per_vehicle[5, k] = 1.0 / m_x
        per_vehicle[6, k] = 1.0 / m_y
    for k in range(nb):
        kv = k if nv > 1 else 0
        ks = k if ns > 1 else 0
        kg = k if ng > 1 else 0
        m_z, i_xx, i_yy, i_zz = m_z_a[kv], i_xx_a[kv], i_yy_a[kv], i_zz_a[kv]
        z_dc, z_dc_lat, x_dc_lat = z_dc_a[kv], z_dc_lat_a[kv], x_dc_lat_a[kv]
        inv_p, inv_q, inv_r = 1.0 / i_xx, 1.0 / i_yy, 1.0 / i_zz
        s_w = s_wx = s_wxx = s_wyy = s_oy = s_qy = s_qo = 0.0
        for i in range(n):
            t, t_w, t_th = t_a[i, ks], t_w_a[i, ks], t_th_a[i, ks]
            t_om, q_th, q_w, q_om = t_om_a[i, ks], q_th_a[i, ks], q_w_a[i, ks], q_om_a[i, ks]
            x, y, z = x_a[i, kg], y_a[i, kg], z_a[i, kg]
            spin, xi = spin_a[i, kg], xi_a[i, kg]
            per_rotor[0, i, k] = -t_th / m_z
            per_rotor[1, i, k] = -t_th * y * inv_p
            per_rotor[2, i, k] = t_th * xi * inv_q
            per_rotor[3, i, k] = spin * q_th * inv_r
            per_rotor[4, i, k] = t * (z + z_dc) * inv_q
            per_rotor[5, i, k] = -t * y * inv_r
            per_rotor[6, i, k] = -t * (z + z_dc_lat) * inv_p
            per_rotor[7, i, k] = t * (x + x_dc_lat) * inv_r
            twx = t_w * xi
            s_w, s_wx, s_wxx = s_w + t_w, s_wx + twx, s_wxx + twx * xi
            s_wyy, s_oy = s_wyy + t_w * y * y, s_oy + t_om * spin * y
            s_qy, s_qo = s_qy + spin * q_w * y, s_qo + spin * spin * q_om
        sums[0, k] = -s_w / m_z
        sums[1, k] = s_wx / m_z
        sums[2, k] = s_wx / i_yy
        sums[3, k] = -s_wxx / i_yy
        sums[4, k] = -s_wyy / i_xx
        sums[5, k] = s_oy / i_xx
        sums[6, k] = s_qy / i_zz
        sums[7, k] = -s_qo / i_zz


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
