"""Blade twist laws: their validation and the pitch moment of the uniform-inflow model.

Three laws, all with the collective ``theta0`` [rad] added everywhere:

- ``"linear"``:     theta(x) = theta0 + twist * x          (twist = theta_tw [rad])
- ``"hyperbolic"``: theta(x) = theta0 + twist / x          (twist = theta_h [rad],
  wash-out is positive; paper Eq. 11 with theta_h = -theta_I)
- ``"tabulated"``:  theta(x) = theta0 + interp(x, table_x, table)   (constant
  extrapolation outside the table, as :func:`numpy.interp`)

The annulus relations only need ``phi(x) = theta(x) * x`` [rad], which stays finite
at the hub for the hyperbolic law; the annular model evaluates it node by node
(:func:`.bemt.annulus_integrals`), the uniform model through :meth:`TwistLaw.pitch_moment`.
The derivation is in ``docs/rotor.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["TWIST_LAWS", "TwistLaw", "make_twist"]

TWIST_LAWS = ("linear", "hyperbolic", "tabulated")
FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class TwistLaw:
    """A validated twist law.

    Attributes
    ----------
    law : str
        ``"linear"``, ``"hyperbolic"`` or ``"tabulated"``.
    twist : ndarray
        theta_tw (linear) or theta_h (hyperbolic) [rad]; 0 for tabulated.
    table_x : ndarray or None
        Stations x = r/R of the table, shape ``(m,)``, strictly increasing [-].
    table : ndarray or None
        Twist at the stations, shape ``(..., m)`` [rad].
    """

    law: str
    twist: FloatArray
    table_x: FloatArray | None = None
    table: FloatArray | None = None

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """Shape the twist parameters contribute to a batch."""
        if self.law == "tabulated":
            return self.table.shape[:-1]
        return self.twist.shape

    def _interp(self, x: FloatArray) -> FloatArray:
        xt = self.table_x
        idx = np.clip(np.searchsorted(xt, x, side="right") - 1, 0, xt.size - 2)
        w = np.clip((x - xt[idx]) / (xt[idx + 1] - xt[idx]), 0.0, 1.0)
        table = np.broadcast_to(self.table, x.shape[:-2] + self.table.shape[-1:])
        flat = idx.reshape(x.shape[:-2] + (-1,))
        lo = np.take_along_axis(table, flat, axis=-1).reshape(x.shape)
        hi = np.take_along_axis(table, flat + 1, axis=-1).reshape(x.shape)
        return lo + w * (hi - lo)

    def pitch_moment(self, theta0: FloatArray, x0: FloatArray) -> FloatArray:
        """Integral of theta(x) x^2 over [x0, 1] [rad] (uniform inflow, Eq. 10)."""
        base = theta0 * (1.0 - x0**3) / 3.0
        if self.law == "linear":
            return base + self.twist * (1.0 - x0**4) / 4.0
        if self.law == "hyperbolic":
            return base + self.twist * (1.0 - x0**2) / 2.0
        # piecewise-linear table times x^2 is cubic per segment: 2-point Gauss is exact
        edges = np.clip(np.concatenate([[0.0], self.table_x, [1.0]]), x0[..., None], 1.0)
        a, b = edges[..., :-1], edges[..., 1:]
        g = np.array([-1.0, 1.0]) / np.sqrt(3.0)
        x = 0.5 * (a + b)[..., None] + 0.5 * (b - a)[..., None] * g
        shape = np.broadcast_shapes(x.shape[:-2], self.table.shape[:-1])
        x = np.broadcast_to(x, shape + x.shape[-2:])
        vals = self._interp(x) * x**2
        return base + np.sum(0.5 * (b - a) * np.sum(vals, axis=-1), axis=-1)


def make_twist(
    twist_law: str,
    twist: ArrayLike | None = 0.0,
    twist_table_x: ArrayLike | None = None,
    twist_table: ArrayLike | None = None,
) -> TwistLaw:
    """Validate a twist law and return a :class:`TwistLaw`.

    Parameters
    ----------
    twist_law : str
        ``"linear"``, ``"hyperbolic"`` or ``"tabulated"``.
    twist : float or array_like or None
        theta_tw (linear) or theta_h (hyperbolic) [rad]. Must be 0 or None for
        ``"tabulated"``.
    twist_table_x : array_like, shape (m,), optional
        Stations x = r/R, strictly increasing, m >= 2 [-] (tabulated only).
    twist_table : array_like, shape (..., m), optional
        Twist at the stations [rad] (tabulated only).

    Raises
    ------
    ValueError
        Unknown law, missing or malformed table, or a twist given with a table.
    """
    if twist_law not in TWIST_LAWS:
        raise ValueError(f"unknown twist law {twist_law!r}; expected one of {TWIST_LAWS}")
    if twist_law != "tabulated":
        if twist_table is not None or twist_table_x is not None:
            raise ValueError(f"twist law {twist_law!r} takes no twist table")
        tw = np.asarray(0.0 if twist is None else twist, dtype=float)
        return TwistLaw(twist_law, tw)
    if twist is not None and np.any(np.asarray(twist) != 0.0):
        raise ValueError("twist law 'tabulated' takes its twist from the table; pass twist=0")
    if twist_table_x is None or twist_table is None:
        raise ValueError("twist law 'tabulated' needs twist_table_x and twist_table")
    xt = np.asarray(twist_table_x, dtype=float)
    tb = np.asarray(twist_table, dtype=float)
    if xt.ndim != 1 or xt.size < 2 or np.any(np.diff(xt) <= 0.0):
        raise ValueError("twist_table_x must be 1-D, of length >= 2 and strictly increasing")
    if tb.shape[-1:] != xt.shape:
        raise ValueError(f"twist_table last axis {tb.shape} must match twist_table_x {xt.shape}")
    return TwistLaw("tabulated", np.zeros(()), xt, tb)
