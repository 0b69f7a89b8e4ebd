"""The compiled state derivative and RK4 step of the nonlinear model (numba).

Every force of the nonlinear model is computed here, once, as a loop over the
vehicles of a batch compiled by numba (``@njit(cache=True)``, compiled on first use
and cached beside this file): the rigid body with its added mass (Kirchhoff's
equations, :mod:`.rigid_body`), the rotors (:mod:`.rotor_forces`, the rotor model's
values from :mod:`.rotor_table` or, evaluated directly, from
:func:`hoverlta.core.rotor.models.rotor_coefficients` between two passes), hull drag
(:mod:`.hull_drag`), the slung load's cable (:mod:`.slung_load`), the air's
acceleration, the actuators and the inflow lag. Those modules document the physics
and hold the public functions, which call this module; :mod:`.equations` (the state
derivative), :mod:`.simulate` (RK4), :mod:`.trim` and :mod:`.linearize` all evaluate
the model through it. One vehicle's state stays in registers through the four RK4
stages, so a step costs no numpy operation (``docs/simulation.md`` gives the speed).

The constants of a batch are packed once (:func:`pack`, cached on the vehicle) into a
few batch-first arrays; the column indices below name their fields.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = [
    "INFLOW_MARGIN", "Packed", "arg", "cable_batch", "derivative_batch", "euler", "euler_batch",
    "first_step_batch", "hull_drag_batch", "kirchhoff_batch", "pack", "part", "rk4_combine_batch",
    "rk4_stage_batch", "rotation_batch", "rotor_arguments", "simulate_batch", "table_batch",
    "workspace",
]  # fmt: skip

FloatArray = NDArray[np.float64]

# IEEE division (inf, nan), as numpy; no reference counting (the kernel allocates
# nothing: the callers pass every array, scratch included, from :func:`workspace`),
# which in the inner loops cost two thirds of the time
_jit = njit(cache=True, error_model="numpy", _nrt=False)
_inline = njit(cache=True, error_model="numpy", _nrt=False, inline="always")
# the entry of a batched run: without the GIL, so that threads run parts of a batch on
# all cores (a function compiled without reference counting keeps the GIL)
_entry = njit(cache=True, error_model="numpy", nogil=True)

# flags (int64 vector)
F_N, F_K, F_TILT, F_FLAP, F_LIMITS, F_ACT, F_INFLOW, F_DRAG, F_SLUNG = range(9)
F_INFLOW0, F_ACT0, F_LOAD0, F_NX, F_TABLE, F_TNT, F_TNS = range(9, 16)
N_FLAGS = 16
# per-vehicle scalars
S_MASS, S_BUOY, S_RHO, S_G, S_AXIS_Z, S_AXIAL = range(6)
S_LMASS, S_LLEN, S_LK, S_LC, S_LDRAG = range(6, 11)
N_SCALARS = 11
# per-vehicle vectors (rows)
V_CG, V_CB, V_HOOK = range(3)
# per-vehicle matrices
M_FULL, M_INV, M_ADDED = range(3)
# per-rotor constants
R_PX, R_PY, R_PZ, R_SPIN, R_RADIUS, R_AREA, R_OMEGA, R_K, R_TLIM, R_TTRIM = range(10)
R_ACTIVE, R_ETA, R_FL0, R_FLT, R_FLL, R_TAU = range(10, 16)
N_ROTOR = 16
# per-input constants
I_LO, I_HI, I_TAU, I_RATE = range(4)
# table parameters
T_THETA0, T_DTHETA, T_S0, T_DS = range(4)

INFLOW_MARGIN = 0.9
"""Largest ``|wbar|`` used, as a fraction of ``sigma a / 8`` [-] (:mod:`.rotor_forces`)."""


class Packed(NamedTuple):
    """A batch's constants for the kernel, batch first (built by :func:`pack`).

    ``flags`` (:data:`N_FLAGS`,) int; ``scalars`` (B, :data:`N_SCALARS`); ``vectors``
    (B, 3, 3) rows CG, CB, hook; ``matrices`` (B, 3, 6, 6) ``M``, ``M^-1``, ``M_A``;
    ``rotors`` (B, n, :data:`N_ROTOR`); ``inputs`` (B, 3 n, 4) limits and actuators;
    ``strips`` (B, 2, K) drag strip positions and areas; ``cells`` (C, 2, 16) the
    rotor table's bicubic coefficients per cell; ``blade`` (B, n) each rotor's blade
    in the table; ``table`` (4,) its grid.
    """

    flags: NDArray[np.int64]
    scalars: FloatArray
    vectors: FloatArray
    matrices: FloatArray
    rotors: FloatArray
    inputs: FloatArray
    strips: FloatArray
    cells: FloatArray
    blade: NDArray[np.int64]
    table: FloatArray


def pack(veh) -> Packed:
    """The constants of a :class:`~.vehicle.NonlinearVehicle` packed for the kernel."""
    from hoverlta.core.rotor.state import flapping_per_advance_ratio

    nb, n = veh.size, veh.n_rotors
    r = veh.rotors
    d, sl = veh.drag, veh.slung
    flags = np.zeros(N_FLAGS, dtype=np.int64)
    flags[F_N] = n
    flags[F_TILT] = r.cyclic_force == "tilt"
    flags[F_FLAP] = bool(r.flapping)
    flags[F_LIMITS] = bool(veh.thrust_limits)
    flags[F_ACT] = veh.actuator_time_constant is not None
    flags[F_INFLOW] = veh.inflow_time_constant is not None
    flags[F_DRAG] = d is not None
    flags[F_SLUNG] = sl is not None
    flags[F_INFLOW0] = veh.inflow_slice.start
    flags[F_ACT0] = veh.actuator_slice.start
    flags[F_LOAD0] = veh.load_slice.start
    flags[F_NX] = veh.n_states
    flags[F_TABLE] = r.table is not None
    sc = np.zeros((nb, N_SCALARS))
    sc[:, S_MASS] = veh.mass
    sc[:, S_BUOY] = veh.buoyancy
    sc[:, S_RHO] = veh.rho
    sc[:, S_G] = veh.g
    vec = np.zeros((nb, 3, 3))
    vec[:, V_CG] = veh.cg
    vec[:, V_CB] = veh.cb
    if d is not None:
        sc[:, S_AXIS_Z] = d.axis_z
        sc[:, S_AXIAL] = d.axial_drag_area
        strips = np.stack([d.strip_x, d.strip_area], axis=1)
    else:
        strips = np.zeros((nb, 2, 1))
    flags[F_K] = strips.shape[2]
    if sl is not None:
        sc[:, S_LMASS], sc[:, S_LLEN], sc[:, S_LK] = sl.mass, sl.length, sl.stiffness
        sc[:, S_LC], sc[:, S_LDRAG] = sl.damping, sl.drag_area
        vec[:, V_HOOK] = sl.hook
    mats = np.stack([veh.mass_matrix, veh.mass_inverse, veh.added_mass], axis=1)
    ro = np.zeros((nb, n, N_ROTOR))
    ro[..., R_PX : R_PZ + 1] = r.position
    ro[..., R_SPIN], ro[..., R_RADIUS], ro[..., R_AREA] = r.spin, r.radius, r.area
    ro[..., R_OMEGA] = r.rotor_speed
    ro[..., R_K] = r.solidity * r.lift_slope / 8.0
    ro[..., R_TLIM], ro[..., R_TTRIM] = r.thrust_limit, r.trim_thrust
    ro[..., R_ACTIVE], ro[..., R_ETA] = r.active, r.transmission_efficiency
    if r.flapping:
        # d a1 / d mu is linear in the collective and the inflow ratio: its value and slopes
        twist = None if r.twist_law == "tabulated" else r.twist

        def flap(theta0, inflow):
            return flapping_per_advance_ratio(np.full((nb, n), theta0), np.full((nb, n), inflow),
                                              r.twist_law, twist, r.twist_table_x,
                                              r.twist_table)  # fmt: skip

        f0 = flap(0.0, 0.0)
        ro[..., R_FL0] = f0
        ro[..., R_FLT], ro[..., R_FLL] = flap(1.0, 0.0) - f0, flap(0.0, 1.0) - f0
    if veh.inflow_time_constant is not None:
        ro[..., R_TAU] = veh.inflow_time_constant
    inp = np.zeros((nb, 3 * n, 4))
    inp[..., I_LO], inp[..., I_HI] = veh.input_lower, veh.input_upper
    if veh.actuator_time_constant is not None:
        inp[..., I_TAU], inp[..., I_RATE] = veh.actuator_time_constant, veh.actuator_rate_limit
    tab = r.table
    if tab is not None:
        _, nt, ns = tab.shape
        flags[F_TNT], flags[F_TNS] = nt, ns
        cells = np.ascontiguousarray(np.moveaxis(tab.cells, -1, 0))
        blade = arg(np.asarray(tab.blade).reshape(nb, n), np.int64)
        grid = np.array([tab.theta_start, tab.theta_step, tab.s_start, tab.s_step])
    else:
        cells, blade, grid = np.zeros((1, 2, 16)), np.zeros((nb, n), np.int64), np.ones(4)
    return Packed(flags, arg(sc), arg(vec), arg(mats), arg(ro), arg(inp), arg(strips),
                  arg(cells), arg(blade, np.int64), arg(grid))  # fmt: skip


def arg(a, dtype=np.float64) -> NDArray:
    """``a`` as the kernel takes arrays: C-contiguous, writeable, of ``dtype`` (copied only
    if need be; a read-only view, such as ``numpy.broadcast_to`` gives, would make numba
    compile the kernel a second time)."""
    return np.require(a, dtype, ("C", "W"))


def part(P: Packed, start: int, stop: int) -> Packed:
    """The vehicles ``start:stop`` of a packed batch (views, no copy)."""
    sl = slice(start, stop)
    return P._replace(scalars=P.scalars[sl], vectors=P.vectors[sl], matrices=P.matrices[sl],
                      rotors=P.rotors[sl], inputs=P.inputs[sl], strips=P.strips[sl],
                      blade=P.blade[sl])  # fmt: skip


# ---------------------------------------------------------------- rigid body


@_inline
def rotation(q0, q1, q2, q3):
    """``R(q)`` (body to earth) as nine scalars, row-major (:mod:`.rigid_body`)."""
    return (
        q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2.0 * (q1 * q2 - q0 * q3), 2.0 * (q1 * q3 + q0 * q2),
        2.0 * (q1 * q2 + q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2.0 * (q2 * q3 - q0 * q1),
        2.0 * (q1 * q3 - q0 * q2), 2.0 * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3,
    )  # fmt: skip


@_jit
def rotation_batch(q, out):
    """``R(q)`` of quaternions ``q`` (N, 4) into ``out`` (N, 3, 3)."""
    for b in range(q.shape[0]):
        rr = rotation(q[b, 0], q[b, 1], q[b, 2], q[b, 3])
        for i in range(3):
            for j in range(3):
                out[b, i, j] = rr[3 * i + j]


@_jit
def euler(q0, q1, q2, q3):
    """3-2-1 Euler angles ``(phi, theta, psi)`` [rad] of a unit quaternion
    (:func:`.rigid_body.euler_from_quaternion`)."""
    phi = np.arctan2(2.0 * (q0 * q1 + q2 * q3), 1.0 - 2.0 * (q1 * q1 + q2 * q2))
    theta = np.arcsin(min(max(2.0 * (q0 * q2 - q3 * q1), -1.0), 1.0))
    psi = np.arctan2(2.0 * (q0 * q3 + q1 * q2), 1.0 - 2.0 * (q2 * q2 + q3 * q3))
    return phi, theta, psi


@_entry
def euler_batch(q, out):
    """:func:`euler` of quaternions ``q`` (N, 4) into ``out`` (N, 3)."""
    for b in range(q.shape[0]):
        out[b, 0], out[b, 1], out[b, 2] = euler(q[b, 0], q[b, 1], q[b, 2], q[b, 3])


@_inline
def _to_body(rr, a0, a1, a2):
    """``R^T a``."""
    return (rr[0] * a0 + rr[3] * a1 + rr[6] * a2, rr[1] * a0 + rr[4] * a1 + rr[7] * a2,
            rr[2] * a0 + rr[5] * a1 + rr[8] * a2)  # fmt: skip


@_inline
def _to_earth(rr, a0, a1, a2):
    """``R a``."""
    return (rr[0] * a0 + rr[1] * a1 + rr[2] * a2, rr[3] * a0 + rr[4] * a1 + rr[5] * a2,
            rr[6] * a0 + rr[7] * a1 + rr[8] * a2)  # fmt: skip


@_inline
def _matvec6(m, a0, a1, a2, a3, a4, a5):
    """``m a`` of a 6x6 matrix, as six scalars."""
    return (
        m[0, 0] * a0 + m[0, 1] * a1 + m[0, 2] * a2 + m[0, 3] * a3 + m[0, 4] * a4 + m[0, 5] * a5,
        m[1, 0] * a0 + m[1, 1] * a1 + m[1, 2] * a2 + m[1, 3] * a3 + m[1, 4] * a4 + m[1, 5] * a5,
        m[2, 0] * a0 + m[2, 1] * a1 + m[2, 2] * a2 + m[2, 3] * a3 + m[2, 4] * a4 + m[2, 5] * a5,
        m[3, 0] * a0 + m[3, 1] * a1 + m[3, 2] * a2 + m[3, 3] * a3 + m[3, 4] * a4 + m[3, 5] * a5,
        m[4, 0] * a0 + m[4, 1] * a1 + m[4, 2] * a2 + m[4, 3] * a3 + m[4, 4] * a4 + m[4, 5] * a5,
        m[5, 0] * a0 + m[5, 1] * a1 + m[5, 2] * a2 + m[5, 3] * a3 + m[5, 4] * a4 + m[5, 5] * a5,
    )


@_inline
def _less_wind(ma, wb0, wb1, wb2, p0, p1, p2, h0, h1, h2):
    """``[p; h] - M_A[:, :3] w_b``."""
    return (p0 - (ma[0, 0] * wb0 + ma[0, 1] * wb1 + ma[0, 2] * wb2),
            p1 - (ma[1, 0] * wb0 + ma[1, 1] * wb1 + ma[1, 2] * wb2),
            p2 - (ma[2, 0] * wb0 + ma[2, 1] * wb1 + ma[2, 2] * wb2),
            h0 - (ma[3, 0] * wb0 + ma[3, 1] * wb1 + ma[3, 2] * wb2),
            h1 - (ma[4, 0] * wb0 + ma[4, 1] * wb1 + ma[4, 2] * wb2),
            h2 - (ma[5, 0] * wb0 + ma[5, 1] * wb1 + ma[5, 2] * wb2))  # fmt: skip


@_inline
def kirchhoff(m, ma, v0, v1, v2, w0, w1, w2, has_wind, wb0, wb1, wb2, out):
    """Kirchhoff's velocity terms (:func:`.rigid_body.kirchhoff_forces`) added to ``out`` (6,).

    ``m`` = ``M``, ``ma`` = ``M_A`` (6, 6); velocity ``nu = (v, w)``; wind in body axes ``wb``.
    """
    p0, p1, p2, h0, h1, h2 = _matvec6(m, v0, v1, v2, w0, w1, w2)
    if has_wind:
        p0, p1, p2, h0, h1, h2 = _less_wind(ma, wb0, wb1, wb2, p0, p1, p2, h0, h1, h2)
    out[0] -= w1 * p2 - w2 * p1
    out[1] -= w2 * p0 - w0 * p2
    out[2] -= w0 * p1 - w1 * p0
    m0 = (v1 * p2 - v2 * p1) + (w1 * h2 - w2 * h1)
    m1 = (v2 * p0 - v0 * p2) + (w2 * h0 - w0 * h2)
    m2 = (v0 * p1 - v1 * p0) + (w0 * h1 - w1 * h0)
    if has_wind:
        r0, r1, r2 = v0 - wb0, v1 - wb1, v2 - wb2
        a0, a1, a2, _, _, _ = _matvec6(ma, r0, r1, r2, w0, w1, w2)
        m0 -= wb1 * a2 - wb2 * a1
        m1 -= wb2 * a0 - wb0 * a2
        m2 -= wb0 * a1 - wb1 * a0
    out[3] -= m0
    out[4] -= m1
    out[5] -= m2


@_jit
def kirchhoff_batch(m, ma, nu, has_wind, wb, out):
    """:func:`kirchhoff` of a batch: ``m``, ``ma`` (B, 6, 6), ``nu`` (B, 6), ``wb`` (B, 3);
    ``out`` (B, 6) set (not added to)."""
    for b in range(nu.shape[0]):
        out[b] = 0.0
        n = nu[b]
        kirchhoff(m[b], ma[b], n[0], n[1], n[2], n[3], n[4], n[5], has_wind, wb[b, 0], wb[b, 1],
                  wb[b, 2], out[b])  # fmt: skip


# ---------------------------------------------------------------- hull drag


@_inline
def hull_drag(strip_x, strip_area, axis_z, axial_area, rho, u, v, w, p, q, r, out):
    """Quadratic hull drag (:mod:`.hull_drag`) about the body origin, added to ``out`` (6,).

    ``strip_x``, ``strip_area`` (K,) [m], [m^2]; velocity relative to the air.
    """
    fy = fz = my = mz = 0.0
    for k in range(strip_x.shape[0]):
        x = strip_x[k]
        vy = v + r * x - p * axis_z
        vz = w - q * x
        c = (-0.5 * rho) * strip_area[k] * np.sqrt(vy * vy + vz * vz)
        fy += c * vy
        fz += c * vz
        my += x * (c * vz)
        mz += x * (c * vy)
    fx = (-0.5 * rho) * axial_area * np.abs(u) * u
    out[0] += fx
    out[1] += fy
    out[2] += fz
    out[3] += -axis_z * fy
    out[4] += axis_z * fx - my
    out[5] += mz


@_jit
def hull_drag_batch(strip_x, strip_area, axis_z, axial_area, rho, nu_r, out):
    """:func:`hull_drag` of a batch (strips (B, K), ``nu_r`` (B, 6)) into ``out`` (B, 6)."""
    for b in range(nu_r.shape[0]):
        out[b] = 0.0
        n = nu_r[b]
        hull_drag(strip_x[b], strip_area[b], axis_z[b], axial_area[b], rho[b],
                  n[0], n[1], n[2], n[3], n[4], n[5], out[b])  # fmt: skip


# ---------------------------------------------------------------- slung load


@_inline
def cable(stiffness, damping, length, h0, h1, h2, hv0, hv1, hv2, x0, x1, x2, v_l0, v_l1, v_l2):
    """Cable tension [N] and its unit vector from the hook to the load (:mod:`.slung_load`).

    Hook position ``h``, velocity ``hv``; load position ``x``, velocity ``v_l``.
    """
    d0, d1, d2 = x0 - h0, x1 - h1, x2 - h2
    ell = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
    inv = 1.0 / max(ell, 1e-9)
    e0, e1, e2 = d0 * inv, d1 * inv, d2 * inv
    rate = e0 * (v_l0 - hv0) + e1 * (v_l1 - hv1) + e2 * (v_l2 - hv2)
    stretch = ell - length
    tension = stiffness * stretch + damping * rate if stretch > 0.0 else 0.0
    return max(tension, 0.0), e0, e1, e2


@_jit
def cable_batch(stiffness, damping, length, hook_position, hook_velocity, load_position,
                load_velocity, tension, force):  # fmt: skip
    """:func:`cable` of a batch (earth vectors (B, 3)): ``tension`` (B,), ``force`` (B, 3)."""
    for b in range(tension.shape[0]):
        hp, hv = hook_position[b], hook_velocity[b]
        lp, lv = load_position[b], load_velocity[b]
        t, e0, e1, e2 = cable(stiffness[b], damping[b], length[b], hp[0], hp[1], hp[2], hv[0],
                              hv[1], hv[2], lp[0], lp[1], lp[2], lv[0], lv[1], lv[2])  # fmt: skip
        tension[b] = t
        force[b, 0], force[b, 1], force[b, 2] = t * e0, t * e1, t * e2


# ---------------------------------------------------------------- rotor table


@_inline
def table_lookup(cells, grid, nt, ns, blade, theta0, s):
    """``C_T``, ``C_Q`` of one rotor from the bicubic table (:mod:`.rotor_table`)."""
    ft = (theta0 - grid[T_THETA0]) / grid[T_DTHETA]
    fs = (s - grid[T_S0]) / grid[T_DS]
    i = min(max(int(ft), 0), nt - 1)
    j = min(max(int(fs), 0), ns - 1)
    t, u = ft - i, fs - j
    c = (blade * nt + i) * ns + j
    out0 = out1 = 0.0
    for k in range(3, -1, -1):  # Horner in t of polynomials in u
        m = 4 * k
        a0 = ((cells[c, 0, m + 3] * u + cells[c, 0, m + 2]) * u + cells[c, 0, m + 1]) * u
        a1 = ((cells[c, 1, m + 3] * u + cells[c, 1, m + 2]) * u + cells[c, 1, m + 1]) * u
        out0 = out0 * t + (a0 + cells[c, 0, m])
        out1 = out1 * t + (a1 + cells[c, 1, m])
    return out0, out1


@_jit
def table_batch(cells, grid, nt, ns, blade, theta0, s, c_t, c_q):
    """:func:`table_lookup` over flat arrays."""
    for m in range(theta0.shape[0]):
        c_t[m], c_q[m] = table_lookup(cells, grid, nt, ns, blade[m], theta0[m], s[m])


# ---------------------------------------------------------------- the state derivative


@_inline
def _inputs(P, b, x, cmd, dx, applied, sat):
    """Position limits, and the actuators' rates into ``dx``; ``applied``, ``sat`` (3 n,)."""
    act = P.flags[F_ACT]
    a0 = P.flags[F_ACT0]
    for m in range(cmd.shape[0]):
        lo, hi, c = P.inputs[b, m, I_LO], P.inputs[b, m, I_HI], cmd[m]
        limited = min(max(c, lo), hi)
        s = (c < lo) or (c > hi)
        if act:
            a = x[a0 + m]
            want = (limited - a) / P.inputs[b, m, I_TAU]
            rate = P.inputs[b, m, I_RATE]
            dx[a0 + m] = min(max(want, -rate), rate)
            s = s or (np.abs(want) > rate)
            applied[m] = a
        else:
            applied[m] = limited
        sat[m] = s


@_inline
def _air(x, has_wind, wind):
    """The rotation and the wind in body axes."""
    rr = rotation(x[3], x[4], x[5], x[6])
    wb0 = wb1 = wb2 = 0.0
    if has_wind:
        wb0, wb1, wb2 = _to_body(rr, wind[0], wind[1], wind[2])
    return rr, wb0, wb1, wb2


@_inline
def _hub(P, b, i, yaw_rate, wr, p, q):
    """A rotor's speed relative to the air, tip speed, shaft inflow ratio (within the
    margin) and whether it was clipped."""
    omega = P.rotors[b, i, R_OMEGA]
    omega_r = max(omega - P.rotors[b, i, R_SPIN] * yaw_rate, 1e-3 * omega)
    tip = omega_r * P.rotors[b, i, R_RADIUS]
    bound = INFLOW_MARGIN * P.rotors[b, i, R_K]
    wbar = (wr + p * P.rotors[b, i, R_PY] - q * P.rotors[b, i, R_PX]) / tip
    clipped = np.abs(wbar) > bound
    return omega_r, tip, min(max(wbar, -bound), bound), clipped


@_jit
def rotor_arguments(P, x, cmd, has_wind, wind, theta0, wbar, ws):
    """Collective as applied and shaft inflow ratio of every rotor (B, n): the arguments
    of the rotor model when it is evaluated directly (no table)."""
    n = P.flags[F_N]
    _, applied, sat, _, _, _, _, _, _, _, _, _, _, _, _, dx = ws
    for b in range(x.shape[0]):
        xb = x[b]
        _inputs(P, b, xb, cmd[b], dx, applied, sat)
        rr, wb0, wb1, wb2 = _air(xb, has_wind, wind[b])
        wr = xb[9] - wb2
        for i in range(n):
            _, _, wbar[b, i], _ = _hub(P, b, i, xb[12], wr, xb[10], xb[11])
            theta0[b, i] = applied[3 * i]


@_inline
def derivative(P, b, x, cmd, has_wind, wind, wrate, working, lookup, ct_given, cq_given,
               dx, tau, applied, sat, thrust, torque, power, c_t, c_q, limited,
               clipped, fm):  # fmt: skip
    """The state derivative of vehicle ``b`` (``docs/nonlinear.md`` section 2).

    ``x`` (n_x,), ``cmd`` (3 n,) [rad], ``wind``, ``wrate`` (3,) earth axes [m/s, m/s^2],
    ``working`` (n,) bool; the rotor coefficients from the table (``lookup``) or given.
    Writes ``dx`` (n_x,), ``tau`` (6,), ``applied``, ``sat`` (3 n,), the rotors' thrust,
    torque, power, quasi-steady ``C_T``, ``C_Q``, thrust-limited and inflow-clipped
    flags (n,), their force and moment ``fm`` (6,); returns the cable tension [N].
    (The constants are indexed in place, ``P.rotors[b, i, R_...]``: a view of them
    would cost a reference count in the inner loop.)
    """
    n = P.flags[F_N]
    rho, g = P.scalars[b, S_RHO], P.scalars[b, S_G]
    _inputs(P, b, x, cmd, dx, applied, sat)
    rr, wb0, wb1, wb2 = _air(x, has_wind, wind)
    u, v, w, p, q, r = x[7], x[8], x[9], x[10], x[11], x[12]
    ur, vr, wr = u - wb0, v - wb1, w - wb2
    # ---- rotors
    tilt, flap, lim_on = P.flags[F_TILT], P.flags[F_FLAP], P.flags[F_LIMITS]
    inflow, i0 = P.flags[F_INFLOW], P.flags[F_INFLOW0]
    nt, ns = P.flags[F_TNT], P.flags[F_TNS]
    f_x = f_y = f_z = m_x = m_y = m_z = 0.0
    for i in range(n):
        omega_r, tip, wbar, clip = _hub(P, b, i, r, wr, p, q)
        theta0, b1, a1 = applied[3 * i], applied[3 * i + 1], applied[3 * i + 2]
        if lookup:
            ct, cq = table_lookup(P.cells, P.table, nt, ns, P.blade[b, i], theta0,
                                  wbar / P.rotors[b, i, R_K])  # fmt: skip
        else:
            ct, cq = ct_given[i], cq_given[i]
        c_t[i], c_q[i] = ct, cq
        if inflow:
            lag_t, lag_q = x[i0 + 2 * i], x[i0 + 2 * i + 1]
            tau_i = P.rotors[b, i, R_TAU]
            dx[i0 + 2 * i] = (ct - lag_t) / tau_i
            dx[i0 + 2 * i + 1] = (cq - lag_q) / tau_i
            ct, cq = lag_t, lag_q
        on = P.rotors[b, i, R_ACTIVE] != 0.0 and working[i]
        area = P.rotors[b, i, R_AREA]
        scale = rho * area * tip * tip
        t = scale * ct if on else 0.0
        qa = scale * P.rotors[b, i, R_RADIUS] * cq if on else 0.0
        lim = False
        if lim_on:
            t_lim = P.rotors[b, i, R_TLIM]
            mag = np.abs(t)
            lim = mag > t_lim
            if lim:
                f = t_lim / mag
                t = t * f
                qa = qa * f * np.sqrt(f)
                sat[3 * i] = True
        px, py, pz = P.rotors[b, i, R_PX], P.rotors[b, i, R_PY], P.rotors[b, i, R_PZ]
        if flap:
            # the disc tilts away from the hub's in-plane velocity
            # (u_r + q z - r y, v_r + r x - p z)
            lam = np.sign(t) * np.sqrt(np.abs(t) / (2.0 * rho * area)) / tip
            a1_mu = (P.rotors[b, i, R_FL0] + P.rotors[b, i, R_FLT] * theta0
                     + P.rotors[b, i, R_FLL] * lam)  # fmt: skip
            b1 = b1 - a1_mu * (ur + q * pz - r * py) / tip
            a1 = a1 - a1_mu * (vr + r * px - p * pz) / tip
        if tilt:
            cb = np.cos(b1)
            fx, fy, fz = t * np.sin(b1), t * (cb * np.sin(a1)), -t * (cb * np.cos(a1))
        else:
            t_in = P.rotors[b, i, R_TTRIM] if on else 0.0
            fx, fy, fz = t_in * b1, t_in * a1, -t
        f_x += fx
        f_y += fy
        f_z += fz
        m_x += py * fz - pz * fy
        m_y += pz * fx - px * fz
        m_z += px * fy - py * fx + P.rotors[b, i, R_SPIN] * qa
        thrust[i], torque[i] = t, qa
        power[i] = qa * omega_r / P.rotors[b, i, R_ETA]
        limited[i] = lim
        clipped[i] = clip and on
    fm[0], fm[1], fm[2], fm[3], fm[4], fm[5] = f_x, f_y, f_z, m_x, m_y, m_z
    # ---- gravity, buoyancy, rotors
    d0, d1, d2 = rr[6], rr[7], rr[8]  # earth z (down) in body axes
    mg, fb = P.scalars[b, S_MASS] * g, P.scalars[b, S_BUOY]
    g0, g1, g2 = mg * d0, mg * d1, mg * d2
    b0, b1_, b2 = -fb * d0, -fb * d1, -fb * d2
    cg0, cg1, cg2 = P.vectors[b, V_CG, 0], P.vectors[b, V_CG, 1], P.vectors[b, V_CG, 2]
    cb0, cb1, cb2 = P.vectors[b, V_CB, 0], P.vectors[b, V_CB, 1], P.vectors[b, V_CB, 2]
    tau[0] = g0 + b0 + f_x
    tau[1] = g1 + b1_ + f_y
    tau[2] = g2 + b2 + f_z
    tau[3] = (cg1 * g2 - cg2 * g1) + (cb1 * b2 - cb2 * b1_) + m_x
    tau[4] = (cg2 * g0 - cg0 * g2) + (cb2 * b0 - cb0 * b2) + m_y
    tau[5] = (cg0 * g1 - cg1 * g0) + (cb0 * b1_ - cb1 * b0) + m_z
    ma = P.matrices[b, M_ADDED]
    kirchhoff(P.matrices[b, M_FULL], ma, u, v, w, p, q, r, has_wind, wb0, wb1, wb2, tau)
    if has_wind:
        # the air's acceleration: added mass of the air moving with the wind, Froude-Krylov
        a0, a1_, a2 = _to_body(rr, wrate[0], wrate[1], wrate[2])
        c0 = a0 - (q * wb2 - r * wb1)
        c1 = a1_ - (r * wb0 - p * wb2)
        c2 = a2 - (p * wb1 - q * wb0)
        for k in range(6):
            tau[k] += ma[k, 0] * c0 + ma[k, 1] * c1 + ma[k, 2] * c2
        rv = fb / g
        k0, k1, k2 = rv * a0, rv * a1_, rv * a2
        tau[0] += k0
        tau[1] += k1
        tau[2] += k2
        tau[3] += cb1 * k2 - cb2 * k1
        tau[4] += cb2 * k0 - cb0 * k2
        tau[5] += cb0 * k1 - cb1 * k0
    if P.flags[F_DRAG]:
        hull_drag(P.strips[b, 0], P.strips[b, 1], P.scalars[b, S_AXIS_Z], P.scalars[b, S_AXIAL],
                  rho, ur, vr, wr, p, q, r, tau)  # fmt: skip
    tension = 0.0
    if P.flags[F_SLUNG]:
        l0 = P.flags[F_LOAD0]
        hk0, hk1, hk2 = P.vectors[b, V_HOOK, 0], P.vectors[b, V_HOOK, 1], P.vectors[b, V_HOOK, 2]
        e0_, e1_, e2_ = _to_earth(rr, hk0, hk1, hk2)
        hv = _to_earth(rr, u + (q * hk2 - r * hk1), v + (r * hk0 - p * hk2),
                       w + (p * hk1 - q * hk0))  # fmt: skip
        vl0, vl1, vl2 = x[l0 + 3], x[l0 + 4], x[l0 + 5]
        tension, e0, e1, e2 = cable(P.scalars[b, S_LK], P.scalars[b, S_LC], P.scalars[b, S_LLEN],
                                    x[0] + e0_, x[1] + e1_, x[2] + e2_, hv[0], hv[1], hv[2],
                                    x[l0], x[l0 + 1], x[l0 + 2], vl0, vl1, vl2)  # fmt: skip
        f0, f1, f2 = tension * e0, tension * e1, tension * e2
        fb0, fb1, fb2 = _to_body(rr, f0, f1, f2)
        tau[0] += fb0
        tau[1] += fb1
        tau[2] += fb2
        tau[3] += hk1 * fb2 - hk2 * fb1
        tau[4] += hk2 * fb0 - hk0 * fb2
        tau[5] += hk0 * fb1 - hk1 * fb0
        m_l = P.scalars[b, S_LMASS]
        acc0, acc1, acc2 = -f0 / m_l, -f1 / m_l, -f2 / m_l + g
        drag_area = P.scalars[b, S_LDRAG]
        if drag_area > 0.0:
            r0, r1, r2 = vl0, vl1, vl2
            if has_wind:
                r0, r1, r2 = vl0 - wind[0], vl1 - wind[1], vl2 - wind[2]
            k = 0.5 * rho * drag_area * np.sqrt(r0 * r0 + r1 * r1 + r2 * r2) / m_l
            acc0, acc1, acc2 = acc0 - k * r0, acc1 - k * r1, acc2 - k * r2
        dx[l0], dx[l0 + 1], dx[l0 + 2] = vl0, vl1, vl2
        dx[l0 + 3], dx[l0 + 4], dx[l0 + 5] = acc0, acc1, acc2
    # ---- kinematics and M nu' = tau
    dx[0], dx[1], dx[2] = _to_earth(rr, u, v, w)
    q0, q1, q2, q3 = x[3], x[4], x[5], x[6]
    dx[3] = -0.5 * (q1 * p + q2 * q + q3 * r)
    dx[4] = 0.5 * (q0 * p + q2 * r - q3 * q)
    dx[5] = 0.5 * (q0 * q + q3 * p - q1 * r)
    dx[6] = 0.5 * (q0 * r + q1 * q - q2 * p)
    mi = P.matrices[b, M_INV]
    n0, n1, n2, n3, n4, n5 = _matvec6(mi, tau[0], tau[1], tau[2], tau[3], tau[4], tau[5])
    dx[7], dx[8], dx[9], dx[10], dx[11], dx[12] = n0, n1, n2, n3, n4, n5
    return tension


@_jit
def derivative_batch(P, x, cmd, has_wind, wind, wrate, working, lookup, ct_given, cq_given,
                     dx, tau, applied, sat, thrust, torque, power, c_t, c_q, limited, clipped, fm,
                     tension):  # fmt: skip
    """:func:`derivative` of every vehicle (batch-first arrays)."""
    for b in range(x.shape[0]):
        tension[b] = derivative(P, b, x[b], cmd[b], has_wind, wind[b], wrate[b], working[b],
                                lookup, ct_given[b], cq_given[b], dx[b], tau[b], applied[b],
                                sat[b], thrust[b], torque[b], power[b], c_t[b], c_q[b],
                                limited[b], clipped[b], fm[b])  # fmt: skip


# ---------------------------------------------------------------- RK4


@_inline
def rk4_stage(j, x, ks, dt, t, fail, has_wind, w0, w1, xs, work, wj):
    """RK4 stage ``j`` (0-3) of one vehicle: its state ``xs`` (from ``x`` and the stage
    derivatives ``ks`` before it), the rotors working at its time (``fail`` the failure
    times) into ``work``, and the wind ``wj`` (linear from ``w0`` to ``w1`` over the step)."""
    h = 0.0 if j == 0 else (dt if j == 3 else 0.5 * dt)
    for i in range(x.shape[0]):
        xs[i] = x[i] if j == 0 else x[i] + h * ks[j - 1, i]
    for i in range(fail.shape[0]):
        work[i] = fail[i] > t + h
    if has_wind:
        for i in range(3):
            wj[i] = w0[i] if j == 0 else (w1[i] if j == 3 else 0.5 * (w0[i] + w1[i]))


@_inline
def rk4_combine(x, ks, dt, out):
    """RK4's step ``x + dt (k1 + 2 (k2 + k3) + k4) / 6``, the quaternion normalised."""
    h = dt / 6.0
    for i in range(x.shape[0]):
        out[i] = x[i] + h * (ks[0, i] + 2.0 * (ks[1, i] + ks[2, i]) + ks[3, i])
    norm = np.sqrt(out[3] * out[3] + out[4] * out[4] + out[5] * out[5] + out[6] * out[6])
    for i in range(3, 7):
        out[i] = out[i] / norm


@_inline
def wind_rate(has_wind, w0, w1, dt, rate):
    """The wind's rate over a step, ``(w1 - w0) / dt``."""
    if has_wind:
        for i in range(3):
            rate[i] = (w1[i] - w0[i]) / dt


@_jit
def rk4_stage_batch(j, x, ks, dt, t, fail, has_wind, w0, w1, xs, work, wj, rate):
    """:func:`rk4_stage` and :func:`wind_rate` of a batch (``ks`` (4, B, n_x))."""
    for b in range(x.shape[0]):
        rk4_stage(j, x[b], ks[:, b], dt, t, fail[b], has_wind, w0[b], w1[b], xs[b], work[b], wj[b])
        wind_rate(has_wind, w0[b], w1[b], dt, rate[b])


@_jit
def rk4_combine_batch(x, ks, dt, out):
    """:func:`rk4_combine` of a batch."""
    for b in range(x.shape[0]):
        rk4_combine(x[b], ks[:, b], dt, out[b])


@_inline
def _advance(P, b, x, u, has_wind, w0, w1, dt, t, fail, advance, ks, xs, work, wj, rate, tau,
             app, st, rot, lim, clp, fm, zero, applied, sat, thrust, torque, power,
             clipped):  # fmt: skip
    """RK4's first stage of vehicle ``b`` at ``t``, recording what the derivative there
    gives (``applied`` ... ``clipped``, rows of one sample), and (``advance``) the step
    from ``x`` (n_x,) in place; wind linear from ``w0`` to ``w1`` (3,); the rest scratch.
    Returns the cable tension at ``t`` [N]."""
    wind_rate(has_wind, w0, w1, dt, rate)
    tension = 0.0
    for j in range(4 if advance else 1):
        rk4_stage(j, x, ks, dt, t, fail, has_wind, w0, w1, xs, work, wj)
        first = j == 0
        ten = derivative(P, b, xs, u, has_wind, wj, rate, work, True, zero, zero, ks[j], tau,
                         applied if first else app, sat if first else st,
                         thrust if first else rot[0], torque if first else rot[1],
                         power if first else rot[2], rot[3], rot[4], lim,
                         clipped if first else clp, fm)  # fmt: skip
        if first:
            tension = ten
    if advance:
        rk4_combine(x, ks, dt, xs)
        for i in range(x.shape[0]):
            x[i] = xs[i]
    return tension


def workspace(n: int, nx: int) -> tuple:
    """Scratch arrays of the drivers for ``n`` rotors and ``n_x`` states."""
    return (np.empty(6), np.empty(3 * n), np.empty(3 * n, dtype=np.bool_), np.empty((5, n)),
            np.empty(n, dtype=np.bool_), np.empty(n, dtype=np.bool_), np.empty(6), np.zeros(n),
            np.zeros(3), np.zeros(3), np.empty(n, dtype=np.bool_), np.empty((4, nx)),
            np.empty(nx), np.empty(nx), np.zeros(3), np.empty(nx))  # fmt: skip


@_jit
def first_step_batch(P, x, u, has_wind, w0, w1, dt, t, fail, advance, out, applied, sat,
                     thrust, torque, power, clipped, tension, ws):  # fmt: skip
    """RK4's first stage of every vehicle, recording what the derivative there gives,
    and (``advance``) the step: ``x`` (B, n_x) at ``t``, ``u`` (B, 3 n) held, wind
    ``w0``, ``w1`` (B, 3) at the step's start and end; ``out`` (B, n_x) at ``t + dt``
    (:func:`.simulate.step`, and :func:`.simulate.simulate` with a controller)."""
    nx = x.shape[1]
    tau, app, st, rot, lim, clp, fm, zero, wm, rate, work, ks, xs, _, _, _ = ws
    for b in range(x.shape[0]):
        xb = out[b]
        for i in range(nx):
            xb[i] = x[b, i]
        tension[b] = _advance(P, b, xb, u[b], has_wind, w0[b], w1[b], dt, t, fail[b], advance,
                              ks, xs, work, wm, rate, tau, app, st, rot, lim, clp, fm, zero,
                              applied[b], sat[b], thrust[b], torque[b], power[b],
                              clipped[b])  # fmt: skip


@_entry
def simulate_batch(P, x0, controls, has_wind, wind, dt, fail, state, applied, sat, thrust,
                   torque, power, clipped, tension, ws):  # fmt: skip
    """RK4 of every vehicle over the samples of ``controls`` (B, n_t, 3 n), recording at
    each sample the state and what the derivative there gives (:func:`.simulate.simulate`).

    ``wind`` (B, n_t, 3) linear between samples (unused without ``has_wind``); ``fail``
    (B, n) failure times [s]; ``ws`` a :func:`workspace`. Runs without the GIL.
    """
    _simulate_loop(P, x0, controls, has_wind, wind, dt, fail, state, applied, sat, thrust,
                   torque, power, clipped, tension, ws)  # fmt: skip


@_jit
def _simulate_loop(P, x0, controls, has_wind, wind, dt, fail, state, applied, sat, thrust,
                   torque, power, clipped, tension, ws):  # fmt: skip
    """RK4 of every vehicle over the samples of ``controls`` (B, n_t, 3 n), recording at
    each sample the state and what the derivative there gives (:func:`.simulate.simulate`).

    ``wind`` (B, n_t, 3) linear between samples (unused without ``has_wind``); ``fail``
    (B, n) failure times [s].
    """
    nb, nt = controls.shape[0], controls.shape[1]
    nx = x0.shape[1]
    tau, app, st, rot, lim, clp, fm, zero, wm, rate, work, ks, xs, x, calm, _ = ws
    for b in range(nb):
        for i in range(nx):
            x[i] = x0[b, i]
        fb = fail[b]
        for k in range(nt):
            t = k * dt
            u = controls[b, k]
            w0 = wind[b, k] if has_wind else calm
            w1 = (wind[b, k + 1] if k + 1 < nt else w0) if has_wind else calm
            for i in range(nx):
                state[b, k, i] = x[i]
            tension[b, k] = _advance(P, b, x, u, has_wind, w0, w1, dt, t, fb, k + 1 < nt, ks, xs,
                                     work, wm, rate, tau, app, st, rot, lim, clp, fm, zero,
                                     applied[b, k], sat[b, k], thrust[b, k], torque[b, k],
                                     power[b, k], clipped[b, k])  # fmt: skip
