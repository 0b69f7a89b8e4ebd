"""The annular rotor's hover state as a function of C_T: precomputed tables for sweeps.

In hover (no shaft inflow, no root cut-out) the trimmed state of an annular
(Eq. 11 model) rotor depends on its blade (solidity ``sigma``, lift slope
``a``, twist law and twist) and on its thrust coefficient ``C_T`` alone; radius,
rotor speed and density only scale it. A :class:`RotorTable` holds, for one
blade, the collective ``theta0`` and the coefficient derivatives at dense
``C_T`` nodes and interpolates them with cubic Hermite polynomials, so that a
sweep trims millions of rotors without a root finder.

Accuracy
--------
``C_T(theta0)`` is smooth except where the zero of the local loading enters or
leaves the blade (hyperbolic twist: ``theta0 = -theta_h``; linear twist:
``theta0 = 0`` and ``-theta_tw``). Near such a *kink* the derivatives of the
tabulated functions grow, and with zero twist ``theta0(C_T)`` even has a
square-root singularity at zero thrust. The table therefore

* splits the ``C_T`` range at the kinks into segments and, on each, places the
  nodes at ``C_T = c_k + L u^2`` with ``u`` uniform, clustering them at the kink
  ``c_k`` (a function of ``C_T`` analytic on one side of ``c_k``, or with a
  square-root branch there, is analytic in ``u``);
* interpolates in ``u`` with cubic Hermite polynomials whose slopes are
  fourth-order finite differences of the node values;
* verifies every cell at its midpoint against the direct computation (Newton
  from the interpolated ``theta0`` on the quadrature model, then all
  coefficients there) and marks a cell *bad* when any quantity misses
  ``|error| <= rtol |f| + atol_scale max|f|``. Queries in bad cells (and only
  those) are computed directly (:func:`.coefficients.direct_coefficients`).

The verified bound is returned in :attr:`RotorTable.max_error`; the tests check
the interpolant against the direct path at random thrusts.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..jit import python_seconds, run_kernel
from .bemt import AnnularBlade
from .coefficients import COLLECTIVE_LIMITS, QUANTITIES, _quantities, direct_coefficients
from .trim import collective_for_thrust_coefficient

__all__ = ["BladeKey", "RotorTable", "rotor_table"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class BladeKey:
    """The blade parameters a table depends on (hashable).

    Attributes
    ----------
    solidity : float
        ``sigma`` [-].
    lift_slope : float
        ``a`` [1/rad].
    twist_law : str
        ``"hyperbolic"`` or ``"linear"``.
    twist : float
        ``theta_h`` or ``theta_tw`` [rad].
    """

    solidity: float
    lift_slope: float
    twist_law: str
    twist: float

    def blade(self) -> dict:
        """Blade keyword arguments of :func:`hoverlta.core.rotor.bemt.annular_rotor`."""
        return {
            "solidity": self.solidity,
            "lift_slope": self.lift_slope,
            "twist_law": self.twist_law,
            "twist": self.twist,
        }


BUILD_EVALUATIONS = 9
"""Quadrature evaluations of a table's build per node [-] (the nodes' guess grid, three
Newton steps, the residual, the values, the verification's two: 73747 at 8192 nodes)."""


def _coefficients_at(
    theta0: FloatArray, key: BladeKey, batch: int | None = None
) -> dict[str, FloatArray]:
    """The tabulated quantities (and C_T) of the annular model at ``theta0`` [rad].

    As :func:`.coefficients.coefficients_at` (no profile drag); ``batch`` chooses
    the quadrature kernel's mode (:meth:`.bemt.AnnularBlade.coefficients`).
    """
    blade = AnnularBlade(**key.blade(), profile_drag_coefficient=0.0, theta0=theta0)
    return _quantities(theta0, blade.coefficients(theta0, batch=batch))


def _kinks(key: BladeKey, lo: float, hi: float) -> list[float]:
    """Collectives where the zero of the local loading meets the hub or the tip [rad]."""
    tw = key.twist
    if key.twist_law == "hyperbolic":
        pts = [-tw]  # phi = theta0 x + theta_h vanishes at the tip
    elif key.twist_law == "linear":
        pts = [0.0, -tw]  # phi = x (theta0 + theta_tw x): zero enters at the hub, leaves at tip
    else:
        raise ValueError(f"rotor tables support hyperbolic and linear twist, not {key.twist_law!r}")
    return sorted({p for p in pts if lo < p < hi})


def _fd_slopes(f: FloatArray) -> FloatArray:
    """Fourth-order finite-difference derivative per node step of uniform samples ``f``."""
    d = np.empty_like(f)
    d[2:-2] = (f[:-4] - 8.0 * f[1:-3] + 8.0 * f[3:-1] - f[4:]) / 12.0
    d[0] = (-25.0 * f[0] + 48.0 * f[1] - 36.0 * f[2] + 16.0 * f[3] - 3.0 * f[4]) / 12.0
    d[1] = (-3.0 * f[0] - 10.0 * f[1] + 18.0 * f[2] - 6.0 * f[3] + f[4]) / 12.0
    d[-1] = (25.0 * f[-1] - 48.0 * f[-2] + 36.0 * f[-3] - 16.0 * f[-4] + 3.0 * f[-5]) / 12.0
    d[-2] = (3.0 * f[-1] + 10.0 * f[-2] - 18.0 * f[-3] + 6.0 * f[-4] - f[-5]) / 12.0
    return d


class RotorTable:
    """Tabulated hover state of one annular-model blade versus ``C_T``.

    Parameters
    ----------
    key : BladeKey
    nodes : int
        Approximate number of nodes over the whole ``C_T`` range [-].
    rtol, atol_scale : float
        Verification tolerance per quantity: ``|error| <= rtol |f| + atol_scale
        max|f|`` at every cell midpoint [-].

    Attributes
    ----------
    c_min, c_max : float
        Reachable thrust coefficients within :data:`COLLECTIVE_LIMITS` [-].
    bad_fraction : float
        Fraction of cells that failed verification (computed directly) [-].
    max_error : dict of str to float
        Largest verified error of the good cells per quantity, relative to
        ``rtol |f| + atol_scale max|f|`` scaled back to ``rtol`` (i.e. the
        achieved ``rtol``) [-].
    """

    def __init__(
        self, key: BladeKey, nodes: int = 8192, rtol: float = 1e-11, atol_scale: float = 1e-12
    ):
        self.key = key
        # the build's quadrature runs compiled when its total would take longer in Python
        self._batch = BUILD_EVALUATIONS * int(nodes)
        lo, hi = COLLECTIVE_LIMITS
        kinks = _kinks(key, lo, hi)
        th_edges = np.array([lo, *kinks, hi])
        c_edges = _coefficients_at(th_edges, key, self._batch)["C_T"]
        if np.any(np.diff(c_edges) <= 0.0):
            raise ValueError("C_T is not increasing with the collective for this blade")
        self.c_min, self.c_max = float(c_edges[0]), float(c_edges[-1])
        # segments (anchor, far end, theta range): nodes cluster at the anchor (a kink)
        segs = []
        last = len(th_edges) - 2
        for i in range(last + 1):
            ca, cb = c_edges[i], c_edges[i + 1]
            ta, tb = th_edges[i], th_edges[i + 1]
            left, right = i > 0, i < last
            if left and right:
                cm = 0.5 * (ca + cb)
                tm = float(self._solve_nodes(np.array([cm]), ta, tb, grid_size=64)[0])
                segs += [(ca, cm, ta, tm, ta), (cb, cm, tm, tb, tb)]
            elif right:
                segs.append((cb, ca, ta, tb, tb))
            else:
                segs.append((ca, cb, ta, tb, ta))
        c_total = sum(abs(s[1] - s[0]) for s in segs)
        t_total = sum(s[3] - s[2] for s in segs)
        anchors, lengths, counts, offsets, coefs = [], [], [], [], []
        off = 0
        for anchor, far, t_lo, t_hi, t_anchor in segs:
            share = 0.5 * abs(far - anchor) / c_total + 0.5 * (t_hi - t_lo) / t_total
            m = max(64, int(round(nodes * share)))
            u = np.arange(m + 1) / m
            c = anchor + (far - anchor) * u * u
            theta = self._solve_nodes(c, t_lo, t_hi)
            theta[0] = t_anchor
            vals = _coefficients_at(theta, key, self._batch)
            # cubic per cell in t: f0 + t d0 + t^2 (3 df - 2 d0 - d1) + t^3 (d0 + d1 - 2 df)
            cell = np.empty((4, len(QUANTITIES), m))
            for iq, q in enumerate(QUANTITIES):
                f, d = vals[q], _fd_slopes(vals[q])
                f0, f1, d0, d1 = f[:-1], f[1:], d[:-1], d[1:]
                df = f1 - f0
                cell[:, iq] = (f0, d0, 3.0 * df - 2.0 * d0 - d1, d0 + d1 - 2.0 * df)
            coefs.append(cell)
            anchors.append(anchor)
            lengths.append(far - anchor)
            counts.append(m)
            offsets.append(off)
            off += m
        order = np.argsort([min(a, a + length) for a, length in zip(anchors, lengths, strict=True)])
        lengths_arr = np.array(lengths)[order]
        # per segment: anchor, 1 / signed length, cell count, first cell index
        self._seg = np.stack(
            [
                np.array(anchors)[order],
                1.0 / lengths_arr,
                np.array(counts, dtype=float)[order],
                np.array(offsets, dtype=float)[order],
            ],
            axis=-1,
        )
        lows = np.minimum(self._seg[:, 0], self._seg[:, 0] + lengths_arr)
        self._edges = lows[1:].copy()  # interior segment boundaries in C_T, sorted
        # (cells, Q, 4): a cell's cubics side by side in memory, as the lookup reads them
        self._coef = np.ascontiguousarray(np.concatenate(coefs, axis=-1).transpose(2, 1, 0))
        self._bad = np.zeros(off, dtype=bool)
        self._verify(rtol, atol_scale)

    def _solve_nodes(
        self, c: FloatArray, t_lo: float, t_hi: float, grid_size: int | None = None
    ) -> FloatArray:
        """Collectives at the node thrust coefficients: guess, Newton, bracketed fallback."""
        grid = np.linspace(t_lo, t_hi, grid_size or 2 * c.size + 1)
        c_grid = _coefficients_at(grid, self.key, self._batch)["C_T"]
        theta = np.interp(c, c_grid, grid)
        for _ in range(3):
            v = _coefficients_at(theta, self.key, self._batch)
            step = np.divide(
                v["C_T"] - c, v["C_T_theta0"], out=np.zeros_like(c), where=v["C_T_theta0"] > 0
            )
            theta = np.clip(theta - step, t_lo, t_hi)
        res = np.abs(_coefficients_at(theta, self.key, self._batch)["C_T"] - c)
        bad = ~(res <= 1e-15 * np.maximum(np.max(np.abs(c)), 1e-300))
        if np.any(bad):
            theta[bad] = collective_for_thrust_coefficient(
                c[bad],
                model="annular",
                collective_limits=(t_lo, t_hi),
                xtol=1e-15,
                **self.key.blade(),
            )
        return theta

    def _interpolate(
        self, c: FloatArray
    ) -> tuple[dict[str, FloatArray], NDArray[np.bool_], NDArray[np.intp], int]:
        """Interpolated quantities at ``c`` (1-D) by :func:`_table_kernel`.

        Returns the quantities (0 where ``c`` is outside the range), the in-range
        flags, the cell of each query (-1 outside the range) and the number of
        queries in bad cells.
        """
        c = np.ascontiguousarray(c, dtype=float)
        n = c.size
        out = np.empty((len(QUANTITIES), n))
        cell = np.empty(n, dtype=np.intp)
        inside = np.empty(n, dtype=np.bool_)
        n_bad = run_kernel(_table_kernel, n, c, self.c_min, self.c_max, self._seg, self._edges,
                           self._coef, self._bad, out, cell, inside)  # fmt: skip
        return dict(zip(QUANTITIES, out, strict=True)), inside, cell, int(n_bad)

    def _verify(self, rtol: float, atol_scale: float) -> None:
        cells = np.arange(self._bad.size)
        seg = np.searchsorted(self._seg[:, 3], cells, side="right") - 1
        u = (cells - self._seg[seg, 3] + 0.5) / self._seg[seg, 2]
        c = self._seg[seg, 0] + u * u / self._seg[seg, 1]
        est = self._interpolate(c)[0]
        first = _coefficients_at(est["theta0"], self.key, self._batch)
        ok = first["C_T_theta0"] > 0
        theta = est["theta0"] - np.divide(
            first["C_T"] - c, first["C_T_theta0"], out=np.zeros_like(c), where=ok
        )
        truth = _coefficients_at(theta, self.key, self._batch)
        bad = ~ok
        scale = np.max(np.abs(self._coef[:, :, 0]), axis=0)
        allowed = {}
        for iq, q in enumerate(QUANTITIES):
            allowed[q] = rtol * np.abs(truth[q]) + atol_scale * scale[iq]
            bad |= ~(np.abs(est[q] - truth[q]) <= allowed[q])
        self.max_error: dict[str, float] = {
            q: float(np.max(np.where(bad, 0.0, np.abs(est[q] - truth[q]) / allowed[q])) * rtol)
            for q in QUANTITIES
        }
        self._bad[cells[bad]] = True
        self.bad_fraction = float(np.mean(bad))
        self.rtol, self.atol_scale = rtol, atol_scale

    def in_range(self, C_T: FloatArray) -> NDArray[np.bool_]:
        """Whether a collective within :data:`COLLECTIVE_LIMITS` gives ``C_T``."""
        c = np.asarray(C_T, dtype=float)
        return (c >= self.c_min) & (c <= self.c_max)

    def coefficients(self, C_T: FloatArray) -> dict[str, FloatArray]:
        """Hover state quantities at thrust coefficients inside the reachable range.

        Parameters
        ----------
        C_T : numpy.ndarray, 1-D
            Thrust coefficients [-]; all must satisfy :meth:`in_range`.

        Returns
        -------
        dict of str to numpy.ndarray
            :data:`QUANTITIES`.
        """
        return self.lookup(C_T)[0]

    def lookup(self, C_T: FloatArray) -> tuple[dict[str, FloatArray], NDArray[np.bool_]]:
        """Hover state quantities at any thrust coefficients, and where they are reachable.

        Parameters
        ----------
        C_T : numpy.ndarray, 1-D
            Thrust coefficients [-].

        Returns
        -------
        coefficients : dict of str to numpy.ndarray
            :data:`QUANTITIES`: interpolated in good cells, computed directly
            (:func:`.coefficients.direct_coefficients`) in bad ones; 0 where
            ``C_T`` is out of range, as :func:`.coefficients.direct_trim` (so a
            rotor's numbers do not depend on whether its blade has a table).
        inside : numpy.ndarray of bool
            :meth:`in_range`.
        """
        c = np.ascontiguousarray(C_T, dtype=float)
        out, inside, cell, n_bad = self._interpolate(c)
        if n_bad:
            bad = np.flatnonzero(self._bad.take(cell) & inside)
            direct = direct_coefficients(c[bad], model="annular", **self.key.blade())
            for q in QUANTITIES:
                out[q][bad] = direct[q]
        return out, inside


@python_seconds(7e-6)  # per query in Python, as measured for 4c7b67d
def _table_kernel(
    c: FloatArray,
    c_min: float,
    c_max: float,
    seg: FloatArray,
    edges: FloatArray,
    coef: FloatArray,
    bad: NDArray[np.bool_],
    out: FloatArray,
    cell: NDArray[np.intp],
    inside: NDArray[np.bool_],
) -> int:
    """Loop kernel of :meth:`RotorTable.lookup`: locate each ``C_T`` and evaluate the cubics.

    Per query: the segment (``edges`` sorted, as ``searchsorted(side="right")``),
    ``u = sqrt((C_T - c_k) / L)`` scaled to the segment's cells, the cell and the
    local coordinate ``t`` in [0, 1], then Horner's rule on the cell's cubic
    ``f0 + t d0 + t^2 (...) + t^3 (...)`` per quantity (see the module docstring).

    Parameters
    ----------
    c : numpy.ndarray, shape (n,)
        Thrust coefficients [-].
    c_min, c_max : float
        Reachable range [-]; a ``c`` outside it gets 0 and cell -1.
    seg : numpy.ndarray, shape (S, 4)
        Per segment: anchor ``c_k`` [-], ``1 / L`` [-], cell count, first cell index.
    edges : numpy.ndarray, shape (S - 1,)
        Interior segment boundaries in ``C_T``, sorted [-].
    coef : numpy.ndarray, shape (cells, Q, 4)
        The cubics' coefficients per cell and quantity, constant term first.
    bad : numpy.ndarray of bool, shape (cells,)
        Cells that failed verification.
    out : numpy.ndarray, shape (Q, n)
        Output: :data:`.coefficients.QUANTITIES` of the annular (Eq. 11) model, ``theta0``
        [rad], ``C_T_theta0`` [1/rad], ``C_T_wbar`` [-], ``C_Qi`` [-], ``C_Q_theta0``
        [1/rad], ``C_Q_wbar`` [-].
    cell, inside : numpy.ndarray, shape (n,)
        Output: each query's cell (-1 out of range); whether it was in range.

    Returns
    -------
    int
        Number of queries (in range) in bad cells.
    """
    n_bad = 0
    n_edges = edges.shape[0]
    n_q = coef.shape[1]
    for i in range(c.shape[0]):
        ci = c[i]
        ok = ci >= c_min and ci <= c_max
        inside[i] = ok
        if not ok:
            for q in range(n_q):
                out[q, i] = 0.0
            cell[i] = -1
            continue
        g = 0
        while g < n_edges and edges[g] <= ci:
            g += 1
        r = (ci - seg[g, 0]) * seg[g, 1]
        s = math.sqrt(r if r > 0.0 else 0.0)
        s *= seg[g, 2]
        j = int(s)
        last = int(seg[g, 2]) - 1
        if j > last:
            j = last
        k = int(seg[g, 3]) + j
        t = s - j
        for q in range(n_q):
            p = coef[k, q, 3] * t + coef[k, q, 2]
            p = p * t + coef[k, q, 1]
            out[q, i] = p * t + coef[k, q, 0]
        cell[i] = k
        if bad[k]:
            n_bad += 1
    return n_bad


_CACHE: OrderedDict[BladeKey, RotorTable] = OrderedDict()
_CACHE_SIZE = 64


def rotor_table(key: BladeKey) -> RotorTable:
    """The :class:`RotorTable` of a blade, built once per process (LRU of 64)."""
    table = _CACHE.get(key)
    if table is None:
        table = RotorTable(key)
        _CACHE[key] = table
        while len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    else:
        _CACHE.move_to_end(key)
    return table
