"""Modal properties of eigenvalues: frequency, damping, period, time constant.

One reason: element-by-element properties of eigenvalues of real systems and
which of them represent a mode (real ones and the ``Im > 0`` member of a
conjugate pair); ``|lambda| <= origin_tol`` is *at the origin* (neutral: no
damping ratio, no time constant). Conventions in ``docs/modes.md`` section 7.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "ModalProperties",
    "modal_properties",
    "mode_mask",
]


@dataclass(frozen=True)
class ModalProperties:
    """Modal properties of eigenvalues, element by element (shape of the input).

    Attributes
    ----------
    eigenvalue : numpy.ndarray of complex
        The eigenvalues [1/s].
    natural_frequency : numpy.ndarray
        ``|lambda|`` [rad/s] (about 0 at the origin).
    damping_ratio : numpy.ndarray
        ``-Re(lambda) / |lambda|`` [-]: +1 stable real, -1 unstable real;
        NaN at the origin (never a silent value).
    period : numpy.ndarray
        ``2 pi / |Im(lambda)|`` [s]; NaN where not oscillatory.
    time_constant : numpy.ndarray
        ``-1 / Re(lambda)`` [s] for real eigenvalues, negative when unstable
        (then ``|time_constant|`` is the e-folding time of the divergence);
        NaN where oscillatory or at the origin.
    is_oscillatory : numpy.ndarray of bool
        ``|Im(lambda)| > origin_tol`` and not at the origin.
    at_origin : numpy.ndarray of bool
        ``|lambda| <= origin_tol``.
    """

    eigenvalue: NDArray[np.complex128]
    natural_frequency: NDArray[np.float64]
    damping_ratio: NDArray[np.float64]
    period: NDArray[np.float64]
    time_constant: NDArray[np.float64]
    is_oscillatory: NDArray[np.bool_]
    at_origin: NDArray[np.bool_]


def modal_properties(eigenvalues: ArrayLike, origin_tol: float = 1e-9) -> ModalProperties:
    """Natural frequency, damping ratio, period and time constant of eigenvalues.

    Parameters
    ----------
    eigenvalues : array_like of complex, any shape
        Eigenvalues [1/s].
    origin_tol : float
        Eigenvalues with ``|lambda| <= origin_tol`` are at the origin, and
        imaginary parts ``|Im| <= origin_tol`` count as real [1/s].

    Returns
    -------
    ModalProperties
        Arrays of the input's shape.
    """
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    wn = np.abs(lam)
    origin = wn <= origin_tol
    osc = (np.abs(lam.imag) > origin_tol) & ~origin
    aperiodic = ~osc & ~origin
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta = np.where(origin, np.nan, -lam.real / np.where(origin, 1.0, wn))
        period = np.where(osc, 2.0 * np.pi / np.abs(np.where(osc, lam.imag, 1.0)), np.nan)
        tau = np.where(aperiodic, -1.0 / np.where(aperiodic, lam.real, 1.0), np.nan)
    return ModalProperties(lam, wn, zeta, period, tau, osc, origin)


def mode_mask(eigenvalues: ArrayLike, origin_tol: float = 1e-9) -> NDArray[np.bool_]:
    """True for the eigenvalues that represent a mode: real ones and ``Im > 0`` of pairs.

    Parameters
    ----------
    eigenvalues : array_like of complex, shape (..., n)
        Eigenvalues of real matrices (complex ones in conjugate pairs) [1/s].
    origin_tol : float
        As in :func:`modal_properties` [1/s].
    """
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    return ~((np.abs(lam.imag) > origin_tol) & (np.abs(lam) > origin_tol) & (lam.imag < 0.0))
