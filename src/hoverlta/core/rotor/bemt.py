"""Annular blade-element/momentum rotor (the Eq. 11 model), by Gauss-Legendre quadrature.

Per annulus (``docs/rotor.md``, section 1)

    dC_T = (sigma a / 2) (theta x^2 - lambda x) dx = 4 |lambda| (lambda - lambda_c) x dx,
    dC_Q = lambda dC_T + (sigma Cd0 / 2) x^3 dx,

with lambda in closed form (section 1.3, :mod:`.inflow`). The derivatives with
respect to theta0 and wbar differentiate these relations annulus by annulus
(implicit differentiation), so they are exact for the model and valid at zero
thrust. The integral is split wherever the local loading changes sign (and at
the nodes of a tabulated twist), so each piece is smooth and the quadrature
converges spectrally. The nodes are clustered at both ends of each piece (see
:func:`_unit_rule`): 32 nodes per piece give about 1e-15 in hover and with
|wbar| up to half of sigma a / 8 (1e-10 at 0.8 sigma a / 8; raise ``nodes`` there).

The quadrature of one rotor at one collective is one scalar function,
:func:`annulus_integrals`, in the subset of Python that :mod:`hoverlta.core.jit`
compiles. It is the only implementation: :class:`AnnularBlade` evaluates it
over a batch in the loop kernel :func:`_blade_kernel` (in Python for small
batches, compiled for large ones such as a rotor table's nodes), and the hover
trim's Newton iterations (:mod:`.annular_trim`) call it rotor by rotor.
"""

from __future__ import annotations

from functools import lru_cache
from math import isfinite

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..jit import python_seconds, run_kernel
from .checks import as_float, check_positive, check_root_cutout
from .inflow import RotorCoefficients, check_climb_inflow, inflow_ratio
from .twist import make_twist

__all__ = ["DEFAULT_NODES", "LAW_CODES", "AnnularBlade", "annular_rotor", "annulus_integrals"]

DEFAULT_NODES = 32
"""Gauss-Legendre nodes per smooth piece of the span [-]."""
LAW_CODES = {"linear": 0, "hyperbolic": 1, "tabulated": 2}
"""The twist laws' codes in :func:`annulus_integrals`."""
FloatArray = NDArray[np.float64]


@lru_cache(maxsize=8)
def _unit_rule(n: int) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Gauss-Legendre rule on [0, 1] after the map x = 3 s^2 - 2 s^3: nodes, weights [-].

    The map has zero slope at both ends, so the square-root behaviour of the
    inflow next to a zero of the local loading (x ~ s^2 there) becomes smooth in
    s. Returned as tuples of Python floats: in a kernel run by Python,
    arithmetic on them is faster than on numpy scalars.
    """
    t, w = np.polynomial.legendre.leggauss(n)
    s = 0.5 * (t + 1.0)
    nodes, weights = s * s * (3.0 - 2.0 * s), 0.5 * w * 6.0 * s * (1.0 - s)
    return tuple(float(v) for v in nodes), tuple(float(v) for v in weights)


def annulus_integrals(
    law: int,
    theta0: float,
    twist: float,
    table_x: FloatArray,
    table: FloatArray,
    row: int,
    x0: float,
    lambda_c: float,
    sigma_a: float,
    s_rule: tuple[float, ...],
    w_rule: tuple[float, ...],
    work: FloatArray,
    full: bool,
) -> tuple[float, float, float, float, float, float]:
    """Thrust, induced torque and their derivatives of one rotor: the span's quadrature.

    The Eq. 11 model (``docs/rotor.md`` sections 1.3-1.5): the span ``[x0, 1]``
    split where the local loading ``phi = theta(x) x`` changes sign and at a
    twist table's stations, :func:`_unit_rule` on each piece, and per node the
    closed-form inflow of the blade-element / annular-momentum balance
    ``k (phi - lambda) = |lambda| (lambda - lambda_c)``,

        lambda = 2 k phi / (B + D),  B = k - sign(phi) lambda_c,  D = sqrt(B^2 + 4 k |phi|),

    ``k = sigma a / 8``, with ``g = dC_T/dx = 4 x |lambda| (lambda - lambda_c)``,
    ``dC_Qi/dx = lambda g`` and the derivative integrands of section 1.4. A
    scalar helper of the loop kernels (:mod:`hoverlta.core.jit`): no allocation,
    sums node by node.

    Parameters
    ----------
    law : int
        :data:`LAW_CODES`: 0 linear, 1 hyperbolic, 2 tabulated.
    theta0 : float
        Collective [rad].
    twist : float
        ``theta_tw`` (linear) or ``theta_h`` (hyperbolic, wash-out positive) [rad];
        unused for a table.
    table_x, table : numpy.ndarray, shapes (m,) and (rows, m)
        A tabulated twist's stations [-] and twist [rad] (constant outside the
        stations, as :func:`numpy.interp`); unused otherwise (any arrays).
    row : int
        The row of ``table`` that is this rotor's [-].
    x0 : float
        Root cut-out ``r0 / R``, ``0 <= x0 < 1`` [-].
    lambda_c : float
        Climb inflow ratio ``-wbar`` [-]; ``|lambda_c| < k`` (checked by the caller).
    sigma_a : float
        Solidity times lift slope ``sigma a`` [1/rad].
    s_rule, w_rule : tuple of float
        Nodes and weights on [0, 1] (:func:`_unit_rule`) [-].
    work : numpy.ndarray
        Scratch for the span's breakpoints: at least 3 (2 m + 1 with a table).
    full : bool
        False: only ``C_T`` and ``C_T_theta0`` (the others are returned as 0).

    Returns
    -------
    C_T : float
        Thrust coefficient [-].
    C_T_theta0 : float
        dC_T/dtheta0 [1/rad].
    C_T_wbar : float
        dC_T/dwbar [-].
    C_Qi : float
        Induced torque coefficient (no profile torque) [-].
    C_Q_theta0 : float
        dC_Q/dtheta0 [1/rad].
    C_Q_wbar : float
        dC_Q/dwbar [-].
    """
    th = theta0
    k = sigma_a / 8.0
    half_sa = 0.5 * sigma_a
    lc = lambda_c
    m = table_x.shape[0]
    # ---- the span's breakpoints: where phi changes sign, and the table's stations
    if law == 2:
        n_edges = 0
        work[n_edges] = x0
        n_edges += 1
        for j in range(m - 1):
            d = table[row, j + 1] - table[row, j]
            p = 1.0
            if d != 0.0:
                frac = -(th + table[row, j]) / d
                if frac >= 0.0 and frac <= 1.0:
                    p = table_x[j] + frac * (table_x[j + 1] - table_x[j])
            work[n_edges] = p
            n_edges += 1
        for j in range(m):
            work[n_edges] = table_x[j]
            n_edges += 1
        work[n_edges] = 1.0
        n_edges += 1
        for j in range(1, n_edges):  # clip to [x0, 1], insertion sort
            v = min(max(work[j], x0), 1.0) if isfinite(work[j]) else 1.0
            q = j
            while q > 0 and work[q - 1] > v:
                work[q] = work[q - 1]
                q -= 1
            work[q] = v
    else:
        p = 1.0
        if law == 0 and twist != 0.0:
            p = -th / twist
        elif law == 1 and th != 0.0:
            p = -twist / th
        if not isfinite(p):
            p = 1.0
        work[0] = x0
        work[1] = min(max(p, x0), 1.0)
        work[2] = 1.0
        n_edges = 3
    # ---- quadrature over the pieces
    i_g = 0.0
    i_gt = 0.0
    i_lg = 0.0
    i_glc = 0.0
    i_qt = 0.0
    i_qlc = 0.0
    for e in range(n_edges - 1):
        start = work[e]
        length = work[e + 1] - start
        if length == 0.0:
            continue
        x_q = dx_q = t_q = dt_q = 0.0
        if law == 2:  # the piece lies in one segment of the table (split at stations)
            q = 0
            while q < m - 2 and table_x[q + 1] <= start + 0.5 * length:
                q += 1
            x_q, dx_q = table_x[q], table_x[q + 1] - table_x[q]
            t_q, dt_q = table[row, q], table[row, q + 1] - table[row, q]
        for s_j, w_j in zip(s_rule, w_rule):  # noqa: B905 (numba: no strict=)
            x = start + length * s_j
            wx = length * w_j
            if law == 1:
                phi = th * x + twist
            elif law == 0:
                phi = x * (th + twist * x)
            else:  # linear interpolation, constant outside the table (numpy.interp)
                f = (x - x_q) / dx_q
                if f < 0.0:
                    f = 0.0
                elif f > 1.0:
                    f = 1.0
                phi = x * (th + (t_q + f * dt_q))
            lam, lam_phi, lam_lc = inflow_ratio(phi, lc, k)  # of the sign of phi
            alam = abs(lam)
            g = 4.0 * x * alam * (lam - lc)
            g_theta = half_sa * x * x * (1.0 - lam_phi)
            i_g += wx * g
            i_gt += wx * g_theta
            if full:
                g_lc = -half_sa * x * lam_lc
                i_lg += wx * (lam * g)
                i_glc += wx * g_lc
                i_qt += wx * (lam_phi * x * g + lam * g_theta)
                i_qlc += wx * (lam_lc * g + lam * g_lc)
    return i_g, i_gt, -i_glc, i_lg, i_qt, -i_qlc


@python_seconds(60e-6)  # measured per rotor in Python, two pieces (a 4-station table: 180 us)
def _blade_kernel(
    law: int,
    theta0: FloatArray,
    twist: FloatArray,
    table_x: FloatArray,
    table: FloatArray,
    x0: FloatArray,
    lambda_c: FloatArray,
    sigma_a: FloatArray,
    s_rule: tuple[float, ...],
    w_rule: tuple[float, ...],
    work: FloatArray,
    full: bool,
    out: FloatArray,
) -> None:
    """Loop kernel of :class:`AnnularBlade`: :func:`annulus_integrals` per rotor.

    Parameters
    ----------
    law : int
        :data:`LAW_CODES`.
    theta0, twist, x0, lambda_c, sigma_a : numpy.ndarray, shape (n,)
        Collective [rad], twist [rad] (0 with a table), root cut-out [-], climb
        inflow ratio [-], ``sigma a`` [1/rad], per rotor.
    table_x, table : numpy.ndarray, shapes (m,) and (n, m)
        A tabulated twist's stations [-] and twist per rotor [rad] (unused otherwise).
    s_rule, w_rule : tuple of float
        The quadrature rule (:func:`_unit_rule`).
    work : numpy.ndarray
        Scratch, as :func:`annulus_integrals`.
    full : bool
        False: only ``C_T`` and ``C_T_theta0`` (rows 0 and 1; 40 % less work).
    out : numpy.ndarray, shape (6, n)
        Output: ``C_T``, ``C_T_theta0``, ``C_T_wbar``, ``C_Qi``, ``C_Q_theta0``,
        ``C_Q_wbar`` (as :func:`annulus_integrals` returns them).
    """
    for i in range(theta0.shape[0]):
        c_t, c_t_th, c_t_w, c_qi, c_q_th, c_q_w = annulus_integrals(
            law, float(theta0[i]), float(twist[i]), table_x, table, i, float(x0[i]),
            float(lambda_c[i]), float(sigma_a[i]), s_rule, w_rule, work, full,
        )  # fmt: skip
        out[0, i] = c_t
        out[1, i] = c_t_th
        if full:
            out[2, i] = c_t_w
            out[3, i] = c_qi
            out[4, i] = c_q_th
            out[5, i] = c_q_w


def annular_rotor(
    theta0: ArrayLike,
    *,
    solidity: ArrayLike,
    lift_slope: ArrayLike,
    twist_law: str = "linear",
    twist: ArrayLike | None = 0.0,
    twist_table_x: ArrayLike | None = None,
    twist_table: ArrayLike | None = None,
    wbar: ArrayLike = 0.0,
    root_cutout: ArrayLike = 0.0,
    profile_drag_coefficient: ArrayLike = 0.01,
    nodes: int = DEFAULT_NODES,
) -> RotorCoefficients:
    """Thrust, torque and analytic derivatives with annular momentum (Eq. 11 model).

    Parameters
    ----------
    theta0 : float or array_like
        Collective pitch [rad].
    solidity : float or array_like
        Solidity sigma [-].
    lift_slope : float or array_like
        Lift-curve slope a [1/rad].
    twist_law : str
        ``"linear"``, ``"hyperbolic"`` or ``"tabulated"`` (see :mod:`.twist`).
    twist : float or array_like or None
        theta_tw (linear) or theta_h (hyperbolic, wash-out positive) [rad].
    twist_table_x, twist_table : array_like, optional
        Tabulated twist: stations x [-], shape (m,), and twist [rad], shape (..., m).
    wbar : float or array_like
        Shaft inflow w_s / (Omega R), positive down (descent) [-]; |wbar| < sigma a / 8.
    root_cutout : float or array_like
        x0 = r0 / R [-] (default 0).
    profile_drag_coefficient : float or array_like
        Blade profile drag coefficient Cd0 [-].
    nodes : int
        Gauss-Legendre nodes per smooth piece of the span [-].

    Returns
    -------
    RotorCoefficients
        C_T, C_Q and their theta0 and wbar derivatives; ``lambda_mean`` is the
        thrust-weighted mean inflow ratio.
    """
    blade = AnnularBlade(
        solidity=solidity, lift_slope=lift_slope, twist_law=twist_law, twist=twist,
        twist_table_x=twist_table_x, twist_table=twist_table, wbar=wbar,
        root_cutout=root_cutout, profile_drag_coefficient=profile_drag_coefficient,
        nodes=nodes, theta0=theta0,
    )  # fmt: skip
    return blade.coefficients(theta0)


class AnnularBlade:
    """A batch of annular-momentum rotor blades, checked and broadcast once.

    :meth:`coefficients` evaluates the batch at a collective: the quadrature
    :func:`annulus_integrals` per element of the broadcast batch, in the loop
    kernel :func:`_blade_kernel` (in Python, or compiled where that pays:
    :func:`hoverlta.core.jit.compiles`).

    Parameters
    ----------
    solidity, lift_slope, twist_law, twist, twist_table_x, twist_table, wbar, root_cutout,
    profile_drag_coefficient, nodes
        As :func:`annular_rotor`.
    theta0 : array_like, optional
        A collective whose shape joins the batch shape [rad].
    """

    def __init__(
        self,
        *,
        solidity: ArrayLike,
        lift_slope: ArrayLike,
        twist_law: str = "linear",
        twist: ArrayLike | None = 0.0,
        twist_table_x: ArrayLike | None = None,
        twist_table: ArrayLike | None = None,
        wbar: ArrayLike = 0.0,
        root_cutout: ArrayLike = 0.0,
        profile_drag_coefficient: ArrayLike = 0.01,
        nodes: int = DEFAULT_NODES,
        theta0: ArrayLike = 0.0,
    ) -> None:
        if int(nodes) < 2:
            raise ValueError(f"nodes must be >= 2, got {nodes}")
        tw = make_twist(twist_law, twist, twist_table_x, twist_table)
        sigma = check_positive("solidity", solidity)
        a = check_positive("lift_slope", lift_slope)
        x0 = check_root_cutout(root_cutout)
        sigma, a, lambda_c, x0, cd0 = (
            as_float(v) for v in (sigma, a, -as_float(wbar), x0, profile_drag_coefficient)
        )
        shape = np.broadcast_shapes(
            *(np.shape(v) for v in (theta0, sigma, a, lambda_c, x0, cd0)), tw.batch_shape
        )
        self.shape = shape
        self.sigma, self.a, self.lambda_c, self.x0, self.cd0 = (
            np.broadcast_to(v, shape) for v in (sigma, a, lambda_c, x0, cd0)
        )
        self.k = self.sigma * self.a / 8.0
        check_climb_inflow(self.lambda_c, self.k)
        self.rule = _unit_rule(int(nodes))
        self.size = n = int(np.prod(shape, dtype=np.int64))

        def flat(v: FloatArray) -> FloatArray:
            return np.ascontiguousarray(np.broadcast_to(v, shape)).reshape(n)

        self._law = LAW_CODES[tw.law]
        self._sigma_a, self._lc, self._x0 = flat(sigma * a), flat(self.lambda_c), flat(self.x0)
        if tw.law == "tabulated":
            self._table_x = np.ascontiguousarray(tw.table_x)
            m = self._table_x.size
            self._table = np.ascontiguousarray(np.broadcast_to(tw.table, shape + (m,)))
            self._table = self._table.reshape(n, m)
            self._twist = np.zeros(n)
            self._work = np.empty(2 * m + 1)
        else:
            self._table_x, self._table = np.zeros(2), np.zeros((1, 2))
            self._twist = flat(tw.twist)
            self._work = np.empty(3)

    def _run(self, theta0: ArrayLike, batch: int | None, full: bool) -> FloatArray:
        """The kernel's output rows (6, size) at ``theta0`` [rad] (see :func:`_blade_kernel`)."""
        n = self.size
        th = np.ascontiguousarray(np.broadcast_to(as_float(theta0), self.shape)).reshape(n)
        out = np.empty((6, n))
        s_rule, w_rule = self.rule
        run_kernel(_blade_kernel, max(n, batch or 0), self._law, th, self._twist, self._table_x,
                   self._table, self._x0, self._lc, self._sigma_a, s_rule, w_rule, self._work,
                   full, out)  # fmt: skip
        return out

    def thrust_coefficient(self, theta0: ArrayLike, *, batch: int | None = None) -> FloatArray:
        """``C_T`` [-] at the collective ``theta0`` [rad] (what a root finder needs).

        The same bits as :meth:`coefficients` ``.C_T`` at 60 % of its work.

        Parameters
        ----------
        theta0, batch
            As :meth:`coefficients`.
        """
        return self._run(theta0, batch, False)[0].reshape(self.shape)[()]

    def coefficients(self, theta0: ArrayLike, *, batch: int | None = None) -> RotorCoefficients:
        """:class:`~.inflow.RotorCoefficients` at the collective ``theta0`` [rad].

        Parameters
        ----------
        theta0 : float or array_like
            Collective [rad], broadcastable to the batch shape.
        batch : int, optional
            The batch size that chooses the kernel's mode
            (:func:`hoverlta.core.jit.run_kernel`) [-]; default the blade's size. A
            caller evaluating many batches in a row (a rotor table's build) passes
            their total, so that they run compiled when Python would take longer
            in all than loading the compiled kernel. Only the time depends on it.
        """
        out = self._run(theta0, batch, True)
        C_T, C_T_theta0, C_T_wbar, C_Qi, C_Q_theta0, C_Q_wbar = (
            v.reshape(self.shape)[()] for v in out
        )
        with np.errstate(divide="ignore", invalid="ignore"):
            lam_mean = np.where(C_T != 0.0, C_Qi / C_T, 0.0)
        return RotorCoefficients(
            C_T=C_T,
            C_Q=C_Qi + self.sigma * self.cd0 * (1.0 - self.x0**4) / 8.0,
            C_T_theta0=C_T_theta0,
            C_T_wbar=C_T_wbar,
            C_Q_theta0=C_Q_theta0,
            C_Q_wbar=C_Q_wbar,
            lambda_mean=lam_mean,
        )
