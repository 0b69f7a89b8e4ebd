"""A rotor's thrust and torque coefficients over collective and shaft inflow, tabulated.

For a fast simulation the rotor model (:func:`hoverlta.core.rotor.models.rotor_coefficients`,
the one the linear derivatives come from) is evaluated once per distinct blade on a
grid of collective ``theta0`` and normalised inflow ``s = wbar / (sigma a / 8)``, with
its analytic derivatives; between the nodes ``C_T`` and ``C_Q`` are bicubic Hermite
interpolants of those values and slopes (the cross slope by a central difference of
the analytic one). The interpolant is the model at the nodes, and its value and
slopes are continuous everywhere, so the trim and the linearization see a smooth
function; ``docs/nonlinear.md`` gives the measured difference from the direct model.
The lookup is compiled (:func:`hoverlta.core.nonlinear.kernel.table_lookup`, Horner's
scheme in ``t`` of the cubics in ``u``); the values come from the rotor model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.core.nonlinear import kernel
from hoverlta.core.rotor.models import rotor_coefficients

__all__ = ["RotorTable", "rotor_table"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class RotorTable:
    """Bicubic Hermite tables of ``C_T`` and ``C_Q`` per distinct blade, as polynomials.

    Attributes
    ----------
    theta_start, theta_step : float
        First node and spacing of the collective grid [rad].
    s_start, s_step : float
        Same for ``s = wbar / (sigma a / 8)`` [-].
    cells : numpy.ndarray, shape (2, 16, U (N_theta - 1) (N_s - 1))
        For ``C_T`` and ``C_Q``, per blade and grid cell (last axis, so that a gather
        gives rows contiguous over the rotors), the coefficients ``c_kl`` (index
        ``4 k + l``) of ``sum c_kl t^k u^l`` in the cell's local coordinates ``t, u``
        in [0, 1].
    shape : tuple of int
        ``(U, N_theta - 1, N_s - 1)``.
    blade : numpy.ndarray of int, shape (B n,)
        The blade of each rotor (flattened ``(B, n)``).
    """

    theta_start: float
    theta_step: float
    s_start: float
    s_step: float
    cells: FloatArray
    shape: tuple[int, int, int]
    blade: NDArray[np.intp]

    def coefficients(self, theta0: FloatArray, s: FloatArray) -> tuple[FloatArray, FloatArray]:
        """``C_T`` and ``C_Q`` at ``theta0`` [rad] and ``s`` [-] (flat, one per rotor)."""
        _, nt, ns = self.shape
        theta0, s = np.broadcast_arrays(np.asarray(theta0, float), np.asarray(s, float))
        shape = theta0.shape
        c_t, c_q = np.empty(theta0.size), np.empty(theta0.size)
        kernel.table_batch(kernel.arg(np.moveaxis(self.cells, -1, 0)),
                           np.array([self.theta_start, self.theta_step, self.s_start, self.s_step]),
                           nt, ns, kernel.arg(self.blade, np.int64).ravel(),
                           kernel.arg(theta0).ravel(), kernel.arg(s).ravel(), c_t, c_q)  # fmt: skip
        return c_t.reshape(shape), c_q.reshape(shape)


_HERMITE = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0],
                     [-3.0, 3.0, -2.0, -1.0], [2.0, -2.0, 1.0, 1.0]])  # fmt: skip
"""Polynomial coefficients (rows: powers 0-3) from ``[f(0), f(1), f'(0), f'(1)]``."""


def rotor_table(
    blades: dict[str, FloatArray],
    *,
    model: str,
    twist_law: str,
    twist_table_x: FloatArray | None,
    theta_range: tuple[float, float],
    s_limit: float,
    theta_nodes: int = 241,
    s_nodes: int = 41,
    nodes: int = 32,
) -> RotorTable:
    """Tabulate the rotor model for the distinct blades among the rotors.

    Parameters
    ----------
    blades : dict of str to numpy.ndarray
        Per rotor (flat, length ``B n``): ``solidity``, ``lift_slope``, ``twist``,
        ``profile_drag_coefficient``, and ``twist_table`` ``(B n, m)`` for a tabulated law.
    model : {"annular", "uniform"}
    twist_law : str
    twist_table_x : numpy.ndarray or None
    theta_range : tuple of float
        Collective range covered [rad] (the input limits).
    s_limit : float
        ``|s|`` covered [-].
    theta_nodes, s_nodes : int
        Grid sizes [-].
    nodes : int
        Quadrature nodes of the annular model [-].

    Returns
    -------
    RotorTable
    """
    keys = ["solidity", "lift_slope", "twist", "profile_drag_coefficient"]
    cols = [np.asarray(blades[k], float).reshape(-1, 1) for k in keys]
    if blades.get("twist_table") is not None:
        cols.append(np.asarray(blades["twist_table"], float).reshape(len(cols[0]), -1))
    rows = np.concatenate(cols, axis=1)
    unique, blade = np.unique(rows, axis=0, return_inverse=True)
    theta = np.linspace(theta_range[0], theta_range[1], theta_nodes)
    s = np.linspace(-s_limit, s_limit, s_nodes)
    ds = 1e-4 * (s[1] - s[0])
    values = np.empty((unique.shape[0], theta_nodes, s_nodes, 2, 4))
    tg, sg = np.meshgrid(theta, s, indexing="ij")
    for b, row in enumerate(unique):
        sigma, a, twist, cd0 = row[:4]
        k = sigma * a / 8.0
        blade_args = dict(
            solidity=sigma, lift_slope=a, twist_law=twist_law,
            twist=None if twist_law == "tabulated" else twist, twist_table_x=twist_table_x,
            twist_table=row[4:] if twist_law == "tabulated" else None,
            profile_drag_coefficient=cd0,
        )  # fmt: skip
        if model == "annular":
            blade_args["nodes"] = nodes

        c, up, down = (
            rotor_coefficients(tg.ravel(), model=model, wbar=k * sv.ravel(), **blade_args)
            for sv in (sg, sg + ds, sg - ds)
        )
        for q, (f, f_t, f_w) in enumerate(
            (("C_T", "C_T_theta0", "C_T_wbar"), ("C_Q", "C_Q_theta0", "C_Q_wbar"))
        ):
            v = values[b, :, :, q]
            v[..., 0] = getattr(c, f).reshape(tg.shape)
            v[..., 1] = getattr(c, f_t).reshape(tg.shape)
            v[..., 2] = k * getattr(c, f_w).reshape(tg.shape)
            v[..., 3] = ((getattr(up, f_t) - getattr(down, f_t)) / (2.0 * ds)).reshape(tg.shape)
    ht, hs = theta[1] - theta[0], s[1] - s[0]
    # local-coordinate data of each cell: G[a, b] with rows (f(0), f(1), f_t(0), f_t(1))
    # and columns (f(0), f(1), f_u(0), f_u(1)) in t and u
    v = values.copy()
    v[..., 1] *= ht
    v[..., 2] *= hs
    v[..., 3] *= ht * hs
    g = np.empty(values.shape[:1] + (theta_nodes - 1, s_nodes - 1, 2, 4, 4))
    for a in (0, 1):
        for b in (0, 1):
            corner = v[:, a : theta_nodes - 1 + a, b : s_nodes - 1 + b]
            g[..., a, b] = corner[..., 0]
            g[..., 2 + a, b] = corner[..., 1]
            g[..., a, 2 + b] = corner[..., 2]
            g[..., 2 + a, 2 + b] = corner[..., 3]
    c = np.einsum("ki,...ij,lj->...kl", _HERMITE, g, _HERMITE)
    shape = (values.shape[0], theta_nodes - 1, s_nodes - 1)
    return RotorTable(
        theta_start=float(theta[0]), theta_step=float(ht), s_start=float(s[0]),
        s_step=float(hs), cells=np.ascontiguousarray(np.moveaxis(c.reshape(-1, 2, 16), 0, -1)),
        shape=shape,
        blade=np.asarray(blade, dtype=np.intp).ravel(),
    )  # fmt: skip
