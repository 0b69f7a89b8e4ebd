"""Control power of a sweep's variants: the Table 2 mixings and the vehicle file's own.

One reason: from the per-rotor control columns of the paper's input matrix
(``B = M_diag^-1 G_DC`` about the dynamic centers, Eqs. 8-9), the initial
accelerations per unit of each mixing, for a block of variants at once. The
Table 2 mixings follow the rules of :func:`hoverlta.core.mixing.standard_mixings`;
a vehicle-file mixing is its per-rotor weights applied to the same columns, as
``hoverlta analyze`` does (:meth:`hoverlta.analysis.hover.HoverAnalysis.control_sensitivity`).

Per rotor ``i`` (arrays ``(n, B)``, rotor-major) and unit control:

* collective ``theta0``: ``(w_dot, p_dot, q_dot, r_dot) = (-T_th / M_z,
  -T_th y / J_p, T_th xi / J_q, spin Q_th / J_r)`` (``xi`` the arm about the DC);
* longitudinal cyclic ``B1``: ``u_dot = T / M_x``, ``q_dot = T (z - T_uq) / J_q``,
  ``r_dot = -T y / J_r``;
* lateral cyclic ``A1``: ``v_dot = T / M_y``, ``p_dot = -T (z + T_vp) / J_p``,
  ``r_dot = T (x - T_vr) / J_r``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "ACCELERATIONS",
    "ControlColumns",
    "clean_rows",
    "table2_rows",
    "user_mixing_rows",
]

ACCELERATIONS = ("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot")
_COLLECTIVE = ("w_dot", "p_dot", "q_dot", "r_dot")

FloatArray = NDArray[np.float64]
Rows = dict[str, tuple[dict[str, FloatArray], NDArray[np.bool_]]]


@dataclass(frozen=True)
class ControlColumns:
    """Per-rotor control columns of ``B`` for a block of variants.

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
        ``1 / M_x``, ``1 / M_y`` with added mass [1/kg].
    """

    collective: FloatArray
    thrust: FloatArray
    lon_q: FloatArray
    lon_r: FloatArray
    lat_p: FloatArray
    lat_r: FloatArray
    inv_mx: FloatArray
    inv_my: FloatArray

    def mixed(self, weights: FloatArray) -> dict[str, FloatArray]:
        """Accelerations of per-rotor weights ``(n, 3)`` (collective, B1, A1) [rad/unit].

        Returns
        -------
        dict of str to numpy.ndarray, shape (B,)
            ``u_dot .. r_dot`` per unit of the mixing [m/s^2, rad/s^2 per unit].
        """
        w = np.asarray(weights, dtype=float)
        wc, wb, wa = (w[:, k, None] for k in range(3))
        col = (self.collective * wc).sum(axis=1)  # (4, B)
        t = self.thrust
        return {
            "u_dot": (wb * t).sum(axis=0) * self.inv_mx,
            "v_dot": (wa * t).sum(axis=0) * self.inv_my,
            "w_dot": col[0],
            "p_dot": col[1] + (wa * self.lat_p).sum(axis=0),
            "q_dot": col[2] + (wb * self.lon_q).sum(axis=0),
            "r_dot": col[3] + (wb * self.lon_r + wa * self.lat_r).sum(axis=0),
        }


def _grouped(c: ControlColumns, pos, neg, signed: bool):
    """A two-group collective mixing (as :func:`hoverlta.core.mixing._two_group`).

    Rows are linear in the weights: scale_+ sum_+ B + (-)scale_- sum_- B, and the
    group effects are entries of those sums (geared: q_dot; differential: w_dot).
    """
    s_pos = (c.collective * pos).sum(axis=1)
    s_neg = (c.collective * neg).sum(axis=1)
    e = 2 if not signed else 0
    p_, n_ = s_pos[e], s_neg[e]
    avail = (np.abs(p_) > 0) & (np.abs(n_) > 0)
    big = np.abs(p_) >= np.abs(n_)
    sp, sn = np.where(avail, p_, 1.0), np.where(avail, n_, 1.0)
    scale_p = np.where(big, np.abs(sn / sp), 1.0)
    scale_n = np.where(big, 1.0, np.abs(sp / sn))
    v = scale_p * s_pos + (-scale_n if signed else scale_n) * s_neg
    return dict(zip(_COLLECTIVE, v, strict=True)), avail


def table2_rows(
    c: ControlColumns,
    y: FloatArray,
    xi: FloatArray,
    act: NDArray[np.bool_],
    centre_tol: float,
) -> Rows:
    """The Table 2 mixings' accelerations and whether the layout can form each.

    Parameters
    ----------
    c : ControlColumns
    y : numpy.ndarray, shape (n, B)
        Rotor lateral positions from the CG [m] (0 for inactive rotors).
    xi : numpy.ndarray, shape (n, B)
        Rotor arm about the longitudinal DC, ``x + T_wq`` [m].
    act : numpy.ndarray of bool, shape (n, B)
        Real rotors.
    centre_tol : float
        Rotors with ``|y|`` below this are central [m].

    Returns
    -------
    dict
        Mixing name -> (accelerations by name (B,), available (B,)).
    """
    nb = c.inv_mx.shape[0]
    actf = act.astype(float)
    always = np.ones(nb, dtype=bool)
    right, left = y > centre_tol, y < -centre_tol  # lateral group +1: left (y < 0)
    fwd, aft = xi > 0, xi < 0
    t = c.thrust
    rows: Rows = {
        "longitudinal_cyclic": (
            {"u_dot": t.sum(axis=0) * c.inv_mx, "q_dot": c.lon_q.sum(axis=0),
             "r_dot": c.lon_r.sum(axis=0)},
            always,
        ),
        "collective": (dict(zip(_COLLECTIVE, c.collective.sum(axis=1), strict=True)), always),
        "geared_collective": _grouped(c, c.collective[2] > 0, c.collective[2] < 0, False),
        "differential_longitudinal_collective": _grouped(c, fwd, aft, True),
        "lateral_cyclic": (
            {"v_dot": t.sum(axis=0) * c.inv_my, "p_dot": c.lat_p.sum(axis=0),
             "r_dot": c.lat_r.sum(axis=0)},
            always,
        ),
        "differential_lateral_collective": _grouped(c, left, right, True),
    }  # fmt: skip
    wb = (left.astype(float) - right) * actf
    centre = ~(left | right)
    wa = (np.where(centre & fwd, 1.0, 0.0) - (centre & aft)) * actf
    ac = np.any(act & ((np.abs(y) > centre_tol) | (np.abs(xi) > centre_tol)), axis=0)
    rows["differential_cyclic"] = (
        {
            "u_dot": (wb * t).sum(axis=0) * c.inv_mx,
            "v_dot": (wa * t).sum(axis=0) * c.inv_my,
            "p_dot": (wa * c.lat_p).sum(axis=0),
            "q_dot": (wb * c.lon_q).sum(axis=0),
            "r_dot": (wb * c.lon_r + wa * c.lat_r).sum(axis=0),
        },
        ac,
    )
    return rows


def user_mixing_rows(
    c: ControlColumns, mixings: Mapping[str, FloatArray]
) -> dict[str, dict[str, FloatArray]]:
    """The vehicle file's mixings: per-rotor weights ``(n, 3)`` applied to ``B``.

    Parameters
    ----------
    c : ControlColumns
    mixings : mapping of str to numpy.ndarray, shape (n, 3)
        Mixing name -> weights per rotor (collective, longitudinal cyclic,
        lateral cyclic) [rad per unit], in the rotor order of the arrays.

    Returns
    -------
    dict
        Mixing name -> accelerations ``u_dot .. r_dot`` (B,) per unit.
    """
    return {name: c.mixed(w) for name, w in mixings.items()}


def clean_rows(stacked: FloatArray) -> FloatArray:
    """Rounding noise below 1e-12 of each variant's largest entry set to 0 (as ``analyze``).

    Parameters
    ----------
    stacked : numpy.ndarray, shape (k, B)
        Accelerations of one mixing, one row per response.

    Returns
    -------
    numpy.ndarray, shape (k, B)
        The same array, cleaned in place.
    """
    mag = np.abs(stacked)
    stacked[mag <= 1e-12 * mag.max(axis=0)] = 0.0
    return stacked
